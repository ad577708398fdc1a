"""The 3D view of the scene (view3d), its Qt-free geometry (geometry), the OpenGL view and items
(gl_view), its primitive meshes (primitives) and the background mesh loader (mesh_loader)."""

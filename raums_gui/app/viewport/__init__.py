"""The 3D view of the scene, its primitive meshes and the background mesh loader."""

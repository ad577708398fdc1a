"""URDF import and export (issue #5); see :mod:`.urdf_import` and :mod:`.urdf_export`.

- ``import_urdf(path, tip=None, package_dirs=()) -> Scene`` (warnings in ``scene.scene_warnings``)
- ``import_urdf_with_report(path, tip=None, package_dirs=()) -> (Scene, [Finding])``
- ``export_urdf(scene, out_path) -> [Finding]`` (the warnings), ``urdf_text(scene, out_path=None)``
- ``rebase_mesh_paths(scene, scene_file)``: imported (absolute) mesh paths made relative to where
  the scene will be saved
- ``load_mesh(path, scale)``: cached mesh loading for the viewer and the collision checker
"""
from .urdf_export import export_urdf, urdf_text
from .urdf_import import import_urdf, import_urdf_with_report, rebase_mesh_paths
from .urdf_meshes import MeshError, clear_cache, load_mesh, resolve_shape_file

__all__ = [
    "import_urdf", "import_urdf_with_report", "export_urdf", "urdf_text", "rebase_mesh_paths",
    "load_mesh", "clear_cache", "resolve_shape_file", "MeshError",
]

"""URDF import and export; see :mod:`.urdf_import` and :mod:`.urdf_export`.

- ``import_urdf(path, tip=None, package_dirs=()) -> Scene`` (warnings in ``scene.scene_warnings``)
- ``import_urdf_with_report(path, tip=None, package_dirs=()) -> (Scene, [Finding])``
- ``urdf_chain_ends(path, package_dirs=()) -> [ChainEnd]``: the links a chain can end at
- ``in_urdf_terms(scene, error)``: an error about an imported scene's shape, placed in the URDF
- ``export_urdf(scene, out_path) -> [Finding]`` (the warnings), ``urdf_text(scene, out_path=None)``
- ``rebase_mesh_paths(scene, scene_file)``: imported (absolute) mesh paths made relative to where
  the scene will be saved
- ``load_mesh`` / ``display_mesh``: the one shared mesh cache (:mod:`.meshes`), re-exported
"""
from .urdf_export import export_urdf, urdf_text
from .urdf_import import (ChainEnd, import_urdf, import_urdf_with_report, in_urdf_terms, rebase_mesh_paths,
                          urdf_chain_ends)
from .meshes import MeshError, clear_cache, display_mesh, load_mesh, resolve_shape_file

__all__ = [
    "import_urdf", "import_urdf_with_report", "urdf_chain_ends", "ChainEnd", "export_urdf", "urdf_text",
    "rebase_mesh_paths", "in_urdf_terms",
    "load_mesh", "display_mesh", "clear_cache", "resolve_shape_file", "MeshError",
]

"""Files: scene JSON (load/save), URDF import/export, result tables."""
from .scene_json import load_scene, save_scene, scene_from_dict, scene_to_dict


def import_urdf(path, tip=None, package_dirs=()):
    """A scene whose manipulator is the URDF's chain from its root to ``tip`` (see docs/architecture.md)."""
    from .urdf import import_urdf as _import

    return _import(path, tip=tip, package_dirs=package_dirs)


__all__ = ["load_scene", "save_scene", "import_urdf", "scene_from_dict", "scene_to_dict"]

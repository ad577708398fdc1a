"""Loading the mesh files that scenes (and imported URDFs) reference, with a cache.

Import never loads meshes; the 3D view and the collision checker do, through :func:`load_mesh`,
so a file used by several shapes, scenes or re-opened scenes is read once. The cache is keyed by
the real path and the file's size and modification time (an edited file is read again) and
holds unscaled meshes; :func:`load_mesh` returns a scaled copy when a scale is given.
"""
from __future__ import annotations

import os
import threading
from collections import OrderedDict

import numpy as np

_lock = threading.Lock()
_cache: "OrderedDict[tuple, object]" = OrderedDict()
MAX_ENTRIES = 256


class MeshError(ValueError):
    """A mesh file that cannot be read."""


def _read(path: str):
    import trimesh

    try:
        loaded = trimesh.load(path, force="mesh", process=False)
    except Exception as e:  # trimesh raises many kinds
        raise MeshError(f"{path}: cannot read the mesh: {e}") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise MeshError(f"{path}: no triangles in the file")
    loaded.vertices.flags.writeable = False
    loaded.faces.flags.writeable = False
    return loaded


def resolve_shape_file(file: str, scene_path=None) -> str:
    """Absolute path of a shape's ``file``: absolute as is, else relative to the scene file's folder."""
    if os.path.isabs(file):
        return file
    base = os.path.dirname(os.path.abspath(os.fspath(scene_path))) if scene_path else os.getcwd()
    return os.path.normpath(os.path.join(base, file))


def load_mesh(path, scale=(1.0, 1.0, 1.0)):
    """The mesh at ``path`` as a ``trimesh.Trimesh`` (shared and read-only when unscaled: copy
    it before changing it), scaled by ``scale`` (per axis). Raises :class:`MeshError`."""
    path = os.fspath(path)
    try:
        real = os.path.realpath(path)
        st = os.stat(real)
    except OSError as e:
        raise MeshError(f"{path}: cannot read the mesh: {e.strerror or e}") from None
    key = (real, st.st_size, st.st_mtime_ns)
    with _lock:
        mesh = _cache.get(key)
        if mesh is not None:
            _cache.move_to_end(key)
    if mesh is None:
        mesh = _read(real)
        with _lock:
            _cache[key] = mesh
            while len(_cache) > MAX_ENTRIES:
                _cache.popitem(last=False)
    s = np.asarray(scale, dtype=float).reshape(3)
    if np.all(s == 1.0):
        return mesh
    scaled = mesh.copy()
    scaled.vertices = np.asarray(mesh.vertices) * s
    if np.prod(s) < 0:
        scaled.invert()
    return scaled


def clear_cache() -> None:
    with _lock:
        _cache.clear()

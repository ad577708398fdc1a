"""The one place mesh files are read: a thread-safe cache shared by the 3D view, the collision
checker and anything else that needs a scene's (or an imported URDF's) meshes.

- :func:`load_mesh` gives the file's triangles as read (no vertex merging), as a read-only
  ``trimesh.Trimesh`` shared by every caller, or a scaled copy when a scale is given.
- :func:`display_mesh` gives ``(vertices float32 (V,3), faces int32 (F,3))`` for drawing, scaled,
  and, when the mesh has more than ``max_faces`` triangles, decimated by quadric error (trimesh with fast-simplification) — CAD exports of robot links often carry
  10^5 triangles that a software renderer draws slowly and the eye does not need.

The cache is keyed by the real path and the file's size and modification time, so an edited file
is read again. A file is read once even when several threads ask for it at the same moment (the
others wait for the first). Units: whatever the file holds (URDF and scene meshes are in metres);
``scale`` multiplies per axis, a mirroring scale (odd number of negative factors) flips the
winding so that normals stay outward.
"""
from __future__ import annotations

import os
import threading
from collections import OrderedDict

import numpy as np

MAX_ENTRIES = 256
DISPLAY_MAX_FACES = 20000  # triangles per mesh drawn in the 3D view

_lock = threading.Lock()
_raw: "OrderedDict[tuple, object]" = OrderedDict()  # file key -> Trimesh as read
_display: "OrderedDict[tuple, tuple]" = OrderedDict()  # (file key, scale, max_faces) -> (V, F)
_reading: dict = {}  # file key -> Event set when the first reader is done
_making_display = threading.Lock()  # held while a display mesh is made (see display_mesh)


class MeshError(ValueError):
    """A mesh file that cannot be read (the message starts with the path)."""


def resolve_shape_file(file: str, scene_path=None) -> str:
    """Absolute path of a shape's ``file`` (a ``file://`` prefix dropped): absolute as is, else
    relative to the folder of the scene file ``scene_path`` (the working folder without one)."""
    if file.startswith("file://"):
        file = file[len("file://"):]
    if os.path.isabs(file):
        return os.path.normpath(file)
    base = os.path.dirname(os.path.abspath(os.fspath(scene_path))) if scene_path else os.getcwd()
    return os.path.normpath(os.path.join(base, file))


def mesh_shapes(scene) -> list:
    """Every mesh shape of a scene: the links' collision and visual shapes, then the objects'."""
    shapes = [s for link in scene.manipulator.links for s in list(link.shapes) + list(link.visual_shapes)]
    shapes += [obj.shape for obj in scene.environment]
    return [s for s in shapes if s.type == "mesh" and s.file]


def rebased_mesh_files(scene, old_base, new_path, absolute_too: bool = False) -> list:
    """``[(shape, new file)]``: the scene's mesh files written relative to the folder of
    ``new_path`` (where the scene is about to be saved) so that they name the same files as
    they do relative to ``old_base``'s folder (the scene's old file; None: the working folder).
    Absolute paths are rewritten only with ``absolute_too`` (an imported URDF's meshes), and
    then only when a relative path exists (not across Windows drives); URIs are left alone."""
    old_dir = os.path.dirname(os.path.abspath(os.fspath(old_base))) if old_base else os.getcwd()
    new_dir = os.path.dirname(os.path.abspath(os.fspath(new_path)))
    out = []
    for s in mesh_shapes(scene):
        if "://" in s.file:
            continue
        if os.path.isabs(s.file):
            if not absolute_too:
                continue
            target = os.path.normpath(s.file)
        else:
            target = os.path.normpath(os.path.join(old_dir, s.file))
        try:
            file = os.path.relpath(target, new_dir).replace(os.sep, "/")
        except ValueError:  # another drive
            file = target
        if file != s.file:
            out.append((s, file))
    return out


def _file_key(path: str) -> tuple:
    try:
        real = os.path.realpath(path)
        st = os.stat(real)
    except OSError as e:
        raise MeshError(f"{path}: cannot read the mesh: {e.strerror or e}") from None
    return real, st.st_size, st.st_mtime_ns


def _read(path: str):
    import trimesh

    try:
        loaded = trimesh.load(path, force="mesh", process=False)
    except Exception as e:  # trimesh and its readers raise many kinds
        raise MeshError(f"{path}: cannot read the mesh: {type(e).__name__}: {e}") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise MeshError(f"{path}: no triangles in the file")
    if not np.all(np.isfinite(loaded.vertices)):
        raise MeshError(f"{path}: the mesh has non-finite vertices")
    loaded.vertices.flags.writeable = False
    loaded.faces.flags.writeable = False
    return loaded


def _remember(table: OrderedDict, key, value) -> None:
    with _lock:
        table[key] = value
        table.move_to_end(key)
        while len(table) > MAX_ENTRIES:
            table.popitem(last=False)


def _raw_mesh(path: str):
    key = _file_key(path)
    while True:
        with _lock:
            mesh = _raw.get(key)
            if mesh is not None:
                _raw.move_to_end(key)
                return key, mesh
            waiting = _reading.get(key)
            if waiting is None:
                _reading[key] = threading.Event()
                break
        waiting.wait()  # another thread reads it; then look again (it may have failed)
    try:
        mesh = _read(key[0])
        _remember(_raw, key, mesh)
        return key, mesh
    finally:
        with _lock:
            _reading.pop(key).set()


def _scale(scale) -> np.ndarray:
    s = np.asarray(scale if scale is not None else (1.0, 1.0, 1.0), dtype=float).reshape(3)
    if not np.all(np.isfinite(s)) or np.any(s == 0):
        raise MeshError(f"scale {tuple(s)}: must be three finite non-zero numbers")
    return s


def load_mesh(path, scale=(1.0, 1.0, 1.0)):
    """The mesh at ``path`` as a ``trimesh.Trimesh``, triangles as in the file. Unscaled: the
    shared read-only cached object (copy it before changing it); scaled: a new mesh with the
    vertices multiplied per axis. Raises :class:`MeshError`."""
    _, mesh = _raw_mesh(os.fspath(path))
    s = _scale(scale)
    if np.all(s == 1.0):
        return mesh
    scaled = mesh.copy()
    scaled.vertices = np.asarray(mesh.vertices) * s
    if np.prod(s) < 0:
        scaled.invert()
    return scaled


def display_mesh(path, scale=(1.0, 1.0, 1.0), max_faces: int = DISPLAY_MAX_FACES):
    """``(vertices, faces)`` of the mesh at ``path`` for drawing: float32 (V,3) in the file's
    units times ``scale``, int32 (F,3), both read-only, at most about ``max_faces`` triangles
    (above that: vertices merged, then quadric decimation). Cached. Raises :class:`MeshError`."""
    key, raw = _raw_mesh(os.fspath(path))
    s = _scale(scale)
    dkey = (key, tuple(s), int(max_faces))
    # one display mesh made at a time: threads asking at once share the first one's result, and
    # the decimation (fast-simplification) is not safe to run in two threads at once
    with _making_display:
        with _lock:
            hit = _display.get(dkey)
        if hit is not None:
            return hit
        V, F = _display_arrays(raw, s, max_faces)
        _remember(_display, dkey, (V, F))
    return V, F


def _display_arrays(raw, s, max_faces: int) -> tuple:
    """(V float32, F int32), read-only, of the raw mesh scaled by ``s``, decimated above ``max_faces``."""
    import trimesh

    mesh = trimesh.Trimesh(np.asarray(raw.vertices) * s, np.asarray(raw.faces), process=False)
    if np.prod(s) < 0:
        mesh.invert()
    if len(mesh.faces) > max_faces:  # decimation needs the triangles connected: merge first
        mesh.merge_vertices()
        try:
            mesh = mesh.simplify_quadric_decimation(face_count=int(max_faces))
        except Exception:  # fast-simplification missing or failing: draw every triangle
            pass
    V = np.ascontiguousarray(mesh.vertices, dtype=np.float32)
    F = np.ascontiguousarray(mesh.faces, dtype=np.int32)
    V.setflags(write=False)
    F.setflags(write=False)
    return V, F


def cached_display_mesh(path, scale=(1.0, 1.0, 1.0), max_faces: int = DISPLAY_MAX_FACES):
    """What :func:`display_mesh` would return, when it is already cached; else None (never reads
    the file, so it is cheap enough for the GUI thread)."""
    try:
        key = _file_key(os.fspath(path))
        dkey = (key, tuple(_scale(scale)), int(max_faces))
    except MeshError:
        return None
    with _lock:
        return _display.get(dkey)


def clear_cache() -> None:
    """Forget every cached mesh (files are also read again when their size or time changes)."""
    with _lock:
        _raw.clear()
        _display.clear()

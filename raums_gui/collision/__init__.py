"""Collision checks of the manipulator against its working environment and itself (FCL).

Qt-free. ::

    from raums_gui.collision import CollisionWorld, SweepResult, GeometryError
    world = CollisionWorld(scene, model, allowed_pairs=[["link1", "link3"]])
    res = world.sweep(t, q)            # SweepResult: per-pair distances, contacts, first contacts
    world.check_state(q)               # {(link, object): distance} at one configuration

See :mod:`raums_gui.collision.world` for what is checked and what the distances mean.
"""
from .geometry import MESH_MODES, GeometryError, MeshGeometry, clear_mesh_cache, load_mesh
from .world import DEFAULT_CAPSULE_RADIUS, DEFAULT_DISTANCE_CAP, CollisionWorld, SweepResult

__all__ = [
    "CollisionWorld", "SweepResult", "GeometryError", "load_mesh", "clear_mesh_cache", "MeshGeometry",
    "DEFAULT_DISTANCE_CAP", "DEFAULT_CAPSULE_RADIUS", "MESH_MODES",
]

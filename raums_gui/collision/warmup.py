"""Compile (or load from the cache) the collision kernels once, on a tiny scene.

numba compiles a kernel at its first call (about 15–25 s for these, fresh) while holding the
interpreter lock; ``python -m raums_gui.collision.warmup`` at set-up time keeps that out of the
first ``raums check`` or the first run in the window. Every sweep calls the same three kernels
with the same argument types, so one sweep compiles all of them.
"""
from __future__ import annotations

import time


def warm() -> float:
    """One sweep and one state check of a 2-link arm against a sphere, one sphere tree;
    returns the seconds."""
    import numpy as np

    from ..model.components import DH, EnvironmentObject, Joint, Link, Manipulator, Pose, Scene, Shape
    from .world import CollisionWorld

    t0 = time.perf_counter()
    links = [Link(name="a", joint=Joint(dh=DH(a=0.5))), Link(name="b", joint=Joint(type="prismatic", dh=DH(a=0.5)))]
    scene = Scene(manipulator=Manipulator(links=links),
                  environment=[EnvironmentObject("ball", Shape("sphere", radius=0.1), Pose((1.0, 0.5, 0.0)))])
    world = CollisionWorld(scene)
    world.sweep(np.zeros(2), np.zeros((2, 2)))
    world.check_state(np.zeros(2))
    from .kernels import build_sphere_tree

    tri = np.array([[[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]] * 9) + np.arange(9.0)[:, None, None]
    build_sphere_tree(tri, 4)  # compiled at the first non-convex mesh otherwise
    return time.perf_counter() - t0


if __name__ == "__main__":
    print(f"collision kernels ready ({warm():.1f} s)")

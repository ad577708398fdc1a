"""Integer codes shared by the collision kernels and their callers, and the numba options.

Part kinds (``kind[k]``), pair modes (``mode[j]``, see :mod:`raums_gui.collision.kernels`) and
value flags (``flag[s, j]``: what a part-pair value at sample s is).
"""
from __future__ import annotations

SPHERE = 0
CAPSULE = 1
BOX = 2
CYLINDER = 3
MESH_CONVEX = 4  # a convex polytope (a convex mesh, or any mesh's hull in mesh_mode "hull")
MESH_BVH = 5  # a non-convex mesh (FCL BVH; its hull gives bounds)

MODE_SSV = 0
MODE_A_SSV = 1
MODE_B_SSV = 2
MODE_GJK = 3
MODE_HULL = 4
MODE_FCL = 5

EXACT = 0  # value is the distance (signed where cheap)
BOUND = 1  # value is a lower bound above the cap
NEED_FCL = 2  # value is a lower bound (<= cap) that FCL must refine

JIT = dict(cache=True, nogil=True)
# Hot helpers that allocate nothing: compiled without numba's reference counting, which would
# otherwise cost ~100 ns a call in atomic increments and decrements of their array arguments.
HOT = dict(cache=True, nogil=True, _nrt=False)

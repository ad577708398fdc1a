"""Compiled inner loops (numba, ``nogil``, cached) of the collision sweep.

Every geometry *part* (one shape of a link or of an environment object) carries a bounding
*swept-sphere volume* (SSV): a segment ``bseg`` (two end points, part frame) and a radius
``brad``; the points within ``brad`` of the segment contain the part. For spheres and capsules
the SSV *is* the part (its *core* is the point or segment, its radius the shape's).

Distances computed here, per sample and per part pair (``mode``):

* ``MODE_SSV`` (sphere/capsule pairs): ``|core_a, core_b| - r_a - r_b``, exact and signed.
* ``MODE_A_SSV`` / ``MODE_B_SSV`` (sphere/capsule against box or cylinder):
  ``min_s sdf(p(s)) - r`` over the capsule's core segment ``p(s)``, ``sdf`` the body's exact
  signed distance function. For a box the core's distance is piecewise quadratic (exact, closed
  form). Otherwise (cylinders, or a core that meets the box) a golden-section search: the SDF of
  a convex body is convex, so along the segment it is a convex function of ``s`` (found to
  1e-11 m). Positive values are the exact distance; negative ones are
  ``-(depth of the core inside the body) - r``, a penetration measure whose sign is exact.
* ``MODE_GJK`` (other convex pairs: box, cylinder, convex mesh, with each other or with a
  sphere/capsule core): the GJK distance algorithm on support functions (a convex mesh's
  support by hill climbing on its hull's vertex graph), to 1e-10 m (+1e-10 relative; curved
  cylinders converge more slowly, in a bounded number of iterations). When the cores overlap
  the pair is flagged for FCL, which gives the penetration depth.
* ``MODE_HULL`` (a non-convex mesh): GJK on the convex hulls gives a lower bound; within the
  cap a branch-and-bound search over the mesh's bounding-sphere tree with exact per-triangle
  distances (segment-triangle, box-triangle, triangle-triangle; GJK for cylinders and convex
  meshes) and, when the hull overlaps but no triangle is touched, a ray-parity containment test
  for closed meshes.
* ``MODE_FCL``: always flagged for FCL (used to cross-check).

Every mode first computes the SSV lower bound; a pair whose bound exceeds the cap keeps it
(flag ``BOUND``).

Modules: :mod:`.codes` (part kinds, pair modes, flags), :mod:`.distance` (primitive distances),
:mod:`.gjk`, :mod:`.bvh` (sphere trees and their searches), :mod:`.sweep` (all pairs at all
samples). Frames: parts are placed by world_T_part, link frames by world_T_link; lengths in m.
"""
from .bvh import BvhPool, SphereTree, build_sphere_tree
from .codes import (BOUND, BOX, CAPSULE, CYLINDER, EXACT, MESH_BVH, MESH_CONVEX, MODE_A_SSV, MODE_B_SSV, MODE_FCL, MODE_GJK,
                    MODE_HULL, MODE_SSV, NEED_FCL, SPHERE)
from .distance import sdf_box, sdf_cylinder, segment_distance
from .sweep import Parts, pair_values, reduce_pairs

__all__ = [
    "SPHERE", "CAPSULE", "BOX", "CYLINDER", "MESH_CONVEX", "MESH_BVH",
    "MODE_SSV", "MODE_A_SSV", "MODE_B_SSV", "MODE_GJK", "MODE_HULL", "MODE_FCL", "EXACT", "BOUND", "NEED_FCL",
    "BvhPool", "SphereTree", "Parts", "build_sphere_tree", "pair_values", "reduce_pairs",
    "sdf_box", "sdf_cylinder", "segment_distance",
]

"""URDF links merged into the bodies of an imported scene: which scene body (or the base group)
owns each URDF link, and the scene links and base environment objects built from them (see
:mod:`.urdf_import`)."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..model.components import Drive, EnvironmentObject, Inertia, Joint, Limits, Link, Pose, Shape
from ..spatial import matrix_to_rpy
from .urdf_inertial import check_merged, merge_inertial

if TYPE_CHECKING:
    from .urdf_import import _Context, _Tree, _UJoint


def pose_of(T: np.ndarray) -> Pose:
    """The pose of the homogeneous transform ``T`` (m, rad; xyz then roll-pitch-yaw)."""
    # (+ 0.0 turns -0.0 into 0.0)
    return Pose(tuple(float(v) + 0.0 for v in T[:3, 3]), tuple(float(v) + 0.0 for v in matrix_to_rpy(T[:3, :3])))


def moved_shape(s: Shape, T: np.ndarray, exact: bool) -> Shape:
    """The shape ``s`` (placed in a link frame L) placed in frame B, with ``T`` = B_T_L."""
    if exact:
        origin = Pose(tuple(s.origin.xyz), tuple(s.origin.rpy))
    else:
        origin = pose_of(T @ s.origin.matrix())
    return Shape(s.type, size=s.size, radius=s.radius, length=s.length, file=s.file, scale=s.scale, origin=origin,
                 color=s.color)


def link_owners(tree: _Tree, tip: str, body_joints: list) -> dict:
    """The owner of every URDF link: link name -> (body index, or -1 for the base group,
    owner_T_link, exact); joints off the chain are locked at 0, with warnings."""
    ctx, root_name = tree.ctx, tree.root_name
    body_index = {j.name: k for k, j in enumerate(body_joints)}
    owner: dict[str, tuple] = {root_name: (-1, np.eye(4), True)}
    for name in tree.order:
        k, T, exact = owner[name]
        for j in tree.children[name]:
            if j.name in body_index:
                owner[j.child] = (body_index[j.name], np.eye(4), True)
                continue
            if j.type != "fixed":
                why = ("urdf-mimic", j.mimic) if j.mimic else ("urdf-off-chain", root_name, tip)
                into = ("-into-link", body_joints[k].child) if k >= 0 else ("-into-base", root_name)
                ctx.warn(f"joint '{j.name}'", why[0] + into[0], j.type, *why[1:], into[1])
                if (j.lower is not None and j.lower > 0) or (j.upper is not None and j.upper < 0):
                    ctx.warn(f"joint '{j.name}'", "urdf-locked-outside-limits", j.lower, j.upper)
            owner[j.child] = (k, T @ j.T, exact and j.origin.is_identity())
    return owner


def merged_shapes(part_list: list, place: str, places: dict) -> tuple[list, list]:
    """The collision and visual shapes of merged URDF links ``(owner_T_link, exact, _ULink)``, in
    the owner's frame; records in ``places`` the URDF element of each collision shape."""
    shapes, visuals = [], []
    for T, exact, ul in part_list:
        geoms = ul.collisions or ul.visuals
        places.update((f"{place}.shapes[{len(shapes) + i}]", g.place) for i, g in enumerate(geoms))
        shapes += [moved_shape(g.shape, T, exact) for g in geoms]
        visuals += [moved_shape(g.shape, T, exact) for g in ul.visuals]
    return shapes, visuals


def scene_link(ctx: _Context, k: int, j: _UJoint, owner: dict, part_list: list, places: dict) -> Link:
    """Scene link ``k``: URDF joint ``j`` and the URDF links merged into its child (``part_list``)."""
    _, T, exact = owner[j.parent]
    origin = Pose(tuple(j.origin.xyz), tuple(j.origin.rpy)) if exact else pose_of(T @ j.T)
    joint = Joint(
        type="prismatic" if j.type == "prismatic" else "revolute",
        dh=None,
        origin=origin,
        axis=tuple(float(v) for v in j.axis),
        limits=Limits(lower=j.lower, upper=j.upper, velocity=j.velocity, effort=j.effort),
    )
    mass, com, I = merge_inertial([(T_, ul) for T_, _, ul in part_list])
    check_merged(ctx, j.child, [ul for _, _, ul in part_list], I)
    shapes, visuals = merged_shapes(part_list, f"manipulator.links[{k}]", places)
    link = Link(
        name=j.child,
        joint=joint,
        mass=mass,
        com=tuple(float(v) for v in com),
        inertia=Inertia.from_matrix(I),
        shapes=shapes,
        drive=Drive(
            viscous_friction=j.damping,
            coulomb_friction=j.friction,
            torque_limit=j.effort,
            velocity_limit=j.velocity,
        ),
    )
    link.visual_shapes = visuals
    return link


def base_objects(ctx: _Context, part_list: list, used: set, places: dict) -> list:
    """The shapes of the base group (``part_list``) as environment objects, named after their URDF
    link and unlike the names in ``used``."""
    environment = []
    check_merged(ctx, None, [ul for _, _, ul in part_list], np.zeros((3, 3)))  # no dynamics there
    for T, exact, ul in part_list:
        geoms = ul.collisions or ul.visuals
        for n, g in enumerate(geoms):
            name = ul.name if len(geoms) == 1 else f"{ul.name}_{n + 1}"
            while name in used:
                name += "_"
            used.add(name)
            pose = Pose() if exact else pose_of(T)
            places[f"environment[{len(environment)}].shape"] = g.place
            environment.append(EnvironmentObject(name=name, shape=moved_shape(g.shape, np.eye(4), True), pose=pose))
    return environment

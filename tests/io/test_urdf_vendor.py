"""Real vendor robot descriptions, imported as a new user would (skipped when the packages that
ship them are absent): example-robot-data (package:// mesh URIs, found without package_dirs
beside the URDF) and pybullet's pybullet_data (relative mesh paths).

For each: the import time, tau and M against Pinocchio's model of the same file reduced to the
chain (1e-10 relative), every mesh found, and export -> import (1e-12) and Pinocchio on the
exported file (1e-10). Run with ``-s`` to see the timings and agreements.
"""
from __future__ import annotations

import importlib.metadata
import os
import time

import numpy as np
import pytest

from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.io.urdf import export_urdf, import_urdf, import_urdf_with_report, load_mesh

RTOL_PINOCCHIO = 1e-10
RTOL_ROUND_TRIP = 1e-12
MAX_IMPORT_SECONDS = 2.0  # the bound for opening a 7-link arm with CAD meshes
GRAVITY = (0.0, 0.0, -9.81)
SEED = 11


def erd_robots():
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    path = dist.locate_file("cmeel.prefix/share/example-robot-data/robots")
    return str(path) if os.path.isdir(path) else None


def pybullet_data_dir():
    try:
        import pybullet_data  # data only; does not import pybullet
    except ImportError:
        return None
    return pybullet_data.getDataPath()


CASES = [
    # (source, path in it, tip, joints)
    ("example-robot-data", "ur_description/urdf/ur5_robot.urdf", "tool0", 6),
    ("example-robot-data", "panda_description/urdf/panda.urdf", "panda_hand_tcp", 7),
    ("example-robot-data", "xarm_description/urdf/xarm7.urdf", None, 7),
    ("example-robot-data", "kinova_description/robots/kinova.urdf", "j2s6s200_end_effector", 6),
    ("pybullet_data", "kuka_iiwa/model.urdf", None, 7),
    ("pybullet_data", "xarm/xarm6_robot.urdf", None, 6),
    ("pybullet_data", "franka_panda/panda.urdf", "panda_grasptarget", 7),
]


def locate(source, rel_path):
    root = erd_robots() if source == "example-robot-data" else pybullet_data_dir()
    if root is None:
        pytest.skip(f"{source} is not installed")
    path = os.path.join(root, rel_path)
    if not os.path.isfile(path):
        pytest.skip(f"{rel_path} is not in this version of {source}")
    return path


def rel(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def pinocchio_errors(path, manipulator, reduce_to_chain=True):
    pin = pytest.importorskip("pinocchio")
    full = pin.buildModelFromUrdf(path)
    model = full
    if reduce_to_chain:
        chain = {full.frames[full.getFrameId(l.name)].parentJoint for l in manipulator.links}
        lock = [j for j in range(1, full.njoints) if j not in chain]
        if lock:
            model = pin.buildReducedModel(full, lock, pin.neutral(full))
    assert model.nv == manipulator.n
    data = model.createData()
    model.gravity.linear = np.asarray(GRAVITY, dtype=float)
    rng = np.random.default_rng(SEED)
    n = manipulator.n
    q, qd, qdd = rng.uniform(-1.5, 1.5, (8, n)), rng.uniform(-2, 2, (8, n)), rng.uniform(-3, 3, (8, n))
    tau = inverse_dynamics(manipulator, q, qd, qdd, gravity=GRAVITY)
    M = mass_matrix(manipulator, q)
    e_tau = e_M = 0.0
    for k in range(len(q)):
        qp = pin.integrate(model, pin.neutral(model), q[k])
        e_tau = max(e_tau, rel(tau[k], pin.rnea(model, data, qp, qd[k], qdd[k])))
        Mp = pin.crba(model, data, qp)
        e_M = max(e_M, rel(M[k], np.triu(Mp) + np.triu(Mp, 1).T))
    return e_tau, e_M


@pytest.mark.parametrize("source,rel_path,tip,joints", CASES, ids=[c[1].split("/")[-1] + "@" + c[0] for c in CASES])
def test_vendor_urdf(source, rel_path, tip, joints, tmp_path):
    path = locate(source, rel_path)
    t = time.perf_counter()
    scene, warnings = import_urdf_with_report(path, tip=tip)
    seconds = time.perf_counter() - t
    m = scene.manipulator
    assert m.n == joints
    assert seconds < MAX_IMPORT_SECONDS
    assert not any("not found" in w.problem for w in warnings), [str(w) for w in warnings]
    meshes = [s for l in m.links for s in l.shapes + l.visual_shapes if s.type == "mesh"]
    meshes += [o.shape for o in scene.environment if o.shape.type == "mesh"]
    assert meshes and all(os.path.isabs(s.file) and os.path.isfile(s.file) for s in meshes)

    e_tau, e_M = pinocchio_errors(path, m)
    out = tmp_path / "exported.urdf"
    export_urdf(scene, out)
    back = import_urdf(out)
    rng = np.random.default_rng(SEED)
    q, qd, qdd = rng.uniform(-1.5, 1.5, (3, 5, m.n))
    e_rt = max(rel(inverse_dynamics(back.manipulator, q, qd, qdd, gravity=GRAVITY), inverse_dynamics(m, q, qd, qdd, gravity=GRAVITY)),
               rel(mass_matrix(back.manipulator, q), mass_matrix(m, q)))
    e_tau_x, e_M_x = pinocchio_errors(str(out), m, reduce_to_chain=False)
    print(f"\n{source}/{rel_path} (tip {tip or 'default'}): {m.n} joints, import {1e3 * seconds:.1f} ms, "
          f"vs Pinocchio tau {e_tau:.1e} M {e_M:.1e}; exported: round trip {e_rt:.1e}, "
          f"Pinocchio tau {e_tau_x:.1e} M {e_M_x:.1e}; {len(warnings)} warnings")
    assert e_tau < RTOL_PINOCCHIO and e_M < RTOL_PINOCCHIO
    assert e_rt < RTOL_ROUND_TRIP
    assert e_tau_x < RTOL_PINOCCHIO and e_M_x < RTOL_PINOCCHIO


def test_panda_opens_with_its_collision_meshes_quickly():
    """Import plus reading every collision mesh (STL) of the 7-link Panda, trimesh already loaded."""
    import trimesh  # noqa: F401  (its own import time is not the arm's)

    path = locate("example-robot-data", "panda_description/urdf/panda.urdf")
    t = time.perf_counter()
    scene = import_urdf(path, tip="panda_hand_tcp")
    shapes = [s for l in scene.manipulator.links for s in l.shapes] + [o.shape for o in scene.environment]
    meshes = [load_mesh(s.file, s.scale) for s in shapes if s.type == "mesh"]
    seconds = time.perf_counter() - t
    print(f"\nPanda: import + {len(meshes)} collision meshes ({sum(len(x.faces) for x in meshes)} triangles) "
          f"in {1e3 * seconds:.0f} ms")
    assert len(meshes) >= 8
    assert seconds < MAX_IMPORT_SECONDS
    # read once: asked again, a file gives the cached mesh itself
    assert all(load_mesh(s.file) is load_mesh(s.file) for s in shapes if s.type == "mesh")


@pytest.mark.parametrize("source,rel_path,tip,joints", CASES, ids=[c[1].split("/")[-1] + "@" + c[0] for c in CASES])
def test_the_import_dialog_offers_the_tool_end_of_vendor_arms(source, rel_path, tip, joints):
    """File → Import URDF's first offer is the chain end these tests pick by hand (the tool
    frame, not a finger), or the one leaf."""
    from raums_gui.app.dialogs.urdf_import import preferred_chain_end
    from raums_gui.io.urdf import urdf_chain_ends

    path = locate(source, rel_path)
    ends = urdf_chain_ends(path)
    offered = preferred_chain_end(ends)
    if tip is None:
        (leaf,) = [e.link for e in ends if e.leaf]
        assert offered == leaf
    else:
        assert offered == tip
    assert len(next(e for e in ends if e.link == offered).joints) == joints


def test_cli_import_allows_the_pairs_touching_at_zero(tmp_path):
    """The Panda's link5 and link7 collision meshes overlap at q = 0: ``raums import-urdf``
    allows that pair (with a warning), so that a check at q = 0 reports no contact."""
    from raums_gui.cli import main
    from raums_gui.io import load_scene
    from raums_gui.problems.contacts import collision_report

    path = locate("example-robot-data", "panda_description/urdf/panda.urdf")
    out = tmp_path / "panda.json"
    assert main(["import-urdf", path, "--out", str(out), "--tip", "panda_hand_tcp"]) == 0
    scene = load_scene(out)
    assert {frozenset(p) for p in scene.manipulator.allowed_collisions} >= {
        frozenset(("panda_link5", "panda_link7")), frozenset(("panda_link1", "panda_link0"))}
    report = collision_report(scene)
    assert report.first_contacts == [] and report.least_clearance[0] > 0

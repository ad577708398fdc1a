"""Speed of the collision sweep: a 7-link arm against 20 objects along a long trajectory.

    .venv/bin/python benchmarks/bench_collision.py [--samples 10000] [--baseline-samples 200]

Scene: a 7-joint standard-DH arm (five links with default capsules, a cylinder on link 4, a
capsule and a box gripper on link 7) among 20 objects: boxes (table, walls, shelves),
spheres, cylinders, capsules, a convex icosphere mesh (5120 triangles) and a non-convex torus
mesh (~3600 triangles), both written to a temporary STL. The trajectory (sinusoids in every
joint) passes near several objects and touches some.

Printed: the sweep's time per sample for several distance caps and modes, the FCL queries it
still made (penetration depths at contact samples), the ratio to the bare FCL queries done in a
plain Python loop over the same part pairs (per sample: set the link transforms, one
``fcl.distance`` per part pair; timed on a subset of samples), an FCL broad-phase manager
(collide only, no distances), and the same sweeps without the non-convex mesh.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import fcl  # noqa: E402
import trimesh  # noqa: E402

from raums_gui.collision import CollisionWorld  # noqa: E402
from raums_gui.kinematics import link_transforms  # noqa: E402
from raums_gui.spatial import matrix_to_rpy, rotation_z_to  # noqa: E402
from raums_gui.model import DH, EnvironmentObject, Inertia, Joint, Link, Manipulator, Pose, Scene, Shape, compile_manipulator  # noqa: E402

PI = np.pi


def _segment_origin(model, i: int) -> Pose:
    """The pose (link frame) of a shape along link i's kinematic segment, z along it, centred."""
    p0 = np.linalg.inv(model.body_T_link[i])[:3, 3]
    d = -p0
    return Pose(tuple(p0 + d / 2), tuple(matrix_to_rpy(rotation_z_to(d / np.linalg.norm(d)))))


def build_scene(folder: str) -> Scene:
    """A KUKA-iiwa-like 7-joint arm (standard DH) on a table among 20 objects."""
    dh = [(0.34, -PI / 2), (0.0, PI / 2), (0.40, PI / 2), (0.0, -PI / 2), (0.40, -PI / 2), (0.0, PI / 2), (0.126, 0.0)]
    links = [
        Link(name=f"link{i + 1}", joint=Joint(dh=DH(d=d, alpha=alpha)), mass=1.0, inertia=Inertia(0.01, 0.01, 0.01))
        for i, (d, alpha) in enumerate(dh)
    ]
    model = compile_manipulator(Manipulator(links=links))
    # links 1 and 3: default capsules; 2, 4, 6: no length (no geometry); 5: a cylinder; 7: wrist + gripper
    links[4].shapes = [Shape("cylinder", radius=0.045, length=0.40, origin=_segment_origin(model, 4))]
    links[6].shapes = [
        Shape("capsule", radius=0.04, length=0.126, origin=Pose((0.0, 0.0, -0.063))),
        Shape("box", size=(0.14, 0.05, 0.10), origin=Pose((0.0, 0.0, 0.07))),
    ]
    ico = trimesh.creation.icosphere(subdivisions=4, radius=0.12)
    torus = trimesh.creation.torus(major_radius=0.2, minor_radius=0.04, major_sections=60, minor_sections=30)
    ico.export(os.path.join(folder, "ico.stl"))
    torus.export(os.path.join(folder, "torus.stl"))
    env = [
        EnvironmentObject("table", Shape("box", size=(1.8, 1.4, 0.05)), Pose((0.3, 0.0, -0.075))),
        EnvironmentObject("wall_back", Shape("box", size=(0.05, 2.4, 1.6)), Pose((-0.75, 0.0, 0.8))),
        EnvironmentObject("wall_side", Shape("box", size=(2.4, 0.05, 1.6)), Pose((0.2, 1.05, 0.8))),
        EnvironmentObject("shelf", Shape("box", size=(0.4, 0.3, 0.02)), Pose((0.6, -0.5, 0.7))),
        EnvironmentObject("crate", Shape("box", size=(0.25, 0.25, 0.25)), Pose((0.8, 0.5, 0.125), (0.0, 0.0, 0.4))),
        EnvironmentObject("post", Shape("box", size=(0.06, 0.06, 1.2)), Pose((-0.4, -0.7, 0.6))),
        EnvironmentObject("ball1", Shape("sphere", radius=0.08), Pose((0.55, 0.0, 0.95))),
        EnvironmentObject("ball2", Shape("sphere", radius=0.05), Pose((0.2, -0.55, 1.0))),
        EnvironmentObject("ball3", Shape("sphere", radius=0.10), Pose((-0.3, 0.6, 0.3))),
        EnvironmentObject("ball4", Shape("sphere", radius=0.06), Pose((0.75, -0.1, 0.3))),
        EnvironmentObject("ball5", Shape("sphere", radius=0.12), Pose((1.1, 0.6, 0.5))),
        EnvironmentObject("ball6", Shape("sphere", radius=0.04), Pose((0.0, 0.0, 1.45))),
        EnvironmentObject("pillar1", Shape("cylinder", radius=0.05, length=1.0), Pose((0.35, 0.9, 0.5))),
        EnvironmentObject("pillar2", Shape("cylinder", radius=0.08, length=0.8), Pose((0.95, -0.55, 0.4))),
        EnvironmentObject("pipe", Shape("cylinder", radius=0.03, length=1.4), Pose((0.2, 0.0, 1.3), (PI / 2, 0.0, 0.0))),
        EnvironmentObject("drum", Shape("cylinder", radius=0.15, length=0.3), Pose((-0.45, -0.3, 0.15))),
        EnvironmentObject("rail", Shape("capsule", radius=0.03, length=1.0), Pose((0.8, 0.0, 0.6), (0.0, 0.0, PI / 2))),
        EnvironmentObject("hose", Shape("capsule", radius=0.02, length=0.6), Pose((0.35, -0.55, 0.25), (0.5, 0.3, 0.0))),
        EnvironmentObject("dome", Shape("mesh", file="ico.stl"), Pose((0.72, -0.5, 0.3))),
        EnvironmentObject("ring", Shape("mesh", file="torus.stl"), Pose((0.1, 0.75, 0.85), (0.4, 0.0, 0.0))),
    ]
    scene = Scene(name="bench", manipulator=Manipulator(name="arm7", links=links), environment=env)
    scene.source_path = os.path.join(folder, "bench.json")
    return scene


def trajectory(S: int, n: int = 7):
    """10 s of smooth motion: sinusoids about a reaching pose."""
    t = np.linspace(0.0, 10.0, S)
    mid = np.array([0.0, 0.6, 0.0, -1.2, 0.0, 0.8, 0.0])
    amp = np.array([1.6, 0.5, 0.8, 0.6, 1.0, 0.8, 1.5])
    freq = np.array([0.1, 0.23, 0.17, 0.31, 0.13, 0.27, 0.19])
    phase = np.array([0.0, 1.0, 2.0, 0.5, 1.5, 2.5, 0.3])
    q = mid + amp * np.sin(2 * PI * freq * t[:, None] + phase)
    return t, q


def bare_fcl_loop(world: CollisionWorld, q: np.ndarray):
    """The reference: per sample, set every link part's FCL transform, one fcl.distance per part pair."""
    parts = world.parts
    lt = link_transforms(world.model, q)
    pairs = list(zip(world._pa.tolist(), world._pb.tolist()))
    link_parts = [k for k, p in enumerate(parts) if p.link >= 0]
    out = np.empty((len(q), len(pairs)))
    t0 = time.perf_counter()
    lt = link_transforms(world.model, q)
    for s in range(len(q)):
        for k in link_parts:
            T = lt[s, parts[k].link] @ parts[k].owner_T_part
            parts[k].obj.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
        for j, (a, b) in enumerate(pairs):
            out[s, j] = fcl.distance(parts[a].obj, parts[b].obj, fcl.DistanceRequest(), fcl.DistanceResult())
    return (time.perf_counter() - t0) / len(q), out, pairs


def manager_loop(world: CollisionWorld, q: np.ndarray):
    """FCL broad phase: link objects in one dynamic AABB tree, the environment in another; collide only."""
    parts = world.parts
    link_objs = [(k, p) for k, p in enumerate(parts) if p.link >= 0]
    env_objs = [p.obj for p in parts if p.link < 0]
    lm = fcl.DynamicAABBTreeCollisionManager()
    lm.registerObjects([p.obj for _, p in link_objs])
    lm.setup()
    em = fcl.DynamicAABBTreeCollisionManager()
    em.registerObjects(env_objs)
    em.setup()
    owner = {id(p.geom): p.owner_name for p in parts}
    hits = 0
    t0 = time.perf_counter()
    lt = link_transforms(world.model, q)
    for s in range(len(q)):
        for k, p in link_objs:
            T = lt[s, p.link] @ p.owner_T_part
            p.obj.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
        lm.update()
        cdata = fcl.CollisionData(request=fcl.CollisionRequest(num_max_contacts=1000, enable_contact=True))
        lm.collide(em, cdata, fcl.defaultCollisionCallback)
        names = {(owner[id(c.o1)], owner[id(c.o2)]) for c in cdata.result.contacts}
        hits += len(names) > 0
    return (time.perf_counter() - t0) / len(q), hits


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=10_000)
    ap.add_argument("--baseline-samples", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        scene = build_scene(folder)
        model = compile_manipulator(scene.manipulator)
        t0 = time.perf_counter()
        world = CollisionWorld(scene, model)
        t_build = time.perf_counter() - t0
        t, q = trajectory(args.samples)
        S = len(t)
        world.sweep(t[:10], q[:10])  # compile / load the numba cache
        print(f"scene: {model.n} links, {len(scene.environment)} objects, {len(world.parts)} parts, "
              f"{world.n_pairs} pairs ({int(world.self_collision.sum())} self), {len(world._pa)} part pairs; "
              f"default capsules: {', '.join(world.default_capsules)}")
        print(f"world built in {t_build * 1e3:.0f} ms (meshes read and cached)")
        print(f"trajectory: {S} samples\n")
        rows = []
        for label, kw in [
            ("contacts only (distances=False)", dict(distances=False)),
            ("distance_cap=0.1 m (default)", dict()),
            ("distance_cap=0.3 m", dict(distance_cap=0.3)),
            ("distance_cap=1 m (result tables)", dict(distance_cap=1.0)),
            ("distance_cap=inf (exact everywhere)", dict(distance_cap=np.inf)),
        ]:
            best = np.inf
            for _ in range(args.repeat if "inf" not in label else 1):
                t0 = time.perf_counter()
                res = world.sweep(t, q, **kw)
                best = min(best, time.perf_counter() - t0)
            rows.append((label, best / S * 1e6, res))
            print(f"{label:40s} {best / S * 1e6:8.1f} µs/sample   FCL pair queries {res.fcl_queries / S:6.2f}/sample   "
                  f"samples in contact {int(res.contact.sum())}, pairs touching {len(res.first_contacts)}")
        res_default = rows[1][2]
        print("\nfirst contacts:", ", ".join(f"{c['link']}/{c['object']}@{c['t']:.3f}s" for c in res_default.first_contacts))

        B = min(args.baseline_samples, S)
        idx = np.linspace(0, S - 1, B).astype(int)
        per_bare, bare, pairs = bare_fcl_loop(world, q[idx])
        prim = [j for j, (a, b) in enumerate(pairs) if world.parts[b].owner_name != "ring"]
        print(f"\nbare FCL loop (fcl.distance per part pair, {len(pairs)} part pairs), on {B} samples: "
              f"{per_bare * 1e6:9.1f} µs/sample")
        # the same loop without the mesh pairs (BVH distances dominate)
        world_nm = world
        t0 = time.perf_counter()
        lt = link_transforms(world.model, q[idx])
        parts = world_nm.parts
        link_parts = [k for k, p in enumerate(parts) if p.link >= 0]
        for s in range(B):
            for k in link_parts:
                T = lt[s, parts[k].link] @ parts[k].owner_T_part
                parts[k].obj.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
            for j in prim:
                a, b = pairs[j]
                fcl.distance(parts[a].obj, parts[b].obj, fcl.DistanceRequest(), fcl.DistanceResult())
        per_prim = (time.perf_counter() - t0) / B
        print(f"bare FCL loop without the ring's pairs ({len(prim)} part pairs):          {per_prim * 1e6:9.1f} µs/sample")
        per_mgr, _ = manager_loop(world, q[idx])
        print(f"FCL broad-phase managers (DynamicAABBTree, collide only):           {per_mgr * 1e6:9.1f} µs/sample")
        print("\nratio bare FCL loop / sweep (same part pairs):")
        for label, us, _ in rows:
            print(f"  {label:40s} {per_bare * 1e6 / us:8.0f}x")
        # agreement with the bare loop where the sweep is exact and positive
        exact = world.sweep(t[idx], q[idx], distance_cap=np.inf)
        ref = np.full((B, world.n_pairs), np.inf)
        for j, (a, b) in enumerate(pairs):
            p = world._pair_of[j]
            ref[:, p] = np.minimum(ref[:, p], bare[:, j])
        ok = (ref > 1e-3) & (exact.distance > 1e-3)
        err = np.abs(ref - exact.distance)[ok]
        print(f"\nexact sweep vs bare FCL distances (positive ones, {ok.sum()} values): max |diff| {err.max():.2e} m, "
              f"median {np.median(err):.1e} m (the large ones are FCL's GJK error; tests/collision check the "
              f"compiled values against independent references)")
        # the same without the non-convex mesh (the ring): what the primitives and the convex mesh cost
        keep = [j for j in range(len(world._pa)) if world.parts[world._pb[j]].owner_name != "ring"]
        scene2 = build_scene(folder)
        scene2.environment = [o for o in scene2.environment if o.name != "ring"]
        world2 = CollisionWorld(scene2, model)
        world2.sweep(t[:10], q[:10])
        print(f"\nwithout the non-convex ring ({len(world2._pa)} part pairs; the bare FCL loop over them: "
              f"{per_prim * 1e6:.1f} µs/sample):")
        for label, kw in [("contacts only", dict(distances=False)), ("distance_cap=0.1 m (default)", dict()),
                          ("distance_cap=1 m", dict(distance_cap=1.0)), ("distance_cap=inf", dict(distance_cap=np.inf))]:
            best = np.inf
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                world2.sweep(t, q, **kw)
                best = min(best, time.perf_counter() - t0)
            print(f"  {label:38s} {best / S * 1e6:8.1f} µs/sample   ratio {per_prim / (best / S):6.0f}x")
        del keep


if __name__ == "__main__":
    main()

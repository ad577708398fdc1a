"""The 3D view's Qt-free geometry: shapes, stick figures, loads, bounds, camera and picking math.

No OpenGL, no Qt: the camera functions get a perspective matrix built here the way pyqtgraph
builds its own (horizontal field of view, a frustum around the viewing axis).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from arms import standing_links
from qt_free import gui_modules_loaded

from raums_gui.app.viewport import geometry as geo
from raums_gui.app.viewport.primitives import primitive
from raums_gui.model.components import (
    DH, EnvironmentObject, Inertia, Joint, Link, Load, Manipulator, Motion, Pose, Scene, Shape, Simulation,
)
from raums_gui.model.robot import compile_manipulator
from raums_gui.spatial import transform


def standing_arm() -> Manipulator:
    """Three links standing straight up at q = 0 (1.1 m of segments: 0.4 + 0.4 + 0.3)."""
    return Manipulator(name="arm", links=standing_links())


def perspective(fov_deg: float, width: int, height: int, eye, near=0.01, far=100.0) -> np.ndarray:
    """clip_T_world of a camera at ``eye`` looking along -z (x right, y up), horizontal field
    of view ``fov_deg``."""
    r = near * math.tan(0.5 * math.radians(fov_deg))
    t = r * height / width
    clip_T_eye = np.array([
        [near / r, 0, 0, 0],
        [0, near / t, 0, 0],
        [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
        [0, 0, -1, 0],
    ])
    return clip_T_eye @ transform(p=-np.asarray(eye, dtype=float))


def test_geometry_imports_no_gui_toolkit():
    assert gui_modules_loaded(["raums_gui.app.viewport.geometry"]) == []


# ------------------------------------------------------------------------------------ shapes
def test_primitive_shapes_span_their_sizes():
    v, f = geo.shape_geometry(Shape(type="box", size=(0.2, 0.4, 0.6)), None)
    assert np.allclose(v.min(axis=0), [-0.1, -0.2, -0.3]) and np.allclose(v.max(axis=0), [0.1, 0.2, 0.3])
    v, _ = geo.shape_geometry(Shape(type="capsule", radius=0.1, length=0.5), None)
    assert np.isclose(v[:, 2].max(), 0.35) and np.isclose(v[:, 2].min(), -0.35)
    v, _ = geo.shape_geometry(Shape(type="cylinder", radius=0.1, length=0.5), None)
    assert np.isclose(np.hypot(v[:, 0], v[:, 1]).max(), 0.1) and np.isclose(v[:, 2].max(), 0.25)
    with pytest.raises(ValueError, match="unknown shape type"):
        geo.shape_geometry(Shape(type="torus"), None)


def test_bounding_spheres_contain_the_shapes_and_follow_the_origin():
    origin = Pose(xyz=(1.0, 2.0, 3.0), rpy=(0.3, -0.2, 0.9))
    shapes = [Shape(type="box", size=(0.2, 0.4, 0.6), origin=origin),
              Shape(type="sphere", radius=0.3, origin=origin),
              Shape(type="cylinder", radius=0.1, length=0.5, origin=origin),
              Shape(type="capsule", radius=0.1, length=0.5, origin=origin)]
    for shape in shapes:
        c, r = geo.shape_bounding_sphere(shape)
        assert np.allclose(c, [1.0, 2.0, 3.0])
        v, _ = geo.shape_geometry(shape, None)
        placed = v @ origin.matrix()[:3, :3].T + origin.matrix()[:3, 3]
        assert np.linalg.norm(placed - c, axis=1).max() <= r + 1e-6, shape.type
    assert np.isclose(geo.shape_bounding_sphere(shapes[0])[1], 0.5 * math.sqrt(0.04 + 0.16 + 0.36))
    # sizes that are no numbers: a point at the origin
    c, r = geo.shape_bounding_sphere(Shape(type="sphere", radius=None, origin=origin))
    assert r == 0.0 and np.allclose(c, [1.0, 2.0, 3.0])


def test_a_box_extends_to_its_corners_not_its_bounding_sphere():
    """A table 1.4 × 1.2 × 0.05 m: the scene's box is the table's, not a 0.9 m ball's around it."""
    table = Shape(type="box", size=(1.4, 1.2, 0.05), origin=Pose(xyz=(0.3, 0.0, -0.025), rpy=(0.0, 0.0, math.pi / 2)))
    points = geo.shape_extent(table)
    assert len(points) == 8 and all(r == 0.0 for _, r in points)
    P = np.array([p for p, _ in points])
    assert np.allclose(P.min(axis=0), [0.3 - 0.6, -0.7, -0.05]) and np.allclose(P.max(axis=0), [0.3 + 0.6, 0.7, 0.0])
    scene = Scene(environment=[EnvironmentObject(name="table", shape=table)])
    lo, hi = geo.scene_bounds(scene, None, [None], 0.04)
    assert np.allclose(lo, [-0.3, -0.7, -0.05]) and np.allclose(hi, [0.9, 0.7, 0.0])
    sphere = Shape(type="sphere", radius=0.3, origin=Pose(xyz=(1.0, 0.0, 0.0)))
    (c, r), = geo.shape_extent(sphere)
    assert np.allclose(c, [1.0, 0.0, 0.0]) and r == 0.3


def test_a_mesh_not_read_yet_has_no_geometry_and_its_key_is_absolute(tmp_path):
    shape = Shape(type="mesh", file="parts/never_read.stl", scale=(2, 2, 2))
    key = geo.mesh_key(shape, str(tmp_path / "scene.json"))
    assert key[0] == str(tmp_path / "parts" / "never_read.stl") and key[1] == (2.0, 2.0, 2.0)
    assert geo.shape_geometry(shape, str(tmp_path / "scene.json")) is None
    assert geo.shape_bounding_sphere(shape, str(tmp_path / "scene.json")) is None


def test_drawn_shapes_prefer_the_visual_ones():
    box, sphere = Shape(type="box", size=(1, 1, 1)), Shape(type="sphere", radius=1.0)
    assert geo.drawn_shapes(Link(shapes=[box], visual_shapes=[sphere])) == [sphere]
    assert geo.drawn_shapes(Link(shapes=[box], visual_shapes=[sphere]), collision=True) == [box]
    assert geo.drawn_shapes(Link(shapes=[box])) == [box]


def test_arrows_run_from_zero_to_their_length():
    force_v, force_f = geo.arrow_geometry("force", 0.5, 0.04)
    moment_v, moment_f = geo.arrow_geometry("moment", 0.5, 0.04)
    for v, f in ((force_v, force_f), (moment_v, moment_f)):
        assert v.dtype == np.float32 and f.dtype == np.int32
        assert np.isclose(v[:, 2].min(), 0.0, atol=1e-6) and np.isclose(v[:, 2].max(), 0.5, atol=1e-6)
        assert f.min() == 0 and f.max() == len(v) - 1
    cone_v, _ = primitive("cone", 2.4 * 0.35 * 0.04, 0.3 * 0.5)
    assert len(moment_v) == len(force_v) + len(cone_v)  # a second head


# ------------------------------------------------------------------------------ manipulator
def test_stick_figure_runs_along_the_chain():
    man = standing_arm()
    model = compile_manipulator(man)
    assert np.isclose(geo.reach(model, man), 1.1)
    assert geo.reach(None, man) == 1.0
    _, W = geo.local_transforms(model, np.zeros(3))
    world = []
    for i in range(model.n):
        world += [(W[i] @ np.append(p, 1.0))[:3] for p in geo.link_segments(model, man.links, "standard", i)]
    # at q = 0 the arm stands on the z axis, from the base to 1.1 m
    world = np.array(world)
    assert np.allclose(world[:, :2], 0.0, atol=1e-12)
    assert np.isclose(world[:, 2].min(), 0.0) and np.isclose(world[:, 2].max(), 1.1)
    a, b = geo.link_segments(model, man.links, "standard", 1)[:2]
    parts = geo.stick_figure(model, man, 1, 0.02)
    (v, _), T = parts[0]
    assert np.isclose(v[:, 2].max() - v[:, 2].min(), 0.4 + 2 * 0.02)  # a capsule of the segment's length
    assert np.allclose(T[:3, 2], (b - a) / 0.4) and np.allclose(T[:3, 3], 0.5 * (a + b))


def test_a_link_of_no_length_is_one_sphere():
    man = Manipulator(links=[Link(name="pivot", joint=Joint(dh=DH()), mass=1.0, inertia=Inertia(0.1, 0.1, 0.1))])
    model = compile_manipulator(man)
    parts = geo.stick_figure(model, man, 0, 0.02)
    assert len(parts) == 1
    (v, _), T = parts[0]
    assert np.isclose(np.linalg.norm(v, axis=1).max(), 1.25 * 0.02) and np.allclose(T, np.eye(4))
    assert geo.reach(model, man) == 1.0


def test_local_transforms_compose_to_the_world_ones():
    rng = np.random.default_rng(7)
    man = standing_arm()
    model = compile_manipulator(man)
    L, W = geo.local_transforms(model, rng.uniform(-np.pi, np.pi, 3))
    acc = np.eye(4)
    for i in range(model.n):
        acc = acc @ L[i]
        assert np.allclose(acc, W[i])
    axis = geo.joint_axis_segment(model, 0, 0.25)
    assert axis.shape == (2, 3) and np.isclose(np.linalg.norm(axis[1] - axis[0]), 0.5)


def test_load_arrows_point_along_the_load():
    world_T_link = Pose(xyz=(0.3, 0.1, 0.2), rpy=(0.4, -1.1, 2.0)).matrix()
    force = Load(type="force", link="l", vector=(0.0, 3.0, 4.0), point=(0.1, 0.0, 0.0), frame="world")
    T = geo.load_transform(force, world_T_link)
    assert np.allclose((world_T_link @ T)[:3, 2], [0.0, 0.6, 0.8]) and np.allclose(T[:3, 3], [0.1, 0.0, 0.0])
    moment = Load(type="moment", link="l", vector=(1.0, 0.0, 0.0), point=(0.1, 0.0, 0.0), frame="link")
    T = geo.load_transform(moment, world_T_link)
    assert np.allclose(T[:3, 2], [1.0, 0.0, 0.0]) and np.allclose(T[:3, 3], 0.0)


def test_home_configuration_picks_the_first_usable_candidate():
    scene = Scene(manipulator=standing_arm(), motion=Motion(type="quintic", start=[0.1, 0.2, 0.3]),
                  simulation=Simulation(initial_q=[1.0, 2.0, 3.0]))
    assert np.allclose(geo.home_configuration(scene, 3), [0.1, 0.2, 0.3])
    scene.motion = Motion(type="quintic", start=[0.1, 0.2])  # wrong length: the simulation's
    assert np.allclose(geo.home_configuration(scene, 3), [1.0, 2.0, 3.0])
    scene.motion = Motion(type="via-points", points=[(0.0, [4.0, 5.0, 6.0])])
    assert np.allclose(geo.home_configuration(scene, 3), [4.0, 5.0, 6.0])
    scene.motion, scene.simulation = None, Simulation(initial_q=[1.0, "x", 3.0])
    assert np.allclose(geo.home_configuration(scene, 3), 0.0)


def test_scene_bounds_cover_arm_and_environment():
    empty = Scene()
    lo, hi = geo.scene_bounds(empty, None, [None], 0.04)
    assert np.allclose(lo, [-0.5, -0.5, 0.0]) and np.allclose(hi, [0.5, 0.5, 1.0])
    man = standing_arm()
    model = compile_manipulator(man)
    table = EnvironmentObject(name="table", shape=Shape(type="box", size=(0.2, 0.2, 0.2)), pose=Pose(xyz=(2.0, 0.0, 0.0)))
    scene = Scene(manipulator=man, environment=[table])
    r = 0.04
    lo, hi = geo.scene_bounds(scene, model, [np.zeros(3)], r)
    assert np.isclose(hi[0], 2.0 + 0.1) and np.isclose(hi[2], 1.1 + r) and np.isclose(lo[0], -2.2 * r)  # the box's face
    # joint 2 at 90°: the upper arm and forearm lie flat at 0.4 m, 0.7 m from the z axis
    scene.environment = []
    lo, hi = geo.scene_bounds(scene, model, [np.zeros(3), np.array([0.0, np.pi / 2, 0.0]), np.full(3, np.nan)], r)
    assert np.isclose(hi[2], 1.1 + r) and np.isclose(max(-lo[0], hi[0]), 0.7 + r)


# --------------------------------------------------------------------------- camera, picking
def test_grid_spacing_steps_one_two_five():
    assert np.allclose(geo.grid_spacing(0.3), (2.0, 0.1))
    assert np.allclose(geo.grid_spacing(1.3), (6.0, 0.5))
    assert np.allclose(geo.grid_spacing(4.0), (16.0, 1.0))


def _ndc(clip_T_world, points):
    clip = np.c_[points, np.ones(len(points))] @ clip_T_world.T
    return clip[:, :2] / clip[:, 3:4]


@pytest.mark.parametrize("width,height", [(640, 480), (300, 900), (660, 260)])
def test_a_fitted_box_shows_whole_and_fills_the_picture(width, height):
    """A flat, long box (an arm stretched out, seen from above): every corner inside the
    picture, the farthest 1/margin from its edge, so the box fills the picture's width or height."""
    rng = np.random.default_rng(11)
    center = rng.normal(size=3)
    half = np.array([0.9, 0.15, 0.05])
    lo, hi = center - half, center + half
    margin = 1.08
    dist = geo.fit_distance(lo, hi, 90.0, -90.0, 45.0, width, height, margin)  # looking down -z, x to the right
    back, right, up = geo.camera_axes(90.0, -90.0)
    assert np.allclose(back, [0, 0, 1]) and np.allclose(right, [1, 0, 0]) and np.allclose(up, [0, 1, 0])
    camera = perspective(45.0, width, height, center + [0, 0, dist])
    assert geo.box_in_view(camera, lo, hi)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    assert np.abs(_ndc(camera, corners)).max() == pytest.approx(1 / margin, rel=1e-9)
    assert not geo.box_in_view(perspective(45.0, width, height, center + [0, 0, 0.8 * dist]), lo, hi, margin=0.0)
    assert not geo.box_in_view(perspective(45.0, width, height, center - [0, 0, dist]), lo, hi)  # behind


def test_the_fit_is_tighter_than_the_bounding_sphere_for_a_stretched_arm():
    lo, hi = np.array([-0.1, -0.25, -0.2]), np.array([0.9, 0.42, 0.38])  # the UR5 at q = 0
    sphere = 0.5 * np.linalg.norm(hi - lo) / math.sin(math.atan(math.tan(math.radians(22.5)) * 260 / 660))
    assert geo.fit_distance(lo, hi, 30.0, 45.0, 45.0, 660, 260) < 0.98 * sphere  # margin included, nearer than the bare sphere


def test_the_ray_through_a_pixel_hits_what_it_shows():
    clip_T_world = perspective(45.0, 640, 480, (0.0, 0.0, 5.0))
    near, far = geo.pixel_ray(clip_T_world, 320, 240, 640, 480)
    assert np.allclose(near[:2], 0.0) and np.allclose(far[:2], 0.0) and near[2] > far[2]
    v, f = primitive("box", 1.0, 1.0, 1.0)
    s = geo.ray_hit(v, f, near[:3], far[:3] - near[:3])
    assert np.allclose(near[:3] + s * (far[:3] - near[:3]), [0.0, 0.0, 0.5])
    # a pixel to the right shows a point with x > 0 and y = 0; the top-left corner misses the box
    near, far = geo.pixel_ray(clip_T_world, 400, 240, 640, 480)
    s = geo.ray_hit(v, f, near[:3], far[:3] - near[:3])
    assert 0.0 < (near[:3] + s * (far[:3] - near[:3]))[0] < 0.5
    near, far = geo.pixel_ray(clip_T_world, 0, 0, 640, 480)
    assert geo.ray_hit(v, f, near[:3], far[:3] - near[:3]) == np.inf
    assert geo.pixel_ray(np.zeros((4, 4)), 0, 0, 640, 480) is None


def test_ray_hit_takes_the_nearest_face_ahead():
    v, f = primitive("box", 1.0, 1.0, 1.0)
    assert np.isclose(geo.ray_hit(v, f, np.array([0.0, 0.0, 5.0]), np.array([0.0, 0.0, -1.0])), 4.5)
    assert np.isclose(geo.ray_hit(v, f, np.zeros(3), np.array([0.0, 0.0, -2.0])), 0.25)  # from inside
    assert geo.ray_hit(v, f, np.array([0.0, 0.0, 5.0]), np.array([0.0, 0.0, 1.0])) == np.inf  # behind
    assert geo.ray_hit(v, np.zeros((0, 3), dtype=int), np.zeros(3), np.ones(3)) == np.inf


def test_mix_keeps_the_first_alpha():
    assert geo.mix((1.0, 0.0, 0.0, 0.5), (0.0, 0.0, 1.0, 1.0), 0.25) == (0.75, 0.0, 0.25, 0.5)

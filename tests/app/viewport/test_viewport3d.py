"""The 3D view, rendered for real: OpenGL under X (Xvfb + Mesa here).

Run with ``QT_QPA_PLATFORM=xcb`` (pytest-xvfb starts an X server and sets DISPLAY). Skipped only
when there is no X display at all; with a display these tests run, and fail with a clear message
if Qt was started on a platform without OpenGL (offscreen).
"""
from __future__ import annotations

import math
import os

import numpy as np
import pytest
from arms import standing_links

if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
    pytest.skip("the 3D view tests need an X display (run them under Xvfb: pytest-xvfb, or "
                "xvfb-run, with QT_QPA_PLATFORM=xcb)", allow_module_level=True)

pytest.importorskip("pytestqt")

from PySide6.QtGui import QGuiApplication, QImage  # noqa: E402

from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.viewport.view3d import (  # noqa: E402
    COLLIDING_COLOR, SELECTED_COLOR, Viewport3D,
)
from raums_gui.io.meshes import clear_cache, display_mesh  # noqa: E402
from raums_gui.kinematics import link_transforms  # noqa: E402
from raums_gui.model.components import (  # noqa: E402
    DH, EnvironmentObject, Inertia, Joint, Link, Load, Manipulator, Motion, Pose, Scene, Shape,
)
from raums_gui.spatial import inverse  # noqa: E402

pytestmark = pytest.mark.gl

W, H = 640, 480


def standing_arm(shapes=False, environment=(), loads=()):
    """Three links standing straight up at q = 0 (joint 1 at the base, 1.1 m tall)."""
    links = standing_links()
    if shapes:
        links[0].shapes = [Shape(type="cylinder", radius=0.06, length=0.4,
                                 origin=Pose(xyz=(0, -0.2, 0), rpy=(math.pi / 2, 0, 0)))]
        links[1].shapes = [Shape(type="box", size=(0.4, 0.08, 0.08), origin=Pose(xyz=(-0.2, 0, 0)))]
        links[2].shapes = [Shape(type="capsule", radius=0.04, length=0.22, origin=Pose(xyz=(-0.15, 0, 0), rpy=(0, math.pi / 2, 0))),
                           Shape(type="sphere", radius=0.05)]
    return Scene(name="standing arm", manipulator=Manipulator(name="arm", links=links),
                 environment=list(environment), loads=list(loads),
                 motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0] * 3, goal=[0.5, 0.3, -0.3]))


@pytest.fixture
def make_view(qtbot):
    if QGuiApplication.platformName() in ("offscreen", "minimal"):
        pytest.fail(f"DISPLAY is set but Qt runs on the {QGuiApplication.platformName()!r} platform, which has "
                    "no OpenGL: run these tests with QT_QPA_PLATFORM=xcb")

    def make(scene):
        doc = SceneDocument(scene)
        view = Viewport3D(doc)
        qtbot.addWidget(view)
        view.resize(W, H + view.toolbar.sizeHint().height())
        view.show()
        qtbot.waitExposed(view)
        assert view.view is not None, view.warnings
        view.set_show_joint_axes(False)
        view.set_view("front")
        view.fit_to_scene()
        qtbot.wait(50)
        return doc, view

    return make


def pixels(view) -> np.ndarray:
    img = view.grab_image().convertToFormat(QImage.Format.Format_RGB888)
    h, w = img.height(), img.width()
    arr = np.frombuffer(img.constBits(), dtype=np.uint8).reshape(h, img.bytesPerLine())[:, : 3 * w]
    return arr.reshape(h, w, 3).astype(int)


def link_mask(px):  # the links' orange, however lit
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    return (r > 60) & (r > 1.25 * g) & (g > 1.6 * b + 5)


def red_mask(px):
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    return (r > 80) & (g < 0.35 * r) & (b < 0.35 * r)


def selected_mask(px):
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    return (b > 80) & (b > 1.8 * r) & (g > 1.4 * r)


def matrix(tr) -> np.ndarray:
    return np.asarray(tr.matrix(), dtype=float).reshape(4, 4)


def test_renders_an_arm_standing_in_the_middle(make_view, tmp_path):
    doc, view = make_view(standing_arm())
    px = pixels(view)
    h, w, _ = px.shape
    assert (w, h) == (view.view.width(), view.view.height())
    QImage(view.grab_image()).save(str(tmp_path / "front.png"))
    assert px.std() > 10 and len(np.unique(px.reshape(-1, 3), axis=0)) > 50, "a blank picture"
    m = link_mask(px)
    assert m.sum() > 2000, f"only {m.sum()} pixels of the links' colour"
    ys, xs = np.nonzero(m)
    assert abs(xs.mean() - w / 2) < 0.08 * w  # in the middle
    assert ys.max() - ys.min() > 0.6 * h  # tall
    assert xs.max() - xs.min() < 0.2 * w  # and thin: standing up
    assert m[: h // 25].sum() == 0 and m[-h // 25:].sum() == 0  # fits, with a margin


def test_links_are_a_tree_of_local_transforms(make_view, qtbot):
    doc, view = make_view(standing_arm())
    items = view.link_items
    assert len(items) == 3
    assert items[0].parentItem() is None
    for i in (1, 2):
        assert items[i].parentItem() is items[i - 1]
    for meshes, node in zip(view.link_meshes, items):
        assert meshes and all(m.parentItem() is node for m in meshes)
    all_items = list(view._all_gl)
    q = np.array([0.4, -1.1, 0.7])
    view.set_configuration(q)
    Wt = link_transforms(view.robot_model, q)
    np.testing.assert_allclose(matrix(items[0].transform()), Wt[0], atol=1e-6)
    for i in (1, 2):
        np.testing.assert_allclose(matrix(items[i].transform()), inverse(Wt[i - 1]) @ Wt[i], atol=1e-6)
        np.testing.assert_allclose(matrix(items[i].viewTransform()), Wt[i], atol=1e-6)
    assert view._all_gl == all_items  # nothing was rebuilt
    np.testing.assert_allclose(view.configuration(), q)


def test_configuration_moves_the_picture(make_view):
    doc, view = make_view(standing_arm())
    before = link_mask(pixels(view))
    view.set_configuration([0.0, -math.pi / 2, 0.0])  # the upper arm and forearm now point along +x
    after = link_mask(pixels(view))
    xs_b = np.nonzero(before)[1]
    xs_a = np.nonzero(after)[1]
    assert xs_a.max() - xs_a.min() > 2.5 * (xs_b.max() - xs_b.min())
    assert xs_a.max() > xs_b.max() + 0.15 * before.shape[1]


def test_colliding_links_and_objects_turn_red(make_view):
    wall = EnvironmentObject(name="wall", shape=Shape(type="box", size=(0.1, 0.6, 0.6)), pose=Pose(xyz=(0.5, 0, 0.5)))
    doc, view = make_view(standing_arm(environment=[wall]))
    view.fit_to_scene()
    assert red_mask(pixels(view)).sum() == 0
    view.set_colliding(["fore"], ["wall"])
    px = pixels(view)
    red = red_mask(px)
    assert red.sum() > 1500
    assert all(m.opts["color"] == COLLIDING_COLOR for m in view.link_meshes[2])
    assert view.object_meshes["wall"][0].opts["color"] == COLLIDING_COLOR
    assert view.link_meshes[0][0].opts["color"] != COLLIDING_COLOR
    view.set_colliding([], [])
    assert red_mask(pixels(view)).sum() == 0


def test_selection_is_highlighted(make_view):
    doc, view = make_view(standing_arm())
    assert selected_mask(pixels(view)).sum() == 0
    link = doc.scene.manipulator.links[1]
    doc.select(link)
    assert all(m.opts["color"] == SELECTED_COLOR for m in view.link_meshes[1])
    assert selected_mask(pixels(view)).sum() > 500
    doc.select(doc.scene.manipulator)  # the whole arm: tinted
    for ms in view.link_meshes:
        for m in ms:
            assert m.opts["color"] not in (SELECTED_COLOR, m._raums_base_color)
    doc.select(None)
    assert selected_mask(pixels(view)).sum() == 0


def test_shapes_meshes_objects_and_loads(make_view, qtbot, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    (tmp_path / "meshes").mkdir()
    trimesh.creation.icosphere(radius=0.1).export(tmp_path / "meshes" / "ball.stl")
    objects = [
        EnvironmentObject(name="ball", shape=Shape(type="mesh", file="meshes/ball.stl", scale=(1.0, 1.0, 2.0)),
                          pose=Pose(xyz=(0.6, 0.0, 0.3))),
        EnvironmentObject(name="post", shape=Shape(type="cylinder", radius=0.05, length=0.5), pose=Pose(xyz=(-0.6, 0, 0.25))),
    ]
    loads = [Load(name="push", type="force", link="fore", vector=(0.0, 0.0, -20.0), frame="world"),
             Load(name="twist", type="moment", link="upper", vector=(0.0, 0.0, 1.0), frame="link")]
    scene = standing_arm(shapes=True, environment=objects, loads=loads)
    scene.source_path = str(tmp_path / "scene.json")
    doc, view = make_view(scene)
    qtbot.waitUntil(lambda: view.meshes_pending == 0, timeout=10000)
    assert view.warnings == []
    assert [len(m) for m in view.link_meshes] == [1, 1, 2]
    assert {k: len(v) for k, v in view.object_meshes.items()} == {"ball": 1, "post": 1}
    assert len(view.load_items) == 2
    v1, _ = display_mesh(str(tmp_path / "meshes" / "ball.stl"), (1.0, 1.0, 2.0))
    assert view.object_meshes["ball"][0].opts["meshdata"].vertexes() is not None
    np.testing.assert_allclose(np.ptp(v1, axis=0), [0.2, 0.2, 0.4], rtol=1e-6)  # scaled
    px = pixels(view)
    assert link_mask(px).sum() > 2000
    # a world-frame force keeps its world direction as the arm moves
    view.set_configuration([0.7, -0.9, 0.5])
    load, item, _ = view.load_items[0]
    z_world = matrix(item.viewTransform())[:3, 2]
    np.testing.assert_allclose(z_world, [0, 0, -1], atol=1e-6)
    # a missing mesh is drawn as a marker, with a warning, never an exception
    doc.scene.environment[0].shape.file = "meshes/missing.stl"
    doc.structureChanged.emit()
    qtbot.waitUntil(lambda: any("missing.stl" in w for w in view.warnings), timeout=10000)
    assert len(view.object_meshes["ball"]) == 1  # the marker


def test_rebuild_on_structure_and_edits(make_view, qtbot):
    doc, view = make_view(standing_arm())
    doc.scene.manipulator.links.append(Link(name="tool", joint=Joint(dh=DH(a=0.2)), mass=0.5,
                                            inertia=Inertia(0.001, 0.001, 0.001)))
    doc.structureChanged.emit()
    assert len(view.link_items) == 4 and view.link_items[3].parentItem() is view.link_items[2]
    link = doc.scene.manipulator.links[2]
    before = matrix(view.link_items[2].transform())
    link.joint.dh.a = 0.6
    doc.changed.emit(link)
    view.flush()
    after = matrix(view.link_items[2].transform())
    assert after[0, 3] == pytest.approx(0.6) and before[0, 3] == pytest.approx(0.3)


def test_grab_with_gl_paints_the_3d_view_into_a_window_grab(make_view, qtbot):
    from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

    from raums_gui.app.viewport.view3d import grab_with_gl

    window = QWidget()
    qtbot.addWidget(window)
    lay = QVBoxLayout(window)
    lay.addWidget(QLabel("above the view"))
    view = Viewport3D(SceneDocument(standing_arm()))
    lay.addWidget(view)
    window.resize(700, 600)
    window.show()
    qtbot.waitExposed(window)
    qtbot.wait(100)
    img = grab_with_gl(window).convertToFormat(QImage.Format.Format_RGB888)
    arr = np.frombuffer(img.constBits(), dtype=np.uint8).reshape(img.height(), img.bytesPerLine())
    px = arr[:, : 3 * img.width()].reshape(img.height(), img.width(), 3).astype(int)
    assert link_mask(px).sum() > 1000


def test_views_fit_and_toggles(make_view):
    doc, view = make_view(standing_arm())
    for name, elevation in (("top", 90.0), ("front", 0.0), ("side", 0.0), ("iso", 28.0)):
        view.set_view(name)
        assert view.view.opts["elevation"] == elevation
    lo, hi = view.scene_bounds()
    view.fit_to_scene()
    c = view.view.opts["center"]
    np.testing.assert_allclose([c.x(), c.y(), c.z()], 0.5 * (lo + hi), atol=1e-6)
    view.set_show_joint_axes(True)
    assert all(i.visible() for i in view.joint_axis_items) and view.action_axes.isChecked()
    view.action_frames.setChecked(True)
    assert view.show_link_frames and all(i.visible() for i in view.link_frame_items)
    view.set_show_grid(False)
    assert not view.grid_item.visible()
    px = pixels(view)
    assert px.std() > 10


def test_live_run_moves_the_3d_view(make_view, qtbot, paced_solve):
    """The whole dynamics side in one window, the 3D view following the run (paced: its first
    chunks each wait for the view to move). How long repaints hold the event loop is measured
    by benchmarks/bench_event_loop.py, not asserted here."""
    from PySide6.QtWidgets import QHBoxLayout, QWidget

    from raums_gui.app.panels.dynamics_panel import DynamicsPanel
    from raums_gui.app.panels.results_plot import ResultsPlot
    from raums_gui.app.panels.results_table import ResultsTableView
    from raums_gui.model.components import Simulation, TorqueInput
    from raums_gui.problems.runner import solve

    scene = standing_arm()
    scene.simulation = Simulation(duration=4.0, dt=1e-4, integrator="rk4",
                                  torques=TorqueInput(type="pd", kp=[60.0, 60.0, 20.0], kd=[8.0, 8.0, 2.0],
                                                      target=[0.8, -0.6, 0.4], gravity_compensation=True))
    solve(scene.copy(), "forward-dynamics")  # kernels loaded before the run
    doc = SceneDocument(scene)
    window = QWidget()
    qtbot.addWidget(window)
    lay = QHBoxLayout(window)
    viewport, table, plot, panel = Viewport3D(doc), ResultsTableView(), ResultsPlot(), DynamicsPanel(doc)
    for w in (viewport, table, plot, panel):
        lay.addWidget(w)
    panel.attach_results(table, plot)
    panel.attach_viewport(viewport)
    panel.show_error = lambda m: pytest.fail(m)
    panel.set_problem("forward-dynamics")
    window.resize(1600, 900)
    window.show()
    qtbot.waitExposed(window)
    qtbot.wait(200)
    moves = []
    viewport.configurationChanged.connect(moves.append)
    paced_solve(viewport.configurationChanged)
    with qtbot.waitSignal(panel.runFinished, timeout=300000) as blocker:  # generous: CI machines may be loaded
        panel.run()
    assert blocker.args[0].status == "complete"
    assert len(moves) >= paced_solve.chunks  # the arm moved with the run
    np.testing.assert_allclose(viewport.configuration(), blocker.args[0].block("q", 3)[-1])


def test_mouse_orbits_and_wheel_zooms(make_view, qtbot):
    from PySide6.QtCore import QPoint, QPointF, Qt
    from PySide6.QtGui import QWheelEvent
    from PySide6.QtTest import QTest

    doc, view = make_view(standing_arm())
    win = view.view
    az, dist = win.opts["azimuth"], win.opts["distance"]
    target = win if hasattr(win, "frameSwapped") else view.gl_widget
    QTest.mousePress(target, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(200, 200))
    for x in range(205, 300, 5):
        QTest.mouseMove(target, QPoint(x, 200))
    QTest.mouseRelease(target, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(300, 200))
    print("\norbit by synthetic mouse events:", win.opts["azimuth"] != az)
    if win.opts["azimuth"] == az:  # some platforms drop synthetic moves without a held button: drive it
        from PySide6.QtGui import QMouseEvent

        win.mousePressEvent(QMouseEvent(QMouseEvent.Type.MouseButtonPress, QPointF(200, 200), QPointF(200, 200),
                                        Qt.MouseButton.LeftButton, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier))
        win.mouseMoveEvent(QMouseEvent(QMouseEvent.Type.MouseMove, QPointF(300, 200), QPointF(300, 200),
                                       Qt.MouseButton.NoButton, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier))
    assert win.opts["azimuth"] != az
    wheel = QWheelEvent(QPointF(100, 100), QPointF(100, 100), QPoint(0, 0), QPoint(0, 120), Qt.MouseButton.NoButton,
                        Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
    win.wheelEvent(wheel)
    assert win.opts["distance"] < dist


def test_refit_when_the_motion_leaves_the_picture(make_view):
    doc, view = make_view(standing_arm())
    lo, hi = view.scene_bounds()
    assert view.in_view(lo, hi)
    # a motion that stays in the picture: the camera does not move
    still = np.zeros((20, 3))
    distance = view.view.opts["distance"]
    assert not view.ensure_motion_visible(still)
    assert view.view.opts["distance"] == distance
    # zoomed in close, a motion sweeping the arm down to the side leaves the picture: re-fit
    view.view.setCameraPosition(distance=0.6 * distance)
    sweep = np.column_stack([np.linspace(0, 1.5, 50), np.linspace(0, 1.4, 50), np.zeros(50)])
    assert view.ensure_motion_visible(sweep)
    lo, hi = view.scene_bounds(sweep)
    assert view.in_view(lo, hi)
    assert not view.ensure_motion_visible(sweep)  # now it fits


def test_visual_meshes_are_read_in_the_background_and_replace_a_stick_figure(qtbot, tmp_path):
    """A link with a visual CAD mesh: drawn at once as a stick figure while a reader thread reads
    (and decimates) the file, then as the mesh; the collision toggle shows the collision shapes."""
    trimesh = pytest.importorskip("trimesh")
    trimesh.creation.icosphere(subdivisions=6, radius=0.08).export(tmp_path / "fore.stl")  # 81,920 triangles
    scene = standing_arm(shapes=True)
    fore = scene.manipulator.links[2]
    fore.visual_shapes = [Shape(type="mesh", file="fore.stl", origin=Pose(xyz=(-0.15, 0.0, 0.0)))]
    scene.source_path = str(tmp_path / "scene.json")
    clear_cache()
    doc = SceneDocument(scene)
    view = Viewport3D(doc)
    qtbot.addWidget(view)
    if view.view is None:
        pytest.fail(f"no OpenGL view: {view.warnings}")
    # right after construction, before any event: the file is being read, link 3 stands in
    assert view.meshes_pending == 1
    assert view.loading.text() == "Reading 1 mesh file…"
    stand_in = list(view.link_meshes[2])
    assert len(stand_in) >= 1 and all(it.opts["meshdata"].faceCount() < 2000 for it in stand_in)
    with qtbot.waitSignal(view.meshesLoaded, timeout=30000):
        pass
    assert view.meshes_pending == 0 and view.loading.text() == ""
    (mesh_item,) = view.link_meshes[2]
    faces = mesh_item.opts["meshdata"].faceCount()
    assert 10000 < faces <= 20000 * 1.02, faces  # decimated for display
    assert all(it not in view.view.items for it in stand_in)
    assert mesh_item.parentItem() is view.link_items[2]
    np.testing.assert_allclose(matrix(mesh_item.transform())[:3, 3], [-0.15, 0.0, 0.0], atol=1e-9)
    assert [len(m) for m in view.link_meshes[:2]] == [1, 1]  # no visual shapes: the collision ones
    doc.select(fore)
    assert view.item_color(mesh_item) == SELECTED_COLOR
    # the collision shapes instead (a capsule and a sphere), and back: from the cache, at once
    view.set_show_collision(True)
    assert view.action_collision.isChecked() and len(view.link_meshes[2]) == 2
    view.action_collision.setChecked(False)
    assert view.meshes_pending == 0 and len(view.link_meshes[2]) == 1
    view.resize(W, H + view.toolbar.sizeHint().height())
    view.show()
    qtbot.waitExposed(view)
    view.set_view("front")
    view.fit_to_scene()
    qtbot.wait(50)
    px = pixels(view)
    assert link_mask(px).sum() > 2000


def test_a_vendor_arm_is_drawn_with_its_cad_meshes(make_view, qtbot, tmp_path):
    """The Franka Panda of example-robot-data (7 joints, DAE visual meshes of 12–22k triangles):
    the arm shows at once, its meshes arrive from the reader thread, every link is drawn by its
    own meshes, and the picture shows the arm (the screenshot goes to the test's folder)."""
    import importlib.metadata

    from raums_gui.io.urdf import import_urdf

    try:
        robots = importlib.metadata.distribution("example-robot-data").locate_file(
            "cmeel.prefix/share/example-robot-data/robots")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    scene = import_urdf(os.path.join(str(robots), "panda_description/urdf/panda.urdf"), tip="panda_hand_tcp")
    clear_cache()
    doc, view = make_view(scene)
    assert view.meshes_pending > 0  # read in the background (about a second)
    assert all(len(m) >= 1 for m in view.link_meshes)  # stick figures meanwhile
    with qtbot.waitSignal(view.meshesLoaded, timeout=60000):
        pass
    assert view.warnings == []
    visual = [len(l.visual_shapes) for l in scene.manipulator.links]
    assert [len(m) for m in view.link_meshes] == visual
    faces = [it.opts["meshdata"].faceCount() for m in view.link_meshes for it in m]
    assert min(faces) > 500 and max(faces) <= 20000 * 1.02
    view.set_view("iso")
    view.fit_to_scene()
    qtbot.wait(50)
    px = pixels(view)
    grey = (np.abs(px - px.mean(axis=2, keepdims=True)).max(axis=2) < 12) & (px.mean(axis=2) > 70)
    assert (link_mask(px) | grey).sum() > 0.03 * W * H  # the arm fills a good part of the picture
    view.grab_image().save(str(tmp_path / "panda.png"))


def screen_point(view, p):
    """Where the world point p is drawn in the GL view (pixels from its top left)."""
    from PySide6.QtGui import QVector4D

    w, h = view.view.width(), view.view.height()
    m = view.view.projectionMatrix((0, 0, w, h), (0, 0, w, h)) * view.view.viewMatrix()
    c = m.map(QVector4D(float(p[0]), float(p[1]), float(p[2]), 1.0))
    return (c.x() / c.w() + 1) / 2 * w, (1 - c.y() / c.w()) / 2 * h


def test_a_click_selects_what_is_under_the_pointer(make_view, qtbot):
    from PySide6.QtCore import QPoint, Qt
    from PySide6.QtTest import QTest

    # a wall behind the arm as the front view sees it (from -y): y from 0.1 to 0.7
    wall = EnvironmentObject(name="wall", shape=Shape(type="box", size=(0.1, 0.6, 0.6)), pose=Pose(xyz=(0.5, 0.4, 0.5)))
    doc, view = make_view(standing_arm(environment=[wall]))
    links = doc.scene.manipulator.links
    wall = doc.scene.environment[0]
    for p, expected in (((0, 0, 0.2), links[0]), ((0, 0, 0.6), links[1]), ((0, 0, 0.95), links[2]), ((0.5, 0.4, 0.5), wall)):
        assert view.pick(*screen_point(view, p)) is expected, p
    assert view.pick(3, 3) is None  # the background
    # the nearer part wins: a link passing in front of the wall
    view.set_configuration([0.0, -np.pi / 2, 0.0])  # upper (x 0 to 0.4) and fore (to 0.7) along +x at z = 0.4
    assert view.pick(*screen_point(view, (0.55, 0, 0.4))) is links[2]
    view.set_configuration([0.0, 0.0, 0.0])
    # a real click through the GL window selects; a drag does not
    doc.select(None)
    x, y = screen_point(view, (0, 0, 0.6))
    QTest.mouseClick(view.view, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(int(x), int(y)))
    assert doc.selection is links[1]
    assert all(m.opts["color"] == SELECTED_COLOR for m in view.link_meshes[1])
    x, y = screen_point(view, (0.5, 0.4, 0.5))
    QTest.mousePress(view.view, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(int(x), int(y)))
    QTest.mouseRelease(view.view, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(int(x) + 40, int(y)))
    assert doc.selection is links[1]
    QTest.mouseClick(view.view, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(int(x), int(y)))
    assert doc.selection is wall


def blue_mask(px):  # a shape's own blue (a URDF material), however lit
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    return (b > 60) & (b > 2.0 * r) & (b > 2.0 * g)


def test_shapes_are_drawn_in_their_own_colours(make_view):
    """A shape with a colour (a URDF <material>) is drawn in it; the others in the links' orange."""
    scene = standing_arm(shapes=True)
    scene.manipulator.links[1].shapes[0].color = (0.1, 0.15, 0.9, 1.0)
    doc, view = make_view(scene)
    item = view.link_meshes[1][0]
    assert view.item_color(item) == (0.1, 0.15, 0.9, 1.0)
    px = pixels(view)
    assert blue_mask(px).sum() > 500 and link_mask(px).sum() > 500
    doc.select(scene.manipulator.links[1])  # selection still shows, and goes back to the shape's colour
    assert view.item_color(item) == SELECTED_COLOR
    doc.select(None)
    assert view.item_color(item) == (0.1, 0.15, 0.9, 1.0)


def test_the_view_refits_as_the_arm_grows_until_the_user_moves_the_camera(make_view, qtbot):
    """Building from scratch: every added link, and a longer DH a, keeps the whole arm in the
    picture; once the user has zoomed, edits leave the camera where the user put it."""
    from PySide6.QtCore import QPoint, QPointF, Qt
    from PySide6.QtGui import QWheelEvent
    from PySide6.QtWidgets import QApplication

    from raums_gui.model import edits

    doc, view = make_view(edits.new_scene())
    distances = [view.view.opts["distance"]]
    for _ in range(3):
        doc.apply_structural(edits.add_link(doc.scene))
        view.flush()
        assert view.in_view(*view.scene_bounds())
        distances.append(view.view.opts["distance"])
    link = doc.scene.manipulator.links[-1]
    assert not doc.apply_edit([edits.AttrChange(link.joint.dh, "a", 1.5)], "a")
    view.flush()
    assert view.in_view(*view.scene_bounds())
    distances.append(view.view.opts["distance"])
    assert all(b > a for a, b in zip(distances, distances[1:])), distances
    wheel = QWheelEvent(QPointF(100, 100), QPointF(100, 100), QPoint(0, 0), QPoint(0, 120), Qt.MouseButton.NoButton,
                        Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(view.view, wheel)
    zoomed = view.view.opts["distance"]
    doc.apply_structural(edits.add_link(doc.scene))
    view.flush()
    assert view.view.opts["distance"] == zoomed


def test_a_new_scene_is_fitted_even_after_the_user_moved_the_camera(make_view, qtbot):
    """File → Open / New / Import URDF (the document's reset): the camera fits the new scene, its
    box fills the picture's width or height, whatever the user did to the old scene's camera;
    and the user's camera is kept through the new scene's edits only after the user moves it."""
    from PySide6.QtCore import QPoint, QPointF, Qt
    from PySide6.QtGui import QWheelEvent
    from PySide6.QtWidgets import QApplication

    from raums_gui.app.viewport import geometry as geo
    from raums_gui.app.viewport.gl_view import clip_T_world

    doc, view = make_view(standing_arm(shapes=True))
    view.set_view("iso")
    wheel = QWheelEvent(QPointF(100, 100), QPointF(100, 100), QPoint(0, 0), QPoint(0, -600), Qt.MouseButton.NoButton,
                        Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(view.view, wheel)  # zoomed far out: the old arm drawn tiny
    far = view.view.opts["distance"]
    lying = standing_arm(shapes=True)
    lying.manipulator.base = Pose(xyz=(0.0, 0.0, 0.2), rpy=(0.0, math.pi / 2, 0.0))  # stretched across the floor
    doc.reset(lying)
    qtbot.wait(50)
    lo, hi = view.scene_bounds()
    o = view.view.opts
    fitted = geo.fit_distance(lo, hi, o["elevation"], o["azimuth"], o["fov"], view.view.width(), view.view.height())
    assert o["distance"] == pytest.approx(fitted) and o["distance"] < 0.5 * far
    assert np.allclose([o["center"].x(), o["center"].y(), o["center"].z()], 0.5 * (lo + hi))
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    clip = np.c_[corners, np.ones(8)] @ clip_T_world(view.view).T
    ndc = np.abs(clip[:, :2] / clip[:, 3:4])
    assert ndc.max() <= 1.0 and ndc.max() > 0.85  # whole, and filling the picture

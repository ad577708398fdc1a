"""File → Import URDF and Export URDF in the application: the real import dialog (chain end
for a branching tree, package folders, both remembered), the import replacing the scene, saving
it with its meshes relative to the scene file, and the export."""
from __future__ import annotations

import os
import shutil

import numpy as np
import pytest
from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDropEvent

from raums_gui.app.dialogs.urdf_import import UrdfImport, UrdfImportDialog, preferred_chain_end
from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.io import load_scene
from raums_gui.io.urdf import import_urdf, import_urdf_with_report, urdf_chain_ends

DATA = os.path.join(os.path.dirname(__file__), os.pardir, os.pardir, "io", "data", "urdf")
FEATURE_ARM = os.path.normpath(os.path.join(DATA, "feature_arm.urdf"))
RTOL_SAME_ARM = 1e-12
SEED = 5

PKG_URDF = """<?xml version="1.0"?>
<robot name="packaged">
  <link name="base"/>
  <link name="arm">
    <inertial><mass value="1.0"/><origin xyz="0.2 0 0"/>
      <inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://raums_test_meshes/tetra.stl" scale="2 2 2"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
</robot>
"""


@pytest.fixture
def dialog(qtbot):
    def make(path="", package_dirs=None):
        d = UrdfImportDialog(None, path=path, package_dirs=package_dirs)
        qtbot.addWidget(d)
        return d

    return make


def packaged_urdf(tmp_path):
    """A URDF whose mesh is package://raums_test_meshes/..., in a folder where it is not found."""
    folder = tmp_path / "robot" / "urdf"
    folder.mkdir(parents=True)
    path = folder / "packaged.urdf"
    path.write_text(PKG_URDF)
    return str(path)


def test_dialog_lists_the_chain_ends_of_a_branching_tree_and_offers_the_tool(dialog):
    d = dialog(FEATURE_ARM, package_dirs=[])
    ends = [d.tip_combo.itemData(k) for k in range(d.tip_combo.count())]
    assert ends == [e.link for e in urdf_chain_ends(FEATURE_ARM)]
    assert ends[:4] == ["finger_left", "sensor_cap", "finger_right", "flange"]  # the leaves, longest first
    assert d.tip() == "flange" == preferred_chain_end(urdf_chain_ends(FEATURE_ARM))
    assert d.tip_combo.isEnabled()
    assert d.chain_label.text() == "j1 → j2 → j3 → j4"
    assert d.import_button.isEnabled()
    scene, warnings = import_urdf_with_report(FEATURE_ARM, tip="flange")
    assert [l.name for l in d.result_import.scene.manipulator.links] == [l.name for l in scene.manipulator.links]
    assert d.warnings_view.toPlainText().count("•") == len(warnings) > 0
    assert "4 joints" in d.summary.text() and f"{len(warnings)} warnings" in d.summary.text()
    # ending the chain on the sensor instead: imported again at once
    assert d.set_tip("sensor_cap")
    assert [l.name for l in d.result_import.scene.manipulator.links] == ["link1", "link2", "link3", "sensor"]
    assert d.result_import.tip == "sensor_cap"


def test_dialog_reports_a_broken_file_and_refuses_to_import(dialog, tmp_path):
    bad = tmp_path / "broken.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    d = dialog(str(bad), package_dirs=[])
    assert not d.import_button.isEnabled()
    assert d.result_import is None
    assert d.summary.text().startswith("Cannot read the URDF:") and "broken.urdf" in d.summary.text()
    d.set_path(str(tmp_path / "nowhere.urdf"))
    assert not d.import_button.isEnabled() and "nowhere.urdf" in d.summary.text()
    d.set_path(FEATURE_ARM)
    assert d.import_button.isEnabled()


def test_package_folders_find_the_meshes_and_are_remembered(dialog, tmp_path):
    path = packaged_urdf(tmp_path)
    d = dialog(path, package_dirs=[])
    assert "not found: add the package folder" in d.summary.text()
    assert "raums_test_meshes" in d.warnings_view.toPlainText()
    d.add_package_dir(DATA)
    assert d.package_dirs() == [os.path.abspath(DATA)]
    assert "not found" not in d.summary.text() and d.warnings_view.toPlainText() == ""
    (shape,) = d.result_import.scene.manipulator.links[0].visual_shapes
    assert os.path.samefile(shape.file, os.path.join(DATA, "raums_test_meshes", "tetra.stl"))
    d.accept()
    # the next dialog starts with the folder (and the last chain end of this file)
    again = dialog(path)
    assert again.package_dirs() == [os.path.abspath(DATA)]
    assert again.tip() == "arm" and "not found" not in again.summary.text()
    again.package_list.setCurrentRow(0)
    again.package_list.item(0).setSelected(True)
    again._remove_package_dir()
    assert again.package_dirs() == [] and "not found" in again.summary.text()


def test_remembered_chain_end_per_file(dialog):
    d = dialog(FEATURE_ARM, package_dirs=[])
    d.set_tip("sensor_cap")
    d.accept()
    assert dialog(FEATURE_ARM).tip() == "sensor_cap"


def test_import_replaces_the_scene_then_saves_with_relative_meshes(window, fake_dialogs, tmp_path):
    # the URDF and its meshes in a folder of their own, as a vendor package would be
    robot = tmp_path / "vendor"
    shutil.copytree(DATA, robot)
    urdf = robot / "feature_arm.urdf"
    scene, warnings = import_urdf_with_report(str(urdf), tip="flange")
    fake_dialogs.urdf_import = UrdfImport(str(urdf), "flange", [], scene, warnings)
    window.document.select(window.document.scene.manipulator.links[0])
    window.property_editor.field("mass").setText("9.5")
    window.property_editor.field("mass").editingFinished.emit()
    assert window.document.dirty
    fake_dialogs.save_changes_answer = "cancel"
    assert not window.files.import_urdf()  # unsaved changes kept
    assert window.document.scene is not scene
    fake_dialogs.save_changes_answer = "discard"
    assert window.actionImportUrdf.shortcut().toString() == "Ctrl+I"
    window.actionImportUrdf.trigger()
    doc = window.document
    assert doc.scene is scene and doc.path is None
    assert [l.name for l in doc.scene.manipulator.links] == ["link1", "link2", "link3", "link4"]
    assert "feature_arm.urdf" in window.statusBar().currentMessage()
    # ready to run: a starter motion and simulation within the joint limits
    m, sim = doc.scene.motion, doc.scene.simulation
    assert m.type == "quintic" and sim.torques.type == "pd" and "starter motion" in window.statusBar().currentMessage()
    for k, link in enumerate(doc.scene.manipulator.links):
        lo, hi = link.joint.limits.lower, link.joint.limits.upper
        for v in (m.start[k], m.goal[k], sim.initial_q[k]):
            assert (lo is None or v >= lo) and (hi is None or v <= hi)
    assert window.document.findings() == [] or all(f.severity == "warning" for f in window.document.findings())
    assert all(os.path.isabs(s.file) for l in scene.manipulator.links for s in l.shapes + l.visual_shapes
               if s.type == "mesh")
    # Save As in another folder: the meshes are written relative to the scene file
    fake_dialogs.save_scene_path = str(tmp_path / "work" / "arm.json")
    (tmp_path / "work").mkdir()
    assert window.files.save_file_as()
    saved = load_scene(tmp_path / "work" / "arm.json")
    files = [s.file for l in saved.manipulator.links for s in l.shapes + l.visual_shapes if s.type == "mesh"]
    files += [o.shape.file for o in saved.environment if o.shape.type == "mesh"]
    assert files and all(f.startswith("../vendor/") for f in files), files
    for f in files:
        assert os.path.isfile(tmp_path / "work" / f)
    rng = np.random.default_rng(SEED)
    q, qd, qdd = (rng.uniform(-1, 1, 4) for _ in range(3))
    np.testing.assert_allclose(inverse_dynamics(saved.manipulator, q, qd, qdd),
                               inverse_dynamics(import_urdf(str(urdf), tip="flange").manipulator, q, qd, qdd),
                               rtol=RTOL_SAME_ARM, atol=0)


def test_export_urdf_writes_a_file_that_imports_to_the_same_arm(window, fake_dialogs, tmp_path):
    out = tmp_path / "out" / "arm.urdf"
    out.parent.mkdir()
    fake_dialogs.save_urdf_path = str(out)
    window.actionExportUrdf.trigger()
    assert fake_dialogs.asked("save_urdf") == 1 and out.is_file()
    back = import_urdf(str(out))
    rng = np.random.default_rng(SEED)
    q = rng.uniform(-1, 1, 3)
    m = window.document.scene.manipulator
    np.testing.assert_allclose(mass_matrix(back.manipulator, q), mass_matrix(m, q), rtol=RTOL_SAME_ARM, atol=1e-14)
    # a folder that cannot be written: a dialog, no traceback, nothing half-written
    fake_dialogs.save_urdf_path = str(tmp_path / "missing" / "deeper" / "arm.urdf")
    assert not window.files.export_urdf()
    assert fake_dialogs.errors and fake_dialogs.errors[-1][0] == "Cannot export URDF"
    assert not (tmp_path / "missing").exists()


def test_a_dropped_urdf_opens_the_import_dialog_on_it(window, fake_dialogs):
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(FEATURE_ARM)])
    event = QDropEvent(QPointF(10, 10), Qt.DropAction.CopyAction, mime, Qt.MouseButton.NoButton,
                       Qt.KeyboardModifier.NoModifier)
    window.dropEvent(event)
    assert ("import_urdf", FEATURE_ARM) in fake_dialogs.calls
    assert window.document.scene.name == "Test arm"  # the fake dialog was cancelled: nothing replaced


def test_enter_in_the_path_field_shows_the_preview_before_importing(dialog, qtbot):
    """A user types a URDF's path and presses Enter: the dialog stays open on the preview (its
    chain and summary); only a second Enter imports."""
    d = dialog()
    d.show()
    qtbot.waitExposed(d)
    d.path_edit.setFocus()
    qtbot.keyClicks(d.path_edit, FEATURE_ARM)
    qtbot.keyClick(d.path_edit, Qt.Key.Key_Return)
    assert d.isVisible() and d.result() == 0
    assert d.result_import is not None and d.import_button.isEnabled()
    assert "joint" in d.summary.text() and d.chain_label.text()
    qtbot.keyClick(d.path_edit, Qt.Key.Key_Return)
    assert not d.isVisible() and d.result() == d.DialogCode.Accepted
    assert d.result_import.path == FEATURE_ARM

"""Files: open / save / save as (atomic, messages in dialogs), the prompt before replacing
unsaved work, autosave to a recovery file and its recovery after a (simulated) crash."""
from __future__ import annotations

import json
import os
import time

from raums_gui.app.document import autosave as autosave_module
from raums_gui.io import load_scene, save_scene, scene_to_dict


def edit_mass(window, value, index=0):
    doc = window.document
    doc.select(doc.scene.manipulator.links[index])
    f = window.property_editor.field("mass")
    f.setText(str(value))
    f.editingFinished.emit()
    assert doc.scene.manipulator.links[index].mass == float(value)


# --------------------------------------------------------------------------- open / save


def test_save_and_reopen_give_the_same_scene(window, make_window, tmp_path):
    doc = window.document
    edit_mass(window, 3.25)
    window.tree_panel.add_object("capsule")
    doc.select(doc.scene.manipulator.links[1])
    window.tree_panel.add_link()
    out = tmp_path / "saved" / "copy.json"
    out.parent.mkdir()
    assert window.files.save_file(out)
    assert not doc.dirty and not window.isWindowModified()
    assert doc.path == str(out)
    assert "copy.json[*]" in window.windowTitle()
    w2 = make_window(out)
    assert scene_to_dict(w2.document.scene) == scene_to_dict(doc.scene)


def test_save_as_asks_for_a_name_and_adds_json(window, fake_dialogs, tmp_path):
    fake_dialogs.save_scene_path = str(tmp_path / "named")
    assert window.files.save_file_as()
    assert (tmp_path / "named.json").exists()
    assert window.document.path == str(tmp_path / "named.json")
    fake_dialogs.save_scene_path = None
    assert not window.files.save_file_as()  # cancelled


def test_save_of_an_untitled_scene_is_save_as(make_window, fake_dialogs, tmp_path):
    w = make_window(None)
    fake_dialogs.save_scene_path = str(tmp_path / "first.json")
    w.actionSave.trigger()
    assert fake_dialogs.asked("save_scene") == 1
    assert load_scene(tmp_path / "first.json").manipulator.n == w.document.scene.manipulator.n


def test_invalid_scene_is_not_saved_and_says_why(window, fake_dialogs, scene_file):
    before = scene_file.read_bytes()
    doc = window.document
    for _ in range(3):
        doc.select(doc.scene.manipulator.links[0])
        window.tree_panel.remove_selected()
    assert not window.files.save_file()
    title, text = fake_dialogs.errors[-1]
    assert str(scene_file.resolve()) in text and "manipulator.links" in text and "no links" in text
    assert scene_file.read_bytes() == before
    assert doc.dirty


def test_failed_write_keeps_the_old_file(window, fake_dialogs, scene_file, monkeypatch):
    before = scene_file.read_bytes()
    edit_mass(window, 8)

    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", broken_replace)
    assert not window.files.save_file()
    assert "No space left on device" in fake_dialogs.errors[-1][1]
    assert scene_file.read_bytes() == before
    assert window.document.dirty
    assert [p.name for p in scene_file.parent.iterdir()] == ["arm.json"]  # no temporary left over


def test_open_via_dialog_and_prompt_over_unsaved_changes(window, fake_dialogs, tmp_path, scene):
    other = tmp_path / "other.json"
    scene.name = "Other"
    save_scene(scene, other)
    edit_mass(window, 5)
    fake_dialogs.open_scene_path = str(other)
    fake_dialogs.save_changes_answer = "cancel"
    assert not window.files.open_file()
    assert window.document.scene.name == "Test arm"
    fake_dialogs.save_changes_answer = "discard"
    window.actionOpen.trigger()
    assert window.document.scene.name == "Other"
    assert not window.document.dirty
    assert fake_dialogs.asked("ask_save_changes") == 2


def test_new_scene(window, fake_dialogs):
    edit_mass(window, 5)
    fake_dialogs.save_changes_answer = "cancel"
    assert not window.files.new_file()
    fake_dialogs.save_changes_answer = "discard"
    window.actionNew.trigger()
    assert window.document.path is None and window.document.scene.manipulator.n == 1


def test_mesh_paths_follow_save_as_into_another_folder(window, tmp_path, fake_dialogs, make_window):
    mesh = tmp_path / "scenes" / "meshes" / "part.stl"
    mesh.parent.mkdir(parents=True)
    mesh.write_text("solid x\nendsolid x\n")
    fake_dialogs.mesh_path = str(mesh)
    obj = window.tree_panel.add_object("mesh")
    assert obj.shape.file == "meshes/part.stl"
    out = tmp_path / "elsewhere" / "deep" / "arm.json"
    out.parent.mkdir(parents=True)
    assert window.files.save_file(out)
    saved = json.loads(out.read_text())
    rel = saved["environment"][-1]["shape"]["file"]
    assert os.path.normpath(os.path.join(out.parent, rel)) == str(mesh)
    assert obj.shape.file == rel


# --------------------------------------------------------------------------- autosave


def recovery_files(tmp_path):
    folder = tmp_path / "data" / "recovery"
    return sorted(p.name for p in folder.glob("*.json")) if folder.exists() else []


def test_autosave_every_minute_writes_a_recovery_file(window, tmp_path, qtbot):
    a = window.autosave
    assert a.timer.isActive() and a.timer.interval() == 60_000
    a.tick()
    assert recovery_files(tmp_path) == []  # nothing unsaved, nothing written
    edit_mass(window, 6)
    a.timer.setInterval(20)
    qtbot.waitUntil(lambda: a.recovery_file is not None and a.recovery_file.exists(), timeout=3000)
    rec = a.recovery_file
    assert rec.parent == tmp_path / "data" / "recovery"
    doc = json.loads(rec.read_text())
    assert doc["x-recovery"]["original"] == window.document.path
    assert doc["manipulator"]["links"][0]["mass"] == 6
    assert rec.name.startswith("arm-")


def test_recovery_is_removed_by_a_clean_save(window, tmp_path):
    edit_mass(window, 6)
    assert window.autosave.write_now()
    assert recovery_files(tmp_path)
    assert window.files.save_file()
    assert recovery_files(tmp_path) == []


def test_recovery_is_removed_by_undo_back_to_the_saved_state(window, tmp_path):
    edit_mass(window, 6)
    window.autosave.write_now()
    window.actionUndo.trigger()
    window.autosave.tick()
    assert recovery_files(tmp_path) == []


def test_recovery_is_removed_on_a_clean_close(make_window, scene_file, tmp_path, fake_dialogs):
    w = make_window(scene_file)
    edit_mass(w, 6)
    w.autosave.write_now()
    fake_dialogs.save_changes_answer = "discard"
    assert w.close()
    assert recovery_files(tmp_path) == []


def test_recovery_is_offered_after_a_crash(make_window, scene_file, tmp_path, fake_dialogs):
    w1 = make_window(scene_file)
    edit_mass(w1, 6.5)
    w1.tree_panel.add_object("sphere")
    expected = scene_to_dict(w1.document.scene)
    assert w1.autosave.write_now()
    w1.autosave.abandon()  # the process "dies": the recovery file stays, its lock is gone

    fake_dialogs.recover_answer = True
    w2 = make_window(scene_file)
    assert fake_dialogs.asked("ask_recover") == 1
    info = [c for c in fake_dialogs.calls if c[0] == "ask_recover"][0][1]
    assert info.original == str(scene_file.resolve())
    assert "arm.json" in info.describe()
    assert scene_to_dict(w2.document.scene) == expected
    assert w2.document.path == str(scene_file.resolve())
    assert w2.document.dirty and w2.isWindowModified()  # recovered work is unsaved work
    assert load_scene(scene_file).manipulator.links[0].mass == 4.0  # the file itself untouched
    # the recovered work is protected again by w2's own recovery file
    assert len(recovery_files(tmp_path)) == 1
    assert w2.files.save_file()
    assert recovery_files(tmp_path) == []


def test_declined_recovery_is_deleted(make_window, scene_file, tmp_path, fake_dialogs):
    w1 = make_window(scene_file)
    edit_mass(w1, 6.5)
    w1.autosave.write_now()
    w1.autosave.abandon()
    fake_dialogs.recover_answer = False
    w2 = make_window(scene_file)
    assert fake_dialogs.asked("ask_recover") == 1
    assert w2.document.scene.manipulator.links[0].mass == 4.0
    assert not w2.document.dirty
    assert recovery_files(tmp_path) == []


def test_check_recovery_can_be_called_again(make_window, scene_file, tmp_path, fake_dialogs):
    w2 = make_window(scene_file)
    assert not w2.files.check_recovery()
    # another session crashed meanwhile: write its recovery file by hand
    scene = load_scene(scene_file)
    scene.name = "Recovered"
    data = scene_to_dict(scene)
    data["x-recovery"] = {"original": str(scene_file.resolve()), "written": time.time() + 5}
    folder = tmp_path / "data" / "recovery"
    folder.mkdir(parents=True, exist_ok=True)
    key = autosave_module.recovery_key(str(scene_file.resolve()))
    rec = folder / f"{key}.json"
    rec.write_text(json.dumps(data))
    os.utime(rec, (time.time() + 5, time.time() + 5))
    assert w2.files.check_recovery()
    assert w2.document.scene.name == "Recovered"


def test_recovery_older_than_the_file_is_offered_never_deleted_unasked(make_window, scene_file, tmp_path, fake_dialogs):
    w1 = make_window(scene_file)
    edit_mass(w1, 6.5)
    w1.autosave.write_now()
    w1.autosave.abandon()
    kept = recovery_files(tmp_path)
    later = time.time() + 10
    os.utime(scene_file, (later, later))  # touched (a checkout, a sync client) after the recovery was written
    fake_dialogs.recover_answer = False
    make_window(scene_file)
    asked = [c[1] for c in fake_dialogs.calls if c[0] == "ask_recover"]
    assert len(asked) == 1 and asked[0].changed_on_disk and "changed on disk" in asked[0].describe()
    assert kept and recovery_files(tmp_path) == []  # removed only once the user declined it


def test_recovery_of_a_running_instance_is_not_offered(make_window, scene_file, tmp_path, fake_dialogs):
    w1 = make_window(scene_file)
    edit_mass(w1, 6.5)
    w1.autosave.write_now()  # w1 still runs and holds the lock
    w2 = make_window(scene_file)
    assert fake_dialogs.asked("ask_recover") == 0
    edit_mass(w2, 7.5)
    assert w2.autosave.write_now() != w1.autosave.recovery_file  # a file of its own
    assert len(recovery_files(tmp_path)) == 2


def test_untitled_work_is_recovered_on_the_next_plain_start(make_window, tmp_path, fake_dialogs):
    w1 = make_window(None)
    w1.tree_panel.add_object("box")
    n = len(w1.document.scene.environment)
    assert w1.autosave.write_now().name == "untitled.json"
    w1.autosave.abandon()
    w2 = make_window(None)
    assert fake_dialogs.asked("ask_recover") == 1
    assert len(w2.document.scene.environment) == n
    assert w2.document.path is None and w2.document.dirty


def test_recovery_of_an_unfinished_scene_keeps_it(make_window, scene_file, fake_dialogs):
    w1 = make_window(scene_file)
    doc = w1.document
    for _ in range(3):
        doc.select(doc.scene.manipulator.links[0])
        w1.tree_panel.remove_selected()
    assert doc.errors()  # no links: cannot be saved, but must be recoverable
    w1.autosave.write_now()
    w1.autosave.abandon()
    w2 = make_window(scene_file)
    assert w2.document.scene.manipulator.n == 0
    assert w2.document.dirty

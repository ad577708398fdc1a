"""Help → Examples: the scenes bundled in ``scenes/``, each with a sentence on what it shows;
choosing one opens it through File → Open's path (unsaved changes: Save / Discard / Cancel)."""
from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

from .. import SCENES, icon


def _tr(text: str) -> str:
    """``text`` (marked with QT_TRANSLATE_NOOP in the context "Examples") in the application's language."""
    return QCoreApplication.translate("Examples", text)


# file name: (title, what the scene shows), translated when the menu is filled
ABOUT = {
    "puma560.json": (
        QT_TRANSLATE_NOOP("Examples", "PUMA 560"),
        QT_TRANSLATE_NOOP("Examples", "The PUMA 560 with its published masses and inertias: a six-joint industrial "
                                      "arm for inverse and forward dynamics.")),
    "planar_2link.json": (
        QT_TRANSLATE_NOOP("Examples", "Planar two-link arm"),
        QT_TRANSLATE_NOOP("Examples", "Two uniform rods in a vertical plane: small enough to check the "
                                      "torques by hand.")),
    "scara.json": (
        QT_TRANSLATE_NOOP("Examples", "SCARA"),
        QT_TRANSLATE_NOOP("Examples", "A SCARA arm of the Adept Cobra 600 class: revolute and prismatic "
                                      "joints in one chain.")),
    "stanford.json": (
        QT_TRANSLATE_NOOP("Examples", "Stanford arm"),
        QT_TRANSLATE_NOOP("Examples", "The Stanford arm: a six-joint arm with a prismatic third joint.")),
    "environment_demo.json": (
        QT_TRANSLATE_NOOP("Examples", "Arm sweeping into a wall"),
        QT_TRANSLATE_NOOP("Examples", "A planar three-joint arm sweeping into a wall: contacts and "
                                      "clearance along a motion.")),
    "payload_cell.json": (
        QT_TRANSLATE_NOOP("Examples", "Payload cell"),
        QT_TRANSLATE_NOOP("Examples", "A UR5-like arm with a 2 kg gripper load in a work cell: loads, obstacles and "
                                      "drive sizing.")),
}


def example_scenes(folder: Path = SCENES) -> list:
    """(path, title, sentence) of each scene file in ``folder``, the described ones first, in
    :data:`ABOUT`'s order; a file not described there gets an empty sentence."""
    files = sorted(folder.glob("*.json")) if folder.is_dir() else []
    order = list(ABOUT)
    files.sort(key=lambda p: (order.index(p.name) if p.name in ABOUT else len(order), p.name))
    return [(p, *(map(_tr, ABOUT[p.name]) if p.name in ABOUT else (p.stem.replace("_", " "), ""))) for p in files]


def fill_examples_menu(window, menu) -> None:
    """``menu`` (Help → Examples) made again: one entry per bundled scene, its sentence as the
    entry's tool tip and status tip; an entry opens its scene with ``window.files.open_file``."""
    menu.clear()
    menu.setToolTipsVisible(True)
    examples = example_scenes()
    for path, title, sentence in examples:
        a = menu.addAction(icon("scene"), title)
        a.setObjectName(f"example_{path.stem}")
        a.setToolTip(sentence or str(path))
        a.setStatusTip(sentence or str(path))
        a.triggered.connect(lambda _c=False, p=path: window.files.open_file(str(p)))
    if not examples:
        text = QCoreApplication.translate("Examples", "(no example scenes found in %1)").replace("%1", str(SCENES))
        menu.addAction(text).setEnabled(False)


__all__ = ["ABOUT", "example_scenes", "fill_examples_menu"]

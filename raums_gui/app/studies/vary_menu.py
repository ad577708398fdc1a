""""Vary in study…" in the context menu of the number fields of the property editor and the
dynamics panel.

:class:`VaryEntries` adds its entries through the fields' context-menu hook
(:func:`~raums_gui.app.widgets.fields.add_field_menu_hook`) to the fields inside the panels it
is given; choosing one emits :attr:`VaryEntries.requested` with the scene-file path of the number, as
error messages name it (``manipulator.links[5].mass``, ``motion.duration``,
``simulation.initial.q[1]``), and its value in the scene's units (radians, not the degrees a
field may show). A field holding several numbers gets one entry per number, in a submenu.
"""
from __future__ import annotations

from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import QMenu

from ...model.expressions import format_number
from ..widgets.fields import add_field_menu_hook


def field_numbers(document, field) -> list[tuple[str, float]]:
    """(path, value) of each number that ``field`` edits; empty when it edits no number of the
    scene file (a name, a choice, a motion the scene does not have yet)."""
    binding = getattr(field, "binding", None)
    owner = getattr(binding, "owner", None)
    if binding is None or not document.contains(owner):
        return []
    value = binding.get()
    path = document.place_of_attr(owner, binding.attr, binding.index)
    if isinstance(value, bool):
        return []
    if isinstance(value, (int, float)):
        return [(path, float(value))]
    if isinstance(value, (list, tuple)) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        return [(f"{path}[{i}]", float(v)) for i, v in enumerate(value)]
    return []


class VaryEntries(QObject):
    """Adds "Vary in study…" to the number fields of ``panels`` (see the module docstring)."""

    requested = Signal(str, float)  # path, value

    def __init__(self, document, panels, parent=None):
        super().__init__(parent)
        self.document = document
        self.panels = list(panels)
        remove = add_field_menu_hook(self.add_entries)
        self.destroyed.connect(lambda *_: remove())

    def context_menu(self, field) -> QMenu:
        """The field's context menu (its own actions, then every hook's: "Vary in Study…" among them)."""
        return field.field_menu()

    def add_entries(self, field, menu: QMenu) -> None:
        """The hook: "Vary in Study…" (objectName ``actionVaryInStudy``; a submenu of
        ``actionVaryInStudy_<path>`` entries for a field of several numbers) when ``field`` is one
        of the panels' and holds numbers of the scene file."""
        if not any(panel.isAncestorOf(field) for panel in self.panels):
            return
        numbers = field_numbers(self.document, field)
        if not numbers:
            return
        menu.addSeparator()
        if len(numbers) == 1:
            path, value = numbers[0]
            action = menu.addAction(self.tr("Vary in Study…"))
            action.setObjectName("actionVaryInStudy")
            action.setStatusTip(self.tr("Vary %1 in the Study panel").replace("%1", path))
            action.triggered.connect(lambda _=False: self.requested.emit(path, value))
            return
        sub = menu.addMenu(self.tr("Vary in Study"))
        sub.setObjectName("varyInStudyMenu")
        for path, value in numbers:
            action = sub.addAction(self.tr("%1 (now %2)").replace("%1", path).replace("%2", format_number(value)))
            action.setObjectName(f"actionVaryInStudy_{path}")
            action.triggered.connect(lambda _=False, p=path, v=value: self.requested.emit(p, v))


__all__ = ["VaryEntries", "field_numbers"]

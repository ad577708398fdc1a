"""The fields of the panels that edit the scene (the property editor, the dynamics panel).

A field is bound to one value of the scene (a :class:`~raums_gui.model.edits.Binding` or an
:class:`~raums_gui.model.edits.InputBinding`) and lives in a :class:`FieldForm`, the panel that
commits its edits: every edit goes through :meth:`SceneDocument.apply_edit`, which validates
it on a copy of the scene first. A refused edit leaves the scene unchanged: the field turns
red and the validator's message shows under it (in its :class:`FieldRow`); Esc puts the
scene's value back.

- :class:`NumberEdit`: one number; :class:`VectorEdit`: numbers on one line. Both read what is
  typed with :mod:`raums_gui.model.expressions` (``pi/2``, ``-1.5e-3``, ``2*pi``, ``30deg``;
  vectors separated by ``,``, ``;`` or spaces).
- :class:`TextEdit` (a name, a file), :class:`ChoiceEdit` (one of a list), :class:`CheckEdit`.

Other parts of the application add actions to the context menu of every field through
:func:`add_field_menu_hook` (the hook sees the field, hence its ``binding``: the value it edits).
"""
from __future__ import annotations

import math
from typing import Optional

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QEvent, QLocale, Qt
from PySide6.QtWidgets import (
    QCheckBox, QFormLayout, QHBoxLayout, QLabel, QLineEdit, QMenu, QVBoxLayout, QWidget,
)

from ...model.expressions import format_number, format_vector, parse_number, parse_vector
from ..i18n import error_text, finding_text, problem_text
from .elided import ElidedComboBox

AXIS_COLORS = ("#d32f2f", "#388e3c", "#1976d2")
_MENU_HOOKS: list = []


def add_field_menu_hook(hook):
    """Call ``hook(field, menu)`` whenever a one-line field's context menu opens (``menu``: a
    QMenu holding the standard editing actions), so that it can add actions about
    ``field.binding``. Returns the function that removes the hook again."""
    _MENU_HOOKS.append(hook)
    return lambda: _MENU_HOOKS.remove(hook)


def field_number(v) -> str:
    """The text a field shows for the number ``v``: :func:`format_number`'s with the installed
    locale's decimal sign ("0,5" in Russian; the parser reads a decimal comma back as the same
    number)."""
    return format_number(v).replace(".", QLocale().decimalPoint())


class FieldForm:
    """What a panel of fields does with their edits (a mix-in of the panel's QWidget class, which
    declares the signals ``statusMessage(str)`` and ``refused(str)`` and sets ``document``).

    ``degrees``: angle fields show degrees (else radians); ``field_base``: the place of the
    component the fields belong to, left out of the messages."""

    degrees = False
    field_base = ""

    def edit_text(self, field) -> str:
        """The undo step's text of an edit of ``field``."""
        return QCoreApplication.translate("Fields", "Set %1").replace("%1", field.label_text)

    def edit_component(self, field):
        """The component an edit of ``field`` reports as changed (None: "anything")."""
        return None

    def refuse(self, field, message: str, base) -> bool:
        """Refuse what ``field`` holds, for ``message`` (``base``: the scene's value meanwhile)."""
        field.set_error(message, base)
        self.refused.emit(message)
        self.statusMessage.emit(QCoreApplication.translate("Fields", "Refused: %1").replace("%1", message))
        return False

    def commit(self, field, changes) -> bool:
        """Make the edit ``changes`` of ``field`` unless the validator refuses it (then the
        field shows why, the scene is unchanged); True when made."""
        doc = self.document
        b = field.binding
        place = doc.place_of_attr(b.owner, b.attr, b.index)
        before = {(f.place, f.problem) for f in doc.findings() if f.severity == "warning"}
        refused = doc.apply_edit(changes, self.edit_text(field), component=self.edit_component(field),
                                 merge_key=b.key())
        if refused:
            near = [f for f in refused if f.place == place or f.place.startswith(place + ".")
                    or f.place.startswith(place + "[") or place.startswith(f.place)]
            shown = near or refused
            message = "; ".join(problem_text(f) if f.place == place else
                                f"{self.relative_place(f.place)}: {problem_text(f)}" for f in shown)
            field.set_error(message, b.get())
            self.refused.emit(message)
            self.statusMessage.emit(QCoreApplication.translate("Fields", "Refused: %1").replace(
                "%1", "; ".join(finding_text(f) for f in shown)))
            return False
        field.set_error(None)
        field.load()  # the canonical text of the stored value ("17.40" -> "17.4"; noop edits too)
        new_warnings = [f for f in doc.findings() if f.severity == "warning" and (f.place, f.problem) not in before]
        if new_warnings:
            self.statusMessage.emit(QCoreApplication.translate("Fields", "Warning: %1").replace(
                "%1", finding_text(new_warnings[0])))
        return True

    def relative_place(self, place: str) -> str:
        base = self.field_base
        if base and place.startswith(base) and len(place) > len(base):
            return place[len(base):].lstrip(".")
        return place


class _FieldMixin:
    """The binding and the error display shared by the field widgets."""

    def _init_field(self, form: FieldForm, binding, name: str, changes_fn=None) -> None:
        self.form = form
        self.binding = binding
        self.changes_fn = changes_fn
        self.row = None  # the FieldRow, once placed in one
        self.label_text = ""  # what messages and undo texts call the field (set by add_row)
        self.base_tooltip = ""
        self.error_text: Optional[str] = None
        self._error_base = None
        self.setObjectName(name)

    def changes_for(self, value):
        """The edit that gives the bound value ``value`` (``changes_fn`` may build it, or return
        None to cancel it)."""
        return self.changes_fn(value) if self.changes_fn else self.binding.changes(value)

    def base_menu(self) -> QMenu:
        """The context menu's own actions (a line field's: undo, cut, copy, paste …)."""
        return QMenu(self)

    def field_menu(self) -> QMenu:
        """The context menu: :meth:`base_menu` and the actions of the hooks (:func:`add_field_menu_hook`)."""
        menu = self.base_menu()
        for hook in list(_MENU_HOOKS):
            hook(self, menu)
        return menu

    def show_field_menu(self, event) -> None:
        """Open :meth:`field_menu` for a context-menu event (none when it is empty)."""
        menu = self.field_menu()
        if menu.actions():
            menu.exec(event.globalPos())
        else:
            event.ignore()
        menu.deleteLater()

    def set_error(self, message: Optional[str], base=None) -> None:
        self.error_text = message
        self._error_base = base
        self.setProperty("invalid", bool(message))
        self.style().unpolish(self)
        self.style().polish(self)
        self.setToolTip(message or self.base_tooltip)
        if self.row is not None:
            self.row.update_error()


class _LineField(QLineEdit, _FieldMixin):
    """A one-line field: shows the scene's value (:meth:`text_of`), commits on Enter / focus
    out (:meth:`value_of` reads the text); Esc puts the scene's value back."""

    empty_message = QT_TRANSLATE_NOOP("Fields", "a value is needed")  # translated where shown

    def __init__(self, form: FieldForm, binding, name="", *, optional=False, placeholder="", changes_fn=None):
        super().__init__()
        self._init_field(form, binding, name, changes_fn)
        self.optional = optional
        self.setPlaceholderText(placeholder)
        self._shown = None
        self.editingFinished.connect(self.commit)

    def text_of(self, value) -> str:
        return "" if value is None else str(value)

    def value_of(self, text: str):
        """The value ``text`` stands for; ValueError with the reason."""
        raise NotImplementedError

    def load(self) -> None:
        value = self.binding.get()
        if self.error_text is not None:
            if value == self._error_base:
                return  # keep showing what was refused
            self.set_error(None)
        self._shown = self.text_of(value)
        if self.text() != self._shown:
            self.setText(self._shown)
            self.setCursorPosition(0)

    def base_menu(self) -> QMenu:
        return self.createStandardContextMenu()

    def contextMenuEvent(self, event):
        self.show_field_menu(event)

    def _reverts_on_escape(self, event) -> bool:
        return event.key() == Qt.Key.Key_Escape and (self.text() != self._shown or bool(self.error_text))

    def event(self, event):
        if event.type() == QEvent.Type.ShortcutOverride and self._reverts_on_escape(event):
            event.accept()  # Esc puts the value back here, before any window shortcut (Cancel Run) sees it
            return True
        return super().event(event)

    def keyPressEvent(self, event):
        if self._reverts_on_escape(event):
            self.set_error(None)
            self.setText(self._shown or "")
            event.accept()
            return
        super().keyPressEvent(event)

    def commit(self) -> bool:
        """Edit the scene with what the field holds (True: made, or nothing to do)."""
        text = self.text()
        if text == self._shown and self.error_text is None:
            return True
        if not text.strip():
            if not self.optional:
                return self.form.refuse(self, QCoreApplication.translate("Fields", self.empty_message),
                                        self.binding.get())
            value = None
        else:
            try:
                value = self.value_of(text)
            except ValueError as e:
                return self.form.refuse(self, error_text(e), self.binding.get())
        return self.form.commit(self, self.changes_for(value))


class NumberEdit(_LineField):
    """A number (in the scene's unit; an ``angle`` in degrees while the form shows degrees)."""

    empty_message = QT_TRANSLATE_NOOP("Fields", "expected a number, got nothing")

    def __init__(self, form: FieldForm, binding, *, angle=False, optional=False, placeholder="", name="",
                 changes_fn=None):
        super().__init__(form, binding, name, optional=optional, placeholder=placeholder, changes_fn=changes_fn)
        self.angle = angle
        self.setMinimumWidth(34)
        self.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        self.load()

    def _scale(self) -> float:
        """Scene value per shown value."""
        return math.pi / 180.0 if self.angle and self.form.degrees else 1.0

    def text_of(self, value) -> str:
        try:
            return field_number(None if value is None else float(value) / self._scale())
        except (TypeError, ValueError):
            return str(value)

    def value_of(self, text: str) -> float:
        return parse_number(text, self._scale())

    def value(self) -> Optional[float]:
        """The scene's value."""
        return self.binding.get()

    def setValue(self, value: float) -> bool:
        """Enter ``value`` (scene unit) as if typed and confirmed; True when the scene took it."""
        self.setText(self.text_of(value))
        return self.commit()


class VectorEdit(_LineField):
    """Numbers on one line, edited as one value (a list of floats, or None when ``optional``
    and empty)."""

    def __init__(self, form: FieldForm, binding, *, optional=True, name="", changes_fn=None):
        super().__init__(form, binding, name, optional=optional,
                         placeholder=QCoreApplication.translate("Fields", "e.g. 0, pi/2, -90deg"),
                         changes_fn=changes_fn)
        self.setMinimumWidth(60)
        self.load()

    def text_of(self, value) -> str:
        try:
            return format_vector(value)
        except (TypeError, ValueError):  # not a flat vector (a table of torques, say): as it is
            return str(value)

    def value_of(self, text: str) -> list:
        return parse_vector(text)


class TextEdit(_LineField):
    """A text (a name, a file)."""

    def __init__(self, form: FieldForm, binding, *, changes_fn=None, name=""):
        super().__init__(form, binding, name, optional=True, changes_fn=changes_fn)
        self.load()

    def commit(self) -> bool:
        text = self.text().strip()
        if text == self._shown and self.error_text is None:
            return True
        return self.form.commit(self, self.changes_for(text))


class ChoiceEdit(ElidedComboBox, _FieldMixin):
    """One of ``choices`` = [(value, text)]; ``getter()`` may give the shown value in place of
    the binding's. Choosing an item (or setting the current index) commits."""

    def __init__(self, form: FieldForm, binding, choices, *, changes_fn=None, name="", getter=None):
        super().__init__()
        self._init_field(form, binding, name, changes_fn)
        self.getter = getter
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setMinimumContentsLength(6)
        for value, text in choices:
            self.addItem(text, value)
        self.load()
        self.currentIndexChanged.connect(self._on_index)

    def current_value(self):
        return self.getter() if self.getter else self.binding.get()

    def load(self) -> None:
        value = self.current_value()
        i = self.findData(value)
        self.blockSignals(True)
        if i < 0 and value is not None:
            self.addItem(str(value), value)
            i = self.count() - 1
        self.setCurrentIndex(i)
        self.blockSignals(False)

    def contextMenuEvent(self, event):
        self.show_field_menu(event)

    def wheelEvent(self, event):
        if self.hasFocus():
            super().wheelEvent(event)
        else:
            event.ignore()

    def _on_index(self, i: int) -> None:
        self.choose(self.itemData(i))

    def choose(self, value) -> bool:
        """Select ``value`` as the user would (tests call this)."""
        if value == self.current_value():
            self.load()
            return True
        changes = self.changes_for(value)
        ok = changes is not None and self.form.commit(self, changes)
        if not ok:
            self.load()
        return ok


class CheckEdit(QCheckBox, _FieldMixin):
    """A yes/no value; toggling commits."""

    def __init__(self, form: FieldForm, binding, text: str, *, name=""):
        super().__init__(text)
        self._init_field(form, binding, name)
        self.label_text = text
        self.load()
        self.toggled.connect(self._on_toggled)

    def load(self) -> None:
        self.blockSignals(True)
        self.setChecked(bool(self.binding.get()))
        self.blockSignals(False)

    def contextMenuEvent(self, event):
        self.show_field_menu(event)

    def _on_toggled(self, on: bool) -> None:
        if not self.form.commit(self, self.changes_for(bool(on))):
            self.load()


class FieldRow(QWidget):
    """A row of a form: one or more fields side by side (``axis_labels`` before each), a unit,
    an ``extra`` widget, and an error line under them."""

    def __init__(self, fields, unit: str = "", axis_labels=None, extra=None):
        super().__init__()
        self.fields = list(fields)
        outer = QVBoxLayout(self)
        outer.setContentsMargins(0, 0, 0, 0)
        outer.setSpacing(2)
        line = QHBoxLayout()
        line.setContentsMargins(0, 0, 0, 0)
        line.setSpacing(3)
        for k, f in enumerate(self.fields):
            f.row = self
            if axis_labels:
                lab = QLabel(axis_labels[k])
                lab.setObjectName("axisLabel")
                color = AXIS_COLORS[k] if axis_labels[k] in ("x", "y", "z") else "#607d8b"
                lab.setStyleSheet(f"color: {color}; font-weight: 600;")
                line.addWidget(lab)
            line.addWidget(f, 1)
        if extra is not None:
            line.addWidget(extra)
        if unit:
            u = QLabel(unit)
            u.setObjectName("unitLabel")
            u.setMinimumWidth(26)
            line.addWidget(u)
        outer.addLayout(line)
        self.error_label = error_label("fieldError")
        outer.addWidget(self.error_label)

    def update_error(self) -> None:
        msgs = [f.error_text for f in self.fields if f.error_text]
        self.error_label.setText("\n".join(dict.fromkeys(msgs)))
        self.error_label.setVisible(bool(msgs))

    def load(self) -> None:
        for f in self.fields:
            f.load()


def error_label(name: str) -> QLabel:
    """The red line under a field (or a grid) that says why what was entered is refused; hidden
    while there is nothing to say."""
    label = QLabel()
    label.setObjectName(name)
    label.setWordWrap(True)
    label.setStyleSheet("color: #c62828;")
    label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
    label.hide()
    return label


def add_row(form: QFormLayout, label: str, row: FieldRow, tip: str = "") -> FieldRow:
    """Put ``row`` into ``form`` under ``label`` (its lower case names the fields in undo texts)."""
    lab = QLabel(label)
    if tip:
        lab.setToolTip(tip)
    for f in row.fields:
        if label:
            f.label_text = label.lower()
        if tip:
            f.base_tooltip = tip
            f.setToolTip(tip)
    form.addRow(lab, row)
    return row


__all__ = ["field_number", "FieldForm", "NumberEdit", "VectorEdit", "TextEdit", "ChoiceEdit", "CheckEdit", "FieldRow",
           "add_row", "add_field_menu_hook", "error_label", "AXIS_COLORS"]

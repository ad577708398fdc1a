"""The validator's messages as templates with stable codes, Qt-free.

Every :class:`~raums_gui.model.validation.Finding` of the validator carries a ``code`` (a key of
:data:`MESSAGES`) and ``args`` (strings); its English ``problem`` is ``fill(MESSAGES[code], args)``.
The placeholders are Qt's: ``%1`` … ``%9``, so the GUI translates a template with
``QCoreApplication.translate("Validation", template)`` and fills in the same arguments (numbers,
names and places as written in the scene file). ``QT_TRANSLATE_NOOP`` below only marks the
templates for ``pyside6-lupdate`` (it reads the name, not the import); it returns the text.
"""
from __future__ import annotations

import re

CONTEXT = "Validation"


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 - the name lupdate looks for
    """``text`` unchanged; marks it for translation in ``context``."""
    return text


MESSAGES = {
    # numbers and vectors
    "not-a-number": QT_TRANSLATE_NOOP("Validation", "expected a number, got %1"),
    "not-finite": QT_TRANSLATE_NOOP("Validation", "must be finite, got %1"),
    "beyond-length-bound": QT_TRANSLATE_NOOP(
        "Validation", "%1 is beyond the bound of ±%2 for sizes, positions and joint values"),
    "beyond-value-bound": QT_TRANSLATE_NOOP("Validation", "%1 is beyond the bound of ±%2 for numbers"),
    "not-positive": QT_TRANSLATE_NOOP("Validation", "must be positive, got %1"),
    "negative": QT_TRANSLATE_NOOP("Validation", "must not be negative, got %1"),
    "zero": QT_TRANSLATE_NOOP("Validation", "must not be zero"),
    "wrong-length": QT_TRANSLATE_NOOP("Validation", "expected %1 numbers, got %2"),
    "not-a-choice": QT_TRANSLATE_NOOP("Validation", "must be one of %1, got %2"),
    "too-many-samples": QT_TRANSLATE_NOOP(
        "Validation", "a step of %1 s over %2 s asks for %3 samples; the limit is %4 "
                      "(raise the step or shorten the duration)"),
    # shapes
    "box-size": QT_TRANSLATE_NOOP("Validation", "a box needs size [lx, ly, lz], got %1"),
    "mesh-no-file": QT_TRANSLATE_NOOP("Validation", "a mesh needs a file"),
    "mesh-not-found": QT_TRANSLATE_NOOP("Validation", "mesh file not found: %1"),
    "colour-length": QT_TRANSLATE_NOOP("Validation", "a colour is [r, g, b, a], got %1"),
    "colour-range": QT_TRANSLATE_NOOP("Validation", "must be within 0..1, got %1"),
    # inertia
    "negative-moment": QT_TRANSLATE_NOOP("Validation", "a principal moment must not be negative, got %1"),
    "inertia-not-psd": QT_TRANSLATE_NOOP(
        "Validation", "the inertia tensor is not positive semi-definite (eigenvalues %1)"),
    "triangle-inequality": QT_TRANSLATE_NOOP(
        "Validation", "%1 = %2 exceeds the sum of the other two principal moments (triangle inequality): "
                      "no real body has it, lumped published models do"),
    # links, joints, drives
    "link-no-name": QT_TRANSLATE_NOOP("Validation", "a link needs a non-empty name"),
    "dh-and-origin": QT_TRANSLATE_NOOP("Validation", "give either 'dh' or 'origin'/'axis', not both"),
    "no-axis": QT_TRANSLATE_NOOP("Validation", "a joint without 'dh' needs an 'axis'"),
    "zero-axis": QT_TRANSLATE_NOOP("Validation", "the axis must not be the zero vector"),
    "limits-reversed": QT_TRANSLATE_NOOP("Validation", "lower (%1) is above upper (%2)"),
    "coulomb-pair": QT_TRANSLATE_NOOP(
        "Validation", "expected a number c or a pair [c_pos, c_neg] (the magnitudes while q̇ > 0 and "
                      "while q̇ < 0), got %1 numbers"),
    "missing-joint-values": QT_TRANSLATE_NOOP("Validation", "missing: expected %1 joint values"),
    # motions, tables, simulations
    "step-over-duration": QT_TRANSLATE_NOOP("Validation", "the step (%1 s) is longer than the duration (%2 s)"),
    "too-few-points": QT_TRANSLATE_NOOP("Validation", "needs at least 2 points, got %1"),
    "times-not-increasing": QT_TRANSLATE_NOOP("Validation", "times must increase (%1 after %2)"),
    "too-few-times": QT_TRANSLATE_NOOP("Validation", "needs at least 2 times, got %1"),
    "row-count": QT_TRANSLATE_NOOP("Validation", "expected %1 rows (one per time), got %2"),
    "negative-gains": QT_TRANSLATE_NOOP("Validation", "gains must not be negative"),
    # the scene as a whole
    "no-links": QT_TRANSLATE_NOOP("Validation", "the manipulator has no links"),
    "duplicate-link": QT_TRANSLATE_NOOP("Validation", "duplicate link name %1 (also links[%2])"),
    "object-no-name": QT_TRANSLATE_NOOP("Validation", "an environment object needs a non-empty name"),
    "duplicate-object": QT_TRANSLATE_NOOP("Validation", "duplicate object name %1 (also environment[%2])"),
    "object-named-like-link": QT_TRANSLATE_NOOP(
        "Validation", "%1 is also the name of manipulator.links[%2]: objects and links need different names"),
    "unknown-collision-name": QT_TRANSLATE_NOOP("Validation", "no link or environment object named %1"),
    "object-pair": QT_TRANSLATE_NOOP(
        "Validation", "a pair needs at least one link (objects never collide with each other here)"),
    "unknown-load-link": QT_TRANSLATE_NOOP("Validation", "no link named %1 (links: %2)"),
    "unknown-load-link-no-links": QT_TRANSLATE_NOOP("Validation", "no link named %1 (links: none)"),
    "load-ends-before-start": QT_TRANSLATE_NOOP("Validation", "ends (%1 s) before it starts (%2 s)"),
}

_PLACEHOLDER = re.compile(r"%([1-9])")


def fill(template: str, args) -> str:
    """``template`` with ``%1`` … ``%9`` replaced by ``args`` in one pass (an argument that holds
    "%2" stays as it is)."""
    return _PLACEHOLDER.sub(lambda m: str(args[int(m.group(1)) - 1]), template)


def message(code: str, args) -> str:
    """The English problem text of ``code`` with ``args``."""
    return fill(MESSAGES[code], args)

"""The validator's messages as templates with stable codes, Qt-free.

Every :class:`~raums_gui.model.validation.Finding` of the validator carries a ``code`` (a key of
:data:`MESSAGES`) and ``args`` (strings); its English ``problem`` is ``fill(MESSAGES[code], args)``.
So do, with ``code`` and ``params``, the scene reader's :class:`~raums_gui.model.validation.SceneError`
and a typed number's :class:`CodedValueError` (codes of :data:`READING`; :data:`TEMPLATES` holds both).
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

# the scene reader's messages (io.scene_json, io.reading: SceneError.code and .params) and those of
# a typed number (model.expressions: CodedValueError)
READING = {
    "expected-object": QT_TRANSLATE_NOOP("Validation", "expected an object, got %1"),
    "expected-json-object": QT_TRANSLATE_NOOP("Validation", "expected a JSON object, got %1"),
    "duplicate-key": QT_TRANSLATE_NOOP("Validation", "the key %1 is given twice"),
    "unknown-key": QT_TRANSLATE_NOOP("Validation", "unknown key %1 (allowed here: %2)"),
    "missing": QT_TRANSLATE_NOOP("Validation", "missing"),
    "missing-number": QT_TRANSLATE_NOOP("Validation", "missing (a number is required)"),
    "missing-string": QT_TRANSLATE_NOOP("Validation", "missing (a string is required)"),
    "missing-vector": QT_TRANSLATE_NOOP("Validation", "missing (a list of %1 numbers is required)"),
    "missing-numbers": QT_TRANSLATE_NOOP("Validation", "missing (a list of numbers is required)"),
    "missing-rows": QT_TRANSLATE_NOOP("Validation", "missing (a list of rows is required)"),
    "missing-inertia": QT_TRANSLATE_NOOP(
        "Validation", 'missing (required when the mass is not 0; a massless link writes "mass": 0)'),
    "expected-list": QT_TRANSLATE_NOOP("Validation", "expected a list, got %1"),
    "expected-rows": QT_TRANSLATE_NOOP("Validation", "expected a list of rows, got %1"),
    "expected-string": QT_TRANSLATE_NOOP("Validation", "expected a string, got %1"),
    "expected-number-kind": QT_TRANSLATE_NOOP("Validation", "expected a number, got %1"),
    "expected-number-value": QT_TRANSLATE_NOOP("Validation", "expected a number, got %1 %2"),
    "expected-numbers": QT_TRANSLATE_NOOP("Validation", "expected a list of numbers, got %1"),
    "expected-bool": QT_TRANSLATE_NOOP("Validation", "expected true or false, got %1"),
    "expected-name-pair": QT_TRANSLATE_NOOP("Validation", 'expected a pair of names ["a", "b"], got %1'),
    "expected-whole-number": QT_TRANSLATE_NOOP("Validation", "expected a whole number, got %1"),
    "lone-surrogate": QT_TRANSLATE_NOOP("Validation", "not valid Unicode: a lone surrogate %1 at character %2"),
    "too-many-digits": QT_TRANSLATE_NOOP("Validation", "the number has %1 digits: too large for a float"),
    "joint-needs-dh-or-origin": QT_TRANSLATE_NOOP("Validation", "a joint needs 'dh', or 'origin' and 'axis'"),
    "coulomb-list": QT_TRANSLATE_NOOP(
        "Validation", "expected a number c or a pair [c_pos, c_neg] (the magnitudes while q̇ > 0 and "
                      "while q̇ < 0), got a list of %1"),
    "wrong-format": QT_TRANSLATE_NOOP("Validation", "expected %1, got %2"),
    "unsupported-version": QT_TRANSLATE_NOOP("Validation", "version %1 is not supported (this program reads %2)"),
    "not-json": QT_TRANSLATE_NOOP("Validation", "not valid JSON: %1"),
    "nested-too-deeply": QT_TRANSLATE_NOOP("Validation", "not a scene: lists or objects nested too deeply"),
    "not-utf8": QT_TRANSLATE_NOOP("Validation", "not a UTF-8 text file"),
    "not-a-regular-file": QT_TRANSLATE_NOOP(
        "Validation", "not a regular file (a folder, device or pipe cannot be read)"),
    "file-too-large": QT_TRANSLATE_NOOP("Validation", "the file has %1 bytes, more than the limit of %2"),
    "file-grew": QT_TRANSLATE_NOOP("Validation", "the file grew past the limit of %1 bytes while being read"),
    "cannot-read": QT_TRANSLATE_NOOP("Validation", "cannot read the file: %1"),
    # a number or a vector typed into a field (model.expressions): CodedValueError
    "entry-empty": QT_TRANSLATE_NOOP("Validation", "entry %1 of %2 is empty"),
    "entry-not-a-number": QT_TRANSLATE_NOOP("Validation", "entry %1: expected a number, got %2"),
    # importing and exporting URDF (io.urdf_import, io.urdf_merge, io.urdf_inertial, io.urdf_export): warnings
    "urdf-no-geometry": QT_TRANSLATE_NOOP("Validation", "has no <geometry>: left out (line %1)"),
    "urdf-not-positive": QT_TRANSLATE_NOOP("Validation", "%1 must be positive, got %2: the shape is left out (line %3)"),
    "urdf-zero-scale": QT_TRANSLATE_NOOP("Validation", "scale %1 has a zero: the shape is left out (line %2)"),
    "urdf-mesh-missing-package": QT_TRANSLATE_NOOP(
        "Validation", "mesh %1 not found (looked for %2): the shape is left out; pass the folder that holds the "
                      "package '%3' (or the package folder itself) in package_dirs (--package-dir) (line %4)"),
    "urdf-mesh-missing-scheme": QT_TRANSLATE_NOOP(
        "Validation", "mesh %1 not found (looked for %2): the shape is left out; only package://, file:// and "
                      "plain paths are supported (line %3)"),
    "urdf-mesh-missing": QT_TRANSLATE_NOOP(
        "Validation", "mesh %1 not found (looked for %2): the shape is left out (line %3)"),
    "urdf-mesh-unresolved-package": QT_TRANSLATE_NOOP(
        "Validation", "mesh %1 not found: the shape is left out; pass the folder that holds the package '%2' "
                      "(or the package folder itself) in package_dirs (--package-dir) (line %3)"),
    "urdf-mesh-unresolved-scheme": QT_TRANSLATE_NOOP(
        "Validation", "mesh %1 not found: the shape is left out; only package://, file:// and plain paths are "
                      "supported (line %2)"),
    "urdf-mesh-unresolved": QT_TRANSLATE_NOOP("Validation", "mesh %1 not found: the shape is left out (line %2)"),
    "urdf-unsupported-geometry": QT_TRANSLATE_NOOP(
        "Validation", "geometry <%1> is not supported: the shape is left out (line %2)"),
    "urdf-colour-clipped": QT_TRANSLATE_NOOP("Validation", "colour %1 outside 0..1: clipped (line %2)"),
    "urdf-no-bound": QT_TRANSLATE_NOOP("Validation", "no %1 bound: taken as no limit (URDF readers take 0) (line %2)"),
    "urdf-no-bounds": QT_TRANSLATE_NOOP(
        "Validation", "no lower or upper bound: taken as no limit (URDF readers take 0) (line %1)"),
    "urdf-negative-limit": QT_TRANSLATE_NOOP("Validation", "negative (%1): taken as no limit (line %2)"),
    "urdf-no-limit": QT_TRANSLATE_NOOP("Validation", "a %1 joint without <limit>: taken as unlimited (line %2)"),
    "urdf-transmissions": QT_TRANSLATE_NOOP(
        "Validation", "%1 <transmission> element(s) ignored (%2): gear ratios and actuators are not read from "
                      "URDF; set them in the links' drive data"),
    "urdf-ignored-in-links": QT_TRANSLATE_NOOP(
        "Validation", "%1 %2 element(s) in links ignored (not used by this program)"),
    "urdf-ignored-in-joints": QT_TRANSLATE_NOOP(
        "Validation", "%1 %2 element(s) in joints ignored (not used by this program)"),
    "urdf-ignored-at-top": QT_TRANSLATE_NOOP(
        "Validation", "%1 %2 element(s) at the top level ignored (not used by this program)"),
    "urdf-indefinite-into-link": QT_TRANSLATE_NOOP(
        "Validation", "not positive semi-definite (eigenvalues %1); merged into link '%2', whose inertia is, "
                      "so it is kept"),
    "urdf-indefinite-into-base": QT_TRANSLATE_NOOP(
        "Validation", "not positive semi-definite (eigenvalues %1); merged into the base, whose inertia is, "
                      "so it is kept"),
    "urdf-massless": QT_TRANSLATE_NOOP(
        "Validation", "has no <inertial>: taken as massless (mass 0), merged into link '%1'"),
    "urdf-mimic-into-link": QT_TRANSLATE_NOOP(
        "Validation", "this %1 joint mimics joint '%2' (the mimic relation is not modelled): locked at 0 and "
                      "merged into link '%3'"),
    "urdf-mimic-into-base": QT_TRANSLATE_NOOP(
        "Validation", "this %1 joint mimics joint '%2' (the mimic relation is not modelled): locked at 0 and "
                      "merged into the base (root link '%3')"),
    "urdf-off-chain-into-link": QT_TRANSLATE_NOOP(
        "Validation", "this %1 joint is off the chain %2 -> %3: locked at 0 and merged into link '%4'"),
    "urdf-off-chain-into-base": QT_TRANSLATE_NOOP(
        "Validation", "this %1 joint is off the chain %2 -> %3: locked at 0 and merged into the base "
                      "(root link '%4')"),
    "urdf-locked-outside-limits": QT_TRANSLATE_NOOP("Validation", "locked at 0, outside its limits [%1, %2]"),
    "urdf-export-coulomb-mean": QT_TRANSLATE_NOOP(
        "Validation", "asymmetric Coulomb friction [%1, %2] written as its mean %3 (URDF has one friction value)"),
    "urdf-export-gear-ratio": QT_TRANSLATE_NOOP(
        "Validation", "gear_ratio not exported (URDF has no element for them)"),
    "urdf-export-rotor-inertia": QT_TRANSLATE_NOOP(
        "Validation", "rotor_inertia not exported (URDF has no element for them)"),
    "urdf-export-drive": QT_TRANSLATE_NOOP(
        "Validation", "gear_ratio and rotor_inertia not exported (URDF has no element for them)"),
    "urdf-export-one-sided": QT_TRANSLATE_NOOP(
        "Validation", "one-sided limits: the missing bound is written as +-%1 (read back as none)"),
    "urdf-export-environment": QT_TRANSLATE_NOOP(
        "Validation", "%1 environment object(s) not exported (a URDF holds the robot only): %2"),
}
# the notes a run leaves on its result table (``ResultTable.warnings``, as :class:`Note`)
RUN = {
    "run-no-geometry": QT_TRANSLATE_NOOP(
        "Validation", "the scene has no environment objects and no link shapes: contacts were not checked"),
    "run-contact": QT_TRANSLATE_NOOP("Validation", "contact %1 – %2 first at t = %3 s"),
    "run-leaves-limits": QT_TRANSLATE_NOOP("Validation", "the motion leaves the limits of joint %1 (%2) at t = %3 s"),
    "run-velocity-limit": QT_TRANSLATE_NOOP("Validation", "joint %1 exceeds its drive's velocity limit at t = %2 s"),
    "run-stopped-on-contact": QT_TRANSLATE_NOOP("Validation", "the simulation stopped on contact at t = %1 s"),
    "run-default-capsules": QT_TRANSLATE_NOOP(
        "Validation", "links without shapes were given default capsules along their segments: %1"),
    "run-links-without-geometry": QT_TRANSLATE_NOOP("Validation", "links with no geometry at all (not checked): %1"),
}
TEMPLATES = {**MESSAGES, **READING, **RUN}  # every code

# the kinds of JSON value some messages name (the argument KIND_ARGS gives), translated with them
KINDS = {
    "null": QT_TRANSLATE_NOOP("Validation", "null"),
    "an object": QT_TRANSLATE_NOOP("Validation", "an object"),
    "a list": QT_TRANSLATE_NOOP("Validation", "a list"),
    "a string": QT_TRANSLATE_NOOP("Validation", "a string"),
    "true/false": QT_TRANSLATE_NOOP("Validation", "true/false"),
}
KIND_ARGS = {"expected-object": 0, "expected-json-object": 0, "expected-list": 0, "expected-rows": 0,
             "expected-string": 0, "expected-number-kind": 0, "expected-number-value": 0, "expected-numbers": 0,
             "expected-bool": 0}

_PLACEHOLDER = re.compile(r"%([1-9])")


def fill(template: str, args) -> str:
    """``template`` with ``%1`` … ``%9`` replaced by ``args`` in one pass (an argument that holds
    "%2" stays as it is)."""
    return _PLACEHOLDER.sub(lambda m: str(args[int(m.group(1)) - 1]), template)


def message(code: str, args) -> str:
    """The English problem text of ``code`` with ``args``."""
    return fill(TEMPLATES[code], args)


class CodedValueError(ValueError):
    """A ValueError whose English text is ``message(code, params)`` (a code of :data:`READING`): ``code`` and ``params`` let
    the GUI say it in its own language (a number typed into a field that is not one)."""

    def __init__(self, code: str, *params):
        self.code = code
        self.params = tuple(str(p) for p in params)
        super().__init__(message(code, self.params))


class Note(str):
    """A note in English (a ``str``: printed, joined and compared as its text) with the ``code``
    (of :data:`RUN`) and ``params`` that let the GUI say it in its own language."""

    code: str
    params: tuple

    def __new__(cls, code: str, *params):
        params = tuple(str(p) for p in params)
        note = super().__new__(cls, message(code, params))
        note.code, note.params = code, params
        return note

    def __reduce__(self):  # pickled (to a worker process and back) with its code
        return (Note, (self.code, *self.params))

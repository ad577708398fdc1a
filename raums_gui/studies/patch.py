"""A variant's values set directly on the parsed scene, instead of parsing the variant's document.

Parsing a scene file reads each JSON number into exactly one field of the scene's dataclasses
(``float(v)``; the document's keys are the field names, but for ``simulation.initial.q`` / ``qd``,
kept as ``initial_q`` / ``initial_qd``, and a motion point, kept as the pair ``(t, q)``), and no
rule of the parser looks at the number itself — with one exception: a link with a mass other than
0 must give ``com`` and ``inertia``. So where the scene document already holds a number at each
varied path (and a varied mass belongs to a link that gives both), the parsed variant equals the
parsed scene with those fields set: :func:`patched` builds that (copying only the objects along
the paths), and :func:`can_patch` says where it applies; elsewhere the study parses the variant's
document as before.
"""
from __future__ import annotations

import copy
import dataclasses

from .spec import _locate

_RENAMED = {"q": "initial_q", "qd": "initial_qd"}  # simulation.initial.<key> -> Simulation field
_POINT = {"t": 0, "q": 1}  # motion.points[k].<key> -> index in the (t, q) pair
# varied paths that leave the collision geometry as it is: the world built for the scene serves
_GEOMETRY_FREE = ("gravity", "loads", "motion", "simulation")
_LINK_GEOMETRY_FREE = ("mass", "com", "inertia", "drive")


def _fields(tokens: tuple) -> tuple:
    """The scene path of a document path: ``("simulation", "initial", "q", 2)`` → ``("simulation",
    "initial_q", 2)``, ``("motion", "points", 1, "t")`` → ``("motion", "points", 1, 0)``."""
    out = []
    k = 0
    while k < len(tokens):
        tok = tokens[k]
        if tokens[:k] == ("simulation",) and tok == "initial" and k + 1 < len(tokens) and tokens[k + 1] in _RENAMED:
            out.append(_RENAMED[tokens[k + 1]])
            k += 2
            continue
        if k == 3 and tokens[:2] == ("motion", "points") and tok in _POINT:
            out.append(_POINT[tok])
        else:
            out.append(tok)
        k += 1
    return tuple(out)


def _leaf(node, path: tuple):
    """The value at ``path`` in the scene objects, or None when the path leaves them."""
    for tok in path:
        if isinstance(tok, int):
            if not isinstance(node, (list, tuple)) or tok >= len(node):
                return None
            node = node[tok]
        elif dataclasses.is_dataclass(node) and tok in {f.name for f in dataclasses.fields(node)}:
            node = getattr(node, tok)
        else:
            return None
    return node


def can_patch(document: dict, scene, entries) -> bool:
    """Whether every entry's path holds a number both in ``document`` and in its parsed
    ``scene``, with no parser rule on it (see the module docstring)."""
    for e in entries:
        found = _locate(document, e.tokens)
        if found is None or found[0] != "number" or not isinstance(found[1], (int, float)) or isinstance(found[1], bool):
            return False
        value = _leaf(scene, _fields(e.tokens))
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return False
        if e.tokens[:2] == ("manipulator", "links") and e.tokens[3:] == ("mass",):
            link = document["manipulator"]["links"][e.tokens[2]]
            if "com" not in link or "inertia" not in link:
                return False
    return True


def keeps_geometry(entries) -> bool:
    """Whether no entry can change the collision geometry (shapes, joint frames, environment)."""
    for e in entries:
        t = e.tokens
        link_free = len(t) > 3 and t[:2] == ("manipulator", "links") and t[3] in _LINK_GEOMETRY_FREE
        limits = len(t) > 4 and t[:2] == ("manipulator", "links") and t[3:5] == ("joint", "limits")
        if not (t[0] in _GEOMETRY_FREE or link_free or limits):
            return False
    return True


def _set(node, path: tuple, value):
    """A copy of ``node`` with the value at ``path`` replaced (only the objects along it copied)."""
    if not path:
        return value
    tok, rest = path[0], path[1:]
    if isinstance(node, tuple):
        return node[:tok] + (_set(node[tok], rest, value),) + node[tok + 1:]
    if isinstance(node, list):
        out = list(node)
        out[tok] = _set(node[tok], rest, value)
        return out
    out = copy.copy(node)
    setattr(out, tok, _set(getattr(node, tok), rest, value))
    return out


def patched(scene, entries, values):
    """``scene`` with each entry's path set to its value (float), ``scene`` left unchanged; the
    parts not on a path are shared with it."""
    for e, value in zip(entries, values):
        scene = _set(scene, _fields(e.tokens), float(value))
    return scene


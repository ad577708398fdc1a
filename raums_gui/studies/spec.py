"""Study specs (``"format": "raums-study"``, version 1) and the variants they expand to.

A spec varies numbers of a scene file named by paths such as ``manipulator.links[2].mass`` or
``motion.goal[1]`` (indices from 0, the way scene errors name places). ``grid`` mode is the
Cartesian product of the entries in the order listed, the last entry varying fastest
(``values``, or ``range`` = numpy.linspace(start, stop, count)); ``random`` mode draws every
entry independently for each of ``samples`` variants, in order, from
``numpy.random.default_rng(seed)`` (``uniform`` [low, high], ``normal`` [mean, std], or one of
``values`` drawn uniformly).

A variant is the scene document with those paths set; :func:`variant_document` copies only the
containers along the paths, so a variant costs little more than parsing the scene.
"""
from __future__ import annotations

import itertools
import json
import math
import re
from dataclasses import dataclass

import numpy as np

FORMAT = "raums-study"
PROBLEMS = ("inverse-dynamics", "forward-dynamics")
METHODS = ("newton-euler", "lagrange-euler")
SPEC_KEYS = ("format", "version", "problem", "method", "mode", "samples", "seed", "vary")
KINDS = {"grid": ("values", "range"), "random": ("values", "uniform", "normal")}

_NAME = r"[A-Za-z_][A-Za-z0-9_-]*"
_PATH = re.compile(rf"{_NAME}(\[\d+\])*(\.{_NAME}(\[\d+\])*)*")
_TOKEN = re.compile(rf"({_NAME})|\[(\d+)\]")


class SpecError(ValueError):
    """A bad study spec or catalog: one line naming the file, the place in it and the problem."""

    def __init__(self, file, place: str, problem: str):
        self.file, self.place, self.problem = file, place, problem
        super().__init__(": ".join(str(p) for p in (file, place, problem) if p))


@dataclass(frozen=True)
class Entry:
    """One varied path: ``kind`` is values/range/uniform/normal, ``args`` its numbers."""

    path: str
    tokens: tuple
    kind: str
    args: tuple


@dataclass(frozen=True)
class StudySpec:
    problem: str
    method: str
    mode: str
    samples: int
    seed: int
    entries: tuple
    document: dict  # the spec as read (goes to study.json)

    @property
    def paths(self) -> list[str]:
        return [e.path for e in self.entries]

    @property
    def total(self) -> int:
        if self.mode == "random":
            return self.samples
        return math.prod(len(_grid_values(e)) for e in self.entries)

    def variants(self) -> list[tuple]:
        """The varied values of every variant, in variant order (floats, one per entry)."""
        if self.mode == "grid":
            return [tuple(v) for v in itertools.product(*(_grid_values(e) for e in self.entries))]
        rng = np.random.default_rng(self.seed)
        out = []
        for _ in range(self.samples):
            out.append(tuple(_draw(rng, e) for e in self.entries))
        return out


def _grid_values(e: Entry) -> list[float]:
    if e.kind == "values":
        return list(e.args)
    start, stop, count = e.args
    return [float(x) for x in np.linspace(start, stop, int(count))]


def _draw(rng, e: Entry) -> float:
    if e.kind == "uniform":
        return float(rng.uniform(e.args[0], e.args[1]))
    if e.kind == "normal":
        return float(rng.normal(e.args[0], e.args[1]))
    return float(e.args[int(rng.integers(len(e.args)))])


def parse_path(path) -> tuple:
    """``"a.b[2].c"`` → ``("a", "b", 2, "c")``; None when the text is not such a path."""
    if not isinstance(path, str) or not _PATH.fullmatch(path):
        return None
    return tuple(m.group(1) or int(m.group(2)) for m in _TOKEN.finditer(path))


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _numbers(file, place, v, length=None) -> tuple:
    if not isinstance(v, list) or not v or not all(_is_number(x) for x in v):
        raise SpecError(file, place, f"expected a non-empty list of finite numbers, got {json.dumps(v)}")
    if length is not None and len(v) != length:
        raise SpecError(file, place, f"expected {length} numbers, got {len(v)}")
    return tuple(float(x) for x in v)


def _entry(file, k: int, obj, mode: str) -> Entry:
    place = f"vary[{k}]"
    if not isinstance(obj, dict):
        raise SpecError(file, place, "expected an object with 'path' and one of values/range/uniform/normal")
    tokens = parse_path(obj.get("path"))
    if tokens is None:
        raise SpecError(file, place, f"'path' must name a place in the scene such as manipulator.links[2].mass, "
                                     f"got {json.dumps(obj.get('path'))}")
    path = obj["path"]
    where = f"{place} ({path})"
    kinds = [key for key in ("values", "range", "uniform", "normal") if key in obj]
    unknown = [key for key in obj if key not in ("path", "values", "range", "uniform", "normal")]
    if unknown:
        raise SpecError(file, where, f"unknown key {unknown[0]!r}")
    if len(kinds) != 1:
        raise SpecError(file, where, "give exactly one of values, range, uniform, normal")
    kind = kinds[0]
    if kind not in KINDS[mode]:
        raise SpecError(file, where, f"{kind!r} is not allowed in {mode} mode (use {' or '.join(KINDS[mode])})")
    if kind == "values":
        return Entry(path, tokens, kind, _numbers(file, f"{where}.values", obj[kind]))
    if kind == "range":
        start, stop, count = _numbers(file, f"{where}.range", obj[kind], 3)
        if not count.is_integer() or count < 1:
            raise SpecError(file, f"{where}.range", f"count must be a whole number of at least 1, got {obj[kind][2]}")
        return Entry(path, tokens, kind, (start, stop, int(count)))
    a, b = _numbers(file, f"{where}.{kind}", obj[kind], 2)
    if kind == "uniform" and not a <= b:
        raise SpecError(file, f"{where}.uniform", f"needs low <= high, got [{a}, {b}]")
    if kind == "normal" and b < 0:
        raise SpecError(file, f"{where}.normal", f"the standard deviation must be >= 0, got {b}")
    return Entry(path, tokens, kind, (a, b))


def _whole(file, doc, key, default, least) -> int:
    v = doc.get(key, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not float(v).is_integer() or v < least:
        raise SpecError(file, key, f"expected a whole number of at least {least}, got {json.dumps(v)}")
    return int(v)


def parse_spec(doc, file=None) -> StudySpec:
    """A :class:`StudySpec` from a parsed spec document; :class:`SpecError` names what is wrong.
    Paths are checked against a scene by :func:`check_paths`."""
    if not isinstance(doc, dict):
        raise SpecError(file, "(top level)", "expected a JSON object")
    unknown = [k for k in doc if k not in SPEC_KEYS and not str(k).startswith("x-")]
    if unknown:
        raise SpecError(file, unknown[0], f"unknown key (allowed: {', '.join(SPEC_KEYS)})")
    if doc.get("format") != FORMAT:
        raise SpecError(file, "format", f"expected {FORMAT!r}, got {json.dumps(doc.get('format'))}")
    if doc.get("version") != 1 or isinstance(doc.get("version"), bool):
        raise SpecError(file, "version", f"version {json.dumps(doc.get('version'))} is not supported (this program reads 1)")
    problem = doc.get("problem")
    if problem not in PROBLEMS:
        raise SpecError(file, "problem", f"unknown problem {json.dumps(problem)} (use {' or '.join(PROBLEMS)})")
    method = doc.get("method", "newton-euler")
    if method not in METHODS:
        raise SpecError(file, "method", f"unknown method {json.dumps(method)} (use {' or '.join(METHODS)})")
    mode = doc.get("mode")
    if mode not in KINDS:
        raise SpecError(file, "mode", f"unknown mode {json.dumps(mode)} (use grid or random)")
    samples = _whole(file, doc, "samples", None, 1) if mode == "random" else 0
    if mode == "grid" and "samples" in doc:
        raise SpecError(file, "samples", "only random mode takes 'samples'")
    seed = _whole(file, doc, "seed", 0, 0)
    vary = doc.get("vary")
    if not isinstance(vary, list) or not vary:
        raise SpecError(file, "vary", "expected a non-empty list of varied paths")
    entries = tuple(_entry(file, k, e, mode) for k, e in enumerate(vary))
    seen = {}
    for k, e in enumerate(entries):
        if e.path in seen:
            raise SpecError(file, f"vary[{k}] ({e.path})", f"the same path as vary[{seen[e.path]}]")
        seen[e.path] = k
    return StudySpec(problem, method, mode, samples, seed, entries, doc)


def read_json(path, error):
    """The parsed JSON document of ``path``; ``error(place, problem)`` builds the exception raised
    when it cannot be read or parsed."""
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise error("", f"cannot read the file: {e.strerror or e}") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise error("", f"not valid JSON: {e}") from None


def load_spec(path) -> StudySpec:
    """Read and parse a spec file (errors name the file)."""
    return parse_spec(read_json(path, lambda place, problem: SpecError(path, place, problem)), path)


# --------------------------------------------------------------------------- paths in a scene document


def _locate(doc, tokens):
    """("number", value) when ``tokens`` names a value of ``doc``; ("missing", None) when the path
    stays in the document up to keys that are absent (an optional key there, maybe); None when
    it leaves the document (an index out of range, a key into a list or a number)."""
    node = doc
    for k, tok in enumerate(tokens):
        if isinstance(tok, int):
            if not isinstance(node, list) or tok >= len(node):
                return None
            node = node[tok]
        elif not isinstance(node, dict):
            return None
        elif tok in node:
            node = node[tok]
        else:
            return ("missing", None) if all(isinstance(t, str) for t in tokens[k:]) else None
    return ("number", node)


def variant_document(doc: dict, entries, values) -> dict:
    """``doc`` with each entry's path set to its value; the containers along the paths are copied,
    ``doc`` itself is left unchanged."""
    out = dict(doc)
    copied = {id(out)}
    for e, value in zip(entries, values):
        node = out
        for k, tok in enumerate(e.tokens[:-1]):
            child = node[tok] if isinstance(tok, int) or tok in node else {}
            if id(child) not in copied:
                child = list(child) if isinstance(child, list) else dict(child)
                copied.add(id(child))
                node[tok] = child
            node = child
        node[e.tokens[-1]] = float(value)
    return out


def check_paths(spec: StudySpec, doc: dict, file=None, scene_file=None) -> None:
    """Raise :class:`SpecError` for an entry whose path is not a number of the scene document
    ``doc`` (of the scene file ``scene_file``), nor an optional number of the scene format (one
    that the scene parser neither calls unknown nor expects to be something else once it is set)."""
    from ..io import scene_from_dict
    from ..model.validation import SceneError

    for k, e in enumerate(spec.entries):
        where = f"vary[{k}] ({e.path})"
        found = _locate(doc, e.tokens)
        if found is None:
            raise SpecError(file, where, "not in the scene")
        state, value = found
        if state == "number":
            if not _is_number(value):
                raise SpecError(file, where, f"the scene holds no number there but {json.dumps(value)[:40]}")
            continue
        try:
            scene_from_dict(variant_document(doc, [e], [0.0]), scene_file)
        except SceneError as err:
            if err.problem.startswith("unknown key") or (err.place == e.path and err.problem.startswith("expected")):
                raise SpecError(file, where, f"not in the scene ({err.place}: {err.problem})") from None

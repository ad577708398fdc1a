"""Scene files: JSON, ``"format": "raums-scene"``, one loader per version; atomic saves.

Unknown keys are rejected with a message naming them (a typo such as ``"Ixx"`` would otherwise
silently give a zero inertia); so are missing physical keys (the four DH parameters, ``mass``,
``com`` and ``inertia`` with its principal moments unless the mass is 0) and a key given twice.
Keys whose name starts with ``"x-"`` are extension keys: accepted anywhere and ignored, so other
tools can annotate scenes.
"""
from __future__ import annotations

import dataclasses
import json
import math
import os
from typing import Any, Callable

from ..model.components import (
    DH,
    Drive,
    EnvironmentObject,
    Inertia,
    Joint,
    Limits,
    Link,
    Load,
    Manipulator,
    Motion,
    Pose,
    Scene,
    Shape,
    Simulation,
    TorqueInput,
)
from ..model.validation import SceneError, raise_on_errors, validate_scene
from .atomic import atomic_write_text
from .reading import read_input

FORMAT = "raums-scene"
CURRENT_VERSION = 1


# --------------------------------------------------------------------------- reading


class _Reader:
    """Typed access to one JSON object with located errors."""

    def __init__(self, obj: Any, place: str, allowed: tuple):
        if not isinstance(obj, dict):
            raise SceneError.coded(place or "(top level)", "expected-object", _kind(obj))
        self.obj = obj
        self.place = place
        duplicate = getattr(obj, "duplicate", None)
        if duplicate is not None:
            raise SceneError.coded(self._at(duplicate), "duplicate-key", repr(duplicate))
        unknown = [k for k in obj if k not in allowed and not str(k).startswith("x-")]
        if unknown:
            raise SceneError.coded(self._at(unknown[0]), "unknown-key", repr(unknown[0]), ", ".join(allowed))

    def _at(self, key) -> str:
        return f"{self.place}.{key}" if self.place else str(key)

    def has(self, key) -> bool:
        return key in self.obj

    def raw(self, key, default=None):
        return self.obj.get(key, default)

    def number(self, key, default=None, required=False):
        if key not in self.obj:
            if required:
                raise SceneError.coded(self._at(key), "missing-number")
            return default
        return _number(self.obj[key], self._at(key))

    def optional_number(self, key):
        v = self.obj.get(key)
        return None if v is None else _number(v, self._at(key))

    def string(self, key, default=None, required=False):
        if key not in self.obj:
            if required:
                raise SceneError.coded(self._at(key), "missing-string")
            return default
        return _text(self.obj[key], self._at(key))

    def vector(self, key, length=3, default=None, required=False):
        if key not in self.obj:
            if required:
                raise SceneError.coded(self._at(key), "missing-vector", length)
            return default
        return _vector(self.obj[key], self._at(key), length)

    def numbers(self, key, required=False):
        """A list of numbers of any length (joint vectors: their length is validated later)."""
        if key not in self.obj:
            if required:
                raise SceneError.coded(self._at(key), "missing-numbers")
            return None
        return _vector(self.obj[key], self._at(key), None)

    def rows(self, key, required=False):
        if key not in self.obj:
            if required:
                raise SceneError.coded(self._at(key), "missing-rows")
            return None
        v = self.obj[key]
        if not isinstance(v, list):
            raise SceneError.coded(self._at(key), "expected-rows", _kind(v))
        return [_vector(r, f"{self._at(key)}[{k}]", None) for k, r in enumerate(v)]

    def child(self, key, allowed, required=False):
        if key not in self.obj:
            if required:
                raise SceneError.coded(self._at(key), "missing")
            return None
        return _Reader(self.obj[key], self._at(key), allowed)

    def list(self, key) -> list:
        v = self.obj.get(key, [])
        if not isinstance(v, list):
            raise SceneError.coded(self._at(key), "expected-list", _kind(v))
        return v


def _kind(v) -> str:
    if v is None:
        return "null"
    return {dict: "an object", list: "a list", str: "a string", bool: "true/false"}.get(type(v), type(v).__name__)


def _text(v, place) -> str:
    if not isinstance(v, str):
        raise SceneError.coded(place, "expected-string", _kind(v))
    try:
        v.encode("utf-8")
    except UnicodeEncodeError as e:
        raise SceneError.coded(place, "lone-surrogate", ascii(v[e.start]), e.start + 1) from None
    return v


def _number(v, place) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise (SceneError.coded(place, "expected-number-value", _kind(v), ascii(v)) if not isinstance(v, (dict, list))
               else SceneError.coded(place, "expected-number-kind", _kind(v)))
    try:
        v = float(v)
    except OverflowError:
        raise SceneError.coded(place, "too-many-digits", len(str(abs(v)))) from None
    if not math.isfinite(v):
        raise SceneError.coded(place, "not-finite", v)
    return v


def _vector(v, place, length):
    if not isinstance(v, list):
        raise SceneError.coded(place, "expected-numbers", _kind(v))
    if length is not None and len(v) != length:
        raise SceneError.coded(place, "wrong-length", length, len(v))
    return [_number(x, f"{place}[{k}]") for k, x in enumerate(v)]


def _pose(r: _Reader | None) -> Pose:
    if r is None:
        return Pose()
    return Pose(tuple(r.vector("xyz", default=[0.0, 0.0, 0.0])), tuple(r.vector("rpy", default=[0.0, 0.0, 0.0])))


POSE_KEYS = ("xyz", "rpy")
SHAPE_KEYS = ("type", "size", "radius", "length", "file", "scale", "origin", "color")


def _shape(obj, place) -> Shape:
    r = _Reader(obj, place, SHAPE_KEYS)
    return Shape(
        type=r.string("type", required=True),
        size=tuple(r.vector("size")) if r.has("size") else None,
        radius=r.optional_number("radius"),
        length=r.optional_number("length"),
        file=r.string("file"),
        scale=tuple(r.vector("scale", default=[1.0, 1.0, 1.0])),
        origin=_pose(r.child("origin", POSE_KEYS)),
        color=tuple(r.vector("color", length=4)) if r.has("color") else None,
    )


LINK_KEYS = ("name", "joint", "mass", "com", "inertia", "shapes", "visual_shapes", "drive")
JOINT_KEYS = ("type", "dh", "origin", "axis", "limits")
INERTIA_KEYS = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")
DRIVE_KEYS = ("gear_ratio", "rotor_inertia", "viscous_friction", "coulomb_friction", "torque_limit", "velocity_limit")


def _link(obj, place) -> Link:
    r = _Reader(obj, place, LINK_KEYS)
    jr = r.child("joint", JOINT_KEYS, required=True)
    dh_r = jr.child("dh", ("a", "alpha", "d", "theta"))
    dh = None if dh_r is None else DH(*(dh_r.number(k, required=True) for k in ("a", "alpha", "d", "theta")))
    lim_r = jr.child("limits", ("lower", "upper", "velocity", "effort"))
    limits = Limits() if lim_r is None else Limits(*(lim_r.optional_number(k) for k in ("lower", "upper", "velocity", "effort")))
    origin_r = jr.child("origin", POSE_KEYS)
    if dh is None and origin_r is None and not jr.has("axis"):
        raise SceneError.coded(f"{place}.joint", "joint-needs-dh-or-origin")
    joint = Joint(
        type=jr.string("type", required=True),
        dh=dh,
        origin=None if origin_r is None else _pose(origin_r),
        axis=tuple(jr.vector("axis")) if jr.has("axis") else None,
        limits=limits,
    )
    mass = r.number("mass", required=True)
    if mass != 0:  # only a massless link may leave its centre of mass and inertia out
        for key in ("com", "inertia"):
            if not r.has(key):
                raise SceneError.coded(r._at(key), "missing-inertia")
    ir = r.child("inertia", INERTIA_KEYS)
    # principal moments required; products of inertia default to 0 (principal axes)
    inertia = Inertia() if ir is None else Inertia(*(ir.number(k, 0.0, required=k in INERTIA_KEYS[:3]) for k in INERTIA_KEYS))
    dr = r.child("drive", DRIVE_KEYS)
    drive = Drive()
    if dr is not None:
        drive = Drive(
            gear_ratio=dr.number("gear_ratio", 1.0),
            rotor_inertia=dr.number("rotor_inertia", 0.0),
            viscous_friction=dr.number("viscous_friction", 0.0),
            coulomb_friction=_coulomb(dr),
            torque_limit=dr.optional_number("torque_limit"),
            velocity_limit=dr.optional_number("velocity_limit"),
        )
    return Link(
        name=r.string("name", required=True),
        joint=joint,
        mass=mass,
        com=tuple(r.vector("com", default=[0.0, 0.0, 0.0])),
        inertia=inertia,
        shapes=[_shape(s, f"{place}.shapes[{k}]") for k, s in enumerate(r.list("shapes"))],
        drive=drive,
        visual_shapes=[_shape(s, f"{place}.visual_shapes[{k}]") for k, s in enumerate(r.list("visual_shapes"))],
    )


def _coulomb(dr: _Reader):
    """``drive.coulomb_friction``: a number c (symmetric) or a pair [c_pos, c_neg] (the
    magnitudes while q̇ > 0 and while q̇ < 0), kept as the file gives it (a tuple for a pair);
    the signs are checked by the validation."""
    v = dr.raw("coulomb_friction", 0.0)
    if not isinstance(v, list):
        return dr.number("coulomb_friction", 0.0)
    if len(v) != 2:
        raise SceneError.coded(dr._at("coulomb_friction"), "coulomb-list", len(v))
    return tuple(dr.vector("coulomb_friction", 2))


def _motion(r: _Reader) -> Motion:
    points = None
    if r.has("points"):
        points = []
        for k, p in enumerate(r.list("points")):
            pr = _Reader(p, f"{r.place}.points[{k}]", ("t", "q"))
            points.append((pr.number("t", required=True), pr.numbers("q", required=True)))
    return Motion(
        type=r.string("type", required=True),
        duration=r.optional_number("duration"),
        dt=r.optional_number("dt"),
        start=r.numbers("start"),
        goal=r.numbers("goal"),
        points=points,
        t=r.numbers("t"),
        q=r.rows("q"),
    )


def _simulation(r: _Reader) -> Simulation:
    init = r.child("initial", ("q", "qd"))
    tr = r.child("torques", ("type", "tau", "t", "kp", "kd", "target", "gravity_compensation"))
    torques = TorqueInput()
    if tr is not None:
        kind = tr.string("type", required=True)
        tau = tr.rows("tau") if kind == "table" else tr.numbers("tau")
        gc = tr.raw("gravity_compensation", True)
        if not isinstance(gc, bool):
            raise SceneError.coded(f"{tr.place}.gravity_compensation", "expected-bool", _kind(gc))
        torques = TorqueInput(
            type=kind, tau=tau, t=tr.numbers("t"), kp=tr.numbers("kp"), kd=tr.numbers("kd"),
            target=tr.numbers("target"), gravity_compensation=gc,
        )
    return Simulation(
        duration=r.number("duration", required=True),
        dt=r.number("dt", required=True),
        integrator=r.string("integrator", "rk4"),
        initial_q=None if init is None else init.numbers("q"),
        initial_qd=None if init is None else init.numbers("qd"),
        torques=torques,
        on_contact=r.string("on_contact", "continue"),
    )


SCENE_KEYS = ("format", "version", "name", "gravity", "manipulator", "environment", "loads", "motion", "simulation",
              "problem", "method")
MANIPULATOR_KEYS = ("name", "base", "dh_convention", "links", "tool", "allowed_collisions")
LOAD_KEYS = ("name", "type", "link", "vector", "point", "frame", "start", "end")
MOTION_KEYS = ("type", "duration", "dt", "start", "goal", "points", "t", "q")
SIMULATION_KEYS = ("duration", "dt", "integrator", "initial", "torques", "on_contact")


def _name_pairs(items: list, place: str) -> list:
    pairs = []
    for k, item in enumerate(items):
        if not (isinstance(item, list) and len(item) == 2 and all(isinstance(x, str) for x in item)):
            raise SceneError.coded(f"{place}[{k}]", "expected-name-pair", ascii(item))
        pairs.append(tuple(_text(x, f"{place}[{k}][{side}]") for side, x in enumerate(item)))
    return pairs


def _scene_v1(doc: dict) -> Scene:
    r = _Reader(doc, "", SCENE_KEYS)
    mr = r.child("manipulator", MANIPULATOR_KEYS, required=True)
    links = [_link(l, f"manipulator.links[{k}]") for k, l in enumerate(mr.list("links"))]
    manipulator = Manipulator(
        name=mr.string("name", "manipulator"),
        base=_pose(mr.child("base", POSE_KEYS)),
        dh_convention=mr.string("dh_convention", "standard"),
        links=links,
        tool=_pose(mr.child("tool", POSE_KEYS)),
        allowed_collisions=_name_pairs(mr.list("allowed_collisions"), "manipulator.allowed_collisions"),
    )
    env = []
    for k, o in enumerate(r.list("environment")):
        orr = _Reader(o, f"environment[{k}]", ("name", "shape", "pose"))
        shape = orr.raw("shape")
        if shape is None:
            raise SceneError.coded(f"environment[{k}].shape", "missing")
        env.append(EnvironmentObject(
            name=orr.string("name", required=True),
            shape=_shape(shape, f"environment[{k}].shape"),
            pose=_pose(orr.child("pose", POSE_KEYS)),
        ))
    loads = []
    for k, o in enumerate(r.list("loads")):
        lr = _Reader(o, f"loads[{k}]", LOAD_KEYS)
        loads.append(Load(
            name=lr.string("name", f"load {k + 1}"),
            type=lr.string("type", required=True),
            link=lr.string("link", required=True),
            vector=tuple(lr.vector("vector", required=True)),
            point=tuple(lr.vector("point", default=[0.0, 0.0, 0.0])),
            frame=lr.string("frame", "world"),
            start=lr.optional_number("start"),
            end=lr.optional_number("end"),
        ))
    mo = r.child("motion", MOTION_KEYS)
    si = r.child("simulation", SIMULATION_KEYS)
    return Scene(
        name=r.string("name", manipulator.name),
        gravity=tuple(r.vector("gravity", default=[0.0, 0.0, -9.81])),
        manipulator=manipulator,
        environment=env,
        loads=loads,
        motion=None if mo is None else _motion(mo),
        simulation=None if si is None else _simulation(si),
        problem=r.string("problem", Scene.problem),
        method=r.string("method", Scene.method),
    )


LOADERS: dict[int, Callable[[dict], Scene]] = {1: _scene_v1}


def scene_from_dict(doc: Any, file: str | None = None, validate: bool = True) -> Scene:
    """Build and validate a scene from a parsed JSON document; errors name ``file``. With
    ``validate`` false the values are read but not validated (for a caller that validates next,
    as the problems' runners do)."""
    try:
        if not isinstance(doc, dict):
            raise SceneError.coded("(top level)", "expected-json-object", _kind(doc))
        fmt = doc.get("format")
        if fmt != FORMAT:
            raise SceneError.coded("format", "wrong-format", repr(FORMAT), repr(fmt))
        version = doc.get("version")
        if isinstance(version, bool) or not isinstance(version, int):
            raise SceneError.coded("version", "expected-whole-number", repr(version))
        if version not in LOADERS:
            raise SceneError.coded("version", "unsupported-version", version, ", ".join(map(str, LOADERS)))
        scene = LOADERS[version](doc)
        scene.source_path = file  # mesh files are found next to it
        if validate:
            raise_on_errors(validate_scene(scene))
    except SceneError as e:
        raise e.with_file(file) if file else e
    return scene


class _Object(dict):
    """A JSON object that remembers the first key it was given twice (``duplicate``)."""

    duplicate = None


def _object(pairs) -> _Object:
    obj = _Object()
    for key, value in pairs:
        if key in obj and obj.duplicate is None:
            obj.duplicate = key
        obj[key] = value
    return obj


def _integer(text: str):
    """A JSON integer; one too long for Python's int conversion becomes inf (refused as not finite)."""
    return int(text) if len(text) <= 1000 else math.copysign(math.inf, -1.0 if text.startswith("-") else 1.0)


def parse_json(text: str, file: str | None = None):
    """The JSON document in ``text``; a :class:`SceneError` naming ``file`` and the place for
    malformed or too deeply nested text. Objects remember a key given twice (refused when read)."""
    try:
        return json.loads(text, object_pairs_hook=_object, parse_int=_integer)
    except json.JSONDecodeError as e:
        raise SceneError.coded(f"line {e.lineno}, column {e.colno}", "not-json", e.msg, file=file) from None
    except RecursionError:
        raise SceneError.coded("", "nested-too-deeply", file=file) from None


def load_scene(path) -> Scene:
    """Read a scene file (a regular file, see :func:`~raums_gui.io.reading.read_input`).
    Raises :class:`SceneError` naming the file, the place and the problem."""
    path = os.fspath(path)
    try:
        text = read_input(path).decode("utf-8")
    except UnicodeDecodeError:
        raise SceneError.coded("", "not-utf8", file=path) from None
    return scene_from_dict(parse_json(text, path), path)


# --------------------------------------------------------------------------- writing


def _num(v: float):
    """Integers stay integers in the file; everything else full precision."""
    v = float(v)
    return int(v) if v.is_integer() and abs(v) < 1e15 else v


def _pose_dict(p: Pose) -> dict:
    d = {}
    if any(p.xyz):
        d["xyz"] = [_num(v) for v in p.xyz]
    if any(p.rpy):
        d["rpy"] = [_num(v) for v in p.rpy]
    return d


def _shape_dict(s: Shape) -> dict:
    d: dict = {"type": s.type}
    if s.size is not None:
        d["size"] = [_num(v) for v in s.size]
    if s.radius is not None:
        d["radius"] = _num(s.radius)
    if s.length is not None:
        d["length"] = _num(s.length)
    if s.file is not None:
        d["file"] = s.file
    if tuple(s.scale) != (1.0, 1.0, 1.0):
        d["scale"] = [_num(v) for v in s.scale]
    if not s.origin.is_identity():
        d["origin"] = _pose_dict(s.origin)
    if s.color is not None:
        d["color"] = [_num(v) for v in s.color]
    return d


def _link_dict(l: Link) -> dict:
    j = l.joint
    jd: dict = {"type": j.type}
    if j.dh is not None:
        jd["dh"] = {k: _num(getattr(j.dh, k)) for k in ("a", "alpha", "d", "theta")}
    if j.origin is not None:
        jd["origin"] = _pose_dict(j.origin)
    if j.axis is not None:
        jd["axis"] = [_num(v) for v in j.axis]
    lim = {k: _num(getattr(j.limits, k)) for k in ("lower", "upper", "velocity", "effort") if getattr(j.limits, k) is not None}
    if lim:
        jd["limits"] = lim
    d = {
        "name": l.name,
        "joint": jd,
        "mass": _num(l.mass),
        "com": [_num(v) for v in l.com],
        "inertia": {k: _num(getattr(l.inertia, k)) for k in INERTIA_KEYS},
    }
    if l.shapes:
        d["shapes"] = [_shape_dict(s) for s in l.shapes]
    if l.visual_shapes:
        d["visual_shapes"] = [_shape_dict(s) for s in l.visual_shapes]
    drive = _drive_dict(l.drive)
    if drive:
        d["drive"] = drive
    return d


def _drive_dict(dr: Drive) -> dict:
    """The drive's values that differ from the defaults; a Coulomb friction pair stays a pair
    (even of equal values), a number a number."""
    default = Drive()
    d = {}
    for k in DRIVE_KEYS:
        v = getattr(dr, k)
        if k == "coulomb_friction" and dr.coulomb_asymmetric:
            d[k] = [_num(x) for x in v]
        elif v != getattr(default, k):
            d[k] = None if v is None else _num(v)
    return d


def _motion_dict(m: Motion) -> dict:
    d: dict = {"type": m.type}
    for k in ("duration", "dt"):
        if getattr(m, k) is not None:
            d[k] = _num(getattr(m, k))
    for k in ("start", "goal", "t"):
        if getattr(m, k) is not None:
            d[k] = [_num(v) for v in getattr(m, k)]
    if m.points is not None:
        d["points"] = [{"t": _num(t), "q": [_num(v) for v in q]} for t, q in m.points]
    if m.q is not None:
        d["q"] = [[_num(v) for v in row] for row in m.q]
    return d


def _simulation_dict(s: Simulation) -> dict:
    d: dict = {"duration": _num(s.duration), "dt": _num(s.dt), "integrator": s.integrator}
    init = {}
    if s.initial_q is not None:
        init["q"] = [_num(v) for v in s.initial_q]
    if s.initial_qd is not None:
        init["qd"] = [_num(v) for v in s.initial_qd]
    if init:
        d["initial"] = init
    t = s.torques
    td: dict = {"type": t.type}
    if t.type == "constant" and t.tau is not None:
        td["tau"] = [_num(v) for v in t.tau]
    elif t.type == "table":
        td["t"] = [_num(v) for v in t.t or []]
        td["tau"] = [[_num(v) for v in row] for row in t.tau or []]
    elif t.type == "pd":
        for k in ("kp", "kd", "target"):
            if getattr(t, k) is not None:
                td[k] = [_num(v) for v in getattr(t, k)]
        td["gravity_compensation"] = bool(t.gravity_compensation)
    d["torques"] = td
    d["on_contact"] = s.on_contact
    return d


def scene_to_dict(scene: Scene) -> dict:
    """The version-1 JSON document of a scene."""
    m = scene.manipulator
    md: dict = {"name": m.name}
    if not m.base.is_identity():
        md["base"] = _pose_dict(m.base)
    md["dh_convention"] = m.dh_convention
    md["links"] = [_link_dict(l) for l in m.links]
    if not m.tool.is_identity():
        md["tool"] = _pose_dict(m.tool)
    if m.allowed_collisions:
        md["allowed_collisions"] = [list(p) for p in m.allowed_collisions]
    doc: dict = {
        "format": FORMAT,
        "version": CURRENT_VERSION,
        "name": scene.name,
        "gravity": [_num(v) for v in scene.gravity],
        "manipulator": md,
        "environment": [
            {"name": o.name, "shape": _shape_dict(o.shape), **({"pose": _pose_dict(o.pose)} if not o.pose.is_identity() else {})}
            for o in scene.environment
        ],
        "loads": [],
    }
    for l in scene.loads:
        ld = {"name": l.name, "type": l.type, "link": l.link, "vector": [_num(v) for v in l.vector]}
        if l.type == "force":
            ld["point"] = [_num(v) for v in l.point]
        ld["frame"] = l.frame
        for k in ("start", "end"):
            if getattr(l, k) is not None:
                ld[k] = _num(getattr(l, k))
        doc["loads"].append(ld)
    if scene.motion is not None:
        doc["motion"] = _motion_dict(scene.motion)
    if scene.simulation is not None:
        doc["simulation"] = _simulation_dict(scene.simulation)
    for key in ("problem", "method"):  # written when not the default
        if getattr(scene, key) != getattr(Scene, key):
            doc[key] = getattr(scene, key)
    return doc


def save_scene(scene: Scene, path) -> None:
    """Write ``scene`` to ``path`` atomically (a temporary file in the same folder, then a
    rename): a crash mid-save leaves the old file whole. Invalid scenes are refused."""
    # mesh paths are checked as they will be read: next to the file being written
    raise_on_errors(validate_scene(dataclasses.replace(scene, source_path=os.fspath(path))), os.fspath(path))
    text = json.dumps(scene_to_dict(scene), indent=2, ensure_ascii=False) + "\n"
    atomic_write_text(path, text)

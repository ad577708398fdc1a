"""Validation of scene components, with messages that name the place and the problem.

Places are written as in the scene file, e.g. ``manipulator.links[2].inertia.ixx``. The same
checks serve the file loader, the command line and the GUI's property editor.

Bounds keep every computation finite and every run bounded: sizes, positions and joint values
within ±:data:`MAX_LENGTH` (m or rad), every other number within ±:data:`MAX_VALUE` (SI units),
and at most :data:`MAX_SAMPLES` samples in a motion or a simulation.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from functools import partial
from typing import Optional

import numpy as np

from .components import (
    DH_CONVENTIONS,
    INTEGRATORS,
    JOINT_TYPES,
    LOAD_FRAMES,
    LOAD_TYPES,
    METHOD_NAMES,
    MOTION_TYPES,
    ON_CONTACT,
    PROBLEM_NAMES,
    SHAPE_TYPES,
    TORQUE_TYPES,
    Link,
    Scene,
    Shape,
)
from .validation_messages import message


MAX_LENGTH = 1e6  # m (and rad, for joint values and angles): beyond it FCL's narrow phase may not return
MAX_VALUE = 1e12  # any other number (kg, kg·m², N, N·m, s, m/s², gains): products stay far from overflow
MAX_SAMPLES = 5_000_000  # samples of one motion or simulation (a run at the limit of a 6-joint arm holds about 6.5 GB)


def sample_count(duration: float, dt: float) -> float:
    """Samples of a grid from 0 to ``duration`` (s) at step ``dt`` (s), both ends included (a
    float: it may be astronomically large)."""
    steps = duration / dt
    return steps + 1.0 if steps > 2.0**52 else math.floor(steps + 1e-9) + 1.0


class SceneError(ValueError):
    """A wrong value in a scene: ``file`` (may be None), ``place`` and ``problem`` (English); most
    also carry ``code`` and ``params`` (:data:`~raums_gui.model.validation_messages.TEMPLATES`),
    from which ``problem`` is made (:meth:`coded`), so that the GUI can say it in its language."""

    def __init__(self, place: str, problem: str, file: Optional[str] = None, code: str = "", params: tuple = ()):
        self.place = place
        self.problem = problem
        self.file = file
        self.code = code
        self.params = tuple(params)
        super().__init__(self.message())

    @classmethod
    def coded(cls, place: str, code: str, *params, file: Optional[str] = None) -> "SceneError":
        """The error of ``code`` with ``params`` (made strings) at ``place``."""
        params = tuple(str(p) for p in params)
        return cls(place, message(code, params), file, code, params)

    def message(self) -> str:
        where = ": ".join(p for p in (self.file, self.place) if p)
        return f"{where}: {self.problem}" if where else self.problem

    def with_file(self, file: str) -> "SceneError":
        return SceneError(self.place, self.problem, file, self.code, self.params)


@dataclass(frozen=True)
class Finding:
    """A validation finding: ``severity`` is "error" or "warning"; ``problem`` is English. The
    validator's own findings also carry ``code`` (a key of
    :data:`~raums_gui.model.validation_messages.MESSAGES`) and ``args`` (strings), from which
    ``problem`` is made, so that the GUI can show them in another language."""

    severity: str
    place: str
    problem: str
    code: str = ""
    args: tuple = ()

    def __str__(self) -> str:
        return f"{self.place}: {self.problem}"

    @classmethod
    def coded(cls, severity: str, place: str, code: str, *args) -> "Finding":
        """The finding of ``code`` (:data:`~raums_gui.model.validation_messages.TEMPLATES`) with
        ``args`` (made strings) at ``place``."""
        args = tuple(str(a) for a in args)
        return cls(severity, place, message(code, args), code, args)


class _Collector:
    def __init__(self):
        self.findings: list[Finding] = []

    def error(self, place, code, *args):
        """An error at ``place``: the message ``code`` (:mod:`.validation_messages`) with ``args`` (strings)."""
        self.findings.append(Finding("error", place, message(code, args), code, args))

    def warning(self, place, code, *args):
        self.findings.append(Finding("warning", place, message(code, args), code, args))

    def finite(self, place, value, *, positive=False, nonnegative=False, bound=MAX_VALUE) -> bool:
        """A finite number within ±``bound`` (and positive or non-negative when asked)."""
        if value is None or isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            self.error(place, "not-a-number", ascii(value))
            return False
        if not math.isfinite(value):
            self.error(place, "not-finite", str(value))
            return False
        if abs(value) > bound:
            code = "beyond-length-bound" if bound == MAX_LENGTH else "beyond-value-bound"
            self.error(place, code, f"{value:g}", f"{bound:g}")
            return False
        if positive and not value > 0:
            self.error(place, "not-positive", str(value))
            return False
        if nonnegative and value < 0:
            self.error(place, "negative", str(value))
            return False
        return True

    def vector(self, place, value, length=3, bound=MAX_VALUE) -> bool:
        if value is None or len(value) != length:
            self.error(place, "wrong-length", str(length), ascii(value))
            return False
        return all(self.finite(f"{place}[{k}]", v, bound=bound) for k, v in enumerate(value))

    def samples(self, place, duration, dt, factor=1) -> None:
        """Refuse a grid of ``factor`` × the samples from 0 to ``duration`` at ``dt`` beyond
        :data:`MAX_SAMPLES` (only when both are positive numbers; other checks name them)."""
        if _num(duration) and _num(dt) and duration > 0 and dt > 0:
            count = factor * sample_count(duration, dt)
            if count > MAX_SAMPLES:
                asked = f"{count:,.0f}" if count < 1e15 else f"{count:.4g}"
                self.error(place, "too-many-samples", f"{dt:g}", f"{duration:g}", asked, f"{MAX_SAMPLES:,}")

    def choice(self, place, value, allowed) -> bool:
        if value not in allowed:
            self.error(place, "not-a-choice", ", ".join(repr(a) for a in allowed), repr(value))
            return False
        return True


def check_shape(c: _Collector, place: str, shape: Shape, base_dir: Optional[str] = None) -> None:
    if not c.choice(f"{place}.type", shape.type, SHAPE_TYPES):
        return
    if shape.type == "box":
        if shape.size is None or len(shape.size) != 3:
            c.error(f"{place}.size", "box-size", repr(shape.size))
        else:
            for k, v in enumerate(shape.size):
                c.finite(f"{place}.size[{k}]", v, positive=True, bound=MAX_LENGTH)
    elif shape.type == "sphere":
        c.finite(f"{place}.radius", shape.radius, positive=True, bound=MAX_LENGTH)
    elif shape.type in ("cylinder", "capsule"):
        c.finite(f"{place}.radius", shape.radius, positive=True, bound=MAX_LENGTH)
        c.finite(f"{place}.length", shape.length, nonnegative=shape.type == "capsule", positive=shape.type == "cylinder",
                 bound=MAX_LENGTH)
    elif shape.type == "mesh":
        if not shape.file:
            c.error(f"{place}.file", "mesh-no-file")
        elif base_dir is not None:
            path = os.path.join(base_dir, shape.file)
            if not os.path.isfile(path):
                c.error(f"{place}.file", "mesh-not-found", os.path.normpath(path))
        if c.vector(f"{place}.scale", shape.scale, bound=MAX_LENGTH):
            for k, v in enumerate(shape.scale):
                if v == 0:
                    c.error(f"{place}.scale[{k}]", "zero")
    if shape.color is not None:
        if len(shape.color) != 4:
            c.error(f"{place}.color", "colour-length", repr(list(shape.color)))
        for k, v in enumerate(shape.color):
            if c.finite(f"{place}.color[{k}]", v, nonnegative=True) and v > 1.0:
                c.error(f"{place}.color[{k}]", "colour-range", str(v))
    _check_pose(c, f"{place}.origin", shape.origin)


def _check_pose(c: _Collector, place: str, pose) -> None:
    c.vector(f"{place}.xyz", pose.xyz, bound=MAX_LENGTH)
    c.vector(f"{place}.rpy", pose.rpy, bound=MAX_LENGTH)


def check_inertia(c: _Collector, place: str, link: Link) -> None:
    I = link.inertia
    names = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")
    if not all(c.finite(f"{place}.{k}", getattr(I, k)) for k in names):
        return
    for k in ("ixx", "iyy", "izz"):
        if getattr(I, k) < 0:
            c.error(f"{place}.{k}", "negative-moment", str(getattr(I, k)))
            return
    M = I.matrix()
    scale = max(1.0, float(np.abs(M).max()))
    eig = np.linalg.eigvalsh(M)
    if eig[0] < -1e-12 * scale:
        c.error(place, "inertia-not-psd", str(np.round(eig, 12).tolist()))
        return
    d = (I.ixx, I.iyy, I.izz)
    tol = 1e-9 * scale
    for k in range(3):
        if d[k] > d[(k + 1) % 3] + d[(k + 2) % 3] + tol:
            c.warning(place, "triangle-inequality", names[k], str(d[k]))
            break


def _check_name(c: _Collector, place: str, link: Link) -> None:
    if not isinstance(link.name, str) or not link.name:
        c.error(f"{place}.name", "link-no-name")


def _check_joint(c: _Collector, place: str, link: Link) -> None:
    j = link.joint
    c.choice(f"{place}.joint.type", j.type, JOINT_TYPES)
    if j.dh is not None:
        for k in ("a", "alpha", "d", "theta"):
            c.finite(f"{place}.joint.dh.{k}", getattr(j.dh, k), bound=MAX_LENGTH)
        if j.origin is not None or j.axis is not None:
            c.error(f"{place}.joint", "dh-and-origin")
    else:
        if j.origin is not None:
            _check_pose(c, f"{place}.joint.origin", j.origin)
        if j.axis is None:
            c.error(f"{place}.joint.axis", "no-axis")
        elif c.vector(f"{place}.joint.axis", j.axis) and np.linalg.norm(j.axis) < 1e-12:
            c.error(f"{place}.joint.axis", "zero-axis")
    lim = j.limits
    for k in ("lower", "upper", "velocity", "effort"):
        v = getattr(lim, k)
        if v is not None:
            c.finite(f"{place}.joint.limits.{k}", v, positive=k in ("velocity", "effort"),
                     bound=MAX_LENGTH if k in ("lower", "upper") else MAX_VALUE)
    if lim.lower is not None and lim.upper is not None and _num(lim.lower) and _num(lim.upper) and lim.lower > lim.upper:
        c.error(f"{place}.joint.limits", "limits-reversed", str(lim.lower), str(lim.upper))


def _check_drive(c: _Collector, place: str, link: Link) -> None:
    d = link.drive
    c.finite(f"{place}.drive.gear_ratio", d.gear_ratio)
    if _num(d.gear_ratio) and d.gear_ratio == 0:
        c.error(f"{place}.drive.gear_ratio", "zero")
    for k in ("rotor_inertia", "viscous_friction"):
        c.finite(f"{place}.drive.{k}", getattr(d, k), nonnegative=True)
    check_coulomb(c, f"{place}.drive.coulomb_friction", d.coulomb_friction)
    for k in ("torque_limit", "velocity_limit"):
        if getattr(d, k) is not None:
            c.finite(f"{place}.drive.{k}", getattr(d, k), positive=True)


def _link_checks(place: str, link: Link, base_dir: Optional[str], want=None):
    """check_link's checks in their order, each as (the place it reads, check(collector)); only
    those whose place ``want(place)`` accepts, when given."""
    checks = (
        (f"{place}.name", lambda: partial(_check_name, place=place, link=link)),
        (f"{place}.joint", lambda: partial(_check_joint, place=place, link=link)),
        (f"{place}.mass", lambda: lambda c: c.finite(f"{place}.mass", link.mass, nonnegative=True)),
        (f"{place}.com", lambda: lambda c: c.vector(f"{place}.com", link.com, bound=MAX_LENGTH)),
        (f"{place}.inertia", lambda: partial(check_inertia, place=f"{place}.inertia", link=link)),
    )
    for where, check in checks:
        if want is None or want(where):
            yield where, check()
    for key in ("shapes", "visual_shapes"):
        for k, s in enumerate(getattr(link, key)):
            where = f"{place}.{key}[{k}]"
            if want is None or want(where):
                yield where, partial(check_shape, place=where, shape=s, base_dir=base_dir)
    if want is None or want(f"{place}.drive"):
        yield f"{place}.drive", partial(_check_drive, place=place, link=link)


def check_link(c: _Collector, place: str, link: Link, base_dir: Optional[str] = None) -> None:
    for _, check in _link_checks(place, link, base_dir):
        check(c)


def check_coulomb(c: _Collector, place: str, value) -> None:
    """``Drive.coulomb_friction``: a number c >= 0 or a pair [c_pos, c_neg] of magnitudes >= 0."""
    if isinstance(value, (tuple, list)):
        if len(value) != 2:
            c.error(place, "coulomb-pair", str(len(value)))
            return
        for k, v in enumerate(value):
            c.finite(f"{place}[{k}]", v, nonnegative=True)
    else:
        c.finite(place, value, nonnegative=True)


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _check_q_vector(c: _Collector, place: str, value, n: int, bound=MAX_LENGTH) -> None:
    """``n`` joint values (rad or m; other per-joint numbers such as torques or gains pass
    ``bound``)."""
    if value is None:
        c.error(place, "missing-joint-values", str(n))
    else:
        c.vector(place, value, n, bound)


def check_motion(c: _Collector, place: str, motion, n: int) -> None:
    if not c.choice(f"{place}.type", motion.type, MOTION_TYPES):
        return
    if motion.type in ("quintic", "trapezoidal"):
        c.finite(f"{place}.duration", motion.duration, positive=True)
        c.finite(f"{place}.dt", motion.dt, positive=True)
        _check_q_vector(c, f"{place}.start", motion.start, n)
        _check_q_vector(c, f"{place}.goal", motion.goal, n)
        if _num(motion.duration) and _num(motion.dt) and motion.dt > motion.duration > 0:
            c.error(f"{place}.dt", "step-over-duration", str(motion.dt), str(motion.duration))
        c.samples(f"{place}.dt", motion.duration, motion.dt)
    elif motion.type == "via-points":
        c.finite(f"{place}.dt", motion.dt, positive=True)
        pts = motion.points or []
        if len(pts) < 2:
            c.error(f"{place}.points", "too-few-points", str(len(pts)))
        last = -math.inf
        for k, (t, q) in enumerate(pts):
            if c.finite(f"{place}.points[{k}].t", t):
                if t <= last:
                    c.error(f"{place}.points[{k}].t", "times-not-increasing", str(t), str(last))
                last = t
            _check_q_vector(c, f"{place}.points[{k}].q", q, n)
        if len(pts) >= 2 and _num(pts[0][0]) and _num(last):
            c.samples(f"{place}.dt", last - pts[0][0], motion.dt)
    elif motion.type == "table":
        _check_table(c, place, motion.t, motion.q, "q", n)


def _check_table(c: _Collector, place: str, t, rows, key: str, n: int, bound=MAX_LENGTH) -> None:
    if not t or len(t) < 2:
        c.error(f"{place}.t", "too-few-times", str(0 if not t else len(t)))
        return
    last = -math.inf
    for k, tk in enumerate(t):
        if c.finite(f"{place}.t[{k}]", tk):
            if tk <= last:
                c.error(f"{place}.t[{k}]", "times-not-increasing", str(tk), str(last))
                return
            last = tk
    if rows is None or len(rows) != len(t):
        c.error(f"{place}.{key}", "row-count", str(len(t)), str(0 if rows is None else len(rows)))
        return
    for k, row in enumerate(rows):
        _check_q_vector(c, f"{place}.{key}[{k}]", row, n, bound)


def check_simulation(c: _Collector, place: str, sim, n: int) -> None:
    c.finite(f"{place}.duration", sim.duration, positive=True)
    c.finite(f"{place}.dt", sim.dt, positive=True)
    c.choice(f"{place}.integrator", sim.integrator, INTEGRATORS)
    c.choice(f"{place}.on_contact", sim.on_contact, ON_CONTACT)
    # from-motion torques are sampled at half steps: twice the samples
    c.samples(f"{place}.dt", sim.duration, sim.dt, 2 if sim.torques.type == "from-motion" else 1)
    if sim.initial_q is not None:
        _check_q_vector(c, f"{place}.initial.q", sim.initial_q, n)
    if sim.initial_qd is not None:
        _check_q_vector(c, f"{place}.initial.qd", sim.initial_qd, n)
    tq = sim.torques
    tp = f"{place}.torques"
    if not c.choice(f"{tp}.type", tq.type, TORQUE_TYPES):
        return
    if tq.type == "constant":
        _check_q_vector(c, f"{tp}.tau", tq.tau, n, MAX_VALUE)
    elif tq.type == "table":
        _check_table(c, tp, tq.t, tq.tau, "tau", n, MAX_VALUE)
    elif tq.type == "pd":
        for k in ("kp", "kd", "target"):
            _check_q_vector(c, f"{tp}.{k}", getattr(tq, k), n, MAX_LENGTH if k == "target" else MAX_VALUE)
        for k in ("kp", "kd"):
            v = getattr(tq, k)
            if v is not None and len(v) == n and all(_num(x) for x in v) and any(x < 0 for x in v):
                c.error(f"{tp}.{k}", "negative-gains")


def _environment_checks(scene: Scene, seen: dict, base_dir: Optional[str], want):
    """The environment's checks and those of the allowed collisions; ``seen``: each link name's first index."""
    names = {}  # each object name's first index
    for k, obj in enumerate(scene.environment):
        names.setdefault(obj.name, k)

    def check(c, place, k, obj):
        if not obj.name:
            c.error(f"{place}.name", "object-no-name")
        elif names[obj.name] < k:
            c.error(f"{place}.name", "duplicate-object", repr(obj.name), str(names[obj.name]))
        elif obj.name in seen:
            c.error(f"{place}.name", "object-named-like-link", repr(obj.name), str(seen[obj.name]))
        check_shape(c, f"{place}.shape", obj.shape, base_dir)
        _check_pose(c, f"{place}.pose", obj.pose)

    for k, obj in enumerate(scene.environment):
        if want(f"environment[{k}]"):
            yield f"environment[{k}]", partial(check, place=f"environment[{k}]", k=k, obj=obj)

    def allowed(c):
        known = set(seen) | set(names)
        for k, pair in enumerate(scene.manipulator.allowed_collisions):
            for side, name in enumerate(pair):
                if name not in known:
                    c.error(f"manipulator.allowed_collisions[{k}][{side}]", "unknown-collision-name", repr(name))
            if all(name in names for name in pair):
                c.error(f"manipulator.allowed_collisions[{k}]", "object-pair")
    if want("manipulator.allowed_collisions"):
        yield "manipulator.allowed_collisions", allowed


def _check_load(c: _Collector, place: str, load, seen: dict) -> None:
    c.choice(f"{place}.type", load.type, LOAD_TYPES)
    c.choice(f"{place}.frame", load.frame, LOAD_FRAMES)
    if load.link not in seen:
        if seen:
            c.error(f"{place}.link", "unknown-load-link", repr(load.link), ", ".join(seen))
        else:
            c.error(f"{place}.link", "unknown-load-link-no-links", repr(load.link))
    c.vector(f"{place}.vector", load.vector)
    c.vector(f"{place}.point", load.point, bound=MAX_LENGTH)
    for key in ("start", "end"):
        if getattr(load, key) is not None:
            c.finite(f"{place}.{key}", getattr(load, key))
    if _num(load.start) and _num(load.end) and load.start > load.end:
        c.error(f"{place}.end", "load-ends-before-start", str(load.end), str(load.start))


def _scene_checks(scene: Scene, want):
    """The checks of :func:`validate_scene` in its order, as (the place it reads, check(collector)):
    those whose place ``want(place)`` accepts (a part is looked into only when it accepts the part)."""
    base_dir = os.path.dirname(os.path.abspath(scene.source_path)) if scene.source_path else None
    m = scene.manipulator
    top = (
        ("gravity", lambda: lambda c: c.vector("gravity", scene.gravity)),
        ("manipulator.dh_convention",
         lambda: lambda c: c.choice("manipulator.dh_convention", m.dh_convention, DH_CONVENTIONS)),
        ("manipulator.base", lambda: lambda c: _check_pose(c, "manipulator.base", m.base)),
        ("manipulator.tool", lambda: lambda c: _check_pose(c, "manipulator.tool", m.tool)),
    )
    for place, check in top:
        if want(place):
            yield place, check()
    if not m.links and want("manipulator.links"):
        yield "manipulator.links", lambda c: c.error("manipulator.links", "no-links")
    seen = {}
    for i, link in enumerate(m.links):
        place = f"manipulator.links[{i}]"
        if want(place):
            yield from _link_checks(place, link, base_dir, want)
            if link.name in seen and want(f"{place}.name"):
                yield f"{place}.name", partial(lambda c, place, name, first: c.error(
                    f"{place}.name", "duplicate-link", repr(name), str(first)), place=place, name=link.name,
                    first=seen[link.name])
        seen.setdefault(link.name, i)
    yield from _environment_checks(scene, seen, base_dir, want)
    for k, load in enumerate(scene.loads):
        if want(f"loads[{k}]"):
            yield f"loads[{k}]", partial(_check_load, place=f"loads[{k}]", load=load, seen=seen)
    rest = (
        ("problem", True, lambda: lambda c: c.choice("problem", scene.problem, PROBLEM_NAMES)),
        ("method", True, lambda: lambda c: c.choice("method", scene.method, METHOD_NAMES)),
        ("motion", scene.motion is not None, lambda: lambda c: check_motion(c, "motion", scene.motion, m.n)),
        ("simulation", scene.simulation is not None,
         lambda: lambda c: check_simulation(c, "simulation", scene.simulation, m.n)),
    )
    for place, present, check in rest:
        if present and want(place):
            yield place, check()


def on_place(path: str, place: str) -> bool:
    """Whether ``path`` is ``place`` or lies inside it (``motion.goal[1]`` inside ``motion``)."""
    return path == place or (path.startswith(place) and path[len(place)] in ".[")


def check_places(scene: Scene, paths) -> Optional[list]:
    """The places of the checks that read ``paths`` (see :func:`validate_scene`), in check order;
    None when a path is in no check's place."""
    checks = _scene_checks(scene, lambda place: any(on_place(p, place) for p in paths))
    places = list(dict.fromkeys(place for place, _ in checks))
    return places if all(any(on_place(p, place) for place in places) for p in paths) else None


def validate_scene(scene: Scene, paths=None) -> list[Finding]:
    """All findings (errors and warnings) of a scene, in file order. Mesh files are looked for
    next to ``scene.source_path`` when the scene has one.

    With ``paths`` (places as findings name them, ``manipulator.links[2].mass``), only the checks
    that read those places run, in the same order — for a scene that differs from one known to
    pass only at those paths, the same errors in the same order as the whole validation (every
    check reads its own place and names; a path that no check's place holds runs them all)."""
    checks = None
    if paths is not None:
        checks = list(_scene_checks(scene, lambda place: any(on_place(p, place) for p in paths)))
        if not all(any(on_place(p, place) for place, _ in checks) for p in paths):
            checks = None
    if checks is None:
        checks = _scene_checks(scene, lambda place: True)
    c = _Collector()
    for _, check in checks:
        check(c)
    return c.findings


def raise_on_errors(findings: list[Finding], file: Optional[str] = None) -> None:
    """Raise a :class:`SceneError` for the first error among ``findings``."""
    for f in findings:
        if f.severity == "error":
            raise SceneError(f.place, f.problem, file, f.code, f.args)

"""The two problems of RAUMS, run on a scene and streamed into a :class:`ResultTable`.

- ``inverse-dynamics`` (the seed paper's *direct problem*): given the motion q(t), the drive
  forces τ(t) that produce it — rigid body + rotor inertia + friction − external loads.
- ``forward-dynamics`` (the paper's *inverse problem*): given the drive forces, the motion, by
  integrating D q̈ = τ − h − c (+ drive and load terms).

Both work in chunks so that a caller (the GUI worker, the command line) sees partial tables:
``on_chunk(table, fraction)`` is called after each chunk (at most ~30 times a second), and
``should_cancel()`` is polled between chunks (:class:`Cancelled` is raised, the table so far
attached). The kernels release the interpreter lock, so a worker thread leaves the GUI free.
"""
from __future__ import annotations

import time
from typing import Callable, Optional

import numpy as np

from ..dynamics import kernels
from ..dynamics.rigid import DynamicsError, drive_arrays, method_code, model_arrays, singular_message
from ..model.components import Scene
from ..model.loads import compile_loads
from ..model.robot import RobotModel, compile_manipulator
from ..model.validation import SceneError, raise_on_errors, validate_scene
from ..model.validation_messages import Note
from .errors import Cancelled, RunError
from .results import ResultTable, classify_motion
from .trajectories import Trajectory, sample_times

PROBLEMS = {
    "inverse-dynamics": "Inverse dynamics (RAUMS: direct problem) — forces from a motion",
    "forward-dynamics": "Forward dynamics (RAUMS: inverse problem) — motion from forces",
}
INTEGRATOR_CODES = {"euler": kernels.EULER, "semi-implicit-euler": kernels.SEMI_IMPLICIT_EULER, "rk4": kernels.RK4}


class _Stream:
    """Chunk sizing (about ``target`` seconds of work a chunk) and throttled callbacks; a run
    with neither callback (a study's variant, the command line) goes in chunks of the largest size."""

    LARGEST = 1 << 16

    def __init__(self, table, total, on_chunk, should_cancel, target=1 / 30):
        self.table = table
        self.total = max(total, 1)
        self.on_chunk = on_chunk
        self.should_cancel = should_cancel
        self.target = target
        self.size = 64 if on_chunk is not None or should_cancel is not None else self.LARGEST
        self._t = time.perf_counter()

    def next_size(self, remaining: int) -> int:
        return max(1, min(self.size, remaining))

    def done_chunk(self, rows: int, final=False) -> None:
        now = time.perf_counter()
        elapsed = max(now - self._t, 1e-6)
        self.size = int(np.clip(rows * self.target / elapsed, 16, self.LARGEST))
        self._t = now
        if self.on_chunk is not None:
            self.on_chunk(self.table, 1.0 if final else self.table.n_rows / self.total)
        if not final and self.should_cancel is not None and self.should_cancel():
            self.table.status = "cancelled"
            raise Cancelled(self.table)


def _prepare(scene: Scene) -> RobotModel:
    raise_on_errors(validate_scene(scene), scene.source_path)
    return compile_manipulator(scene.manipulator)


def _contact_monitor(scene: Scene, model: RobotModel, table: ResultTable, check: bool, world=None):
    """A :class:`ContactMonitor` when asked for and the scene has geometry to check, else None;
    ``world``: the scene's collision world when the caller has it (else it is built)."""
    if not check:
        return None
    if not scene.environment and not any(l.shapes for l in scene.manipulator.links):
        table.warnings.append(Note("run-no-geometry"))
        return None
    from .contacts import ContactMonitor

    return ContactMonitor(scene, model, table, world)


def _contact_warnings(monitor, table: ResultTable) -> None:
    if monitor is None:
        return
    table.warnings.extend(monitor.notes)
    t_end = table.column("t")[-1] if table.n_rows else -np.inf
    for c in monitor.first_contacts.values():
        if c["t"] > t_end:  # swept past a stop on contact
            continue
        table.warnings.append(Note("run-contact", c["link"], c["object"], f"{c['t']:.6g}"))


def _capacity(rows: int) -> int:
    """Rows to allocate up front: all of a run up to 100,000; longer runs grow as they go (a
    cancelled long run then never held memory for rows it did not reach)."""
    return min(rows, 100_000)


def _finish(scene: Scene, table: ResultTable, status: str) -> ResultTable:
    """Mark ``table`` finished with ``status``; a table with a non-finite value is refused (a
    :class:`RunError` naming the first sample and column), never returned as a result."""
    bad = table.first_non_finite()
    if bad is not None:
        row, name = bad
        table.status = "failed"
        raise RunError(f"{scene.source_path or scene.name}: the result is not finite from sample {row + 1} "
                       f"(t = {table.data[row, 0]:.6g} s), column {name}: the scene's numbers overflow the "
                       "computation", table)
    table.status = status
    return table


def _limit_mask(model: RobotModel, q) -> np.ndarray:
    tol = 1e-12
    return (q > model.q_upper + tol) | (q < model.q_lower - tol)


def inverse_dynamics_run(scene: Scene, method="lagrange-euler", on_chunk=None, should_cancel=None,
                         check_contacts=True, world=None) -> ResultTable:
    """τ(t) along the scene's motion, with energies, the character of motion and (unless
    ``check_contacts`` is false) the contact columns; ``world``: a collision world of the
    scene's geometry to sweep (one is built when None)."""
    if scene.motion is None:
        raise SceneError("motion", "the scene has no motion: the inverse-dynamics problem needs one", scene.source_path)
    code = method_code(method)
    model = _prepare(scene)
    traj = Trajectory(scene.motion)
    t = traj.times
    q, qd, qdd = traj.evaluate(t)
    table = ResultTable.for_model(model, _capacity(len(t)), problem="inverse-dynamics", method=method, scene_name=scene.name)
    at_limit = _limit_mask(model, q)
    if at_limit.any():
        k, j = np.argwhere(at_limit)[0]
        table.warnings.append(Note("run-leaves-limits", j + 1, model.link_names[j], f"{t[k]:.6g}"))
    vlim = model.velocity_limit
    over = np.abs(qd) > np.where(np.isnan(vlim), np.inf, vlim)
    if over.any():
        k, j = np.argwhere(over)[0]
        table.warnings.append(Note("run-velocity-limit", j + 1, f"{t[k]:.6g}"))
    loads = compile_loads(scene.loads, model)
    g = np.asarray(scene.gravity, dtype=float)
    arrays, drives = model_arrays(model), drive_arrays(model)
    monitor = _contact_monitor(scene, model, table, check_contacts, world)
    stream = _Stream(table, len(t), on_chunk, should_cancel)
    start = 0
    while start < len(t):
        stop = start + stream.next_size(len(t) - start)
        sl = slice(start, stop)
        tau = np.empty((stop - start, model.n))
        kernels.batch_drive_torque(code, arrays, t[sl], q[sl], qd[sl], qdd[sl], g, loads, drives, tau)
        ke = np.empty(stop - start)
        pe = np.empty(stop - start)
        kernels.batch_energy(code, arrays, drives, g, q[sl], qd[sl], ke, pe)
        table.append({
            "t": t[sl], "q": q[sl], "qd": qd[sl], "qdd": qdd[sl], "tau": tau,
            "kinetic_energy": ke, "potential_energy": pe, "total_energy": ke + pe,
            "motion": classify_motion(qd[sl], qdd[sl], at_limit[sl]),
        })
        if monitor is not None:
            monitor.update()
        start = stop
        stream.done_chunk(stop - sl.start, final=start >= len(t))
    _contact_warnings(monitor, table)
    return _finish(scene, table, "complete")


def _torque_source(scene: Scene, model: RobotModel, method: str) -> kernels.TorqueSource:
    """The simulation's drive torques as the simulation kernel reads them."""
    sim = scene.simulation
    tq = sim.torques
    n = model.n
    z = np.zeros(n)
    table = (np.zeros(1), np.zeros((1, n)))
    kp = kd = target = z
    kind = kernels.SRC_TABLE
    if tq.type == "constant":
        table = (np.zeros(1), np.asarray(tq.tau, dtype=float)[None, :])
    elif tq.type == "table":
        table = (np.asarray(tq.t, dtype=float), np.asarray(tq.tau, dtype=float))
    elif tq.type == "from-motion":
        # τ of the motion sampled at half steps, so RK4's midpoint stages read exact values
        if scene.motion is None:
            raise SceneError("simulation.torques.type", "'from-motion' needs the scene's motion", scene.source_path)
        traj = Trajectory(scene.motion)
        ts = sample_times(0.0, float(sim.duration), float(sim.dt) / 2.0)
        q, qd, qdd = traj.evaluate(ts)
        tau = np.empty_like(q)
        loads = compile_loads(scene.loads, model)
        kernels.batch_drive_torque(method_code(method), model_arrays(model), ts, q, qd, qdd,
                                   np.asarray(scene.gravity, dtype=float), loads, drive_arrays(model), tau)
        table = (ts, tau)
    elif tq.type == "pd":
        kind = kernels.SRC_PD
        kp, kd, target = (np.asarray(getattr(tq, k), dtype=float) for k in ("kp", "kd", "target"))
    return kernels.TorqueSource(kind, np.ascontiguousarray(table[0]), np.ascontiguousarray(table[1]), kp, kd, target,
                                bool(tq.gravity_compensation), model.torque_limit)


def initial_state(scene: Scene, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(q0, q̇0): the simulation's, else the motion's start for 'from-motion', else zero."""
    sim = scene.simulation
    q0 = np.zeros(n)
    qd0 = np.zeros(n)
    if sim.torques.type == "from-motion" and scene.motion is not None:
        q, qd, _ = Trajectory(scene.motion).evaluate([0.0])
        q0, qd0 = q[0], qd[0]
    if sim.initial_q is not None:
        q0 = np.asarray(sim.initial_q, dtype=float)
    if sim.initial_qd is not None:
        qd0 = np.asarray(sim.initial_qd, dtype=float)
    return q0.copy(), qd0.copy()


def forward_dynamics_run(scene: Scene, method="lagrange-euler", on_chunk=None, should_cancel=None,
                         check_contacts=True, world=None) -> ResultTable:
    """The motion under the scene's drive torques, integrated as the simulation says; with
    ``check_contacts`` false no contact columns and no stop on contact."""
    sim = scene.simulation
    if sim is None:
        raise SceneError("simulation", "the scene has no simulation: the forward-dynamics problem needs one", scene.source_path)
    code = method_code(method)
    model = _prepare(scene)
    n = model.n
    dt = float(sim.dt)
    total = int(np.floor(float(sim.duration) / dt + 1e-9)) + 1
    table = ResultTable.for_model(model, _capacity(total), problem="forward-dynamics", method=method, scene_name=scene.name)
    source = _torque_source(scene, model, method)
    loads = compile_loads(scene.loads, model)
    q, qd = initial_state(scene, n)
    g = np.asarray(scene.gravity, dtype=float)
    arrays, drives = model_arrays(model), drive_arrays(model)
    steps = kernels.Integration(INTEGRATOR_CODES[sim.integrator], dt, model.q_lower, model.q_upper)
    monitor = _contact_monitor(scene, model, table, check_contacts, world)
    stream = _Stream(table, total, on_chunk, should_cancel)
    done = 0
    while done < total:
        out = kernels.SimRows.empty(stream.next_size(total - done), n)
        status, rows = kernels.simulate(code, arrays, g, loads, drives, source, steps, done, q, qd, out)
        if rows:
            r = out.head(rows)
            table.append({
                "t": r.t, "q": r.q, "qd": r.qd, "qdd": r.qdd, "tau": r.tau,
                "kinetic_energy": r.kinetic_energy, "potential_energy": r.potential_energy,
                "total_energy": r.kinetic_energy + r.potential_energy,
                "motion": classify_motion(r.qd, r.qdd, r.at_limit),
            })
        if status != kernels.SIM_OK:
            table.status = "failed"
            raise RunError(_failure(scene, model, status, (done + rows) * dt, q, qd), table)
        done += rows
        contact_row = monitor.update() if monitor is not None else None
        if contact_row is not None and sim.on_contact == "stop":
            table.truncate(contact_row + 1)
            monitor.block_contact_row(contact_row)
            stream.done_chunk(rows, final=True)
            _contact_warnings(monitor, table)
            table.warnings.append(Note("run-stopped-on-contact", f"{table.column('t')[-1]:.6g}"))
            return _finish(scene, table, "stopped on contact")
        stream.done_chunk(rows, final=done >= total)
    _contact_warnings(monitor, table)
    return _finish(scene, table, "complete")


def _failure(scene: Scene, model: RobotModel, status: int, t_fail: float, q, qd) -> str:
    """The message of a forward run the kernel stopped at ``t_fail`` (s): a singular mass matrix,
    numbers that overflowed, or a divergence (with advice that fits the integrator)."""
    where = f"{scene.source_path or scene.name}: at t = {t_fail:.6g} s"
    if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
        return (f"{where} the state became infinite or undefined: the scene's numbers (torques, gravity, loads) "
                "overflow the computation")
    if status == kernels.SIM_SINGULAR:
        return f"{where} " + singular_message(model, q)
    advice = ("reduce simulation.dt" if scene.simulation.integrator == "rk4"
              else "reduce simulation.dt or use the rk4 integrator")
    return f"{where} the simulation diverged (|q| or |q̇| above {kernels.BLOW_UP:g}): {advice}"


RUNNERS: dict[str, Callable] = {
    "inverse-dynamics": inverse_dynamics_run,
    "forward-dynamics": forward_dynamics_run,
}


def solve(scene: Scene, problem: str, method: str = "lagrange-euler",
          on_chunk: Optional[Callable] = None, should_cancel: Optional[Callable[[], bool]] = None,
          check_contacts: bool = True, world=None) -> ResultTable:
    """Run ``problem`` ("inverse-dynamics" or "forward-dynamics") on ``scene`` (``world``: see
    :func:`inverse_dynamics_run`)."""
    try:
        runner = RUNNERS[problem]
    except KeyError:
        raise ValueError(f"unknown problem {problem!r}: use one of {', '.join(RUNNERS)}") from None
    return runner(scene, method=method, on_chunk=on_chunk, should_cancel=should_cancel, check_contacts=check_contacts,
                  world=world)


__all__ = ["solve", "PROBLEMS", "Cancelled", "RunError", "DynamicsError", "inverse_dynamics_run", "forward_dynamics_run"]

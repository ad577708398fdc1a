"""Reference process for the forward-simulation benchmark: the same simulation as
``raums solve SCENE --problem forward-dynamics`` (RK4, PD torques with gravity compensation,
reflected rotor inertia as armature, viscous and Coulomb friction, the latter per direction of
motion), done with Pinocchio's ``aba`` in a Python loop, writing the same CSV columns.

Usage: python pin_forward_reference.py SCENE OUT.csv
"""
import sys

import numpy as np
import pinocchio as pin

from raums_gui.io import load_scene
from raums_gui.io.pinocchio_bridge import to_pinocchio
from raums_gui.model.robot import compile_manipulator
from raums_gui.problems.results import ResultTable, classify_motion


def main(scene_path, out_path):
    scene = load_scene(scene_path)
    model = compile_manipulator(scene.manipulator)
    pm = to_pinocchio(model)
    pm.gravity.linear[:] = scene.gravity
    pm.armature[:] = model.reflected_inertia
    data = pm.createData()
    sim = scene.simulation
    tq = sim.torques
    kp, kd, target = (np.array(getattr(tq, k), dtype=float) for k in ("kp", "kd", "target"))
    b = model.viscous_friction
    dt = sim.dt
    steps = int(np.floor(sim.duration / dt + 1e-9)) + 1
    n = model.n

    def torque(q, qd):
        return pin.computeGeneralizedGravity(pm, data, q) + kp * (target - q) - kd * qd

    def accel(q, qd, tau):
        return pin.aba(pm, data, q, qd, tau - b * qd - model.coulomb_torque(qd))

    q = np.array(sim.initial_q, dtype=float)
    qd = np.array(sim.initial_qd, dtype=float)
    out = {k: np.empty((steps, n)) for k in ("q", "qd", "qdd", "tau")}
    ke = np.empty(steps)
    pe = np.empty(steps)
    for k in range(steps):
        tau = torque(q, qd)
        a1 = accel(q, qd, tau)
        out["q"][k], out["qd"][k], out["qdd"][k], out["tau"][k] = q, qd, a1, tau
        ke[k] = pin.computeKineticEnergy(pm, data, q, qd) + 0.5 * float(model.reflected_inertia @ qd**2)
        pe[k] = pin.computePotentialEnergy(pm, data, q)
        h = 0.5 * dt
        q2, v2 = q + h * qd, qd + h * a1
        a2 = accel(q2, v2, torque(q2, v2))
        q3, v3 = q + h * v2, qd + h * a2
        a3 = accel(q3, v3, torque(q3, v3))
        q4, v4 = q + dt * v3, qd + dt * a3
        a4 = accel(q4, v4, torque(q4, v4))
        q = q + dt / 6 * (qd + 2 * v2 + 2 * v3 + v4)
        qd = qd + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
    table = ResultTable.for_model(model, steps)
    table.append({**out, "t": dt * np.arange(steps), "kinetic_energy": ke, "potential_energy": pe,
                  "total_energy": ke + pe, "motion": classify_motion(out["qd"], out["qdd"])})
    table.write_csv(out_path)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

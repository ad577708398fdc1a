"""A Pinocchio model of a compiled robot, for cross-checks and benchmarks (needs ``pin``)."""
from __future__ import annotations

import numpy as np

from ..model.robot import REVOLUTE, RobotModel, as_model


def to_pinocchio(robot):
    """A ``pinocchio.Model`` with the same joints (z-axis, placements ``parent_T_joint``) and the
    same inertial data (body frames) as ``robot``. Gravity is left at Pinocchio's default; set
    ``model.gravity.linear`` to match a scene."""
    import pinocchio as pin

    model: RobotModel = as_model(robot)
    pm = pin.Model()
    parent = 0
    for i in range(model.n):
        X = model.parent_T_joint[i]
        placement = pin.SE3(np.array(X[:3, :3]), np.array(X[:3, 3]))
        joint = pin.JointModelRZ() if model.joint_type[i] == REVOLUTE else pin.JointModelPZ()
        parent = pm.addJoint(parent, joint, placement, f"joint{i + 1}")
        inertia = pin.Inertia(float(model.mass[i]), np.array(model.com[i]), np.array(model.inertia[i]))
        pm.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    return pm

"""Scene components, validation and the compiled robot model (Qt-free)."""
from .components import (
    DH, Drive, EnvironmentObject, Inertia, Joint, Limits, Link, Load, Manipulator, Motion, Pose, Scene,
    Shape, Simulation, TorqueInput,
)
from .robot import PRISMATIC, REVOLUTE, RobotModel, as_model, compile_manipulator
from .validation import Finding, SceneError, validate_scene

__all__ = [
    "DH", "Drive", "EnvironmentObject", "Inertia", "Joint", "Limits", "Link", "Load", "Manipulator",
    "Motion", "Pose", "Scene", "Shape", "Simulation", "TorqueInput", "RobotModel", "compile_manipulator",
    "as_model", "REVOLUTE", "PRISMATIC", "SceneError", "Finding", "validate_scene",
]

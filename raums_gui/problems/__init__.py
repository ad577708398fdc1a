"""The two problems (inverse and forward dynamics) along motions, and their result tables.

The runs load the compiled kernels: they are imported at their first use (:mod:`raums_gui.lazy`)."""
from ..lazy import lazy_attributes
from .errors import Cancelled, RunError
from .results import MOTION_LABELS, ResultTable, classify_motion
from .trajectories import Trajectory, sample_times

__getattr__ = lazy_attributes(__name__, {name: ".runner" for name in (
    "PROBLEMS", "forward_dynamics_run", "inverse_dynamics_run", "solve")})

__all__ = [
    "solve", "PROBLEMS", "Cancelled", "RunError", "ResultTable", "MOTION_LABELS", "classify_motion",
    "Trajectory", "sample_times", "inverse_dynamics_run", "forward_dynamics_run",
]

"""The two problems (inverse and forward dynamics) along motions, and their result tables."""
from .results import MOTION_LABELS, ResultTable, classify_motion
from .runner import PROBLEMS, Cancelled, RunError, forward_dynamics_run, inverse_dynamics_run, solve
from .trajectories import Trajectory, sample_times

__all__ = [
    "solve", "PROBLEMS", "Cancelled", "RunError", "ResultTable", "MOTION_LABELS", "classify_motion",
    "Trajectory", "sample_times", "inverse_dynamics_run", "forward_dynamics_run",
]

"""Engineering analysis of runs (Qt-free; the GUI's analysis views are built on these).

- :mod:`.terms` — torque terms (inertial, coupling, gravity, friction, loads, rotor) summing to τ;
- :mod:`.reactions` — the 6-component joint reactions, joint and world frames;
- :mod:`.drives` — drive sizing (link and motor side, power, energy, limits, torque–speed data);
- :mod:`.energy` — energy balance residual, integrator warnings and comparison;
- :mod:`.inner` — the Lagrange–Euler matrices as text / LaTeX, LE–NE cross-check, round trip;
- :mod:`.compare` — the difference of two result tables;
- :mod:`.report` — the HTML/CSV report (``raums report``), charts from :mod:`.svg`.
"""
from .compare import ColumnDifference, RunDifference, compare_runs
from .drives import DriveSizing, JointDrive, TorqueSpeed, drive_sizing, envelope_polygon
from .energy import (EnergyBalance, IntegratorComparison, IntegratorRun, add_energy_columns, compare_integrators,
                     energy_balance)
from .inner import (CrossCheck, InnerWorkings, Matrix, RoundTrip, format_latex, format_text, inner_workings,
                    inner_workings_at, method_cross_check, method_cross_check_of, round_trip)
from .reactions import JointReactions, add_reaction_columns, joint_reactions, joint_reactions_of
from .report import Report, build_report
from .terms import TERM_LABELS, TERM_NAMES, add_torque_term_columns, torque_terms, torque_terms_of

__all__ = [
    "torque_terms", "torque_terms_of", "add_torque_term_columns", "TERM_NAMES", "TERM_LABELS",
    "joint_reactions", "joint_reactions_of", "add_reaction_columns", "JointReactions",
    "drive_sizing", "DriveSizing", "JointDrive", "TorqueSpeed", "envelope_polygon",
    "energy_balance", "add_energy_columns", "EnergyBalance", "compare_integrators", "IntegratorComparison", "IntegratorRun",
    "inner_workings", "inner_workings_at", "InnerWorkings", "Matrix", "format_text", "format_latex",
    "method_cross_check", "method_cross_check_of", "CrossCheck", "round_trip", "RoundTrip",
    "compare_runs", "RunDifference", "ColumnDifference", "build_report", "Report",
]

"""Engineering analysis of runs (Qt-free; the GUI's analysis views are built on these).

- :mod:`.terms` — torque terms (inertial, coupling, gravity, friction, loads, rotor) summing to τ;
- :mod:`.reactions` — the 6-component joint reactions, joint and world frames;
- :mod:`.drives` — drive sizing (link and motor side, power, energy, limits, torque–speed data);
- :mod:`.energy` — energy balance residual, integrator warnings and comparison;
- :mod:`.inner` — the Lagrange–Euler matrices as text / LaTeX, LE–NE cross-check, round trip;
- :mod:`.compare` — the difference of two result tables;
- :mod:`.report` — the HTML/CSV report (``raums report``), charts from :mod:`.svg`.
"""
from importlib import import_module

# each name is imported from its module when first asked for (a command needing one analysis
# does not import them all)
_MODULES = {
    "compare": ("ColumnDifference", "RunDifference", "compare_runs"),
    "drives": ("DriveSizing", "JointDrive", "TorqueSpeed", "drive_sizing", "envelope_polygon"),
    "energy": ("EnergyBalance", "IntegratorComparison", "IntegratorRun", "add_energy_columns", "compare_integrators",
               "energy_balance"),
    "inner": ("CrossCheck", "InnerWorkings", "Matrix", "RoundTrip", "format_latex", "format_text", "inner_workings",
              "inner_workings_at", "method_cross_check", "method_cross_check_of", "round_trip"),
    "reactions": ("JointReactions", "add_reaction_columns", "joint_reactions", "joint_reactions_of"),
    "report": ("Report", "build_report"),
    "terms": ("TERM_LABELS", "TERM_NAMES", "add_torque_term_columns", "torque_terms", "torque_terms_of"),
}
_HOME = {name: module for module, names in _MODULES.items() for name in names}


def __getattr__(name):
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(f".{_HOME[name]}", __name__), name)


__all__ = [
    "torque_terms", "torque_terms_of", "add_torque_term_columns", "TERM_NAMES", "TERM_LABELS",
    "joint_reactions", "joint_reactions_of", "add_reaction_columns", "JointReactions",
    "drive_sizing", "DriveSizing", "JointDrive", "TorqueSpeed", "envelope_polygon",
    "energy_balance", "add_energy_columns", "EnergyBalance", "compare_integrators", "IntegratorComparison", "IntegratorRun",
    "inner_workings", "inner_workings_at", "InnerWorkings", "Matrix", "format_text", "format_latex",
    "method_cross_check", "method_cross_check_of", "CrossCheck", "round_trip", "RoundTrip",
    "compare_runs", "RunDifference", "ColumnDifference", "build_report", "Report",
]

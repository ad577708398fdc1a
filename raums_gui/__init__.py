"""raums_gui: modelling of robot manipulators and their working environment (RAUMS)."""
__version__ = "0.1.0"

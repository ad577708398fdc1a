"""raums_gui: modelling of robot manipulators and their working environment (RAUMS)."""
from . import kernel_cache

__version__ = "0.1.0"

kernel_cache.configure()  # before any kernel module is imported

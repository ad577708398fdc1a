"""Collision tests: make the scene helpers (collision_helpers.py) importable."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))

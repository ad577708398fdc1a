"""Shared test setup: make tests/ importable (helpers such as ``arms``)."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))

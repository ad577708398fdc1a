"""Dock panels of the main window: component tree, property editor, dynamics panel, results table and plot."""

"""The open scene as a document: its undo stack and commands, autosave and recovery, file operations."""
from .scene_document import SceneDocument

__all__ = ["SceneDocument"]

"""Work off the GUI thread: snapshot on the GUI thread, compute in a worker, apply on the GUI thread."""

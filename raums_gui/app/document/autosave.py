"""Autosave of unsaved work to a recovery file, and its recovery after a crash.

Every :data:`INTERVAL_MS` (one minute) a dirty document is written to a recovery file in a
per-user folder (``<GenericDataLocation>/raums-gui/recovery``, or ``$RAUMS_GUI_DATA_DIR/recovery``),
named after the scene's path (``puma560-<hash of the path>.json``; ``untitled.json`` for a scene
without a file). The recovery file is an ordinary scene document with an ``"x-recovery"`` key
(the original path, the time written). A clean save or close removes it. A recovery file is
never removed unasked: one older than its scene file (touched, checked out or synced since) is
still offered, saying that the file changed on disk.

A recovery file belongs to the running process that writes it: it holds a :class:`QLockFile`
beside it (``….json.lock``). A lock left by a crashed process is stale, so on the next start
:meth:`Autosave.find` can take the file over and offer it back; while another running instance
holds it, it is not offered (and this instance autosaves under a name of its own).
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from PySide6.QtCore import QCoreApplication, QLockFile, QObject, QStandardPaths, QTimer, Signal

from ...io.atomic import atomic_write_text
from ...io.scene_json import CURRENT_VERSION, LOADERS, scene_from_dict, scene_to_dict
from ...model.components import Scene
from ...model.validation import SceneError

INTERVAL_MS = 60_000
RECOVERY_KEY = "x-recovery"


def recovery_dir() -> Path:
    """The per-user folder of recovery files."""
    env = os.environ.get("RAUMS_GUI_DATA_DIR")
    if env:
        base = Path(env)
    else:
        loc = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.GenericDataLocation)
        base = Path(loc or Path.home() / ".local" / "share") / "raums-gui"
    return base / "recovery"


def recovery_key(scene_path: Optional[str]) -> str:
    """The recovery file's stem for a scene path (None: an untitled scene)."""
    if not scene_path:
        return "untitled"
    absolute = os.path.abspath(os.fspath(scene_path))
    stem = re.sub(r"[^\w.-]+", "_", Path(absolute).stem)[:40] or "scene"
    digest = hashlib.sha1(absolute.encode("utf-8", "surrogatepass")).hexdigest()[:12]
    return f"{stem}-{digest}"


@dataclass
class RecoveryInfo:
    """A recovery file found for a scene: where it is, which file it recovers, when written."""

    path: Path
    original: Optional[str]
    source_path: Optional[str]
    written: float
    changed_on_disk: bool = False  # the scene file was modified after the recovery was written

    def describe(self) -> str:
        """What the recovery question tells, in the installed language."""
        when = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(self.written))
        if self.original:
            text = QCoreApplication.translate("Autosave", "Unsaved changes to %1 were kept from %2.").replace(
                "%1", os.path.basename(self.original)).replace("%2", when)
        else:
            text = QCoreApplication.translate("Autosave", "Unsaved changes to an untitled scene were kept from %1.")\
                .replace("%1", when)
        if self.changed_on_disk:
            text += " " + QCoreApplication.translate(
                "Autosave", "%1 changed on disk since then: recovering replaces that version in the editor "
                "(the file itself stays as it is until you save).").replace("%1", os.path.basename(self.original or ""))
        return text


def _lock_for(path: Path) -> QLockFile:
    lock = QLockFile(str(path) + ".lock")
    lock.setStaleLockTime(0)  # only a dead owner makes a lock stale, never its age
    return lock


def _owned_by_other(path: Path) -> bool:
    """True while another live process (or another window of this one) holds ``path``'s lock."""
    lock = _lock_for(path)
    if lock.tryLock(0):
        lock.unlock()
        return False
    return True


def read_recovery(path: Path) -> RecoveryInfo:
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    meta = doc.get(RECOVERY_KEY) or {}
    return RecoveryInfo(
        path=Path(path),
        original=meta.get("original"),
        source_path=meta.get("source_path"),
        written=float(meta.get("written") or os.path.getmtime(path)),
    )


def load_recovery(info: RecoveryInfo) -> Scene:
    """The scene kept in a recovery file. An unfinished (invalid) scene is loaded as it was,
    so that nothing typed is lost; unreadable files raise :class:`SceneError`."""
    path = os.fspath(info.path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise SceneError("", f"cannot read the recovery file: {e}", path) from None
    try:
        scene = scene_from_dict(doc, path)
    except SceneError:
        scene = LOADERS[CURRENT_VERSION](doc)  # built without the final validation
    scene.source_path = info.source_path or info.original
    return scene


def remove_recovery(path: Path) -> None:
    for p in (Path(path), Path(str(path) + ".lock")):
        try:
            p.unlink()
        except FileNotFoundError:
            pass
        except OSError:
            pass


class Autosave(QObject):
    """Writes ``document`` to its recovery file every ``interval_ms`` while it has unsaved changes."""

    written = Signal(str)  # the recovery file
    failed = Signal(str)  # a message

    def __init__(self, document, interval_ms: int = INTERVAL_MS, parent=None, folder: Optional[Path] = None):
        super().__init__(parent)
        self.document = document
        self._folder = Path(folder) if folder is not None else None
        self._lock: Optional[QLockFile] = None
        self._file: Optional[Path] = None  # the recovery file this instance owns
        self._key_path: Optional[str] = None
        self._written_rev: Optional[int] = None
        self.timer = QTimer(self)
        self.timer.setInterval(int(interval_ms))
        self.timer.timeout.connect(self.tick)
        self.timer.start()
        document.pathChanged.connect(self._on_path_changed)

    # ------------------------------------------------------------------ paths
    @property
    def folder(self) -> Path:
        return self._folder if self._folder is not None else recovery_dir()

    @property
    def recovery_file(self) -> Optional[Path]:
        """The recovery file this instance writes (None until the first write)."""
        return self._file

    def _acquire(self) -> Path:
        """Own the recovery file of the document's current path (lock it)."""
        path = self.document.path or None
        if self._file is not None and self._key_path == path:
            return self._file
        self._release(remove=True)
        folder = self.folder
        folder.mkdir(parents=True, exist_ok=True)
        key = recovery_key(path)
        for candidate in (key, f"{key}-{os.getpid()}-{id(self) & 0xFFFF:x}"):
            file = folder / f"{candidate}.json"
            lock = _lock_for(file)
            if lock.tryLock(0):
                self._lock, self._file, self._key_path = lock, file, path
                return file
        raise OSError(f"cannot lock a recovery file in {folder}")

    def _release(self, remove: bool) -> None:
        if self._file is not None and remove:
            try:
                self._file.unlink()
            except OSError:
                pass
        if self._lock is not None:
            self._lock.unlock()
            self._lock = None
        self._file = None
        self._key_path = None
        self._written_rev = None

    def _on_path_changed(self, _path: str) -> None:
        # the scene now has another file (save as, open): the old recovery file is obsolete
        if self._file is not None and self._key_path != (self.document.path or None):
            self._release(remove=True)

    # ------------------------------------------------------------------ writing
    def tick(self) -> None:
        doc = self.document
        if doc.dirty:
            if doc.revision != self._written_rev or self._file is None or not self._file.exists():
                self.write_now()
        elif self._file is not None:
            self._release(remove=True)  # back at the saved state (undo): nothing to recover

    def write_now(self) -> Optional[Path]:
        """Write the recovery file now (whether or not anything changed); None on failure."""
        doc = self.document
        try:
            file = self._acquire()
            data = scene_to_dict(doc.scene)
            data[RECOVERY_KEY] = {
                "original": os.path.abspath(doc.path) if doc.path else None,
                "source_path": doc.scene.source_path,
                "written": time.time(),
                "pid": os.getpid(),
            }
            atomic_write_text(file, json.dumps(data, indent=1, ensure_ascii=False) + "\n")
        except Exception as e:  # never let autosave take the application down
            self.failed.emit(self.tr("Autosave failed: %1").replace("%1", str(e)))
            return None
        self._written_rev = doc.revision
        self.written.emit(str(file))
        return file

    def discard(self) -> None:
        """Remove this instance's recovery file (after a clean save or close)."""
        self._release(remove=True)

    def stop(self) -> None:
        """Stop autosaving and remove the recovery file (clean close)."""
        self.timer.stop()
        self._release(remove=True)

    def abandon(self) -> None:
        """Stop and let go of the recovery file, leaving it on disk — what a crash does."""
        self.timer.stop()
        if self._lock is not None:
            self._lock.unlock()
        self._lock = None
        self._file = None
        self._key_path = None

    # ------------------------------------------------------------------ recovery
    def find(self, scene_path: Optional[str]) -> Optional[RecoveryInfo]:
        """The newest recovery file left for ``scene_path`` by an instance that is gone (None:
        nothing to recover); ``changed_on_disk`` when the scene file is newer than it."""
        folder = self.folder
        if not folder.is_dir():
            return None
        key = recovery_key(scene_path)
        candidates = [folder / f"{key}.json"] + sorted(folder.glob(f"{key}-*-*.json"))
        best: Optional[RecoveryInfo] = None
        for file in candidates:
            if not file.exists() or file == self._file or _owned_by_other(file):
                continue
            try:
                info = read_recovery(file)
            except (OSError, ValueError):
                remove_recovery(file)
                continue
            info.changed_on_disk = bool(scene_path and os.path.exists(scene_path)
                                        and os.path.getmtime(file) <= os.path.getmtime(scene_path))
            if best is None or info.written > best.written:
                best = info
        return best

    def load(self, info: RecoveryInfo) -> Scene:
        return load_recovery(info)

    def remove(self, info: RecoveryInfo) -> None:
        """Delete a recovery file that was recovered (or declined)."""
        if self._file is not None and Path(info.path) == self._file:
            self._release(remove=True)
        else:
            remove_recovery(info.path)

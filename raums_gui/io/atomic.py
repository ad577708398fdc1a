"""Atomic file writes: write a temporary file beside the target, flush it to disk, rename.

The temporary file is ``.NAME.PID.XXXX.tmp`` in the target's folder. A write that was killed
leaves it behind; the next write of the same target removes those of processes that are no
longer running (on Windows, those older than a day). Errors name the target, never the
temporary file, and a target the user may not write is refused rather than replaced.
"""
from __future__ import annotations

import errno
import glob
import os
import tempfile
import time
from contextlib import contextmanager

STALE_AGE = 86400.0  # s: where process ids cannot be checked, a temporary file this old is stale


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def remove_stale_temporaries(path) -> list[str]:
    """Remove the temporary files that killed writes of ``path`` left beside it; returns them."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    removed = []
    for tmp in glob.glob(os.path.join(glob.escape(folder), glob.escape("." + os.path.basename(path)) + ".*.tmp")):
        pid = os.path.basename(tmp)[len(os.path.basename(path)) + 2:].split(".")[0]
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            stale = not _alive(int(pid)) if os.name == "posix" else time.time() - os.path.getmtime(tmp) > STALE_AGE
            if stale:
                os.remove(tmp)
                removed.append(tmp)
        except OSError:
            continue  # gone meanwhile, or not ours to remove: leave it
    return removed


def _named(e: OSError, path: str) -> OSError:
    """``e`` (about the temporary file, or about no file: a full disk) as the same kind of error
    naming ``path``, the file the user asked for."""
    return type(e)(e.errno, e.strerror or str(e), path) if e.errno is not None else e


@contextmanager
def atomic_path(path):
    """Yield a temporary path in the target's folder; on success it replaces ``path``
    (``os.replace``, atomic on POSIX and Windows), on failure it is removed and ``path`` is
    untouched. The target's permission bits are kept when it exists; a read-only target (no
    write bit, or not writable by this user) raises :class:`PermissionError`. Errors of the write name ``path``."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isfile(path) and (not os.access(path, os.W_OK) or not os.stat(path).st_mode & 0o222):
        raise PermissionError(errno.EACCES, "the file is read-only: not replaced", path)
    if os.path.isdir(path):
        raise IsADirectoryError(errno.EISDIR, "is a folder, not a file", path)
    remove_stale_temporaries(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.{os.getpid()}.", suffix=".tmp", dir=folder)
    except OSError as e:
        raise _named(e, path) from None
    os.close(fd)
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        if os.path.exists(path):
            os.chmod(tmp, os.stat(path).st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except OSError as e:
        _discard(tmp)
        if e.filename not in (None, tmp):
            raise
        raise _named(e, path) from None
    except BaseException:
        _discard(tmp)
        raise


def _discard(tmp: str) -> None:
    if os.path.exists(tmp):
        os.remove(tmp)


def atomic_write_text(path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)

"""Reading input files: regular files only, with a size limit (a FIFO, a device such as
``/dev/zero`` or a runaway file is refused instead of blocking or filling the memory)."""
from __future__ import annotations

import os
import stat

from ..model.validation import SceneError

MAX_INPUT_BYTES = 256 * 1024 * 1024  # 256 MiB: far above any scene or URDF


def read_input(path, limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of the regular file at ``path``; a :class:`SceneError` naming the file when it
    cannot be read, is not a regular file or is larger than ``limit`` bytes."""
    file = os.fspath(path)
    try:
        st = os.stat(file)
        if not stat.S_ISREG(st.st_mode):
            raise SceneError("", "not a regular file (a folder, device or pipe cannot be read)", file)
        if st.st_size > limit:
            raise SceneError("", f"the file has {st.st_size:,} bytes, more than the limit of {limit:,}", file)
        with open(file, "rb") as f:
            data = f.read(limit + 1)
    except OSError as e:
        raise SceneError("", f"cannot read the file: {e.strerror or e}", file) from None
    if len(data) > limit:
        raise SceneError("", f"the file grew past the limit of {limit:,} bytes while being read", file)
    return data

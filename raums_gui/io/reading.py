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
            raise SceneError.coded("", "not-a-regular-file", file=file)
        if st.st_size > limit:
            raise SceneError.coded("", "file-too-large", f"{st.st_size:,}", f"{limit:,}", file=file)
        with open(file, "rb") as f:
            data = f.read(limit + 1)
    except OSError as e:
        raise SceneError.coded("", "cannot-read", e.strerror or e, file=file) from None
    if len(data) > limit:
        raise SceneError.coded("", "file-grew", f"{limit:,}", file=file)
    return data

"""Atomic writes and table export at their limits: errors name the target, Excel's row limit,
stale temporaries."""
import errno
import os
import tempfile
import time

import numpy as np
import pytest

from raums_gui.io.atomic import atomic_write_text
from raums_gui.io.tables import EXCEL_MAX_ROWS, remove_stale_openpyxl_files, write_table
from raums_gui.problems.results import Column, ResultTable


def test_full_disk_names_the_target(tmp_path, monkeypatch):
    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))  # as the kernel says it: no file

    target = tmp_path / "r.csv"
    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OSError) as info:
        atomic_write_text(target, "data")
    assert info.value.errno == errno.ENOSPC and info.value.filename == str(target)
    assert list(tmp_path.iterdir()) == []


def test_a_folder_is_not_replaced(tmp_path):
    with pytest.raises(IsADirectoryError) as info:
        atomic_write_text(tmp_path, "data")
    assert info.value.filename == str(tmp_path)


def test_excel_row_limit_is_refused_before_writing(tmp_path):
    table = ResultTable(columns=[Column("t", "s")], capacity=EXCEL_MAX_ROWS)
    table.data[:, 0] = np.arange(EXCEL_MAX_ROWS)
    table.n_rows = EXCEL_MAX_ROWS  # with the header one row too many
    out = tmp_path / "r.xlsx"
    with pytest.raises(OSError) as info:
        write_table(table, out)
    assert info.value.errno == errno.EFBIG and "1,048,576" in info.value.strerror and info.value.filename == str(out)
    assert not out.exists()


def test_stale_openpyxl_sheet_files_are_removed(tmp_path):
    old = tempfile.NamedTemporaryFile(prefix="openpyxl.", delete=False, dir=tempfile.gettempdir())
    old.close()
    fresh = tempfile.NamedTemporaryFile(prefix="openpyxl.", delete=False, dir=tempfile.gettempdir())
    fresh.close()
    try:
        day_ago = time.time() - 2 * 86400
        os.utime(old.name, (day_ago, day_ago))
        removed = remove_stale_openpyxl_files()
        assert old.name in removed and not os.path.exists(old.name)
        assert os.path.exists(fresh.name)  # a write in progress keeps its sheet
    finally:
        for name in (old.name, fresh.name):
            if os.path.exists(name):
                os.remove(name)

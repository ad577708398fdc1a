#!/usr/bin/env bash
# Run the whole test suite: the import contracts (the layers and the Qt-free core, written in
# pyproject.toml), the core and the offscreen GUI tests without any display, then the OpenGL
# tests under Xvfb with Mesa (pytest-xvfb starts the virtual screen). The GL tests must not skip
# here: RAUMS_REQUIRE_GL=1 turns a missing GL context into a failure.
set -uo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
status=0

.venv/bin/lint-imports || status=$?

env -u DISPLAY QT_QPA_PLATFORM=offscreen "$PY" -m pytest -p no:xvfb -m "not gl" -q "$@" || status=$?

env QT_QPA_PLATFORM=xcb RAUMS_REQUIRE_GL=1 "$PY" -m pytest -m gl -q \
  -o xvfb_width=1280 -o xvfb_height=1024 -o xvfb_colordepth=24 "$@"
gl=$?
# exit 5: no GL tests collected (none selected) — not a failure of the suite
if [ "$gl" != "0" ] && [ "$gl" != "5" ]; then status=$gl; fi
exit $status

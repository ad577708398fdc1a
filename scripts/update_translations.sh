#!/usr/bin/env bash
# Update the translation catalogues from the sources, then compile them.
#   resources/translations/raums_ru.ts   every string of the GUI (raums_gui/app) and the validator's
#                                        messages (raums_gui/model/validation_messages.py), Russian
#   resources/translations/raums_en.ts   only the plural forms ("%n sample(s)" -> 1 sample, 2 samples):
#                                        English is the source language
# New strings come in as unfinished: translate them in Qt Linguist (pyside6-linguist) or in the
# .ts itself, then run this again; the compiled .qm files are committed next to the .ts files
# (tests/app/test_translations.py checks they are up to date). Locations are left out of the
# .ts, so that line moves in the sources do not change the catalogues.
set -euo pipefail
cd "$(dirname "$0")/.."
# the PySide6 tools of the project's environment (scripts/setup.sh), else of $PYTHON's
PY=${PYTHON:-.venv/bin/python}
BIN=$(dirname "$("$PY" -c 'import sys; print(sys.executable)')")
SOURCES="raums_gui/app raums_gui/model/validation_messages.py"
OUT=resources/translations
"$BIN/pyside6-lupdate" -silent -extensions py -no-obsolete -locations none -source-language en \
  -target-language ru $SOURCES -ts "$OUT/raums_ru.ts"
"$BIN/pyside6-lupdate" -silent -extensions py -no-obsolete -locations none -source-language en \
  -target-language en -pluralonly $SOURCES -ts "$OUT/raums_en.ts"
for ts in "$OUT"/raums_*.ts; do
  "$BIN/pyside6-lrelease" -silent "$ts" -qm "${ts%.ts}.qm"
done

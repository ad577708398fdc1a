"""Studies: many variants of one scene, run here or on a Dask cluster, and the choice of drives
from a catalog (Qt-free).

- :mod:`.spec` — the ``raums-study`` spec, its variants, paths into a scene document;
- :mod:`.engine` — one variant: the scene with its values set, solved, reduced to figures;
- :mod:`.incremental` — a variant of a valid scene solved from its validated, compiled parts;
- :mod:`.runners` — a local pool of workers or a Dask distributed cluster, batched;
- :mod:`.catalog` — the ``raums-drives`` catalog and the selection rule;
- :mod:`.apply` — a choice written into a scene; the chosen drives' masses on their links;
- :mod:`.study` — a whole study (envelope, selection, re-selection with drive masses);
- :mod:`.output` — ``variants.csv``, ``study.json``, ``selection.csv``; :mod:`.cli` — ``raums study``.
"""
import importlib

# the public names, imported on first use (``raums`` builds its argument parser from .cli without
# importing numpy or the kernels)
_EXPORTS = {
    ".apply": ("apply_selection", "with_drive_masses"),
    ".catalog": ("Catalog", "JointChoice", "load_catalog", "parse_catalog", "select"),
    ".engine": ("FIGURES", "VariantResult", "evaluate"),
    ".output": ("read_study", "write_study"),
    ".spec": ("SpecError", "StudySpec", "load_spec", "parse_spec"),
    ".study": ("Study", "StudyResult", "prepare", "prepare_document", "run_study"),
}
_WHERE = {name: module for module, names in _EXPORTS.items() for name in names}
__all__ = sorted(_WHERE)


def __getattr__(name):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(_WHERE[name], __name__), name)

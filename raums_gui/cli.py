"""The ``raums`` command line: thin, calling the same functions as the GUI.

Any bad input ends with exit status 2 and one line on stderr naming the file, the place in it
and the problem; nothing is written then. No command writes over one of its own inputs.
"""
from __future__ import annotations

import argparse
import json
import os
import sys

from .studies.cli import add_study_parser, run_study_command

EXIT_BAD_INPUT = 2


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: {message}\n")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="raums", description="RAUMS: dynamics of robot manipulators and their working environment")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    g = sub.add_parser("gui", help="the desktop application")
    g.add_argument("scene", nargs="?", help="a scene (.json) to open, or a URDF (.urdf) to import")
    g.add_argument("--lang", choices=["en", "ru"],
                   help="the interface language (default: $RAUMS_LANG, else View → Language, else the system's)")
    s = sub.add_parser("solve", help="solve a problem on a scene and write the result table")
    s.add_argument("scene")
    s.add_argument("--problem", choices=["inverse-dynamics", "forward-dynamics"],
                   help="inverse-dynamics (RAUMS 'direct problem': forces from motion) or "
                        "forward-dynamics (RAUMS 'inverse problem': motion from forces); "
                        "default: the scene's 'problem'")
    s.add_argument("--out", required=True, help="result table (.csv, .tsv, .xlsx)")
    s.add_argument("--method", choices=["lagrange-euler", "newton-euler"], help="default: the scene's 'method'")
    s.add_argument("--quiet", action="store_true", help="no warnings on stderr")
    c = sub.add_parser("check", help="validate a scene and report collisions along its motion")
    c.add_argument("scene")
    c.add_argument("--json", action="store_true", help="print one JSON object")
    i = sub.add_parser("import-urdf", help="a scene from a URDF chain")
    i.add_argument("urdf")
    i.add_argument("--out", required=True)
    i.add_argument("--tip")
    i.add_argument("--package-dir", action="append", default=[])
    e = sub.add_parser("export-urdf", help="the scene's manipulator as URDF")
    e.add_argument("scene")
    e.add_argument("--out", required=True)
    r = sub.add_parser("report", help="engineering report: drive sizing, torque terms, joint reactions, energy (HTML + CSV)")
    r.add_argument("scene")
    r.add_argument("--out", required=True, help="folder for report.html, drive_sizing.csv, results.csv")
    r.add_argument("--method", default="lagrange-euler", choices=["lagrange-euler", "newton-euler"])
    r.add_argument("--envelope", default="rectangle", choices=["rectangle", "linear"],
                   help="torque-speed envelope of the drives (default: the limits as a rectangle)")
    r.add_argument("--no-compare", action="store_true", help="skip the integrator comparison")
    r.add_argument("--quiet", action="store_true", help="no warnings on stderr")
    r.add_argument("--study", help="a study folder (raums study --out): adds its section to the report")
    r.add_argument("--lang", default="en", choices=["en", "ru"],
                   help="the language of report.html (default: en; the CSV files stay English)")
    add_study_parser(sub)
    return p


def _fail(message: str) -> int:
    print(message.splitlines()[0] if message else "error", file=sys.stderr)
    return EXIT_BAD_INPUT


def _same_file(a, b) -> bool:
    """Whether paths ``a`` and ``b`` name one file (same inode, or the same resolved path)."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def _refuse_overwriting(out, source):
    """A one-line failure when writing ``out`` would replace the input ``source``, else None."""
    if _same_file(out, source):
        return _fail(f"{out}: is the input file {source}: choose another output (the input is never overwritten)")
    return None


def _warn(lines, quiet=False):
    if not quiet:
        for line in lines:
            print(f"warning: {line}", file=sys.stderr)


def _cmd_solve(a) -> int:
    from .io import load_scene
    from .io.tables import FORMATS
    from .problems import solve

    ext = os.path.splitext(a.out)[1].lower()
    if ext not in FORMATS:
        return _fail(f"{a.out}: unknown table format {ext or '(none)'!r}: use one of {', '.join(FORMATS)}")
    if (refused := _refuse_overwriting(a.out, a.scene)) is not None:
        return refused
    scene = load_scene(a.scene)
    problem = a.problem or scene.problem
    table = solve(scene, problem, method=a.method or scene.method)
    table.write(a.out)
    _warn(table.warnings + _energy_warnings(scene, table, problem), a.quiet)
    return 0


def _energy_warnings(scene, table, problem) -> list:
    """The energy-balance warning of a forward run (as the report gives it)."""
    if problem != "forward-dynamics" or table.n_rows < 2:
        return []
    from .analysis.energy import energy_balance

    return energy_balance(table, scene).warnings(scene.simulation.integrator, float(scene.simulation.dt))


def _cmd_check(a) -> int:
    from .io import load_scene
    from .model.validation import validate_scene

    scene = load_scene(a.scene)
    warnings = [str(f) for f in validate_scene(scene) if f.severity == "warning"]
    from .problems.contacts import collision_report

    report = collision_report(scene)
    if a.json:
        print(json.dumps({"valid": True, "collisions": report.first_contacts, "warnings": warnings + report.notes}))
    else:
        print(f"{a.scene}: valid scene '{scene.name}', {scene.manipulator.n} joints, "
              f"{len(scene.environment)} environment objects, {len(scene.loads)} loads")
        for w in warnings + report.notes:
            print(f"  note: {w}")
        print(report.text())
    return 0


def _cmd_import_urdf(a) -> int:
    from .io import save_scene
    from .io.urdf import import_urdf_with_report, in_urdf_terms, rebase_mesh_paths
    from .model.validation import SceneError
    from .problems.contacts import allow_pairs_touching_at_zero

    if (refused := _refuse_overwriting(a.out, a.urdf)) is not None:
        return refused
    scene, warnings = import_urdf_with_report(a.urdf, tip=a.tip, package_dirs=tuple(a.package_dir))
    try:
        warnings = warnings + allow_pairs_touching_at_zero(scene)  # reads the meshes
    except SceneError as e:
        raise in_urdf_terms(scene, e, a.urdf) from None
    rebase_mesh_paths(scene, a.out)
    save_scene(scene, a.out)
    _warn(f"{a.urdf}: {w}" for w in warnings)
    return 0


def _cmd_export_urdf(a) -> int:
    from .io import load_scene
    from .io.urdf import export_urdf

    if (refused := _refuse_overwriting(a.out, a.scene)) is not None:
        return refused
    _warn(f"{a.out}: {w}" for w in export_urdf(load_scene(a.scene), a.out))
    return 0


def _cmd_report(a) -> int:
    from .analysis.report import REPORT_FILES, build_report
    from .io import load_scene

    if os.path.exists(a.out) and not os.path.isdir(a.out):
        return _fail(f"{a.out}: exists and is not a folder")
    for name in REPORT_FILES:
        if (refused := _refuse_overwriting(os.path.join(a.out, name), a.scene)) is not None:
            return refused
    study = None
    if a.study:
        from .analysis.study_section import load_study_folder

        try:
            study = load_study_folder(a.study)
        except ValueError as e:
            return _fail(str(e))
    report = build_report(load_scene(a.scene), method=a.method, compare=not a.no_compare, envelope=a.envelope,
                          language=a.lang)
    report.study = study
    report.write(a.out)
    _warn(report.warnings, a.quiet)
    return 0


def _cmd_gui(a) -> int:
    if sys.platform.startswith("linux") and not any(os.environ.get(k) for k in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")):
        return _fail("raums gui: no display (neither DISPLAY nor WAYLAND_DISPLAY is set): start it in a desktop "
                     "session or under xvfb-run, or use `raums solve` headless")
    from .app import run

    return run(a.scene, a.lang, preload=_gui_preload)


def _gui_preload() -> list:
    """The kernels' warm-up steps the window loads in the background (imported off the GUI thread)."""
    from .warmup import steps

    return steps()


COMMANDS = {
    "solve": _cmd_solve,
    "check": _cmd_check,
    "import-urdf": _cmd_import_urdf,
    "export-urdf": _cmd_export_urdf,
    "report": _cmd_report,
    "study": run_study_command,
    "gui": _cmd_gui,
}


_COMPILING = ("solve", "check", "report", "study", "import-urdf")  # the commands that run numba kernels


def _tell_compiling() -> None:
    from .kernel_cache import cache_dir

    folder = os.environ.get("NUMBA_CACHE_DIR") or cache_dir()
    print(f"raums: compiling the numerical kernels for this installation (once; a minute or more), "
          f"then kept in {folder}", file=sys.stderr, flush=True)


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    if args.command in _COMPILING and sys.stderr.isatty() and not getattr(args, "quiet", False):
        from .kernel_cache import on_first_compile

        on_first_compile(_tell_compiling)  # said on a terminal only: scripts read stderr for errors
    from .dynamics.common import DynamicsError
    from .model.validation import SceneError
    from .problems.errors import RunError

    try:
        return COMMANDS[args.command](args)
    except (SceneError, DynamicsError, RunError) as e:
        return _fail(str(e))
    except OSError as e:
        return _fail(f"{e.filename or ''}: {e.strerror or e}".lstrip(": "))
    except KeyboardInterrupt:
        return 130


def gui_main() -> int:
    """Entry point of ``raums-gui``."""
    return main(["gui", *sys.argv[1:]])


if __name__ == "__main__":
    sys.exit(main())

"""Command line: ``pig-exudyn modes STUDY.yaml`` and ``pig-exudyn calibrate CALIBRATION.yaml``.

Thin handlers over :mod:`pig_exudyn.workflows.modes` and :mod:`pig_exudyn.workflows.calibrate`, registered on the
main parser's subparsers by :func:`add_modes_commands`; :data:`MODES_COMMANDS` maps the command
names to their handlers. Bad input raises :class:`pig_exudyn.errors.ConfigError` (exit 2 in the
main CLI); a failed case or model evaluation gives exit 1.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from pig_exudyn.cli.checks import check_jobs
from pig_exudyn.cli.options import add_set_option, add_sweep_option

log = logging.getLogger("pig_exudyn")


def add_modes_commands(subparsers) -> None:
    """Register ``modes`` and ``calibrate`` on an ``argparse`` subparsers object."""
    modes = subparsers.add_parser("modes", help="eigenfrequencies and classified mode shapes of every case")
    modes.add_argument("study", type=Path)
    modes.add_argument("--out", type=Path, default=None, help="result folder (default results/<name>_modes)")
    modes.add_argument("--force", action="store_true", help="replace an existing result folder")
    add_set_option(modes)
    add_sweep_option(modes)
    modes.add_argument("--no-sliding", action="store_true", help="skip the damped modes at steady sliding")

    calibrate = subparsers.add_parser("calibrate", help="fit unstated parameters to the paper's numbers")
    calibrate.add_argument("calibration", type=Path)
    calibrate.add_argument("--out", type=Path, default=None, help="report folder (default results/<name>_calibration)")
    calibrate.add_argument("--jobs", type=int, default=1, help="worker processes, one model evaluation each")
    calibrate.add_argument("--force", action="store_true", help="replace an existing report folder and parameter set")
    calibrate.add_argument(
        "--parameters-dir",
        type=Path,
        default=None,
        help="folder for the new parameter set (default ./parameters, on the parameter-set "
        "search path; never the package's own folder)",
    )


def cmd_modes(args: argparse.Namespace) -> int:
    from pig_exudyn.config.study import load_study, parse_cli_overrides
    from pig_exudyn.config.study_cases import parse_cli_sweep
    from pig_exudyn.workflows.modes import run_modes_study

    study = load_study(args.study, parse_cli_overrides(args.overrides), parse_cli_sweep(args.sweeps))
    out = args.out or Path("results") / f"{study.name}_modes"
    summary = run_modes_study(study, out, force=args.force, sliding=not args.no_sliding)
    failed = [c for c in summary["cases"] if c["status"] != "ok"]
    for case in failed:
        print(f"pig-exudyn: case {case['name']} failed: {case['error']}", file=sys.stderr)
    print(f"{study.name}: modes of {len(summary['cases']) - len(failed)}/{len(summary['cases'])} case(s) -> {out}")
    return 1 if failed else 0


def cmd_calibrate(args: argparse.Namespace) -> int:
    from pig_exudyn.config.parameter_sets import lookup_note
    from pig_exudyn.workflows.calibrate import calibrate, load_calibration
    from pig_exudyn.workflows.calibration_output import check_outputs, parameter_file, write_calibration

    check_jobs(args.jobs)
    spec = load_calibration(args.calibration)
    out = args.out or Path("results") / f"{spec.name}_calibration"
    target = parameter_file(spec.name, args.parameters_dir)
    check_outputs(out, target, args.force, spec.name)  # before the work, not after
    note = lookup_note(spec.name, target)
    if note:
        log.warning("note: %s", note)
    result = calibrate(spec, jobs=args.jobs, progress=log.info)
    path = write_calibration(result, out, target.parent, force=args.force)
    print(
        f"{spec.name}: {result.evaluations} evaluations, weighted rms residual {100 * result.weighted_rms():.2f} % "
        f"-> {path}, report {out}"
    )
    return 0


MODES_COMMANDS = {"modes": cmd_modes, "calibrate": cmd_calibrate}

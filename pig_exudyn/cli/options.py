"""Options several subcommands share: ``--set`` and ``--sweep``, the two ways of choosing a study's cases' values.

``run``, ``validate``, ``modes`` and ``animate-modes`` all load a study with
:func:`pig_exudyn.config.study.load_study`: ``--set`` gives every case one value of a key the study does
not vary, ``--sweep`` varies a key (:mod:`pig_exudyn.config.study_cases`). One definition here keeps
their help and their destinations (``args.overrides``, ``args.sweeps``) the same on every command.
"""

from __future__ import annotations

SET_HELP = "override a dotted key for every case (not one the study varies: see --sweep)"


def add_set_option(command, help_text: str = SET_HELP) -> None:
    """Add ``--set KEY=VALUE`` (repeatable, into ``args.overrides``) to an ``argparse`` subcommand."""
    command.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE", help=help_text)


def add_sweep_option(command) -> None:
    """Add ``--sweep KEY=V1,V2`` (repeatable, into ``args.sweeps``) to an ``argparse`` subcommand."""
    command.add_argument(
        "--sweep",
        dest="sweeps",
        action="append",
        default=[],
        metavar="KEY=V1,V2",
        help="vary a dotted key (or parameters) over these values, e.g. --sweep drive.velocity='2 m/s,3 m/s': "
        "replaces the study's values of that key, or adds it to the product (pig_exudyn.config.study_cases)",
    )

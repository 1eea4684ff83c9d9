"""The file names of every result folder, defined once.

A study's result folder (``pig-exudyn run``)::

    summary.json             study, versions, config hash, one entry per case (results.summary)
    study.yaml               copy of the study file that produced it
    report.md, report.html   the study report, with its figures in report_figures/
    <case>/config.json       resolved SI configuration with the source of every value
    <case>/timeseries.csv    step-resolution time series (columns in SI, results.timeseries.COLUMNS)
    <case>/solution.sol      Exudyn binary solution file, when output.solution_file is true

A modes folder (``pig-exudyn modes``) holds ``modes.json``, ``modes.md`` and ``study.yaml``, with
the mode animations (``pig-exudyn animate-modes``) and their index beside them; a calibration
folder (``pig-exudyn calibrate``) holds ``calibration.yaml``, ``calibration.json`` and
``calibration.md``.
"""
from __future__ import annotations

from pathlib import Path

# ---------------------------------------------------------------- study folder
SUMMARY_FILE = "summary.json"        #: the study summary (:mod:`pig_exudyn.results.summary`)
STUDY_FILE = "study.yaml"            #: copy of the study (or modes study) file
REPORT_MD = "report.md"              #: the study report, markdown
REPORT_HTML = "report.html"          #: the study report, HTML
FIGURE_DIR = "report_figures"        #: folder of the report's PNG figures

# ---------------------------------------------------------------- case folder (one per case)
CONFIG_FILE = "config.json"          #: resolved configuration, dotted key -> {value, source}
TIMESERIES_FILE = "timeseries.csv"   #: the case's time series
SOLUTION_FILE = "solution.sol"       #: Exudyn binary solution file (output.solution_file: true)
ANIMATION_STEM = "animation"         #: default weld-passage animation: ``animation.<gif|mp4>``

# ---------------------------------------------------------------- modes folder
MODES_JSON = "modes.json"                      #: modes of every case
MODES_MD = "modes.md"                          #: their markdown report
MODE_ANIMATION_INDEX_MD = "modes_animation.md"      #: index of the mode animations
MODE_ANIMATION_INDEX_JSON = "modes_animation.json"  #: its machine-readable twin

# ---------------------------------------------------------------- calibration folder
CALIBRATION_SPEC = "calibration.yaml"   #: copy of the calibration file
CALIBRATION_JSON = "calibration.json"   #: fitted values, residuals, history
CALIBRATION_MD = "calibration.md"       #: its markdown report


def case_file(study_folder: Path, case: str, name: str) -> Path:
    """Path of file ``name`` (e.g. :data:`TIMESERIES_FILE`) in the folder of case ``case``."""
    return Path(study_folder) / case / name

"""The file names of every result folder, defined once.

A study's result folder (``pig-exudyn run``)::

    summary.json             study, versions, config hash, one entry per case (results.summary)
    study.yaml               copy of the study file that produced it
    report.md, report.html   the study report, with its figures in report_figures/
    summary.csv, summary.parquet   the tidy table: one row per case, every parameter and metric with its unit
    sweep_report.md, .html   the sweep report of a larger sweep or design, figures in sweep_figures/
    <case>/config.json       resolved SI configuration with the source of every value
    <case>/timeseries.parquet  step-resolution time series (columns in SI, results.timeseries.COLUMNS),
                             by output.timeseries: parquet (default), csv (timeseries.csv, the format
                             of older folders, still read) or none
    <case>/solution.sol      Exudyn binary solution file, when output.solution_file is true
    <case>/case.json         the case's summary entry, configuration hash and the size and SHA-256 of
                             each file above (results.integrity), written last: a case folder
                             without it, or whose files differ from it, is unfinished (results.study_folder)
    .pig-exudyn.lock         the PID of the run writing into the folder (while it runs)
    .partial/                cases being computed (removed by the next run)

A modes folder (``pig-exudyn modes``) holds ``modes.json``, ``modes.md`` and ``study.yaml``, with
the mode animations (``pig-exudyn animate-modes``) and their index beside them; a calibration
folder (``pig-exudyn calibrate``) holds ``calibration.yaml``, ``calibration.json`` and
``calibration.md``; a fidelity folder (``pig-exudyn fidelity``) ``fidelity.json`` with its page.
"""

from __future__ import annotations

from pathlib import Path

# ---------------------------------------------------------------- study folder
SUMMARY_FILE = "summary.json"  #: the study summary (:mod:`pig_exudyn.results.summary`)
STUDY_FILE = "study.yaml"  #: copy of the study (or modes study) file
REPORT_MD = "report.md"  #: the study report, markdown
REPORT_HTML = "report.html"  #: the study report, HTML
FIGURE_DIR = "report_figures"  #: folder of the report's PNG figures
TABLE_CSV = "summary.csv"  #: the tidy table of the study (one row per case), CSV
TABLE_PARQUET = "summary.parquet"  #: the same table, Parquet
SWEEP_REPORT_MD = "sweep_report.md"  #: the sweep report, markdown
SWEEP_REPORT_HTML = "sweep_report.html"  #: the sweep report, HTML
SWEEP_FIGURE_DIR = "sweep_figures"  #: folder of the sweep report's PNG figures
LOCK_FILE = ".pig-exudyn.lock"  #: PID of the run writing into the folder
STAGING_DIR = ".partial"  #: cases being computed, moved into place when finished

# ---------------------------------------------------------------- case folder (one per case)
CONFIG_FILE = "config.json"  #: resolved configuration, dotted key -> {value, source}
TIMESERIES_FILE = "timeseries.parquet"  #: the case's time series (results.timeseries)
TIMESERIES_CSV = "timeseries.csv"  #: the same as CSV (output.timeseries: csv; older result folders)
SOLUTION_FILE = "solution.sol"  #: Exudyn binary solution file (output.solution_file: true)
ANIMATION_STEM = "animation"  #: default weld-passage animation: ``animation.<gif|mp4>``
CASE_FILE = "case.json"  #: the case's summary entry, hash and file digests; it marks a finished case

#: the files ``pig-exudyn run`` writes into a case folder; any other file there (an animation) is kept
CASE_RUN_FILES = (CONFIG_FILE, TIMESERIES_FILE, TIMESERIES_CSV, SOLUTION_FILE, CASE_FILE)
#: the files and folders ``pig-exudyn run`` writes at the top of a study folder
STUDY_RUN_FILES = (
    SUMMARY_FILE,
    STUDY_FILE,
    REPORT_MD,
    REPORT_HTML,
    FIGURE_DIR,
    TABLE_CSV,
    TABLE_PARQUET,
    SWEEP_REPORT_MD,
    SWEEP_REPORT_HTML,
    SWEEP_FIGURE_DIR,
)

# ---------------------------------------------------------------- modes folder
MODES_JSON = "modes.json"  #: modes of every case
MODES_MD = "modes.md"  #: their markdown report
MODE_ANIMATION_INDEX_MD = "modes_animation.md"  #: index of the mode animations
MODE_ANIMATION_INDEX_JSON = "modes_animation.json"  #: its machine-readable twin

# ---------------------------------------------------------------- calibration folder
CALIBRATION_SPEC = "calibration.yaml"  #: copy of the calibration file
CALIBRATION_JSON = "calibration.json"  #: fitted values, residuals, history
CALIBRATION_MD = "calibration.md"  #: its markdown report

# ---------------------------------------------------------------- fidelity folder
FIDELITY_JSON = "fidelity.json"  #: every number of the fidelity page


def case_file(study_folder: Path, case: str, name: str) -> Path:
    """Path of file ``name`` (e.g. :data:`TIMESERIES_FILE`) in the folder of case ``case``.

    Parameters
    ----------
    study_folder : Path
        The study's result folder.
    case : str
        The case name (its folder's name).
    name : str
        The file name inside the case folder.

    Returns
    -------
    Path
        ``study_folder / case / name`` (not checked for existence).
    """
    return Path(study_folder) / case / name

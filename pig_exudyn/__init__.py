"""pig_exudyn: Exudyn multibody studies of a pipeline inspection gauge (PIG) passing a girth weld.

Data flows one way, one layer per step::

    study YAML --config--> validated SI PigConfig --model--> Exudyn system --simulate--> CaseResult
        --results--> result folder --analysis--> peaks, spectra, claims --report--> report.md/.html

The public API (imported lazily, so ``import pig_exudyn`` stays light and works without Exudyn):

* :func:`load_study` - a study YAML to validated cases (``pig_exudyn.config.study``);
* :func:`run_case` - build, preload and solve one configuration (``pig_exudyn.simulate.run``);
* :func:`peak_readings` - a solved case's peaks as its report gives them (``pig_exudyn.analysis.readings``);
* :func:`run_study` - every case of a study into a result folder (``pig_exudyn.workflows.study``);
* :func:`write_report` - the study report of a result folder (``pig_exudyn.report.study_report``);
* :func:`compute_modes` - modes at the preloaded equilibrium (``pig_exudyn.workflows.modes``);
* :func:`calibrate` - fit unstated parameters to targets (``pig_exudyn.workflows.calibrate``).
"""

from __future__ import annotations

import importlib

__version__ = "0.2.0"

_API = {
    "load_study": "pig_exudyn.config.study",
    "run_case": "pig_exudyn.simulate.run",
    "peak_readings": "pig_exudyn.analysis.readings",
    "run_study": "pig_exudyn.workflows.study",
    "write_report": "pig_exudyn.report.study_report",
    "compute_modes": "pig_exudyn.workflows.modes",
    "calibrate": "pig_exudyn.workflows.calibrate",
}

__all__ = ["__version__", *_API]


def __getattr__(name: str):
    if name in _API:
        return getattr(importlib.import_module(_API[name]), name)
    raise AttributeError(f"module 'pig_exudyn' has no attribute {name!r}")

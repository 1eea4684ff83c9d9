"""``pig-exudyn modes``: the modes of every case of a study into a result folder.

The linearisation and eigen-solution are :mod:`pig_exudyn.simulate.linearise`, the classification
and Table 2 matching :mod:`pig_exudyn.analysis.modal`, the markdown
:func:`pig_exudyn.report.text_reports.modes_markdown`; this module runs them case by case and
writes ``modes.json``, ``modes.md`` and a copy of the study.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from pig_exudyn.analysis.modal import RIGID_MODE_HZ, analysis_record, load_table2, modal_analysis, mode_shapes
from pig_exudyn.config.records import PigConfig
from pig_exudyn.config.study import Study
from pig_exudyn.errors import PigError
from pig_exudyn.report.text_reports import markdown_twin, modes_markdown
from pig_exudyn.results.modal import ModalAnalysis, ModeShapes
from pig_exudyn.simulate.linearise import LINEARISATION, eigen_solution
from pig_exudyn.simulate.mode_shapes import raw_mode_shapes

log = logging.getLogger("pig_exudyn")


def compute_modes(
    cfg: PigConfig, name: str = "case", *, sliding: bool = True, compare_exudyn: bool = True
) -> ModalAnalysis:
    """Linearise the full model at its preloaded equilibrium and classify its modes.

    Parameters
    ----------
    cfg : PigConfig
        Resolved SI configuration (the solver and output keys are not used).
    name : str
        Case name, carried into the result.
    sliding : bool
        Also compute the damped modes at steady sliding.
    compare_exudyn : bool
        Also run Exudyn's ``ComputeODE2Eigenvalues`` (no constraint geometric stiffness) for comparison.

    Returns
    -------
    ModalAnalysis
        The undamped modes [Hz] by frequency, named (:func:`pig_exudyn.analysis.modal.modal_analysis`),
        and the damped ones at sliding if asked for.

    Raises
    ------
    SimulationError
        The equilibrium or the eigenvalue computation failed, or a frequency is not finite.
    """
    return modal_analysis(eigen_solution(cfg, name, sliding=sliding, compare_exudyn=compare_exudyn))


def compute_mode_shapes(cfg: PigConfig, name: str = "case") -> ModeShapes:
    """The undamped modes of :func:`compute_modes` together with their shape vectors.

    Parameters
    ----------
    cfg : PigConfig
        The case.
    name : str
        Case name, carried along for titles and file names.

    Returns
    -------
    ModeShapes
        The named modes, their mass-normalised shapes over the ODE2 coordinates and the system at
        its equilibrium.

    Raises
    ------
    SimulationError
        The equilibrium or the eigen-solution failed, or a frequency is not finite.
    """
    return mode_shapes(raw_mode_shapes(cfg, name))


def run_modes_study(study: Study, out_dir: Path, *, force: bool = False, sliding: bool = True) -> dict[str, Any]:
    """Compute the modes of every case of ``study`` into ``out_dir`` (``modes.json``, ``modes.md``, ``study.yaml``).

    The folder is assembled in a hidden sibling and moved into place at the end; an existing folder
    is replaced only with ``force``. A case whose analysis fails is recorded, the others still run.

    Parameters
    ----------
    study : Study
        The loaded study.
    out_dir : Path
        The result folder.
    force : bool
        Replace an existing folder.
    sliding : bool
        Also compute the damped modes at steady sliding.

    Returns
    -------
    dict of str to any
        The content of ``modes.json``: study, provenance, linearisation, Table 2 and one record per case.

    Raises
    ------
    ConfigError
        ``out_dir`` may not be replaced (:func:`~pig_exudyn.results.out_folder.claim_out_folder`:
        it exists and ``force`` is False, or it is not a modes folder of this study); nothing is
        touched then.
    StorageError
        The disk filled up while the folder was written (an old folder is unchanged).
    """
    from pig_exudyn.results.files import write_json_atomic, write_result_folder
    from pig_exudyn.results.layout import MODES_JSON, MODES_MD, STUDY_FILE
    from pig_exudyn.results.out_folder import Owner, claim_out_folder
    from pig_exudyn.results.provenance import Provenance, study_hash

    out_dir = Path(out_dir)
    claim_out_folder(out_dir, "modes", force=force, owner=Owner(study.name, tuple(c.name for c in study.cases)))
    table2 = load_table2()
    records = [_case_modes(case, sliding) for case in study.cases]
    summary = {
        "study": study.name,
        "description": study.description,
        "parameter_set": study.parameter_set.name,
        **Provenance.now(study_hash(study)).record(),
        "linearisation": LINEARISATION,
        "rigid_mode_hz": RIGID_MODE_HZ,
        "table2_hz": list(table2.frequencies_hz),
        "table2_source": table2.source,
        "matching_rule": table2.matching_rule,
        "cases": records,
    }

    def write(staging: Path) -> None:
        (staging / STUDY_FILE).write_text(study.recorded_text(), encoding="utf-8")  # with --sweep: as it ran
        write_json_atomic(staging / MODES_JSON, summary)
        _write_modes_markdown(staging / MODES_MD, study.name, records, table2, summary)

    write_result_folder(out_dir, write)
    return summary


def _case_modes(case, sliding: bool) -> dict[str, Any]:
    """The modes record of one case, or its failure (the other cases still run)."""
    try:
        record = analysis_record(compute_modes(case.config, case.name, sliding=sliding))
    except PigError as exc:
        record = {"name": case.name, "status": "failed", "error": str(exc)}
    log.info("modes of case %s: %s", case.name, record["status"])
    return record


def _write_modes_markdown(path: Path, study_name: str, records: list, table2, summary: dict[str, Any]) -> None:
    """``modes.md`` of the study and its HTML twin."""
    from pig_exudyn.results.files import write_text_atomic

    write_text_atomic(
        path,
        modes_markdown(
            study_name,
            records,
            linearisation=LINEARISATION,
            matching_rule=table2.matching_rule,
            table2_hz=table2.frequencies_hz,
        ),
    )
    markdown_twin(
        path,
        f"Modes of study {study_name}",
        [
            ("study", study_name),
            ("created", summary.get("created", "")),
            ("config hash", summary.get("config_hash", "")),
        ],
    )

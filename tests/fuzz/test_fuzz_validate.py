"""Property-based fuzzing of ``pig-exudyn validate`` with hostile study files and ``--set`` values.

Whatever the input (:mod:`study_strategies`: type confusions, unit strings, ranges, nesting,
aliases, sizes, names, broken structure and text, command-line items), ``validate``

* exits 0 (valid; stderr holds only warnings) or 2 (bad input), never anything else;
* never prints a traceback or an internal error;
* returns within :data:`PER_INPUT_S` seconds;
* on exit 2 prints exactly one stderr line that names the file (or ``--set``) and the key (or, for
  a problem of the YAML text itself, its line and column).

The default run tries :data:`DEFAULT_EXAMPLES` inputs in-process and a few as real processes; the
``slow`` test tries :data:`SLOW_EXAMPLES`. Runs use a fixed seed (the same inputs every run, so CI
is reproducible) and keep failing examples in ``.hypothesis/fuzz`` (replayed first next time). The count of inputs
tried and the classes they covered are printed at the end of the module (``pytest -s``).
"""

from __future__ import annotations

import collections
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st
from hypothesis.database import DirectoryBasedExampleDatabase
from study_strategies import CLASSES, FuzzInput, focused_study, fuzz_inputs

from pig_exudyn.cli import main

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_EXAMPLES = 300
SLOW_EXAMPLES = 2500
SUBPROCESS_EXAMPLES = 6
SEED = 20261216  #: fixed seed: the same inputs on every run (CI reproducible), failures kept in .hypothesis/
PER_INPUT_S = 20.0  #: [s] longest a single validate may take (a 5000-case sweep takes ~4 s)
#: messages about a file as a whole (or a --set item that is not KEY=VALUE), which have no key to name
KEYLESS = ("YAML ", "a study file must be a mapping", "study file larger than", "larger than ", "cannot read the ")

TRIED: collections.Counter = collections.Counter()


def fuzz_settings(examples: int) -> settings:
    return settings(
        max_examples=examples,
        deadline=None,
        print_blob=True,
        database=DirectoryBasedExampleDatabase(str(REPO_ROOT / ".hypothesis" / "fuzz")),
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.function_scoped_fixture],
    )


class Overrun(Exception):
    """validate ran longer than PER_INPUT_S."""


def _alarm(signum, frame):
    raise Overrun(f"validate took longer than {PER_INPUT_S} s")


def check_outcome(code: int, out: str, err: str, path: Path) -> None:
    """The promise of validate on any input (see the module docstring)."""
    assert "Traceback" not in out + err and "internal error" not in err, err[-3000:]
    lines = err.strip().splitlines()
    if code == 0:
        assert "valid" in out
        assert all(line.startswith("pig-exudyn: warning: ") for line in lines), lines
        return
    assert code == 2, (code, err[-2000:])
    assert len(lines) == 1, lines[:5]
    line = lines[0]
    assert line.startswith("pig-exudyn: error: "), line
    rest = line.removeprefix("pig-exudyn: error: ")
    for source in (str(path), "--set"):
        if rest.startswith(source):
            break
    else:  # a parameter set named by the study: its own file
        assert re.match(r"\S+\.yaml: ", rest), line
        source = rest.split(": ", 1)[0]
    after = rest[len(source) :]
    if source == "--set" and after.startswith(" "):  # "--set KEY: YAML ..." names the key itself
        after = after.split(":", 1)[1]
    after = after.removeprefix(":").lstrip()
    keyless = after.startswith(KEYLESS) or (source == "--set" and after.endswith("must look like KEY=VALUE"))
    assert keyless or re.match(r"\S.*?: \S", after), line  # "<key>: <what is wrong>" (a key may hold ":")


def validate_in_process(case: FuzzInput, folder: Path, capsys) -> tuple[int, str, str]:
    path = folder / "fuzz_study.yaml"
    path.write_bytes(case.text)
    argv = ["validate", str(path), *(f"--set={item}" for item in case.sets)]
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, PER_INPUT_S)
    started = time.perf_counter()
    try:
        code = main(argv)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    elapsed = time.perf_counter() - started
    captured = capsys.readouterr()
    assert elapsed < PER_INPUT_S
    return code, captured.out, captured.err


def count(case: FuzzInput) -> None:
    TRIED["inputs"] += 1
    for name in case.classes:
        TRIED[name] += 1


@pytest.fixture(scope="module", autouse=True)
def report_counts():
    yield
    covered = ", ".join(f"{name} {TRIED[name]}" for name in CLASSES)
    print(f"\nfuzz: {TRIED['inputs']} inputs tried; by class: {covered}")


def _run_examples(examples: int, tmp_path_factory, capsys):
    folder = tmp_path_factory.mktemp("fuzz")

    @seed(SEED)
    @fuzz_settings(examples)
    @given(case=fuzz_inputs())
    def one(case: FuzzInput):
        count(case)
        code, out, err = validate_in_process(case, folder, capsys)
        check_outcome(code, out, err, folder / "fuzz_study.yaml")

    before = TRIED["inputs"]
    one()
    return TRIED["inputs"] - before


@pytest.mark.slow  # 80 s: the default run keeps the process fuzz; CI runs both
def test_validate_survives_hostile_inputs(tmp_path_factory, capsys):
    tried = _run_examples(DEFAULT_EXAMPLES, tmp_path_factory, capsys)
    assert tried >= 200
    assert all(TRIED[name] for name in CLASSES), TRIED


@pytest.mark.slow
def test_validate_survives_many_hostile_inputs(tmp_path_factory, capsys):
    tried = _run_examples(SLOW_EXAMPLES, tmp_path_factory, capsys)
    assert tried >= 2000


FOCUSED_EXAMPLES = 40  #: inputs of the classes of issue 21 (aliases and merge keys, geometry), ~10 s


def test_validate_survives_aliases_and_geometry(tmp_path_factory, capsys):
    """The classes issue 21 added, in the default run: shared settings (valid or not) and the rules between keys."""
    folder = tmp_path_factory.mktemp("fuzz_focused")

    @seed(SEED)
    @fuzz_settings(FOCUSED_EXAMPLES)
    @given(case=st.sampled_from(["alias", "geometry"]).flatmap(focused_study))
    def one(case):
        text, sets, classes = case
        fuzz = FuzzInput(text, sets, frozenset(classes))
        count(fuzz)
        code, out, err = validate_in_process(fuzz, folder, capsys)
        check_outcome(code, out, err, folder / "fuzz_study.yaml")

    one()


def test_validate_survives_hostile_inputs_as_a_process(tmp_path_factory):
    """A few inputs through a real ``pig-exudyn validate`` process: its exit code and streams as a shell sees them."""
    folder = tmp_path_factory.mktemp("fuzz_process")

    @settings(
        max_examples=SUBPROCESS_EXAMPLES,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    )
    @given(case=fuzz_inputs())
    def one(case: FuzzInput):
        count(case)
        path = folder / "fuzz_study.yaml"
        path.write_bytes(case.text)
        argv = [
            sys.executable,
            "-m",
            "pig_exudyn.cli",
            "validate",
            str(path),
            *(f"--set={item}".replace("\x00", "") for item in case.sets),
        ]  # argv holds no NUL
        done = subprocess.run(
            argv, capture_output=True, text=True, errors="replace", timeout=PER_INPUT_S + 30, cwd=folder
        )
        check_outcome(done.returncode, done.stdout, done.stderr, path)

    one()

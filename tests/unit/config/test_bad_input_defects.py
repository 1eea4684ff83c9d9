"""Bad study and parameter-set input through ``pig-exudyn validate``: one line, exit 2, file and key named.

One test (or one parametrized group) per defect of the input-robustness issue; the numbers in the
test names are the issue's. Every study here is validated in-process (no simulation).
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from pig_exudyn.cli import main
from pig_exudyn.config.names import MAX_NAME_LENGTH, RESERVED_CASE_NAMES
from pig_exudyn.config.parameter_sets import load_parameter_set
from pig_exudyn.config.resolve import resolve_config
from pig_exudyn.config.specs import PARAMETER_SPECS
from pig_exudyn.config.study import load_study, parse_cli_overrides
from pig_exudyn.config.units import to_si
from pig_exudyn.errors import MESSAGE_LIMIT, ConfigError

LOG_UNITS = ("dB", "dBm", "Np", "decade", "octave", "neper", "decibel")


def validate(capsys, path: Path, *args: str) -> tuple[int, str, list[str]]:
    code = main(["validate", str(path), *args])
    captured = capsys.readouterr()
    return code, captured.out, captured.err.strip().splitlines()


def study(tmp_path: Path, text: str, name: str = "study.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def one_line(code: int, err: list[str], source: str, key: str | None, *fragments: str) -> str:
    """The promised error: exit 2, one stderr line, naming the file (or option) and the key."""
    assert code == 2, err
    assert len(err) == 1, err
    line = err[0]
    assert line.startswith(f"pig-exudyn: error: {source}: " + (f"{key}: " if key else "")), line
    assert "Traceback" not in line and len(line) <= MESSAGE_LIMIT + 40
    for fragment in fragments:
        assert fragment in line, (fragment, line)
    return line


# ---------------------------------------------------------------- 1: logarithmic units


def _si_unit(key: str) -> str:
    return PARAMETER_SPECS[key].unit


QUANTITY_KEYS = sorted(k for k, s in PARAMETER_SPECS.items() if s.kind == "quantity")


@pytest.mark.parametrize("key", QUANTITY_KEYS)
def test_1_a_log_unit_inside_a_compound_unit_is_refused_for_every_key(paper_set, key):
    unit = _si_unit(key)
    for value in (
        f"150 dB*{unit}" if unit else "1 dB",
        f"1 {unit}/dB" if unit else "1 1/Np",
        f"2 Np*{unit}" if unit else "2 decade",
    ):
        with pytest.raises(ConfigError) as info:
            resolve_config(paper_set, {key: value}, sources=("s.yaml",))
        assert info.value.key == key and "logarithmic unit" in str(info.value), (value, str(info.value))


@pytest.mark.parametrize("unit", LOG_UNITS)
def test_1_a_log_unit_on_a_dimensionless_key_is_not_turned_into_a_ratio(unit):
    with pytest.raises(ConfigError, match="logarithmic unit"):
        to_si(f"1 {unit}", "", key="contact.mu_static")


def test_1_the_issue_reproductions_are_one_line(tmp_path, capsys):
    code, _, err = validate(capsys, study(tmp_path, "name: p\nset: {pipe.inner_diameter: 150 dB*mm}\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "pipe.inner_diameter", "'150 dB*mm'", "logarithmic")
    code, _, err = validate(capsys, study(tmp_path, "name: p\n"), "--set", "drive.velocity=1 m/s/dB")
    one_line(code, err, "--set", "drive.velocity", "logarithmic")
    code, _, err = validate(capsys, study(tmp_path, "name: p\nset: {contact.mu_static: 1 dB}\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "contact.mu_static", "logarithmic")


# ---------------------------------------------------------------- 2, 3, 15: the YAML reader


@pytest.mark.parametrize("depth", [33, 450, 5000])
def test_2_deep_nesting_is_one_line_in_a_file_and_in_set(tmp_path, capsys, depth):
    deep = "[" * depth + "]" * depth
    code, _, err = validate(capsys, study(tmp_path, f"name: p\nset: {{drive.velocity: {deep}}}\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), None, "nested deeper than")
    code, _, err = validate(capsys, study(tmp_path, "name: p\n"), "--set", f"drive.velocity={deep}")
    one_line(code, err, "--set drive.velocity", None, "nested deeper than")


@pytest.mark.parametrize("levels", [7, 9])  # 9**6 and 9**8 values expanded, past MAX_NODES
def test_3_an_alias_bomb_even_in_the_description_returns_at_once_in_one_short_line(tmp_path, capsys, levels):
    lines = ["  - &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    lines += [f"  - &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]" for i in range(1, levels)]
    path = study(tmp_path, "name: p\ndescription:\n" + "\n".join(lines) + "\n")
    started = time.perf_counter()
    code, _, err = validate(capsys, path)
    assert time.perf_counter() - started < 5.0
    line = one_line(code, err, str(path), None, "values (aliases expanded)")
    assert len(line) < 300


LONG = 100_000


@pytest.mark.parametrize(
    "text, key",
    [
        (f"name: p\nset: {{drive.velocity: '{'x' * LONG}'}}\n", "drive.velocity"),  # a long text
        ("name: p\nset: {drive.mode: [" + ", ".join(["1"] * 20_000) + "]}\n", "drive.mode"),  # a long list
        (f"name: p\nset: {{disc.segments: {'9' * 5000}}}\n", None),  # a huge number
        (f"name: p\nset: {{{'b' * LONG}: 1}}\n", None),  # a long key
        (f"name: {'a' * LONG}\n", "name"),  # a long name
        (f"name: p\nparameters: {'q' * LONG}\n", "parameters"),  # a long set name
        (f"name: p\ncases: [{{name: {'c' * LONG}}}]\n", "cases[0].name"),
        (f"name: p\ncompare: ['{'k' * LONG}']\n", None),
    ],
    ids=["text", "list", "number", "key", "name", "set-name", "case-name", "compare"],
)
def test_3_echoed_values_are_shortened(tmp_path, capsys, text, key):
    code, _, err = validate(capsys, study(tmp_path, text))
    line = one_line(code, err, str(tmp_path / "study.yaml"), key)
    assert len(line) < 1500, len(line)


def test_15_duplicate_keys_are_refused_at_every_level(tmp_path, capsys):
    for text, dup in [
        ("name: a\nname: b\n", "'name'"),
        ("name: a\nset: {weld.height: 1 mm, weld.height: 2 mm}\n", "'weld.height'"),
        ("name: a\ncases: [{name: x, name: y}]\n", "'name'"),
    ]:
        code, _, err = validate(capsys, study(tmp_path, text))
        one_line(code, err, str(tmp_path / "study.yaml"), None, f"duplicate key {dup}")


# ---------------------------------------------------------------- 4: sweep size


def _count_resolutions(monkeypatch) -> list[object]:
    """Record every case the study loader resolves (a list that stays empty if none is)."""
    import pig_exudyn.config.study as study_module

    calls: list[object] = []

    def counting(*args, **kwargs):
        calls.append(args)
        return resolve_config(*args, **kwargs)

    monkeypatch.setattr(study_module, "resolve_config", counting)
    return calls


def test_4_a_huge_sweep_is_refused_before_it_is_expanded(tmp_path, capsys, monkeypatch):
    keys = ["drive.velocity", "weld.height", "contact.mu_static", "disc.k_radial", "body.mass"]
    text = "name: p\nsweep:\n" + "".join(f"  {k}: [{', '.join(['1'] * 100)}]\n" for k in keys)
    resolved = _count_resolutions(monkeypatch)
    code, _, err = validate(capsys, study(tmp_path, text))
    assert resolved == []  # refused from the sweep's shape: no case was resolved
    one_line(code, err, str(tmp_path / "study.yaml"), "sweep", "10000000000 cases", "limit of 5000")


def test_4_a_huge_cases_list_is_refused_before_any_case_is_resolved(tmp_path, capsys, monkeypatch):
    cases = ", ".join(f"{{name: c{i}}}" for i in range(5001))
    resolved = _count_resolutions(monkeypatch)
    code, _, err = validate(capsys, study(tmp_path, f"name: p\ncases: [{cases}]\n"))
    assert resolved == []  # refused from the list's length: no case was resolved
    one_line(code, err, str(tmp_path / "study.yaml"), "cases", "limit of 5000")


@pytest.mark.slow  # 5000 cases resolved: in CI, not in a plain pytest
def test_4_a_sweep_at_the_limit_validates_in_bounded_time(tmp_path, capsys, monkeypatch):
    velocities = ", ".join(f"{1 + 0.001 * i:.3f} m/s" for i in range(100))
    heights = ", ".join(f"{1 + 0.01 * i:.2f} mm" for i in range(50))
    path = study(tmp_path, f"name: p\nsweep: {{drive.velocity: [{velocities}], weld.height: [{heights}]}}\n")
    import pig_exudyn.config.units as units_module

    conversions: list[object] = []
    convert = units_module._conversion

    def counting(value, si_unit):
        conversions.append(value)
        return convert(value, si_unit)

    units_module._cached_conversion.cache_clear()
    monkeypatch.setattr(units_module, "_conversion", counting)
    code, out, _ = validate(capsys, path)
    assert code == 0 and "5000 case(s)" in out
    # bounded work: each distinct value text is converted once, not once per case (5000 cases)
    swept = [v for v in conversions if isinstance(v, str) and (v.endswith(" m/s") or v.endswith(" mm"))]
    assert len(set(swept)) >= 150 and len(swept) == len(set(swept))


# ---------------------------------------------------------------- 7, 8: names that lose a run


@pytest.mark.parametrize(
    "name",
    [
        *RESERVED_CASE_NAMES,
        "Summary.JSON",
        "REPORT.md",
        ".hidden",
        "..",
        ".",
        "-v",
        "con",
        "NUL.txt",
        "a/b",
        "../x",
        "a b",
    ],
)
def test_7_reserved_and_unsafe_case_names_are_refused(tmp_path, capsys, name):
    code, _, err = validate(capsys, study(tmp_path, f"name: p\ncases: [{{name: '{name}'}}]\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "cases[0].name")


def test_7_the_reserved_names_are_every_name_the_package_writes_at_the_top_of_a_study_folder():
    from pig_exudyn.report.html import ASSET_DIR
    from pig_exudyn.report.study_report import FIRST_SCREEN_PNG
    from pig_exudyn.results import layout

    top = {getattr(layout, n) for n in dir(layout) if n.isupper() and isinstance(getattr(layout, n), str)}
    top -= {
        layout.CONFIG_FILE,
        layout.TIMESERIES_FILE,
        layout.TIMESERIES_CSV,
        layout.SOLUTION_FILE,
        layout.CASE_FILE,
        layout.ANIMATION_STEM,
    }
    top |= {ASSET_DIR, FIRST_SCREEN_PNG}
    assert top <= set(RESERVED_CASE_NAMES), top - set(RESERVED_CASE_NAMES)


@pytest.mark.parametrize("name", [".x", "-x", "a/b", "summary json"])
def test_7_unsafe_study_names_are_refused(tmp_path, capsys, name):
    code, _, err = validate(capsys, study(tmp_path, f"name: '{name}'\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "name", "not a valid folder name")


def test_8_over_long_names_are_refused_and_the_longest_allowed_is_valid(tmp_path, capsys):
    code, _, err = validate(capsys, study(tmp_path, f"name: {'s' * 238}\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "name", f"more than the {MAX_NAME_LENGTH}")
    code, _, err = validate(capsys, study(tmp_path, f"name: p\ncases: [{{name: {'c' * 256}}}]\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "cases[0].name", f"more than the {MAX_NAME_LENGTH}")
    code, _, err = validate(capsys, study(tmp_path, f"name: {'s' * 100}\ncases: [{{name: {'c' * 100}}}]\n"))
    assert code == 0 and err == []


def test_8_a_sweep_whose_case_names_grow_too_long_is_refused(tmp_path, capsys):
    values = ", ".join(f"'{i}{'0' * 95} mm'" for i in range(1, 3))
    code, _, err = validate(capsys, study(tmp_path, f"name: p\nsweep: {{body.front_mark: [{values}]}}\n"))
    one_line(code, err, str(tmp_path / "study.yaml"), "sweep", "more than the 100")


# ---------------------------------------------------------------- 13, 14: layers


def test_13_a_cross_field_error_blames_the_key_the_user_changed_in_its_file(tmp_path, capsys):
    path = study(tmp_path, "name: p\nset: {contact.mu_static: 0.1}\n")
    code, _, err = validate(capsys, path)
    one_line(
        code,
        err,
        str(path),
        "contact.mu_static",
        "must not exceed contact.mu_static",
        "contact.mu_dynamic from paper.yaml",
    )
    code, _, err = validate(capsys, study(tmp_path, "name: p\n", "p.yaml"), "--set", "solver.end_time=1e-5 s")
    one_line(code, err, "--set", "solver.end_time", "must be smaller than solver.end_time")


def test_13_the_latest_layer_is_blamed_between_set_cases_and_set_option(tmp_path, capsys):
    path = study(tmp_path, "name: p\nset: {weld.length: 12 mm}\ncases: [{name: a, set: {weld.height: 6.5 mm}}]\n")
    code, _, err = validate(capsys, path)
    one_line(code, err, str(path), "weld.height", "height < length/2")  # the case's value, not the set's length
    path = study(tmp_path, "name: p\nset: {weld.length: 12 mm}\ncases: [{name: a, set: {weld.height: 5.5 mm}}]\n")
    assert validate(capsys, path)[0] == 0
    code, _, err = validate(capsys, path, "--set", "weld.length=10 mm")
    one_line(code, err, "--set", "weld.length", "height < length/2")


def test_13_a_derived_parameter_set_is_blamed_in_its_own_file(tmp_path, capsys):
    (tmp_path / "mine.yaml").write_text(
        "name: mine\nbase: paper\nparameters:\n  contact: {mu_static: {value: 0.1, source: measured}}\n"
    )
    code, _, err = validate(capsys, study(tmp_path, "name: p\nparameters: mine\n", "p.yaml"))
    one_line(code, err, str(tmp_path / "mine.yaml"), "contact.mu_static", "must not exceed")


def test_13_a_changed_exponent_blames_the_exponent_not_the_inherited_stiffness(tmp_path, capsys):
    path = study(tmp_path, "name: p\nset: {contact.law: impact, contact.exponent: 1.5}\n")
    code, _, err = validate(capsys, path)
    one_line(code, err, str(path), "contact.exponent", "N/m^1.5", "contact.stiffness")


def test_14_the_same_key_in_set_and_solver_is_refused_as_ambiguous(tmp_path, capsys):
    for value in ("false", "1e-4 s"):
        path = study(tmp_path, f"name: p\nset: {{solver.step: {value}}}\nsolver: {{step: 2e-4 s}}\n")
        code, _, err = validate(capsys, path)
        one_line(code, err, str(path), "solver.step", "both in set: and in solver:")


@pytest.mark.parametrize(
    "text, args, source, key",
    [
        (
            "name: p\nset: {drive.velocity: fast}\ncases: [{name: a, set: {drive.velocity: 1 m/s}}]\n",
            (),
            None,
            "drive.velocity",
        ),
        ("name: p\nset: {solver.end_time: banana}\n", ("--set", "solver.end_time=0.1 s"), None, "solver.end_time"),
        ("name: p\nsolver: {step: -1 s}\n", ("--set", "solver.step=1e-5 s"), None, "solver.step"),
        (
            "name: p\nset: {body.mass: 3 kg}\n",
            ("--set", "body.mass=heavy", "--set", "body.mass=3 kg"),
            "--set",
            "body.mass",
        ),
    ],
)
def test_14_a_value_shadowed_by_a_later_layer_is_still_checked(tmp_path, capsys, text, args, source, key):
    path = study(tmp_path, text)
    code, _, err = validate(capsys, path, *args)
    if source == "--set":  # two --set of one key: the last wins, and the first is never read
        assert code == 0
        return
    one_line(code, err, source or str(path), key)


def test_14_a_broken_parameter_set_value_is_checked_even_when_a_study_replaces_it(tmp_path, capsys):
    (tmp_path / "mine.yaml").write_text(
        "name: mine\nbase: paper\nparameters:\n  body: {mass: {value: 3 klg, source: a typo}}\n"
    )
    code, _, err = validate(capsys, study(tmp_path, "name: p\nparameters: mine\nset: {body.mass: 3 kg}\n", "p.yaml"))
    one_line(code, err, str(tmp_path / "mine.yaml"), "body.mass", "unknown unit")


# ---------------------------------------------------------------- 16: physically meaningless values


@pytest.mark.parametrize(
    "setting, key, fragment",
    [
        ("solver.end_time: 1e9 s", "solver.end_time", "physical range"),
        ("solver.step: 1e-15 s", "solver.step", "physical range"),
        ("solver.output_step: 5 s", "solver.output_step", "at least 10 output rows"),
        ("{weld.height: 30 mm, weld.length: 100 mm}", "weld.height", "cannot be climbed"),
        ("{weld.height: 19.8 mm, weld.length: 100 mm}", "weld.height", "cannot be climbed"),
        ("body.com_offset: 10 m", "body.com_offset", "lies within it"),
        ("disc.interference: 19 mm", "disc.interference", "half of disc.rod_length"),
        ("body.mass: 1e-30 kg", "body.mass", "physical range"),
        ("disc.rod_mass: 1e-12 kg", "disc.rod_mass", "physical range"),
        ("environment.gravity: 1e6 m/s^2", "environment.gravity", "physical range"),
        ("drive.velocity: 1000 m/s", "drive.velocity", "physical range"),
        ("{solver.end_time: 100 s, solver.step: 1e-7 s}", "solver.end_time", "steps, more than"),
    ],
)
def test_16_physically_meaningless_values_are_refused_with_their_reason(tmp_path, capsys, setting, key, fragment):
    body = setting[1:-1] if setting.startswith("{") else setting
    path = study(tmp_path, f"name: p\nset: {{{body}}}\n")
    code, _, err = validate(capsys, path)
    line = one_line(code, err, str(path), key, fragment)
    assert "(" in line  # the reason is stated


@pytest.mark.parametrize(
    "setting, fragment",
    [
        ("environment.gravity: 20 m/s^2", "not Earth's"),
        ("solver.step: 1e-3 s", "fewer than 10 steps"),
        ("{weld.height: 9.8 mm, weld.length: 30 mm}", "more than 60 degrees"),
    ],
)
def test_16_doubtful_values_are_allowed_with_a_warning(tmp_path, capsys, setting, fragment):
    body = setting[1:-1] if setting.startswith("{") else setting
    path = study(tmp_path, f"name: p\nset: {{{body}, solver.schedule: fixed}}\n")
    code, out, err = validate(capsys, path)
    assert code == 0 and "valid" in out
    assert len(err) == 1 and err[0].startswith("pig-exudyn: warning: every case: ") and fragment in err[0], err
    assert any(fragment in w for w in load_study(path).cases[0].warnings)


def test_16_the_shipped_defaults_have_no_warning(paper_set, studies_dir):
    from pig_exudyn.config.fidelity_spec import is_fidelity_file

    for path in studies_dir.glob("*.yaml"):
        if "calibrat" in path.name or is_fidelity_file(path):  # calibration and fidelity files are no studies
            continue
        for case in load_study(path).cases:
            assert case.warnings == (), (path.name, case.name, case.warnings)


# ---------------------------------------------------------------- 18: malformed parameter sets


@pytest.mark.parametrize(
    "files, source, key, fragment",
    [
        (
            {"a": "name: a\nbase: b\nparameters: {}\n", "b": "name: b\nbase: a\nparameters: {}\n"},
            "b.yaml",
            "base",
            "a -> b -> a loops",
        ),
        ({"a": "name: a\nbase: a\nparameters: {}\n"}, "a.yaml", "base", "loops"),
        ({"a": "name: a\nbase: nowhere\nparameters: {}\n"}, "a.yaml", "base", "unknown parameter set 'nowhere'"),
        ({"a": "name: a\nbase: [paper]\nparameters: {}\n"}, "a.yaml", "base", "must name a parameter set"),
        (
            {"a": "name: a\nbase: paper\nparameters: {body: {mass: {value: 3 kg}}}\n"},
            "a.yaml",
            "body.mass",
            "needs value and source",
        ),
        ({"a": "name: a\nbase: paper\nparameters: {body: {mass: 3 kg}}\n"}, "a.yaml", "body.mass", "needs value"),
        (
            {"a": "name: a\nbase: paper\nparameters: {body: {mass: {value: 3 kg, source: [x]}}}\n"},
            "a.yaml",
            "body.mass.source",
            "must be a text",
        ),
        ({"a": "name: a\nbase: paper\nparameters: {body: [1, 2]}\n"}, "a.yaml", "body", "must be a mapping"),
        ({"a": ""}, "a.yaml", None, "must be a mapping with parameters"),
        ({"a": "[1, 2]\n"}, "a.yaml", None, "must be a mapping with parameters"),
        ({"a": "name: a\nparameters: [1]\n"}, "a.yaml", None, "must be a mapping with parameters"),
        ({"a": "name: a\nparameters: {}\n"}, "a.yaml", "parameters", "lacks"),
        (
            {"a": "name: a\nbase: paper\nparameters: {bdy: {mass: {value: 3 kg, source: x}}}\n"},
            "a.yaml",
            "bdy.mass",
            "did you mean body.mass",
        ),
    ],
)
def test_18_malformed_parameter_sets_are_one_line_naming_the_set_file(tmp_path, capsys, files, source, key, fragment):
    for name, text in files.items():
        (tmp_path / f"{name}.yaml").write_text(text)
    code, _, err = validate(capsys, study(tmp_path, "name: p\nparameters: a\n", "p.yaml"))
    one_line(code, err, str(tmp_path / source), key, fragment)


# ---------------------------------------------------------------- 20: quirks


@pytest.mark.parametrize(
    "text, key, fragment",
    [
        ("name: p\ncompare: 0\n", "compare", "must be a list of dotted keys"),
        ("name: p\ncompare: false\n", "compare", "must be a list of dotted keys"),
        ("name: p\ncompare: ''\n", "compare", "must be a list of dotted keys"),
        ("name: null\n", "name", "must be a non-empty string"),
        ("name: p\ncases: [{name: null}]\n", "cases[0].name", "must be a non-empty string"),
        ("name: p\ncases: [{name: ''}]\n", "cases[0].name", "must be a non-empty string"),
        ("name: p\nset: {drive.mode: no}\n", "drive.mode", "'no' is not allowed; choose one of"),
        ("name: p\nset: {output.energy: yes}\n", "output.energy", "'yes' is not allowed; use true or false"),
        ("name: p\nset: {solver.end_time: 1:00}\n", "solver.end_time", "'1:00' is not a number"),
    ],
)
def test_20_quirks_are_clear_messages(tmp_path, capsys, text, key, fragment):
    path = study(tmp_path, text)
    code, _, err = validate(capsys, path)
    one_line(code, err, str(path), key, fragment)


def test_20_yaml_1_2_integers_are_decimal(tmp_path):
    path = study(tmp_path, "name: p\nset: {disc.segments: 010}\n")
    assert load_study(path).cases[0].config.disc.segments == 10


def test_20_set_values_are_yaml_1_2_too():
    assert parse_cli_overrides(["disc.segments=010", "drive.mode=no", "solver.end_time=1:00"]) == {
        "disc.segments": 10,
        "drive.mode": "no",
        "solver.end_time": "1:00",
    }


def test_20_config_sources_name_the_layer_that_set_each_value(tmp_path):
    path = study(
        tmp_path, "name: p\nset: {weld.height: 2 mm}\nsolver: {end_time: 0.5 s}\nsweep: {drive.velocity: [1.5 m/s]}\n"
    )
    case = load_study(path, parse_cli_overrides(["body.mass=3 kg"])).cases[0]
    sources = case.value_sources()
    assert sources["weld.height"] == "study set: '2 mm'"
    assert sources["solver.end_time"] == "study solver: '0.5 s'"
    assert sources["drive.velocity"] == "study sweep: '1.5 m/s'"
    assert sources["body.mass"] == "--set: '3 kg'"
    assert sources["disc.segments"] == load_parameter_set("paper").sources["disc.segments"]
    explicit = study(tmp_path, "name: q\ncases: [{name: a, set: {drive.velocity: 2 m/s}}]\n", "q.yaml")
    assert load_study(explicit).cases[0].value_sources()["drive.velocity"] == "study cases: '2 m/s'"

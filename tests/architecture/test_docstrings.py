"""The curated API's docstrings: numpy style, Parameters and Returns, a unit on every physical parameter.

The names checked are ``pig_exudyn.__all__`` without ``__version__``, the one list the
documentation's API page (``docs/conf.py``) reads too. The check is numpydoc's own validator
(:func:`numpydoc.validate.validate`): it parses the docstring with the parser Sphinx renders it with
and compares it with the real signature, so a parameter added to a function but not to its
docstring fails here. (ruff's pydocstyle rules under ``convention = "numpy"`` check the layout only:
that convention switches D417, "every argument documented", off.)
"""

from __future__ import annotations

import inspect
import re
import typing

import pytest

import pig_exudyn

numpydoc_validate = pytest.importorskip("numpydoc.validate", reason="numpydoc is a docs dependency (.[docs])")


def public_api() -> list[str]:
    """The curated names: ``pig_exudyn.__all__`` without the version (docs/conf.py renders the same list)."""
    return [n for n in pig_exudyn.__all__ if n != "__version__"]


#: numpydoc checks that every curated function must pass: a docstring (GL08), a one-line summary
#: (SS01-SS03, SS05), every parameter documented (PR01), none unknown (PR02), each with a type and a
#: description (PR04, PR07), a Returns section (RT01) with a description (RT03), sections in order (GL07)
REQUIRED = ("GL07", "GL08", "SS01", "SS02", "SS03", "SS05", "PR01", "PR02", "PR04", "PR07", "RT01", "RT03")

#: a parameter annotated with one of these is a physical number: its description needs ``[unit]``
PHYSICAL_TYPES = ("float", "ndarray", "np.ndarray")
UNIT = re.compile(r"\[[^\]]+\]")


def _function(name: str):
    return getattr(pig_exudyn, name)


def _qualified(name: str) -> str:
    return f"{_function(name).__module__}.{name}"


def physical_parameters_without_unit(func) -> list[str]:
    """Parameters of ``func`` annotated as a float or array whose docstring line has no ``[unit]``.

    Parameters
    ----------
    func : callable
        A documented function.

    Returns
    -------
    list of str
        The names of the offending parameters ("[-]" marks a dimensionless number).
    """
    from numpydoc.docscrape import FunctionDoc

    hints = typing.get_type_hints(func) if not isinstance(func, type) else {}
    described = {p.name.split(":")[0].strip(): " ".join(p.desc) for p in FunctionDoc(func)["Parameters"]}
    missing = []
    for name in inspect.signature(func).parameters:
        annotation = str(hints.get(name, ""))
        if any(re.search(rf"\b{re.escape(kind)}\b", annotation) for kind in PHYSICAL_TYPES):
            if not UNIT.search(described.get(name, "")):
                missing.append(name)
    return missing


def test_the_checked_names_are_the_curated_api():
    assert public_api() == list(pig_exudyn._API)


@pytest.mark.parametrize("name", public_api())
def test_curated_docstring_is_numpy_style(name):
    result = numpydoc_validate.validate(_qualified(name))
    problems = [f"{code}: {message}" for code, message in result["errors"] if code in REQUIRED]
    assert not problems, f"pig_exudyn.{name}: " + "; ".join(problems)


@pytest.mark.parametrize("name", public_api())
def test_curated_physical_parameters_carry_a_unit(name):
    assert physical_parameters_without_unit(_function(name)) == []


def _good(end_time: float, name: str = "x") -> float:
    """Return the end time.

    Parameters
    ----------
    end_time : float
        Simulated time [s].
    name : str
        A name.

    Returns
    -------
    float
        The end time [s].
    """
    return end_time


def _bad(end_time: float, velocity: float) -> float:
    """Return the end time.

    Parameters
    ----------
    end_time : float
        Simulated time.
    velocity : float
        Speed [m/s].

    Returns
    -------
    float
        The end time [s].
    """
    return end_time


def test_the_unit_rule_catches_a_missing_unit():
    assert physical_parameters_without_unit(_good) == []
    assert physical_parameters_without_unit(_bad) == ["end_time"]

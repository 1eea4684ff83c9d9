"""Grid (step-size) convergence of a reported number: Richardson extrapolation and Roache's GCI.

A peak read from a simulation is a function of the time step, f(h) = f_0 + C h^p + ... . From three
steps h1 < h2 < h3 (any ratios; Celik et al. 2008, J. Fluids Eng. 130, 078001, procedure for
non-uniform refinement) this module estimates

* the observed order p (fixed-point iteration of ``p = |ln|e32/e21| + q(p)| / ln r21`` with
  ``q(p) = ln((r21^p - s)/(r32^p - s))``, ``s = sign(e32/e21)``, ``e21 = f2 - f1``),
* the Richardson extrapolate ``f_ext = (r21^p f1 - f2) / (r21^p - 1)``,
* Roache's grid convergence index of the finest step, ``GCI21 = Fs |e21/f1| / (r21^p - 1)``, Fs = 1.25
  (Roache 1998, for three or more grids), and of the next, ``GCI32``;
* the asymptotic-range check: the fourth step's difference ``f4 - f3`` over the one the finest
  triple's power law predicts, ``(f3 - f2)(h4^p - h3^p)/(h3^p - h2^p)``; 1 in the asymptotic range
  (accepted within ``asymptotic_tolerance``). With three steps the usual ``GCI32 / (r^p GCI21)`` is 1
  by construction, so the check needs a fourth step.

When the two finest steps agree within the noise floor (:data:`NOISE_FLOOR_FRACTION` of the
tolerance, unless given), the number has converged below what a
step change can show: no order is observable (the differences are scatter), the finest value is the
reference and each step's error is its difference from it. Contact peaks behave so: once the step
resolves the contact they stop moving, rather than following a clean power law.

The verdict is "converged to X % at h = ..." for the coarsest step whose estimated error
``|f(h) - f_ext| / |f_ext|`` is within the tolerance (it and every finer step), or "not converged:
refine" when the finest difference is above the noise floor and the order is not observable
(oscillating or diverging values), outside a plausible range, or the asymptotic check fails. The
recommendation is a step that was run, never the extrapolate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from pig_exudyn.errors import AnalysisError

SAFETY_FACTOR = 1.25  #: Roache's Fs for studies of three or more steps
ORDER_RANGE = (0.3, 6.0)  #: observed orders outside this are not trusted (Celik et al. 2008)
#: [-] accepted ``abs(ratio - 1)`` of the asymptotic ratio (measured over predicted fourth-step difference)
ASYMPTOTIC_TOLERANCE = 0.25
#: [-] the noise floor as a fraction of the accepted error: differences between the finest steps below
#: a tenth of the tolerance are below what the verdict has to resolve. Measured scatter of converged
#: contact peaks (results/step_convergence, impact law): the finest two steps 0.14 % apart at most
#: (3.5 m/s axial), generalized-alpha against trapezoidal 0.06 %; Newton's relative tolerance is 1e-6
NOISE_FLOOR_FRACTION = 0.1


@dataclass(frozen=True)
class GridConvergence:
    """Convergence of one number over a step ladder (SI steps, the number in its own unit)."""

    steps: tuple[float, ...]  #: [s] ascending (finest first)
    values: tuple[float, ...]  #: the number at each step
    order: float | None  #: observed order p (None: not observable)
    extrapolated: float | None  #: Richardson extrapolate f_ext
    gci_fine: float | None  #: GCI of the finest step [-] (relative)
    gci_coarse: float | None  #: GCI of the second step [-]
    asymptotic_ratio: float | None  #: measured / predicted fourth-step difference; 1 in the asymptotic range
    errors: tuple[float | None, ...]  #: estimated relative error of each step vs f_ext [-]
    tolerance: float  #: [-] the accepted relative error
    recommended_step: float | None  #: [s] the coarsest step within tolerance (None: not converged)
    reason: str  #: why, in one line

    @property
    def converged(self) -> bool:
        """True if a step within the tolerance is recommended (:attr:`recommended_step` is not None)."""
        return self.recommended_step is not None

    @property
    def verdict(self) -> str:
        """The verdict in one line: ``converged to X % at h = H s``, or ``not converged: refine (reason)``."""
        if self.converged:
            error = self.errors[self.steps.index(self.recommended_step)] or 0.0
            return f"converged to {100 * error:.2g} % at h = {self.recommended_step:g} s"
        return f"not converged: refine ({self.reason})"


def grid_convergence(
    steps: Sequence[float],
    values: Sequence[float],
    *,
    tolerance: float = 0.02,
    asymptotic_tolerance: float = ASYMPTOTIC_TOLERANCE,
    noise_floor: float | None = None,
) -> GridConvergence:
    """Richardson extrapolation and GCI of ``values`` over ``steps`` (at least three distinct steps).

    Parameters
    ----------
    steps : sequence of float
        Time steps [s], any order; the three finest are used for the order and the extrapolate.
    values : sequence of float
        The number (e.g. a peak in g) read at each step.
    tolerance : float
        Accepted relative error [-] of a recommended step against the extrapolate.
    asymptotic_tolerance : float
        Accepted deviation of the asymptotic-range ratio from 1 [-].
    noise_floor : float, optional
        Relative difference of the two finest steps below which the number counts as converged [-];
        default :data:`NOISE_FLOOR_FRACTION` x ``tolerance``.

    Returns
    -------
    GridConvergence
        The observed order, extrapolate, GCIs, per-step errors and the recommended step (None when
        not converged), with the reason.

    Raises
    ------
    AnalysisError
        Fewer than three distinct steps.
    """
    if noise_floor is None:
        noise_floor = NOISE_FLOOR_FRACTION * tolerance
    pairs = sorted(zip(map(float, steps), map(float, values)))
    if len(pairs) < 3 or len({h for h, _ in pairs}) < 3:
        raise AnalysisError("grid convergence needs at least three distinct steps")
    hs, fs = tuple(h for h, _ in pairs), tuple(f for _, f in pairs)
    (h1, f1), (h2, f2), (h3, f3) = pairs[:3]
    e21, e32 = f2 - f1, f3 - f2
    unobservable = _no_order_observable(hs, fs, pairs, noise_floor, tolerance)
    if unobservable is not None:
        return unobservable
    order = _observed_order(h2 / h1, h3 / h2, e21, e32)
    if order is None or not ORDER_RANGE[0] <= order <= ORDER_RANGE[1]:
        shown = "oscillating" if e32 / e21 < 0 else f"order {order:.2g}" if order else "no order"
        return _result(
            hs, fs, order, None, None, None, None, tolerance, f"{shown}, outside {ORDER_RANGE[0]}-{ORDER_RANGE[1]}"
        )
    return _extrapolated(hs, fs, pairs, order, tolerance, asymptotic_tolerance)


def _no_order_observable(hs, fs, pairs, noise_floor: float, tolerance: float) -> GridConvergence | None:
    """The result when the finest steps agree within the noise floor or diverge; None otherwise."""
    (h1, f1), (h2, f2), (h3, f3) = pairs[:3]
    scale = max(abs(f1), abs(f2), abs(f3), 1e-300)
    e21, e32 = f2 - f1, f3 - f2
    if abs(e21) <= noise_floor * scale:
        return _result(
            hs,
            fs,
            None,
            f1,
            None,
            None,
            None,
            tolerance,
            f"the finest two steps agree within the {100 * noise_floor:g} % noise floor "
            "(no order observable; errors against the finest step)",
        )
    if e32 / e21 > 0 and abs(e21) >= abs(e32):
        return _result(
            hs,
            fs,
            None,
            None,
            None,
            None,
            None,
            tolerance,
            f"diverging: the finest difference {abs(e21 / f1):.2%} is not smaller than the next {abs(e32 / f2):.2%}",
        )
    return None


def _extrapolated(hs, fs, pairs, order: float, tolerance: float, asymptotic_tolerance: float) -> GridConvergence:
    """Richardson extrapolate and GCIs for an observed ``order``; the asymptotic range checked with a fourth step."""
    (h1, f1), (h2, f2), (h3, f3) = pairs[:3]
    e21, e32 = f2 - f1, f3 - f2
    r21p, r32p = (h2 / h1) ** order, (h3 / h2) ** order
    extrapolated = (r21p * f1 - f2) / (r21p - 1.0)
    gci_fine = SAFETY_FACTOR * abs(e21 / f1) / (r21p - 1.0) if f1 else math.inf
    gci_coarse = SAFETY_FACTOR * abs(e32 / f2) / (r32p - 1.0) if f2 else math.inf
    if len(pairs) < 4:
        return _result(
            hs,
            fs,
            order,
            extrapolated,
            gci_fine,
            gci_coarse,
            None,
            tolerance,
            "three steps: order observed, asymptotic range not checked (needs a fourth)",
        )
    ratio = _asymptotic_ratio(pairs[:4], order)
    if ratio is None or abs(ratio - 1.0) > asymptotic_tolerance:
        shown = "n/a" if ratio is None else f"{ratio:.2f}"
        return _result(
            hs,
            fs,
            order,
            extrapolated,
            gci_fine,
            gci_coarse,
            ratio,
            tolerance,
            f"not in the asymptotic range (fourth-step ratio {shown})",
            trusted=False,
        )
    return _result(hs, fs, order, extrapolated, gci_fine, gci_coarse, ratio, tolerance, "")


def _asymptotic_ratio(pairs, order: float) -> float | None:
    """The fourth step's difference over what the finest triple's power law predicts (1 in the asymptotic range).

    With ``f = f_0 + C h^p`` the differences are ``f4 - f3 = C (h4^p - h3^p)`` and
    ``f3 - f2 = C (h3^p - h2^p)``; the ratio of the measured to the predicted ``f4 - f3`` is 1. The
    order comes from the finest three steps and the check from the next one up, so it is not
    tautological as a three-step form would be.
    """
    (_, _), (h2, f2), (h3, f3), (h4, f4) = pairs
    predicted = (f3 - f2) * (h4**order - h3**order) / (h3**order - h2**order)
    return (f4 - f3) / predicted if predicted else None


def _observed_order(r21: float, r32: float, e21: float, e32: float, iterations: int = 50) -> float | None:
    """Celik et al. (2008) fixed-point iteration for the observed order p (None if not observable)."""
    ratio = e32 / e21
    sign = 1.0 if ratio > 0 else -1.0
    if sign < 0:
        return None  # oscillatory convergence: no monotone order
    order = abs(math.log(abs(ratio))) / math.log(r21)
    for _ in range(iterations):
        q = math.log((r21**order - sign) / (r32**order - sign)) if order > 0 else 0.0
        new = abs(math.log(abs(ratio)) + q) / math.log(r21)
        if abs(new - order) < 1e-10:
            return new
        order = new
    return order


def _result(
    hs, fs, order, extrapolated, gci_fine, gci_coarse, ratio, tolerance, reason, trusted: bool = True
) -> GridConvergence:
    """Errors against the extrapolate and the recommendation (only from a trusted extrapolate)."""
    errors: tuple[float | None, ...] = tuple(None for _ in hs)
    recommended = None
    if extrapolated is not None:
        scale = abs(extrapolated) if extrapolated else 1.0
        errors = tuple(abs(f - extrapolated) / scale for f in fs)
    if extrapolated is not None and trusted:
        for h, e in zip(hs, errors):  # the coarsest step with it and every finer step in tolerance
            if e > tolerance:
                break
            recommended = h
        if recommended is None:
            reason = f"no step within {100 * tolerance:g} % of the extrapolate"
    return GridConvergence(
        tuple(hs),
        tuple(fs),
        order,
        extrapolated,
        gci_fine,
        gci_coarse,
        ratio,
        errors,
        tolerance,
        recommended,
        reason or "asymptotic range, order observed",
    )

"""Sealing-disc matrices of paper Eqs. 10-16: M, C, K of the n-segment disc and its frequencies.

The corrections to Eqs. 4, 8 and 9 applied here are listed in :mod:`pig_exudyn.analysis.theory`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from pig_exudyn.config.records import PigConfig

FloatArray = np.ndarray


@dataclass(frozen=True)
class DiscTheory:
    """Parameters of one sealing disc of n mass-block/rod segments (paper Sec. 2), SI.

    ``block_mass`` and ``rod_mass`` are per segment (length n): the paper allows ``m_i``, ``M_i``.
    """

    block_mass: tuple[float, ...]  #: m_i [kg]
    rod_mass: tuple[float, ...]  #: M_i [kg]
    rod_length: float  #: l [m], hinge to tip
    theta: float  #: [rad] angle between neighbouring rods
    k_radial: float  #: k1 [N/m]
    c_radial: float  #: c1 [N s/m]
    k_circumferential: float  #: k2 [N/m]
    c_circumferential: float  #: c2 [N s/m]
    k_axial: float  #: k3 [N m/rad]
    c_axial: float  #: c3 [N m s/rad]

    def __post_init__(self):
        if len(self.block_mass) != len(self.rod_mass) or not self.block_mass:
            raise ValueError("block_mass and rod_mass need one entry per segment")

    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.block_mass)

    @classmethod
    def uniform(
        cls,
        n: int,
        block_mass: float,
        rod_mass: float,
        rod_length: float,
        k_radial: float,
        c_radial: float,
        k_circumferential: float,
        c_circumferential: float,
        k_axial: float,
        c_axial: float,
        theta: float | None = None,
    ) -> DiscTheory:
        """n equal segments; ``theta`` defaults to ``2 pi / n`` [rad]."""
        return cls(
            (block_mass,) * n,
            (rod_mass,) * n,
            rod_length,
            2.0 * math.pi / n if theta is None else theta,
            k_radial,
            c_radial,
            k_circumferential,
            c_circumferential,
            k_axial,
            c_axial,
        )

    @classmethod
    def from_config(cls, cfg: PigConfig) -> DiscTheory:
        """The disc of a resolved configuration (all segments equal)."""
        d = cfg.disc
        return cls.uniform(
            d.segments,
            d.block_mass,
            d.rod_mass,
            d.rod_length,
            d.k_radial,
            d.c_radial,
            d.k_circumferential,
            d.c_circumferential,
            d.k_axial,
            d.c_axial,
        )


def _ring_matrix(p: DiscTheory, ring: str) -> FloatArray:
    """Radial ring stiffness pattern [-] times theta^2 (paper) or sin^2(theta/2) circulant (chord)."""
    n = p.n
    if ring == "paper":
        return p.theta**2 * np.eye(n)
    if ring == "chord":
        if n < 3:
            raise ValueError("the chord ring needs n >= 3 segments (n = 2 would join one pair twice)")
        s2 = math.sin(0.5 * p.theta) ** 2
        ring_matrix = 2.0 * np.eye(n) + np.roll(np.eye(n), 1, axis=1) + np.roll(np.eye(n), -1, axis=1)
        return s2 * ring_matrix
    raise ValueError(f"ring must be 'paper' or 'chord', not {ring!r}")


def mass_matrix(p: DiscTheory) -> FloatArray:
    """Eqs. 10-11: ``M = diag(M_i + m_i, M_i l^2 / 3)`` [kg, kg m^2], shape (2n, 2n)."""
    m = np.asarray(p.block_mass) + np.asarray(p.rod_mass)
    j = np.asarray(p.rod_mass) * p.rod_length**2 / 3.0
    return np.diag(np.concatenate([m, j]))


def damping_matrix(p: DiscTheory, ring: str = "paper") -> FloatArray:
    """Eqs. 12-13: ``C = diag(c1 + c2 theta^2, c3)`` [N s/m, N m s/rad]; ``ring`` as in :func:`stiffness_matrix`."""
    return _kelvin_matrix(p, p.c_radial, p.c_circumferential, p.c_axial, ring)


def stiffness_matrix(p: DiscTheory, ring: str = "paper") -> FloatArray:
    """Eqs. 14-15: ``K = diag(k1 + k2 theta^2, k3)`` [N/m, N m/rad].

    ``ring="chord"`` replaces ``k2 theta^2 I`` by the linearised chord ring
    ``k2 sin^2(theta/2) (2 I + S + S^T)`` (S the cyclic shift), see the module docstring.
    """
    return _kelvin_matrix(p, p.k_radial, p.k_circumferential, p.k_axial, ring)


def _kelvin_matrix(p: DiscTheory, radial: float, circumferential: float, axial: float, ring: str) -> FloatArray:
    n = p.n
    out = np.zeros((2 * n, 2 * n))
    out[:n, :n] = radial * np.eye(n) + circumferential * _ring_matrix(p, ring)
    out[n:, n:] = axial * np.eye(n)
    return out


def disc_matrices(p: DiscTheory, ring: str = "paper") -> tuple[FloatArray, FloatArray, FloatArray]:
    """M, C, K of Eq. 16, ``M q'' + C q' + K q = Q``, for ``q = [r_1..r_n, alpha_1..alpha_n]``."""
    return mass_matrix(p), damping_matrix(p, ring), stiffness_matrix(p, ring)


def natural_frequencies_hz(mass: FloatArray, stiffness: FloatArray) -> FloatArray:
    """Undamped natural frequencies [Hz], ascending: ``sqrt(eig(K, M)) / 2 pi`` (negative eigenvalues clipped to 0)."""
    eigenvalues = sla.eigh(stiffness, mass, eigvals_only=True)
    return np.sqrt(np.clip(eigenvalues, 0.0, None)) / (2.0 * math.pi)


def damped_modes(mass: FloatArray, damping: FloatArray, stiffness: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Damped natural frequencies [Hz] and damping ratios [-] of the oscillatory modes, by frequency.

    From the state-space eigenvalues ``lambda`` of ``M q'' + C q' + K q = 0``: the damped frequency
    is ``|Im lambda| / 2 pi``, the damping ratio ``-Re lambda / |lambda|``. Over-damped (real)
    eigenvalues are left out; one value is returned per conjugate pair.
    """
    n = mass.shape[0]
    minv = np.linalg.inv(mass)
    system = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ stiffness, -minv @ damping]])
    lam = np.linalg.eigvals(system)
    lam = lam[lam.imag > 1e-9 * max(1.0, float(np.max(np.abs(lam))))]
    order = np.argsort(lam.imag)
    lam = lam[order]
    return lam.imag / (2.0 * math.pi), -lam.real / np.abs(lam)

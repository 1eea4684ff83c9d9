"""Closed forms of the free thin ring: the references of the ANCF ring disc (``disc.model: ancf_ring``).

The section arguments are any object with ``axial_stiffness`` EA [N], ``bending_stiffness`` EI [N m^2]
and ``mass_per_length`` rho A [kg/m] (the model's ``RingSection``, read by attribute); the derivation of
the out-of-plane form for Exudyn's 3D cable (one bending stiffness, no torsion) is in
:mod:`pig_exudyn.model.ancf`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def in_plane_frequency(n: int, section: Any, radius: float) -> float:
    """Lowest in-plane frequency [Hz] of the free ring with n nodal diameters (n >= 2), EA included.

    Extensible curved Euler-Bernoulli ring (the cable's continuum limit): hoop strain
    ``(u_phi + w)/R``, curvature change ``(u_phi - w_phiphi)/R^2``; with ``w = W cos(n phi)``,
    ``u = U sin(n phi)`` the 2 x 2 eigenproblem below. For EA -> inf it tends to
    ``sqrt(EI/(rho A R^4)) n (n^2 - 1) / sqrt(n^2 + 1) / (2 pi)``.
    """
    ea, ei, mass = section.axial_stiffness, section.bending_stiffness, section.mass_per_length
    stiffness = ea / radius**2 * np.array([[n * n, n], [n, 1.0]]) + ei * n * n / radius**4 * np.array(
        [[1.0, n], [n, n * n]]
    )
    return float(math.sqrt(np.linalg.eigvalsh(stiffness / mass)[0]) / (2.0 * math.pi))


def in_plane_frequency_inextensible(n: int, section: Any, radius: float) -> float:
    """``f_n = 1/(2 pi) sqrt(EI/(rho A R^4)) n (n^2-1)/sqrt(n^2+1)`` [Hz]: the classic inextensible ring."""
    base = math.sqrt(section.bending_stiffness / (section.mass_per_length * radius**4)) / (2.0 * math.pi)
    return base * n * (n * n - 1) / math.sqrt(n * n + 1)


def out_of_plane_frequency(n: int, section: Any, radius: float) -> float:
    """Out-of-plane frequency [Hz] with n nodal diameters of a free ring of Exudyn 3D cables.

    ``omega^2 = EI n^2 (n^2 + 1) / (rho A R^4)`` - no torsion (see the module docstring); n = 1 is
    the ring's rigid tilt, resisted by the global-frame reference curvature.
    """
    base = math.sqrt(section.bending_stiffness / (section.mass_per_length * radius**4)) / (2.0 * math.pi)
    return base * n * math.sqrt(n * n + 1)


def uniform_pressure_deflection(pressure: float, section: Any, radius: float) -> float:
    """Radial displacement [m] of a free thin ring under a uniform radial line load ``pressure`` [N/m].

    Hoop force ``N = p R``, strain ``N / EA``: ``delta = p R^2 / EA`` (the cable's material curvature
    measure does not change under a uniform expansion, so bending takes no part).
    """
    return pressure * radius**2 / section.axial_stiffness


# ---------------------------------------------------------------- Hermite shape functions

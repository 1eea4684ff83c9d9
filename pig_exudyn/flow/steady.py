"""The steady start of the two columns: the pressure profiles a PIG sliding at its steady speed sits in.

With the mass flux uniform along each column, the momentum balance with wall friction gives the
pressure profile; :func:`steady_columns` integrates it outward from the PIG's faces (see
:meth:`pig_exudyn.flow.column.PigFlowLine.set_steady`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pig_exudyn.flow import column_kernel as ck
from pig_exudyn.flow.bypass import orifice_mass_flow
from pig_exudyn.flow.friction import friction_gradient
from pig_exudyn.flow.media import EquationOfState


@dataclass(frozen=True)
class SteadyState:
    """The steady start of :meth:`PigFlowLine.set_steady`.

    Parameters
    ----------
    inlet_mass_flow : float
        Mass flow into the line [kg/s].
    inlet_pressure : float
        Pressure at the inlet [Pa].
    outlet_pressure : float
        Pressure at the outlet [Pa] (held by the outlet boundary).
    bypass_mass_flow : float
        Mass flow through the PIG [kg/s], rear to front.
    slip_velocity : float
        ``mdot_b / (rho_rear A)`` [m/s]: how much faster the medium behind the PIG moves than the PIG.
    upstream_velocity : float
        Medium velocity at the rear face [m/s] (the PIG velocity plus the slip).
    """

    inlet_mass_flow: float
    inlet_pressure: float
    outlet_pressure: float
    bypass_mass_flow: float
    slip_velocity: float
    upstream_velocity: float


def _steady_profile(eos: EquationOfState, geo: np.ndarray, flux: float, p_face: float, x_face: float, x_cells, x_end):
    """Steady pressure [Pa] at ``x_cells`` and ``x_end`` [m] for mass flux ``flux`` [kg/(m^2 s)] from ``x_face``.

    With ``rho u = G`` uniform, ``d(G^2/rho + p)/dx = -f rho u |u| / (2 D)`` and ``dp = c^2 drho`` give
    ``dp/dx = -f rho u |u| / (2 D) / (1 - u^2 / c^2)``, integrated with an adaptive Runge-Kutta (Dormand-Prince)
    to 1e-10 relative.
    """
    eos_prm = eos.parameters()
    mu, diameter, rough = geo[ck.GEO_VISCOSITY], geo[ck.GEO_DIAMETER], geo[ck.GEO_ROUGHNESS]

    def slope(_x, y):
        p = y[0]
        if not p > 0.0:  # the profile left the medium's range: stop at a clear non-positive value
            return [0.0]
        rho = eos.density(p)
        u = flux / rho
        c = ck.eos_sound_speed(eos_prm, rho)
        return [-friction_gradient(rho, u, mu, diameter, rough) / (1.0 - (u / c) ** 2)]

    x_eval = np.append(np.asarray(x_cells, float), x_end)
    order = np.argsort(np.abs(x_eval - x_face))  # solve_ivp wants the points in the direction of integration
    from scipy.integrate import solve_ivp  # imported on use: scipy.integrate is slow to import

    solution = solve_ivp(slope, (x_face, x_end), [p_face], t_eval=x_eval[order], rtol=1e-10, atol=1e-8 * p_face)
    if not solution.success or solution.y.shape[1] != x_eval.size:
        raise ValueError(
            f"no steady pressure profile over the column (solver: {solution.message}): "
            "non-positive pressure or choked flow along the line"
        )
    p = np.empty_like(x_eval)
    p[order] = solution.y[0]
    if not np.all(p > 0.0):
        raise ValueError(f"steady pressure falls to {p.min():.6g} Pa: non-positive pressure along the line")
    return p[:-1], p[-1]


def steady_columns(eos: EquationOfState, geo: np.ndarray, n_up: int, n_dn: int, v: float, dp: float, p_front: float):
    """Steady start of the two columns with the PIG at its start position.

    Parameters
    ----------
    eos : EquationOfState
        The medium's law.
    geo : numpy.ndarray
        The kernel's geometry vector (area, bore, roughness, viscosity, lengths, C_d A_b, cfl).
    n_up, n_dn : int
        Cells of the columns.
    v : float
        PIG velocity [m/s].
    dp : float
        p_rear - p_front [Pa].
    p_front : float
        Front face pressure [Pa].

    Returns
    -------
    tuple
        The :class:`SteadyState` and the cell arrays (rho_up, mom_up, rho_dn, mom_dn) [kg/m^3, kg/(m^2 s)].

    Raises
    ------
    ValueError
        A non-positive face pressure or steady pressure.
    """
    p_rear = p_front + dp
    if not (p_front > 0.0 and p_rear > 0.0):
        raise ValueError(f"PIG face pressures must be positive, got rear {p_rear!r} Pa, front {p_front!r} Pa")
    area, l_up, l_dn = geo[ck.GEO_AREA], geo[ck.GEO_L_UP], geo[ck.GEO_L_DN]
    rho_rear, rho_front = eos.density(p_rear), eos.density(p_front)
    mdot_b = orifice_mass_flow(dp, geo[ck.GEO_CD_AREA], rho_rear if dp >= 0.0 else rho_front)
    flux_up = (rho_rear * area * v + mdot_b) / area
    flux_dn = (rho_front * area * v + mdot_b) / area
    x_up = (np.arange(n_up) + 0.5) * l_up / n_up
    x_dn = l_up + (np.arange(n_dn) + 0.5) * l_dn / n_dn
    # the scheme takes a face cell's state as the face's (the wall flux, the look-ahead), and the boundary
    # fluxes hold the end cells' pressures: so the discrete steady state has the face pressures at the
    # face cells' centres and the inlet / outlet holding the end cells' values, not the profile's half a
    # cell further out (in water at 3.5 m/s that half cell was 1.5 % of the pressure difference)
    p_up, _ = _steady_profile(eos, geo, flux_up, p_rear, x_up[-1], x_up, 0.0)
    p_dn, _ = _steady_profile(eos, geo, flux_dn, p_front, x_dn[0], x_dn, l_up + l_dn)
    rho_up, rho_dn = eos.density(p_up), eos.density(p_dn)
    state = SteadyState(
        inlet_mass_flow=float(flux_up * area),
        inlet_pressure=float(p_up[0]),
        outlet_pressure=float(p_dn[-1]),
        bypass_mass_flow=float(mdot_b),
        slip_velocity=float(mdot_b / (rho_rear * area)),
        upstream_velocity=float(v + mdot_b / (rho_rear * area)),
    )
    return state, (rho_up, np.full(n_up, flux_up), rho_dn, np.full(n_dn, flux_dn))

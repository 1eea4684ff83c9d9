"""1D transient flow of the medium either side of the PIG: two columns with the PIG a moving boundary.

The upstream column runs from the inlet (x = 0) to the PIG's rear face at ``L_up + s(t)``, the downstream
column from the PIG's front face to the outlet at ``L_up + L_dn``; the PIG is a zero-length interface
(Nguyen et al., KSME Int. J. 15, 2001) and ``s`` its displacement since the start. Each column solves the
barotropic Euler equations

    rho_t + (rho u)_x = 0,   (rho u)_t + (rho u^2 + p(rho))_x = -f rho u |u| / (2 D)

(:mod:`pig_exudyn.flow.media` for p(rho), :mod:`pig_exudyn.flow.friction` for f) by a first-order finite
volume scheme, forward Euler in time, on a grid that stretches with the column
(:mod:`pig_exudyn.flow.column_kernel`). Finite volumes conserve mass to round-off with the moving
boundary, which the method of characteristics on a fixed grid does not.

Every boundary takes its missing value from the characteristic arriving from the interior (Wylie &
Streeter, *Fluid Transients in Systems*, 1993), so each is exact for linear acoustics: the inlet
(mass flow or pressure, optionally ramped), the outlet (pressure), and the PIG's faces
(:mod:`pig_exudyn.flow.bypass`).

Coupling to an implicit multibody solver: at frozen face invariants (:meth:`PigFlowLine.face_coefficients`,
refreshed after each :meth:`PigFlowLine.advance`) the force on the PIG is a closed-form function of its
velocity, :meth:`PigFlowLine.force`, with the analytic derivative :meth:`PigFlowLine.force_derivative`
(a damper ``-A (Z_up + Z_dn)`` for a sealed PIG); the solver iterates on it within a step and the flow
is advanced with the accepted motion afterwards.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pig_exudyn.flow import column_kernel as ck
from pig_exudyn.flow.bypass import pig_faces, pig_force_derivative
from pig_exudyn.flow.friction import roughness_term
from pig_exudyn.flow.media import (
    GasMedium,
    LiquidMedium,
    PipeWall,
    equation_of_state,
    medium_viscosity,
)
from pig_exudyn.flow.remap import remap_uniform
from pig_exudyn.flow.steady import SteadyState, steady_columns

INLETS = {"mass_flow": ck.INLET_MASS_FLOW, "pressure": ck.INLET_PRESSURE}


@dataclass(frozen=True)
class FaceCoefficients:
    """The PIG faces' state frozen at the last flow level: the force is closed form in v with these.

    Parameters
    ----------
    upstream_invariant : float
        P_up = p_N + Z_up u_N [Pa] of the last upstream cell (C+).
    downstream_invariant : float
        P_dn = p_0 - Z_dn u_0 [Pa] of the first downstream cell (C-).
    upstream_impedance : float
        Z_up = rho_N c_N [Pa s/m].
    downstream_impedance : float
        Z_dn = rho_0 c_0 [Pa s/m].
    upstream_density : float
        rho_N [kg/m^3].
    downstream_density : float
        rho_0 [kg/m^3].
    area : float
        Bore area A [m^2].
    bypass_cd_area : float
        C_d A_b [m^2] of the bypass (0 for a sealed PIG).
    """

    upstream_invariant: float
    downstream_invariant: float
    upstream_impedance: float
    downstream_impedance: float
    upstream_density: float
    downstream_density: float
    area: float
    bypass_cd_area: float

    def arguments(self, v: float) -> tuple:
        """The arguments of :func:`~pig_exudyn.flow.bypass.pig_faces` at PIG velocity ``v`` [m/s].

        Parameters
        ----------
        v : float
            PIG velocity [m/s].

        Returns
        -------
        tuple
            Nine floats (Pa, Pa, Pa s/m, Pa s/m, kg/m^3, kg/m^3, m^2, m^2, m/s).
        """
        return (
            self.upstream_invariant,
            self.downstream_invariant,
            self.upstream_impedance,
            self.downstream_impedance,
            self.upstream_density,
            self.downstream_density,
            self.area,
            self.bypass_cd_area,
            float(v),
        )


class PigFlowLine:
    """Two medium columns with the PIG a moving boundary between them (see the module docstring).

    Parameters
    ----------
    medium : GasMedium or LiquidMedium
        The medium.
    pipe : PipeWall
        The pipe.
    upstream_length, downstream_length : float
        Column lengths [m] at the start (inlet to PIG, PIG to outlet).
    upstream_cells, downstream_cells : int
        Cells per column (at least 2 each).
    pig_length : float
        Length of the PIG [m]: no cell may be longer at the start or after a :meth:`regrid` (a grid coarser
        than the PIG's length); the upstream cells grow as the PIG advances, which is not checked again.
    reference_pressure : float
        p_ref [Pa] of the equation of state (a liquid's density holds at it).
    bypass_area : float
        Bypass flow area A_b [m^2] through the PIG (0: sealed); smaller than the bore area.
    discharge_coefficient : float
        C_d [-] of the bypass orifice (ISO 5167, including the velocity-of-approach factor).
    inlet : str
        ``"mass_flow"`` or ``"pressure"``: what the inlet holds.
    ramp_factor : float
        The inlet value goes linearly from its steady value to ``ramp_factor`` times it [-] (1: constant).
    ramp_start, ramp_time : float
        Start [s] and duration [s] of the ramp (0 duration: a step).
    cfl : float
        Courant number [-] of the sub-steps, in (0, 1].
    resolve_pig : bool
        Refuse a cell longer than the PIG (the default: a passage's pulses live on the PIG's length).
        ``False`` for the reduced model of a whole line, whose grid resolves the line's waves
        (:mod:`pig_exudyn.flow.line_model`); a column still needs two cells.

    Raises
    ------
    ValueError
        Bad input, the quantity named: a bypass area not below the bore area, a non-positive pressure or
        length, a column of fewer than 2 cells, a cell longer than the PIG, a medium property missing.
    """

    def __init__(
        self,
        medium: GasMedium | LiquidMedium,
        pipe: PipeWall,
        *,
        upstream_length: float,
        downstream_length: float,
        upstream_cells: int,
        downstream_cells: int,
        pig_length: float,
        reference_pressure: float,
        bypass_area: float = 0.0,
        discharge_coefficient: float = 0.6,
        inlet: str = "mass_flow",
        ramp_factor: float = 1.0,
        ramp_start: float = 0.0,
        ramp_time: float = 0.0,
        cfl: float = 0.9,
        resolve_pig: bool = True,
    ):
        self.eos = equation_of_state(medium, pipe, reference_pressure)
        viscosity = medium_viscosity(medium)
        _check_geometry(
            pipe, upstream_length, downstream_length, upstream_cells, downstream_cells, pig_length, resolve_pig
        )
        if not 0.0 <= bypass_area < pipe.area:
            raise ValueError(f"bypass area {bypass_area!r} m^2 must be in [0, bore area {pipe.area:.6g} m^2)")
        if not discharge_coefficient > 0.0:
            raise ValueError(f"discharge coefficient must be positive, got {discharge_coefficient!r}")
        if inlet not in INLETS:
            raise ValueError(f"inlet kind must be one of {', '.join(INLETS)}, got {inlet!r}")
        if not 0.0 < cfl <= 1.0:
            raise ValueError(f"CFL number must be in (0, 1], got {cfl!r}")
        if not (ramp_factor > 0.0 and ramp_time >= 0.0):
            raise ValueError(
                f"inlet ramp factor must be positive and ramp time >= 0, got {ramp_factor!r}, {ramp_time!r}"
            )
        self.pipe, self.medium, self.area = pipe, medium, pipe.area
        self.pig_length, self.resolve_pig = float(pig_length), bool(resolve_pig)
        self._eos = self.eos.parameters()
        rough_term = roughness_term(pipe.roughness / pipe.inner_diameter)
        self._geo = np.array(
            [pipe.area, pipe.inner_diameter, rough_term, viscosity, upstream_length, downstream_length, 0.0, cfl],
            float,
        )
        self._geo[ck.GEO_CD_AREA] = discharge_coefficient * bypass_area
        self._inlet = np.array([INLETS[inlet], np.nan, ramp_factor, ramp_start, ramp_time], float)
        self.inlet_kind = inlet
        self._rho_u, self._mom_u = np.zeros(upstream_cells), np.zeros(upstream_cells)
        self._rho_d, self._mom_d = np.zeros(downstream_cells), np.zeros(downstream_cells)
        self._scratch = np.zeros((8, max(upstream_cells, downstream_cells) + 1))
        self._out = np.zeros(ck.N_OUT)
        self._ahead = np.zeros(ck.N_OUT)  # work vector of coefficients_at
        self._p_out = np.nan
        self.time, self.displacement = 0.0, 0.0
        self.inflow_mass, self.outflow_mass = 0.0, 0.0
        self.coefficients: FaceCoefficients | None = None
        self.stable_step = 0.0  #: [s] largest stable flow step at the last flow level (CFL)
        self.wall_velocity = 0.0  #: [m/s] the PIG's velocity over the last advance (or the steady start's)
        self.steady: SteadyState | None = None

    # --- start -----------------------------------------------------------------------------------

    def set_steady(self, pig_velocity: float, pressure_difference: float, front_pressure: float) -> SteadyState:
        """Start from the steady flow with the PIG moving at ``pig_velocity`` (time and displacement 0).

        The bypass flow is the orifice's at ``pressure_difference``; each column carries the uniform mass
        flux that its face passes, ``rho_face A v + mdot_b`` (the same bypass flow through everything);
        the pressure follows the steady momentum balance with friction, integrated from the PIG faces
        outward (:func:`steady_columns`).

        Parameters
        ----------
        pig_velocity : float
            PIG velocity v [m/s].
        pressure_difference : float
            p_rear - p_front [Pa] (e.g. the PIG's friction force / A).
        front_pressure : float
            Pressure at the front face [Pa], positive.

        Returns
        -------
        SteadyState
            The inlet and outlet values the boundaries then hold, the bypass flow and the slip.

        Raises
        ------
        ValueError
            A non-positive pressure at a face or anywhere along the steady profile.
        """
        start = steady_columns(
            self.eos, self._geo, self.upstream_cells, self.downstream_cells, pig_velocity, pressure_difference,
            front_pressure,
        )  # fmt: skip
        state, (self._rho_u[:], self._mom_u[:], self._rho_d[:], self._mom_d[:]) = start
        self._inlet[ck.IN_VALUE] = state.inlet_mass_flow if self.inlet_kind == "mass_flow" else state.inlet_pressure
        self._p_out = state.outlet_pressure
        self.time, self.displacement = 0.0, 0.0
        self.inflow_mass, self.outflow_mass = 0.0, 0.0
        self._refresh()
        self.wall_velocity = float(pig_velocity)
        self.stable_step = self._stable_step()
        self.steady = state
        return state

    # --- the grid --------------------------------------------------------------------------------

    def regrid(self, upstream_cells: int, downstream_cells: int) -> None:
        """Move both columns onto uniform grids of the given cell counts over their present lengths.

        The columns stretch with the PIG at a fixed cell count, so over a long run the upstream cells grow
        and the downstream ones shrink (and with them the CFL step). This puts each column's density and
        momentum density (the kernel's conserved cell averages ``rho`` and ``rho u``) on the new cells by
        exact overlap integration of the piecewise-constant old cells (:func:`~pig_exudyn.flow.remap.
        remap_uniform`): each column's mass and momentum are kept to round-off, a uniform column stays
        uniform. The time, displacement and boundary masses are unchanged; the face coefficients and
        :attr:`stable_step` are those of the new cells (the face cells' values are new averages), at the
        last advance's PIG velocity :attr:`wall_velocity`.

        Parameters
        ----------
        upstream_cells, downstream_cells : int
            New cell counts [-] of the upstream (inlet to PIG) and downstream (PIG to outlet) column, at
            least 2 each.

        Raises
        ------
        ValueError
            No state yet (:meth:`set_steady` first), a count below 2, or (``resolve_pig``) a new cell longer
            than the PIG.
        """
        if self.coefficients is None:
            raise ValueError("the flow has no state yet: call set_steady first")
        lengths = self._geo[ck.GEO_L_UP] + self.displacement, self._geo[ck.GEO_L_DN] - self.displacement
        for name, cells, length in zip(("upstream", "downstream"), (upstream_cells, downstream_cells), lengths):
            if int(cells) != cells or cells < 2:
                raise ValueError(f"{name} column needs at least 2 cells, got {cells!r}")
            if self.resolve_pig and length / cells > self.pig_length:
                raise ValueError(
                    f"{name} cell length {length / cells:.6g} m is larger than the PIG length {self.pig_length!r} m"
                )
        nu, nd = int(upstream_cells), int(downstream_cells)
        self._rho_u, self._mom_u = remap_uniform(self._rho_u, nu), remap_uniform(self._mom_u, nu)
        self._rho_d, self._mom_d = remap_uniform(self._rho_d, nd), remap_uniform(self._mom_d, nd)
        if self._scratch.shape[1] != max(nu, nd) + 1:
            self._scratch = np.zeros((8, max(nu, nd) + 1))
        self._refresh()
        self.stable_step = self._stable_step()

    def _stable_step(self) -> float:
        """The CFL step [s] of the present cells at :attr:`wall_velocity` (as the kernel's advance forms it)."""
        nu, nd = self.upstream_cells, self.downstream_cells
        fastest = max(
            ck._states(self._rho_u, self._mom_u, self._eos, self._scratch[0, :nu], self._scratch[1, :nu]),
            ck._states(self._rho_d, self._mom_d, self._eos, self._scratch[4, :nd], self._scratch[5, :nd]),
        )
        return float(ck.stable_step(fastest, self._geo, self.displacement, self.wall_velocity, nu, nd))

    # --- the PIG's force at frozen faces -----------------------------------------------------------

    def face_coefficients(self) -> FaceCoefficients:
        """The frozen face record of the last flow level.

        Returns
        -------
        FaceCoefficients
            Invariants, impedances, densities, area and bypass C_d A_b.
        """
        if self.coefficients is None:
            raise ValueError("the flow has no state yet: call set_steady first")
        return self.coefficients

    def coefficients_at(self, t: float) -> FaceCoefficients:
        """The face record at time ``t`` [s], at or after the last flow level (:attr:`time`).

        Between flow levels the invariant arriving at each face is the one a sound wave's travel
        ``c (t - time)`` inside the column at the last level (:func:`~pig_exudyn.flow.column_kernel.
        invariants_ahead`), so a multibody step longer than the flow's does not see the medium late.

        Parameters
        ----------
        t : float
            Time [s]; at or before :attr:`time` the last level's record is returned.

        Returns
        -------
        FaceCoefficients
            Invariants, impedances, densities, area and bypass C_d A_b at ``t``.
        """
        ahead = t - self.time
        if not ahead > 0.0:
            return self.face_coefficients()
        dx_u, dx_d = self.cell_lengths()
        out = self._ahead
        ck.invariants_ahead(
            self._rho_u, self._mom_u, self._rho_d, self._mom_d, self._eos, self._geo, dx_u, dx_d, ahead, out
        )
        return FaceCoefficients(
            float(out[ck.OUT_P_UP]), float(out[ck.OUT_P_DN]), float(out[ck.OUT_Z_UP]), float(out[ck.OUT_Z_DN]),
            float(out[ck.OUT_RHO_UP]), float(out[ck.OUT_RHO_DN]), self.area, float(self._geo[ck.GEO_CD_AREA]),
        )  # fmt: skip

    def face_pressures(self, v: float) -> tuple[float, float, float]:
        """Rear and front face pressures and bypass flow at PIG velocity ``v``, at frozen coefficients.

        Parameters
        ----------
        v : float
            PIG velocity [m/s].

        Returns
        -------
        tuple of float
            p_rear [Pa], p_front [Pa], bypass mass flow [kg/s] (rear to front).
        """
        return pig_faces(*self.face_coefficients().arguments(v))

    def force(self, v: float) -> float:
        """Axial force of the medium on the PIG, ``A (p_rear - p_front)`` [N], at frozen coefficients.

        Parameters
        ----------
        v : float
            PIG velocity [m/s].

        Returns
        -------
        float
            Force [N], positive in the flow direction.
        """
        p_rear, p_front, _ = pig_faces(*self.face_coefficients().arguments(v))
        return self.area * (p_rear - p_front)

    def force_derivative(self, v: float) -> float:
        """The derivative dF/dv [N s/m] at frozen coefficients (analytic; ``-A (Z_up + Z_dn)`` for a sealed PIG).

        Parameters
        ----------
        v : float
            PIG velocity [m/s].

        Returns
        -------
        float
            Derivative of :meth:`force` [N s/m].
        """
        return pig_force_derivative(*self.face_coefficients().arguments(v))

    # --- time stepping -----------------------------------------------------------------------------

    def advance(self, t_new: float, displacement: float) -> None:
        """Advance the flow to ``t_new`` [s] with the PIG moving linearly to ``displacement`` [m].

        The wall velocity over the interval is ``(displacement - s) / (t_new - t)``, also the velocity at
        the PIG faces in the fluxes, so a sealed PIG passes no mass. The interval is split into as many
        equal sub-steps as the CFL limit needs; the frozen face coefficients are refreshed at the end.
        :attr:`last_face_pressures` holds the sub-step means of (p_rear, p_front, mdot_b) of the call.

        Parameters
        ----------
        t_new : float
            End time [s], later than :attr:`time`.
        displacement : float
            PIG displacement since the start at ``t_new`` [m].

        Raises
        ------
        ValueError
            ``t_new`` not after the current time, a displacement that empties a column.
        FloatingPointError
            A density fell to zero or below (the medium cavitated or the step diverged).
        """
        if self.coefficients is None:
            raise ValueError("the flow has no state yet: call set_steady first")
        if not t_new > self.time:
            raise ValueError(f"advance time {t_new!r} s must be after the current time {self.time!r} s")
        length_left = min(self._geo[ck.GEO_L_UP] + displacement, self._geo[ck.GEO_L_DN] - displacement)
        if not length_left > 0.0:
            raise ValueError(f"PIG displacement {displacement!r} m leaves a column of no length")
        out = self._out
        ck.advance_columns(
            self._rho_u, self._mom_u, self._rho_d, self._mom_d, self._scratch, self._eos, self._geo,
            self._inlet, self._p_out, self.time, float(t_new), self.displacement, float(displacement), out,
        )  # fmt: skip
        if not out[ck.OUT_MIN_RHO] > 0.0:
            raise FloatingPointError(f"medium density fell to {out[ck.OUT_MIN_RHO]!r} kg/m^3 at t = {t_new!r} s")
        self.inflow_mass += out[ck.OUT_INFLOW]
        self.outflow_mass += out[ck.OUT_OUTFLOW]
        self.last_face_pressures = (out[ck.OUT_P_REAR], out[ck.OUT_P_FRONT], out[ck.OUT_BYPASS])
        self.last_substeps = int(out[ck.OUT_SUBSTEPS])
        self.stable_step = float(out[ck.OUT_STABLE_STEP])
        self.wall_velocity = (float(displacement) - self.displacement) / (float(t_new) - self.time)
        self.time, self.displacement = float(t_new), float(displacement)
        self._coefficients_from(out)

    def _refresh(self) -> None:
        ck.face_invariants(self._rho_u, self._mom_u, self._rho_d, self._mom_d, self._eos, self._out)
        self._coefficients_from(self._out)

    def _coefficients_from(self, out: np.ndarray) -> None:
        self.coefficients = FaceCoefficients(
            float(out[ck.OUT_P_UP]), float(out[ck.OUT_P_DN]), float(out[ck.OUT_Z_UP]), float(out[ck.OUT_Z_DN]),
            float(out[ck.OUT_RHO_UP]), float(out[ck.OUT_RHO_DN]), self.area, float(self._geo[ck.GEO_CD_AREA]),
        )  # fmt: skip

    # --- bookkeeping and fields ------------------------------------------------------------------

    @property
    def upstream_cells(self) -> int:
        """Cells of the upstream column [-]."""
        return self._rho_u.size

    @property
    def downstream_cells(self) -> int:
        """Cells of the downstream column [-]."""
        return self._rho_d.size

    def medium_mass(self) -> float:
        """Mass of the medium in both columns, ``sum(rho dx A)`` [kg].

        Returns
        -------
        float
            Mass [kg].
        """
        dx_u, dx_d = self.cell_lengths()
        return float(self.area * (dx_u * self._rho_u.sum() + dx_d * self._rho_d.sum()))

    def cell_lengths(self) -> tuple[float, float]:
        """The cell lengths [m] of the upstream and the downstream column now (they stretch with the PIG).

        Returns
        -------
        tuple of float
            Upstream and downstream cell length [m].
        """
        s = self.displacement
        return (self._geo[ck.GEO_L_UP] + s) / self.upstream_cells, (self._geo[ck.GEO_L_DN] - s) / self.downstream_cells

    def cell_positions(self) -> np.ndarray:
        """Cell centres [m] from the inlet, upstream column then downstream column.

        Returns
        -------
        numpy.ndarray
            ``upstream_cells + downstream_cells`` positions [m], increasing.
        """
        dx_u, dx_d = self.cell_lengths()
        x_pig = self._geo[ck.GEO_L_UP] + self.displacement
        upstream = (np.arange(self.upstream_cells) + 0.5) * dx_u
        return np.concatenate([upstream, x_pig + (np.arange(self.downstream_cells) + 0.5) * dx_d])

    def pressures(self) -> np.ndarray:
        """Cell pressures [Pa] in the order of :meth:`cell_positions`.

        Returns
        -------
        numpy.ndarray
            Pressures [Pa].
        """
        return self.eos.pressure(np.concatenate([self._rho_u, self._rho_d]))

    def velocities(self) -> np.ndarray:
        """Cell medium velocities [m/s] in the order of :meth:`cell_positions`.

        Returns
        -------
        numpy.ndarray
            Velocities [m/s].
        """
        return np.concatenate([self._mom_u / self._rho_u, self._mom_d / self._rho_d])

    def densities(self) -> np.ndarray:
        """Cell densities [kg/m^3] in the order of :meth:`cell_positions`.

        Returns
        -------
        numpy.ndarray
            Densities [kg/m^3].
        """
        return np.concatenate([self._rho_u, self._rho_d])


def _check_geometry(
    pipe, upstream_length, downstream_length, upstream_cells, downstream_cells, pig_length, resolve_pig
):
    """ValueError naming the quantity for a bad bore, length, cell count or a grid coarser than the PIG."""
    for name, value in (
        ("pipe inner diameter", pipe.inner_diameter),
        ("upstream column length", upstream_length),
        ("downstream column length", downstream_length),
        ("PIG length", pig_length),
    ):
        if not value > 0.0:
            raise ValueError(f"{name} must be positive, got {value!r} m")
    if not pipe.roughness >= 0.0:
        raise ValueError(f"pipe roughness must be >= 0, got {pipe.roughness!r} m")
    for name, cells, length in (
        ("upstream", upstream_cells, upstream_length),
        ("downstream", downstream_cells, downstream_length),
    ):
        if int(cells) != cells or cells < 2:
            raise ValueError(f"{name} column needs at least 2 cells, got {cells!r}")
        if resolve_pig and length / cells > pig_length:
            raise ValueError(
                f"{name} cell length {length / cells:.6g} m is larger than the PIG length {pig_length!r} m "
                "(a grid coarser than the PIG's length)"
            )

"""A rigid PIG of mass M pushed by the flow of a :class:`~pig_exudyn.flow.column.PigFlowLine`.

The reduced model of line studies, and the flow layer's end-to-end check without Exudyn; it is not the
multibody model. Per step the velocity is implicit at frozen face coefficients (the same coupling as
the multibody solver's):

    M (v+ - v) / dt = F(v+) - F_fric(v+),   s+ = s + dt v+,

with F the flow's :meth:`~pig_exudyn.flow.column.PigFlowLine.force` (affine in v for a sealed PIG,
closed form with a bypass) and ``F_fric`` the caller's friction law; the scalar equation is solved by
Brent's method on a bracket widened until it changes sign, which covers a nonlinear friction law
(e.g. a regularised Coulomb law with a static breakaway force). The flow is then advanced with the
accepted motion, its wall velocity exactly ``v+``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from pig_exudyn.flow.column import PigFlowLine

#: bracket widenings before the step gives up
MAX_WIDENINGS = 60


class RigidPigLine:
    """A rigid PIG in the flow line, stepped semi-implicitly.

    Parameters
    ----------
    flow : PigFlowLine
        The flow, already started (:meth:`PigFlowLine.set_steady`); its time and displacement are the PIG's.
    mass : float
        PIG mass M [kg], positive.
    friction : callable
        ``friction(v)`` [N]: the wall friction force on the PIG at velocity v [m/s], opposing motion
        (positive for v > 0). It should not decrease with v, so the step's equation has one root.
    velocity : float
        PIG velocity at the start [m/s].

    Raises
    ------
    ValueError
        A non-positive mass.
    """

    def __init__(self, flow: PigFlowLine, mass: float, friction: Callable[[float], float], velocity: float = 0.0):
        if not mass > 0.0:
            raise ValueError(f"PIG mass must be positive, got {mass!r} kg")
        self.flow, self.mass, self.friction = flow, float(mass), friction
        self.velocity = float(velocity)

    def _residual(self, v_new: float, dt: float) -> float:
        """M (v+ - v)/dt - F(v+) + F_fric(v+) [N] at frozen face coefficients."""
        return self.mass * (v_new - self.velocity) / dt - self.flow.force(v_new) + self.friction(v_new)

    def solve_velocity(self, dt: float) -> float:
        """The velocity v+ [m/s] after a step of ``dt`` [s] at the flow's frozen face coefficients.

        Parameters
        ----------
        dt : float
            Step [s], positive.

        Returns
        -------
        float
            v+ [m/s].

        Raises
        ------
        RuntimeError
            No sign change of the step's residual within :data:`MAX_WIDENINGS` widenings.
        """
        from scipy.optimize import brentq  # imported on use: scipy.optimize is slow to import

        v = self.velocity
        width = max(abs(self._residual(v, dt)) * dt / self.mass, 1e-9 * max(abs(v), 1.0))
        for _ in range(MAX_WIDENINGS):
            lo, hi = v - width, v + width
            if self._residual(lo, dt) <= 0.0 <= self._residual(hi, dt):
                return brentq(self._residual, lo, hi, args=(dt,), xtol=1e-14, rtol=4.0 * np.finfo(float).eps)
            width *= 2.0
        raise RuntimeError(f"no PIG velocity balances the forces in a step of {dt!r} s at v = {v!r} m/s")

    def step(self, dt: float) -> float:
        """One step: the implicit velocity, the displacement, then the flow advanced with them.

        Parameters
        ----------
        dt : float
            Step [s], positive.

        Returns
        -------
        float
            The new velocity [m/s].
        """
        v_new = self.solve_velocity(dt)
        self.flow.advance(self.flow.time + dt, self.flow.displacement + dt * v_new)
        self.velocity = v_new
        return v_new

    def run(self, duration: float, dt: float) -> dict[str, np.ndarray]:
        """Steps of ``dt`` over ``duration``, with the history.

        Parameters
        ----------
        duration : float
            Time to run [s].
        dt : float
            Step [s].

        Returns
        -------
        dict of numpy.ndarray
            ``time`` [s], ``velocity`` [m/s], ``displacement`` [m], ``force`` [N] (the medium's force,
            the sub-step mean of the flow) and ``bypass_mass_flow`` [kg/s], one entry per step.
        """
        steps = int(round(duration / dt))
        names = ("time", "velocity", "displacement", "force", "bypass_mass_flow")
        history = {name: np.empty(steps) for name in names}
        for k in range(steps):
            self.step(dt)
            p_rear, p_front, mdot_b = self.flow.last_face_pressures
            history["time"][k] = self.flow.time
            history["velocity"][k] = self.velocity
            history["displacement"][k] = self.flow.displacement
            history["force"][k] = self.flow.area * (p_rear - p_front)
            history["bypass_mass_flow"][k] = mdot_b
        return history

"""The paper's analytic ("theoretical") models, Secs. 2-3, beside the Exudyn multibody answer.

Four parts, all SI, no Exudyn (one module each; every name is re-exported here):

* **Sealing-disc matrices** (Eqs. 10-16): :class:`DiscTheory` holds the segment parameters;
  :func:`disc_matrices` gives M, C, K for any n; :func:`natural_frequencies_hz` and
  :func:`damped_modes` the undamped and damped natural frequencies.
* **Reduced axial models** (Eqs. 17-25: the bead only compresses the radial springs; Eqs. 26-34:
  the bead only turns the rods), as ODEs solved with scipy's implicit integrators (Radau or BDF):
  :func:`simulate_radial_passage`, :func:`simulate_rod_passage`, and their linearised
  frequencies :func:`passage_frequencies_hz`.
* **Analytic PIG estimate** (:func:`analytic_pig_modes`): the rigid body on its 2n disc supports
  plus the disc modes of Eqs. 10-16 - the "analytic" column of the modal report.
* **Free thin ring** (:mod:`~pig_exudyn.analysis.theory.ring`): in-plane and out-of-plane
  frequencies and the uniform-pressure deflection, the references of the ANCF ring disc.

Modules: :mod:`~pig_exudyn.analysis.theory.disc` (Eqs. 10-16), :mod:`~pig_exudyn.analysis.theory.bead`
(Eqs. 17 and 26), :mod:`~pig_exudyn.analysis.theory.passage` (Eqs. 17-34),
:mod:`~pig_exudyn.analysis.theory.pig_modes`, :mod:`~pig_exudyn.analysis.theory.ring`.

**Corrections to the paper's equations** (each is applied below; the reason is given):

* Eq. 8 and Eq. 9 are garbled in print (``1/2 k3 alpha_n^2`` repeated nine times, a trailing
  ``1/2 c3 ...``). Read, consistently with Eqs. 12-15, as
  ``U = sum_i [1/2 k1 r_i^2 + 1/2 k2 (r_i theta)^2 + 1/2 k3 alpha_i^2]`` and
  ``D = sum_i [1/2 c1 rdot_i^2 + 1/2 c2 (rdot_i theta)^2 + 1/2 c3 alphadot_i^2]``.
  The generalised coordinates are ``q = [r_1..r_n, alpha_1..alpha_n]`` (the printed
  ``... alpha_n alpha_{n-1}`` order is a typo).
* Eq. 4 (``Delta L = -r theta``) holds only for the breathing pattern ``r_i = r_{i+1}`` and with the
  arc ``(R + l/2) theta`` standing for the chord. The linearised chord between two rod centres is
  ``Delta L_i = -sin(theta/2) (r_i + r_{i+1})``, which couples neighbours (a circulant ring
  matrix). ``ring="paper"`` gives the diagonal Eq. 14, ``ring="chord"`` the exact linear ring;
  they agree on the breathing mode up to ``theta^2`` vs ``(2 sin(theta/2))^2`` (for n = 8: -5 % on
  the ring term, -1.9 % on the breathing stiffness with k1 = k2).
* Eq. 17, ``Delta l = sqrt(R_w^2 - (R_w - x)^2)``, is a full half circle of radius R_w = 7.25 mm
  - a bead as tall as R_w, not h = 2 mm - and its slope is infinite where the tip first touches
  (Eq. 21 divides by ``sqrt(R_w^2 - (R_w - x)^2) = 0`` at x = 0). Used here: the circular segment of
  radius R_w and height h, ``Delta(s) = sqrt(R_w^2 - s^2) - (R_w - h)`` for ``|s| <= L/2`` (s from
  the crest), and, for a tip sphere of radius r_t, the path of its centre
  ``sqrt((R_w + r_t)^2 - s^2) - (R_w - h + r_t)`` (``r_t = 0`` is the bead itself). The "R" of
  Eqs. 19-23 is this R_w.
* Eq. 21: the k1 terms carry a minus sign while the damping terms carry a plus; Lagrange's
  equation (Eq. 6) with Eqs. 19-20 gives ``+`` for both (``dU/dx = k1 (Delta + r) Delta'``: the
  bead resists the climb). The second damping term is printed with ``c2``; Eq. 20 has only ``c1``
  (both front segments have radial dampers), so it is ``c1``.
* Eqs. 22-23 carry a stray ``] x ]``; read ``(M_i + m_i) r_i'' + c1 (Delta' x' + r_i') + k1 (Delta + r_i) = 0``.
* ``F_f`` on the right of Eqs. 22-25 and 31-34 is the friction of a rod - an axial force along the
  wall, which cannot enter the radial (or rotational) equation of a segment. It is dropped there;
  the paper's drive equals the steady friction (Sec. 4.2), so the net axial load on the body is the
  drive's extra part only (``force`` argument, default zero).
* Eq. 19 keeps each ``r_i`` free and makes the radial Kelvin element the link between the
  bead-following point (moved by ``Delta(x)``) and the segment mass ``M_i + m_i``: a base-excited
  Kelvin element. That structure is kept as written - it is what Eqs. 19-25 say.
* Eq. 26 takes the rod as a line tangent to the bead circle (again a full circle of radius R_w
  centred on the wall) and jumps back to zero at ``x = 2 R_w``. Used here: the tip-sphere centre on
  the bead path of Eq. 17 (corrected), the rod rigid and hinged at a fixed radius:
  ``l (1 - cos beta) = Delta(s - l sin beta)``, solved in closed form along beta for both flanks
  (:class:`RodBeadGeometry`). On the falling flank the transmission ``dbeta/ds`` grows without
  bound (the tip's circle about the hinge turns tangent to the bead: an infinite axial force for a
  finite torque); the rod is taken to leave the bead where ``|dbeta/ds|`` is back at ``1/l``, its
  value at first touch, and beta jumps to 0 there - a jump of the Kelvin element's force, as the
  printed Eq. 26 has at ``2 R_w``. This release point is a modelling choice of this module.
  :func:`paper_rod_angle_eq26` evaluates the printed formula for comparison.
* Eq. 27 drops the coupling of body and rod velocities: the rod's centre moves axially with
  ``x' - (l/2) cos(alpha) alpha'``, which adds ``-M_i (l/2) cos(alpha_i) x' alpha_i'`` to T. A
  multibody model has it; ``inertial_coupling=True`` (default) keeps it, ``False`` reproduces
  Eq. 27. For the paper's masses it shifts the rod frequency by ~0.1 %.
* Eq. 30 is consistent with Eqs. 28-29 (``d(-beta')/dx' = -dbeta/dx``) and is used as is.
"""

from __future__ import annotations

from pig_exudyn.analysis.theory.bead import BeadProfile, RodBeadGeometry, paper_depth_eq17, paper_rod_angle_eq26
from pig_exudyn.analysis.theory.disc import (
    DiscTheory,
    damped_modes,
    damping_matrix,
    disc_matrices,
    mass_matrix,
    natural_frequencies_hz,
    stiffness_matrix,
)
from pig_exudyn.analysis.theory.passage import (
    PassageParameters,
    PassageResponse,
    passage_frequencies_hz,
    passage_matrices,
    simulate_radial_passage,
    simulate_rod_passage,
)
from pig_exudyn.analysis.theory.pig_modes import AnalyticMode, analytic_pig_modes
from pig_exudyn.analysis.theory.ring import (
    in_plane_frequency,
    in_plane_frequency_inextensible,
    out_of_plane_frequency,
    uniform_pressure_deflection,
)

__all__ = [
    "AnalyticMode",
    "BeadProfile",
    "DiscTheory",
    "PassageParameters",
    "PassageResponse",
    "RodBeadGeometry",
    "analytic_pig_modes",
    "damped_modes",
    "damping_matrix",
    "disc_matrices",
    "in_plane_frequency",
    "in_plane_frequency_inextensible",
    "mass_matrix",
    "natural_frequencies_hz",
    "out_of_plane_frequency",
    "paper_depth_eq17",
    "paper_rod_angle_eq26",
    "passage_frequencies_hz",
    "passage_matrices",
    "simulate_radial_passage",
    "simulate_rod_passage",
    "stiffness_matrix",
    "uniform_pressure_deflection",
]

"""The bead's push on the PIG, split by face: what the front face takes, what the back face gives back.

A rod tip climbing the bead's front face is pushed back (the bead's normal force points against the
motion); running down the back face, the compressed disc presses it on a surface that faces forward,
and the bead pushes the PIG on - if the tip follows the surface. Where the tip leaves the back face
(the lip jumps the bead) that forward push is lost. The split needs no estimate of when the tips pass
the crest: the sign of the bead normal force's axial component says which face a tip is on. Each
case's series holds that component per disc (``weld_axial_force_<disc>_disc_n``, summed over its
tips; +x forward); :func:`face_impulses` integrates its negative part (front face) and its positive
part (back face) over the record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pig_exudyn.results.timeseries import TimeSeries

__all__ = ["FaceImpulse", "face_impulses", "face_column"]


def face_column(disc: str) -> str:
    """The series column of a disc's bead axial force [N] (``"front"`` or ``"rear"``)."""
    return f"weld_axial_force_{disc}_disc_n"


@dataclass(frozen=True)
class FaceImpulse:
    """One disc's bead passage: the axial impulse of the bead's front face and of its back face."""

    disc: str  #: "front" or "rear"
    front_face_n_s: float  #: [N s] <= 0: the front face holding the PIG back
    back_face_n_s: float  #: [N s] >= 0: the back face pushing it on
    peak_back_n: float  #: [N] the largest forward push of the back face

    @property
    def back_share(self) -> float:
        """back face / abs(front face) [-]: ~1 where the back face returns what the front face took, ~0 where the
        tips leave it (the lip jumps the bead); NaN where the bead never held the disc back."""
        if not self.front_face_n_s:
            return math.nan
        return self.back_face_n_s / abs(self.front_face_n_s)


def face_impulses(series: TimeSeries) -> dict[str, FaceImpulse]:
    """Each disc's bead impulse split by face (see the module text).

    Parameters
    ----------
    series : TimeSeries
        A case's series; series written before the bead axial force existed give no split.

    Returns
    -------
    dict of str to FaceImpulse
        ``"front"`` and ``"rear"``, each where its column exists (a ring disc's series has none) and holds
        numbers.
    """
    out = {}
    time = np.asarray(series.time, dtype=float)
    for disc in ("front", "rear"):
        if not series.has(face_column(disc)):
            continue
        force = np.asarray(series[face_column(disc)], dtype=float)
        if not np.isfinite(force).all():
            continue
        out[disc] = FaceImpulse(
            disc,
            float(np.trapezoid(np.minimum(force, 0.0), time)),
            float(np.trapezoid(np.maximum(force, 0.0), time)),
            float(max(force.max(), 0.0)),
        )
    return out

"""The solved time series of one case: fixed columns, SI units, uniform sampling, CSV round trip.

The columns are :data:`COLUMNS` (in file order), then one normal force per rod tip,
:func:`tip_column` (``tip_normal_force_front_0_n`` ...): of a segment disc its tips, of a ring disc
(``disc.model: ancf_ring``) the sectors of its rim, as many as the segment disc has tips. Files written before
``pitch_angle_rad``, ``vertical_displacement_m`` and the tip columns existed read as they are,
without them.
"""
from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pig_exudyn.results.files import write_text_atomic


#: Column name -> unit, in file order (the column names carry their SI unit).
COLUMNS: dict[str, str] = {
    "time_s": "s",
    "axial_position_m": "m",
    "axial_velocity_m_s": "m/s",
    "axial_acc_com_m_s2": "m/s^2",
    "vertical_acc_com_m_s2": "m/s^2",
    "pitch_acc_com_rad_s2": "rad/s^2",
    "axial_acc_front_m_s2": "m/s^2",
    "vertical_acc_front_m_s2": "m/s^2",
    "drive_force_n": "N",
    "normal_force_front_disc_n": "N",
    "normal_force_rear_disc_n": "N",
    "kinetic_energy_j": "J",
    "potential_energy_j": "J",
    "dissipated_energy_j": "J",
    "drive_work_j": "J",
    "pitch_angle_rad": "rad",            # body pitch about +y (nose down positive) from its attitude at t = 0
    "vertical_displacement_m": "m",      # centre of mass height (z, up positive) from its height at t = 0
}

TIP_COLUMN_PREFIX = "tip_normal_force_"  #: per-tip normal force columns: tip_normal_force_<disc>_<index>_n [N]


def tip_column(disc: str, index: int) -> str:
    """Column of the normal force [N] on tip ``index`` (0 = top, counted towards +y) of ``disc`` (front/rear)."""
    return f"{TIP_COLUMN_PREFIX}{disc}_{index}_n"


def tip_columns(names, disc: str) -> list[str]:
    """The tip columns of ``disc`` among ``names``, in tip order."""
    prefix = f"{TIP_COLUMN_PREFIX}{disc}_"
    found = [n for n in names if n.startswith(prefix) and n.endswith("_n") and n[len(prefix):-2].isdigit()]
    return sorted(found, key=lambda n: int(n[len(prefix):-2]))

#: Extra columns kept in memory for analysis (not written to the CSV).
EXTRA_COLUMNS = ("weld_force_front_disc_n", "weld_force_rear_disc_n")


@dataclass(frozen=True)
class TimeSeries:
    """Columns of one case, all of equal length, sampled uniformly (SI units, see :data:`COLUMNS`)."""

    columns: dict[str, np.ndarray]

    @property
    def time(self) -> np.ndarray:
        return self.columns["time_s"]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    @property
    def sample_step(self) -> float:
        """Sampling step [s]."""
        return float(np.median(np.diff(self.time)))

    def has(self, name: str) -> bool:
        """True if the series holds column ``name``."""
        return name in self.columns

    @property
    def file_columns(self) -> list[str]:
        """The columns a CSV holds: :data:`COLUMNS` (those present), then the tip columns."""
        names = [n for n in COLUMNS if n in self.columns]
        return names + [n for disc in ("front", "rear") for n in tip_columns(self.columns, disc)]

    def to_csv_text(self) -> str:
        """The file columns as CSV text: a header line, then one row per sample (9 significant digits)."""
        names = self.file_columns
        data = np.column_stack([self.columns[name] for name in names])
        buffer = io.StringIO()
        np.savetxt(buffer, data, delimiter=",", header=",".join(names), comments="", fmt="%.9g")
        return buffer.getvalue()

    def to_csv(self, path: Path) -> None:
        """Write the file columns to ``path`` atomically (see :meth:`to_csv_text`)."""
        write_text_atomic(Path(path), self.to_csv_text())

    @classmethod
    def from_csv(cls, path: Path) -> "TimeSeries":
        """Read a file written by :meth:`to_csv`."""
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        with Path(path).open() as handle:
            header = handle.readline().strip().split(",")
        return cls({name: data[:, i] for i, name in enumerate(header)})


def uniform_grid(start: float, end: float, step: float) -> np.ndarray:
    """The uniform time grid ``start, start + step, ...`` up to ``end`` (within round-off) [s]."""
    count = int(np.floor((end - start) / step + 1e-9)) + 1
    return start + step * np.arange(count)


def resample_signal(time: np.ndarray, values: np.ndarray, step: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The one resampler: linear interpolation of ``values`` onto :func:`uniform_grid` of ``time``.

    Parameters
    ----------
    time : ndarray
        Sample times [s], increasing, possibly non-uniform.
    values : ndarray
        Samples, same length as ``time`` [any unit].
    step : float, optional
        Grid step [s]; default the median step of ``time``.

    Returns
    -------
    (ndarray, ndarray)
        Uniform grid [s] and the interpolated values [same unit].
    """
    time = np.asarray(time, dtype=float)
    step = float(np.median(np.diff(time))) if step is None else float(step)
    grid = uniform_grid(float(time[0]), float(time[-1]), step)
    return grid, np.interp(grid, time, values)


def resample_uniform(columns: dict[str, np.ndarray], rtol: float = 1e-6) -> dict[str, np.ndarray]:
    """Return the columns on a uniform time grid; unchanged if already uniform.

    Exudyn's implicit solvers cut the step when Newton fails, which leaves non-uniform samples;
    those are linearly interpolated (:func:`resample_signal`) onto the nominal (median) step.
    """
    time = columns["time_s"]
    steps = np.diff(time)
    if steps.size == 0 or np.allclose(steps, steps[0], rtol=rtol, atol=1e-12):
        return columns
    step = float(np.median(steps))
    grid = uniform_grid(float(time[0]), float(time[-1]), step)
    return {name: (grid if name == "time_s" else np.interp(grid, time, values)) for name, values in columns.items()}

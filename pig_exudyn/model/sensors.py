"""Exudyn sensors of a PIG system, and reading them back as plain arrays.

Sensors are stored internally (``storeInternal=True``) at the solver's output step, which by default
is every integration step: the weld spike is too narrow to be read from a coarser output.

Besides the kinematic sensors and every tip's position and velocity (the contact forces are formed
from them), every body's kinetic energy and position (for its gravity potential, which Exudyn's body
PotentialEnergy does not include), every spring's potential energy and every damper's relative
velocity is recorded, so the energy balance can be formed from the forces themselves (see
:mod:`pig_exudyn.simulate.extract`). Those ~160 energy sensors are left out with
``output.energy: false`` (sweeps that need only peaks and forces).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from pig_exudyn.model.ancf import add_ring_sensors

if TYPE_CHECKING:
    from pig_exudyn.model.builder import PigSystem

OV = exu.OutputVariableType


def _body_sensor(mbs, body: int, variable, local_position=(0.0, 0.0, 0.0)) -> int:
    return mbs.AddSensor(
        eii.SensorBody(
            bodyNumber=body,
            localPosition=list(local_position),
            outputVariableType=variable,
            storeInternal=True,
            writeToFile=False,
        )
    )


def _object_sensor(mbs, obj: int, variable) -> int:
    return mbs.AddSensor(
        eii.SensorObject(objectNumber=obj, outputVariableType=variable, storeInternal=True, writeToFile=False)
    )


def add_sensors(system: PigSystem) -> None:
    """Attach all sensors to ``system`` and record their indices in its handles."""
    mbs, cfg, body = system.mbs, system.config, system.body
    front_mark = [cfg.body.front_mark - cfg.body.com_offset, 0.0, 0.0]
    system.sensors.update(
        com_position=_body_sensor(mbs, body, OV.Position),
        com_velocity=_body_sensor(mbs, body, OV.Velocity),
        com_acceleration=_body_sensor(mbs, body, OV.Acceleration),
        angular_acceleration=_body_sensor(mbs, body, OV.AngularAcceleration),
        com_rotation=_body_sensor(mbs, body, OV.Rotation),  # Tait-Bryan angles: the pitch angle
        front_acceleration=_body_sensor(mbs, body, OV.Acceleration, front_mark),
        drive_force=_object_sensor(mbs, system.drive, OV.Force),
    )
    for ring in system.rings:  # nodal coordinates and velocities: contact forces and energy are formed from them
        add_ring_sensors(mbs, ring)
    segs = system.segments
    tip = system.tip_local_position
    system.tip_sensors.update(
        tip_position=[_body_sensor(mbs, s.rod, OV.Position, tip) for s in segs],
        tip_velocity=[_body_sensor(mbs, s.rod, OV.Velocity, tip) for s in segs],
    )
    if not cfg.output.energy:
        return
    system.energy_sensors.update(
        kinetic=[_body_sensor(mbs, b, OV.KineticEnergy) for b in system.bodies],
        body_position=[_body_sensor(mbs, b, OV.Position) for b in system.bodies],
        spring_potential=[_object_sensor(mbs, s.radial_spring, OV.PotentialEnergy) for s in segs]
        + [_object_sensor(mbs, s.axial_spring, OV.PotentialEnergy) for s in segs]
        + [_object_sensor(mbs, s.circumferential_spring, OV.PotentialEnergy) for s in segs],
        radial_velocity=[_object_sensor(mbs, s.radial_spring, OV.VelocityLocal) for s in segs],
        axial_angular_velocity=[_object_sensor(mbs, s.axial_spring, OV.AngularVelocityLocal) for s in segs],
        # body-point sensors: measured ~15 % cheaper per step than the connectors' own outputs
        rod_velocity=[_body_sensor(mbs, s.rod, OV.Velocity) for s in segs],
    )


def read_sensor(mbs, sensor: int) -> np.ndarray:
    """Stored data of one sensor: column 0 is time [s], the rest the value's components (SI)."""
    return np.asarray(mbs.GetSensorStoredData(sensor))


def read_sensor_values(mbs, sensors: list[int]) -> np.ndarray:
    """Values (without time) of several sensors stacked: shape (n_sensors, n_samples, n_components)."""
    return np.stack([read_sensor(mbs, s)[:, 1:] for s in sensors])

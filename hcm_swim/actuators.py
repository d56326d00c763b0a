"""Drive signals: what the pneumatic channels and the servo do over time, written into ``ctrl``.

Both drives alternate at the tail-beat frequency f: the first half period pushes the core ends
towards ``first_sign`` (the side that snaps the assembled clip), the second half the other way.

Pneumatic: channel a is connected to the supply (gauge pressure p_s) for the first half period and
vented for the second, channel b the opposite. Each channel's pressure follows the first-order
model of a chamber filled and vented through a tube and valve, dp/dt = (p_cmd - p) / tau, with
tau the fill or vent time (the update is the exact solution over a step). The pair's rest position
at the pushed point moves by (p_a - p_b) times the free stroke per pascal, from where the actuators
were fitted (the assembled clip's core ends); fish_model.PneumaticActuator.

Servo: the horn angle command is a square wave +-alpha_max; the horn follows it at the datasheet
speed (slew limit), and the position actuator (gain and force limit from the stall torque, see
fish_model.ServoActuator) tracks the horn tip's lateral position r sin(alpha).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from hcm_swim.fish_model import PneumaticActuator, ServoActuator


@dataclasses.dataclass
class PneumaticDrive:
    """Alternating pressurisation of the antagonistic pair."""

    actuator: PneumaticActuator
    supply_pressure_pa: float
    frequency_hz: float
    first_sign: float
    rest_position_m: float = 0.0
    pressure_a_pa: float = 0.0
    pressure_b_pa: float = 0.0

    def advance(self, time_s: float, dt_s: float) -> float:
        """Advances the channel pressures over [t, t + dt]; returns the pair's rest position [m]."""
        first_half = (time_s * self.frequency_hz) % 1.0 < 0.5
        self.pressure_a_pa = self._relax(self.pressure_a_pa, self.supply_pressure_pa if first_half else 0.0, dt_s)
        self.pressure_b_pa = self._relax(self.pressure_b_pa, 0.0 if first_half else self.supply_pressure_pa, dt_s)
        return self.rest_position_m + self.signal * self.actuator.stroke_per_pascal_m

    def _relax(self, p: float, target: float, dt: float) -> float:
        tau = self.actuator.fill_time_s if target > p else self.actuator.vent_time_s
        return target + (p - target) * math.exp(-dt / tau)

    @property
    def signal(self) -> float:
        """Net pressure p_a - p_b [Pa], signed towards ``first_sign``."""
        return self.first_sign * (self.pressure_a_pa - self.pressure_b_pa)


@dataclasses.dataclass
class ServoDrive:
    """A slew-limited square-wave position command of the servo horn."""

    actuator: ServoActuator
    amplitude_rad: float
    frequency_hz: float
    first_sign: float
    angle_rad: float = 0.0

    def advance(self, time_s: float, dt_s: float) -> float:
        """Moves the horn towards this half period's end angle; returns the lateral target [m]."""
        first_half = (time_s * self.frequency_hz) % 1.0 < 0.5
        command = self.first_sign * self.amplitude_rad * (1.0 if first_half else -1.0)
        step = self.actuator.speed_rad_s * dt_s
        self.angle_rad += float(np.clip(command - self.angle_rad, -step, step))
        return self.actuator.horn_radius_m * math.sin(self.angle_rad)

    @property
    def signal(self) -> float:
        """Horn angle [rad]."""
        return self.angle_rad

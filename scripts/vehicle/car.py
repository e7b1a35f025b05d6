"""A car for ShiftInVehicle.ssp, packaged as an FMU by PythonFMU (another exporter than the
shifter's): the acceleration at the shifter's mount in the lever plane of docs/model.md (X
forward, Y up), for a car that crosses a bump and then brakes hard to a stop.

- The bump: at `bump_time` the body rises and falls over `bump_duration`, one full sine of
  vertical acceleration with amplitude `bump_peak` (up first).
- The brake: from `brake_time` the deceleration builds up to `brake_decel` over `brake_rise`
  (the brake's jerk) and holds until the car, from `speed`, stops; then it is 0.

Outputs `ax`, `ay` (m/s²) feed ShiftRobot's `base_ax`, `base_ay`; `v` is the car's speed.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Car(Fmi2Slave):
    author = "ShiftRobot FMU"
    description = "A car crossing a bump and braking hard: the acceleration at the shifter's mount"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.speed = 20.0
        self.bump_time = 0.5
        self.bump_duration = 0.08
        self.bump_peak = 30.0
        self.brake_time = 1.5
        self.brake_decel = 9.0
        self.brake_rise = 0.15
        self.ax = 0.0
        self.ay = 0.0
        self.v = self.speed
        for name in ("speed", "bump_time", "bump_duration", "bump_peak", "brake_time", "brake_decel",
                     "brake_rise"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.fixed))
        for name in ("ax", "ay", "v"):
            self.register_variable(Real(name, causality=Fmi2Causality.output))

    def accelerations(self, t):
        """(ax, ay) at time t, and the speed."""
        ay = 0.0
        s = (t - self.bump_time) / self.bump_duration
        if 0.0 <= s <= 1.0:
            ay = self.bump_peak * math.sin(2.0 * math.pi * s)
        # speed while braking: the ramp's integral, then constant deceleration
        tb = t - self.brake_time
        if tb <= 0.0:
            return 0.0, ay, self.speed
        r = self.brake_rise
        lost = self.brake_decel * (tb * tb / (2 * r) if tb < r else tb - r / 2)
        if lost >= self.speed:
            return 0.0, ay, 0.0
        decel = self.brake_decel * min(tb / r, 1.0)
        return -decel, ay, self.speed - lost

    def exit_initialization_mode(self):
        self.ax, self.ay, self.v = self.accelerations(0.0)

    def do_step(self, current_time, step_size):
        # the value at the step's start: the shifter holds it over the step
        self.ax, self.ay, self.v = self.accelerations(current_time + step_size)
        return True

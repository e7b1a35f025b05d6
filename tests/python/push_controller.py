"""A shift controller for co-simulation tests, packaged as an FMU by pythonfmu: it drives the
robot's X actuator so that the lever travels from `q_start` to `q_lock` at `speed`, then locks
the actuators (output `locked`) so the passive process starts."""

import math

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PushController(Fmi2Slave):
    author = "ShiftRobot tests"
    description = "Pushes the shift lever to a lock angle, then locks the robot"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.H = 0.6779
        self.q_start = math.radians(79.2)
        self.q_lock = math.radians(76.3)
        self.speed = math.radians(10.0)
        self.x = self.H / math.tan(self.q_start)
        self.locked = False
        for name in ("H", "q_start", "q_lock", "speed"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Real("x", causality=Fmi2Causality.output))
        self.register_variable(Boolean("locked", causality=Fmi2Causality.output, variability=Fmi2Variability.discrete))

    def do_step(self, current_time, step_size):
        q = max(self.q_lock, self.q_start - self.speed * (current_time + step_size))
        self.x = self.H / math.tan(q)
        self.locked = q <= self.q_lock
        return True

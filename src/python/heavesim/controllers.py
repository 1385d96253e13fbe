"""Position loops written in Python, for Model.from_yaml(..., controller=...).

A controller is any callable taking a heavesim.ControlInput (motor-shaft units: the
angle theta_m(k) in rad, the reference theta_r(k..k+Np) in rad, the period T, W(k-1)
and the bounds every command meets) and returning W(k) in rad/s at the motor. The host
holds the returned W inside the bounds, as the built-in controllers hold their own.
Optional methods: reset(), and save_state() -> bytes / load_state(bytes) for Data.save.
"""

import math
import struct


def limit(candidate, previous, speed_bound, increment_bound):
    """The command nearest candidate with |W| <= speed_bound and |W - previous| <=
    increment_bound, both true in floating point: the rule of
    src/control/command_limit.h (LimitCommand), written again in Python."""
    if not math.isfinite(candidate):
        candidate = previous
    w = min(max(candidate, previous - increment_bound), previous + increment_bound)
    w = min(max(w, -speed_bound), speed_bound)
    # previous + bound may round one ulp past the bound: step inward
    for _ in range(8):
        if not w - previous > increment_bound:
            break
        w = math.nextafter(w, -speed_bound)
    for _ in range(8):
        if not w - previous < -increment_bound:
            break
        w = math.nextafter(w, speed_bound)
    return w


class PI:
    """W = Kp e + Ki I, I(k) = I(k-1) + T e, e = theta_r(k) - theta_m(k) (paper Formula
    17), limited, with conditional-integration anti-windup: I is not advanced while the
    limit is active and e pushes further into it. The C++ PiController's law
    (src/control/pi_controller.cc); tests/python/test_controller.py holds them equal."""

    def __init__(self, kp_1ps=20.0, ki_1ps2=100.0):
        self.kp_1ps = float(kp_1ps)
        self.ki_1ps2 = float(ki_1ps2)
        self.integral_rad_s = 0.0

    def reset(self):
        """Zeroes the integral (Data(model) calls it at the run's start)."""
        self.integral_rad_s = 0.0

    def __call__(self, inp):
        e = inp.reference_rad[0] - inp.motor_angle_rad
        advanced = self.integral_rad_s + inp.period_s * e
        unlimited = self.kp_1ps * e + self.ki_1ps2 * advanced
        w = limit(unlimited, inp.previous_command_rad_s, inp.speed_bound_rad_s, inp.increment_bound_rad_s)
        excess = unlimited - w
        winding = (excess > 0.0 and e > 0.0) or (excess < 0.0 and e < 0.0)
        if not winding:
            self.integral_rad_s = advanced
        return w

    def save_state(self):
        """The integral as 8 bytes, for a checkpoint (Data.save)."""
        return struct.pack("<d", self.integral_rad_s)

    def load_state(self, state):
        """The integral back from save_state's bytes (Data.restore)."""
        (self.integral_rad_s,) = struct.unpack("<d", state)

"""A position loop written in Python: heavesim.controllers.PI, the C++ PI's law, run as
the drive's position loop on Case 1, beside the built-in PI. The two give the same run.
A controller is any callable(ControlInput) -> W (rad/s at the motor).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/python_controller.py
"""

import argparse
import time

import numpy as np

import heavesim
from heavesim.controllers import PI



class PD:
    """A controller of one's own: W = Kp e + Kd de/dt on the error, plus the reference's rate."""

    def __init__(self, kp_1ps=20.0):
        self.kp_1ps = kp_1ps

    def __call__(self, inp):
        ref = inp.reference_rad
        feedforward = (ref[1] - ref[0]) / inp.period_s  # the preview's rate
        return self.kp_1ps * (ref[0] - inp.motor_angle_rad) + feedforward


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=20.0)
    args = p.parse_args()
    case1 = heavesim.data_path("scenarios", "paper", "case1.yaml")
    sets = {"duration_s": args.duration, "control.controller": "pi"}

    for label, controller in [("C++ PI", None), ("Python PI", PI(20.0, 100.0)), ("Python PD + feedforward", PD())]:
        model = heavesim.Model.from_yaml(case1, overrides=sets, controller=controller)
        data = heavesim.Data(model)
        t0 = time.perf_counter()
        cols = heavesim.run(model, data)
        wall = time.perf_counter() - t0
        print(f"{label:24s} CE {heavesim.ce_percent(model, data):6.2f} %   "
              f"std(load heave) {np.std(cols['load_heave_m']):.4f} m   {wall:.2f} s wall")


if __name__ == "__main__":
    main()

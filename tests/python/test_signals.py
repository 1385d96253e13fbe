"""Ctrl-C reaches step() and run(): the loop runs with the GIL released, notes SIGINT
itself and hands it to Python between whole steps, every 20 ms of wall time
(src/python/run_released.cc, docs/python.md). A child interpreter gets SIGINT 0.3 s
into a call that would take days; the call must end within 0.5 s with KeyboardInterrupt
and leave the Data as a whole number of steps, from which it goes on as if never stopped."""

import os
import signal
import subprocess
import sys
import time

import pytest

from child import PRELUDE

CHILD = PRELUDE + """
import time
python = "{controller}" == "python"  # a Python position loop holding the drum still
model = heavesim.Model.from_yaml(CASE1, overrides={{"duration_s": 5, "control.controller": "none" if
                                                   "{controller}" == "none" else "pi"}},
                                 controller=(lambda inp: 0.0) if python else None)
data = heavesim.Data(model)
heavesim.step(model, data, 7)
print("ready", flush=True)
start = time.monotonic()
try:
    {call}
    print("returned", flush=True)
except KeyboardInterrupt:
    took = time.monotonic() - start
    print("interrupted", took, data.step_count, flush=True)
# the Data is a whole step's, a Python controller's too (the signal is taken between
# steps, not inside its call): its clock agrees, and it goes on exactly as a Data never stopped
assert abs(data.time_s - data.step_count * model.physics_dt_s) < 1e-9
alone = heavesim.Data(model)
heavesim.step(model, alone, data.step_count)
heavesim.step(model, data, 250)
heavesim.step(model, alone, 250)
assert alone.sample() == data.sample()
assert heavesim.ce_percent(model, alone) == heavesim.ce_percent(model, data)
print("consistent", flush=True)
"""


@pytest.mark.parametrize("call", ["heavesim.step(model, data, 10**12)", "heavesim.run(model, data, until_s=1e6)"])
@pytest.mark.parametrize("controller", ["none", "pi", "python"])
def test_ctrl_c_stops_a_long_call_within_half_a_second(call, controller):
    child = subprocess.Popen([sys.executable, "-c", CHILD.format(call=call, controller=controller)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=dict(os.environ))
    try:
        assert child.stdout.readline().strip() == "ready", child.stderr.read()
        time.sleep(0.3)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline().split()
        latency = time.monotonic() - sent
        out, err = child.communicate(timeout=120)
    finally:
        child.kill()
    assert child.returncode == 0, f"exit {child.returncode}\n{out}\n{err}"
    assert line and line[0] == "interrupted", (line, err)
    took = float(line[1])
    print(f"{controller}, {call}: the call took {took:.3f} s, ended {1000 * latency:.0f} ms after SIGINT; "
          f"{out.split()[-1]}")
    assert 0.3 <= took < 0.5, f"the call took {took:.3f} s"
    assert latency < 0.2, f"{latency:.3f} s from SIGINT to the call's end"
    assert int(line[2]) > 7  # it stepped before the signal
    assert "consistent" in out, out

"""Data.restore() of bytes a user made or broke: each restores or raises StateError, and
a restored Data steps (or stops on a NumericalFault); nothing crashes the interpreter.
Bytes of another Model, and an index out of its table (DriveState.next_change = -1),
are StateError (the C++ restore's checks, src/sim/data.cc and the blocks it restores).
The fuzzing runs in a child interpreter, so a crash, or a step that does not end within
20 s, is a failed test naming the blob."""

from child import require_clean_exit, run_child

BLOBS = 20000

FUZZ = r"""
import faulthandler
import math
import random
import struct

# a driven run with a scheduled motor change (drive.changes), past its change: the
# drive's state holds next_change = 1, an index into that schedule
scenario = {"extends": CASE1, "duration_s": 2, "control": {"controller": "pi"},
            "drive": {"changes": [{"at_s": 1.0, "R_s_ohm": 4.321, "L_d_H": 7.12e-5, "L_q_H": 7.13e-5}]}}
model = heavesim.Model.from_dict(scenario)
data = heavesim.Data(model)
heavesim.step(model, data, 1200)
blob = data.save()

# DriveState (src/drive/drive.h): the present electrical values, then next_change
electrical = struct.pack("<3d", 4.321, 7.12e-5, 7.13e-5)
at = [i for i in range(len(blob)) if blob.startswith(electrical, i)
      and struct.unpack_from("<i", blob, i + len(electrical))[0] == 1]
assert len(at) == 1, at
next_change = bytearray(blob)
struct.pack_into("<i", next_change, at[0] + len(electrical), -1)

rng = random.Random(30)
INT32 = [-1, -2, 2**31 - 1, -2**31, 2**24, 3]
INT64 = [-1, 2**62, 2**63 - 1, -2**63, 2**40, 2**32]
DOUBLE = [math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, 0.0, -1.0]


def mutate(b):
    b = bytearray(b)
    kind = rng.randrange(7)
    at = rng.randrange(len(b) - 8)
    if kind == 0:
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
    elif kind == 1:
        struct.pack_into("<i", b, at, rng.choice(INT32))
    elif kind == 2:
        struct.pack_into("<q", b, at, rng.choice(INT64))
    elif kind == 3:
        struct.pack_into("<d", b, at, rng.choice(DOUBLE))
    elif kind == 4:
        del b[rng.randrange(len(b)):]
    elif kind == 5:
        b[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    else:
        for i in range(at, min(len(b), at + rng.randint(1, 32))):
            b[i] = rng.randrange(256)
    return bytes(b)


# an index one before the schedule: refused, not read
try:
    data.restore(bytes(next_change))
except heavesim.StateError as e:
    print("next_change = -1: StateError:", e)
else:
    print("next_change = -1: restored")
data.restore(blob)

counts = {"restored": 0, "StateError": 0, "fault after": 0}
unexpected = []
for n in range(BLOBS_COUNT):
    what, mutated = f"mutation {n}", mutate(blob)
    sys.stderr.write(what + "\n")
    sys.stderr.flush()
    # a step that never ends is no answer either: the child then exits, naming the blob
    faulthandler.dump_traceback_later(20, exit=True)
    try:
        data.restore(mutated)
    except heavesim.StateError:
        counts["StateError"] += 1
    except Exception as e:
        unexpected.append(f"{what}: restore raised {type(e).__name__}: {e}")
    else:
        counts["restored"] += 1
        try:
            heavesim.step(model, data, 1)
        except heavesim.NumericalFault:
            counts["fault after"] += 1
        except Exception as e:
            unexpected.append(f"{what}: step after restore raised {type(e).__name__}: {e}")
    try:
        data.restore(blob)  # the good bytes always restore, whatever came before
    except Exception as e:
        unexpected.append(f"{what}: then the good bytes raised {type(e).__name__}: {e}")
        data = heavesim.Data(model)
        data.restore(blob)
faulthandler.cancel_dump_traceback_later()
print(counts)
print("unexpected", len(unexpected))
for line in unexpected[:20]:
    print(line)
"""


def test_restore_of_mutated_bytes_never_crashes():
    out = require_clean_exit(run_child(FUZZ.replace("BLOBS_COUNT", str(BLOBS)), timeout=1200))
    print(out)
    assert "next_change = -1: StateError:" in out, out
    assert "unexpected 0" in out, out


def test_bytes_of_another_model_raise_state_error():
    out = require_clean_exit(run_child("""
        base = {"duration_s": 2, "control.controller": "pi"}
        one = heavesim.Model.from_yaml(CASE1, overrides=base)
        other = heavesim.Model.from_yaml(CASE1, overrides=dict(base, **{"rope.length_m": 20}))
        saved = heavesim.Data(one)
        heavesim.step(one, saved, 100)
        try:
            heavesim.Data(other).restore(saved.save())
        except heavesim.StateError as e:
            print("StateError:", e)
        else:
            print("accepted")
    """))
    assert "StateError:" in out, out

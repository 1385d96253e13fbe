#!/usr/bin/python3
"""scripts/benchmark_table.py on synthetic compare --seeds tables whose right output is known."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "benchmark_table.py")


def cell(scenario, controller, mean, half, *, best=False, failed=(), w=0, dw=0, seeds=(11, 12)):
    c = {"scenario": scenario, "controller": controller, "n_seeds": len(seeds),
         "n_ok": len(seeds) - len(failed), "n_failed": len(failed), "failed_seeds": list(failed),
         "status": "failed_seeds" if failed else "ok", "W_violations": w, "dW_violations": dw,
         "claimed_best": best,
         "per_seed": [{"seed": s, "status": "failed" if s in failed else "ok"} for s in seeds]}
    if not failed:
        c.update({"ce_mean_percent": mean, "ce_ci95_half_width_percent": half,
                  "ce_ci95_low_percent": mean - half, "ce_ci95_high_percent": mean + half,
                  "effort": {"rms_current_A": 26.25, "peak_power_kW": 31.04, "rms_dW_dt_mps2": 0.555}})
    return c


TABLE = [
    # case a: mpc claimed best, its interval above adrc's
    cell("a", "pi", 90.0, 0.5), cell("a", "adrc", 91.0, 0.5), cell("a", "mpc", 95.0, 0.5, best=True),
    # case b: mpc below pi with intervals apart; adrc broke the limits (higher mean, not eligible)
    cell("b", "pi", 90.0, 0.2), cell("b", "adrc", 99.0, 0.1, w=12), cell("b", "mpc", 80.0, 0.2),
    # case c: overlap; adrc lost a seed
    cell("c", "pi", 90.0, 2.0), cell("c", "adrc", 0, 0, failed=(12,)), cell("c", "mpc", 91.0, 2.0),
]


def run(table, *args):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "table.json")
        with open(path, "w", encoding="utf-8") as f:
            f.write(table if isinstance(table, str) else json.dumps(table))
        return subprocess.run([sys.executable, SCRIPT, path, *args], capture_output=True, text=True)


class BenchmarkTable(unittest.TestCase):
    def setUp(self):
        r = run(TABLE, "--controllers", "pi,adrc,mpc")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.out = r.stdout
        self.lines = self.out.splitlines()

    def row(self, table_index, scenario):
        """The row of `scenario` in the first (0) or second (1) table."""
        rows = [l for l in self.lines if l.startswith("| %s |" % scenario)]
        self.assertEqual(len(rows), 2, self.out)
        return [c.strip() for c in rows[table_index].strip("|").split("|")]

    def test_header_names_the_seeds_and_the_controllers_in_order(self):
        self.assertIn("CE % over seeds 11..12", self.out)
        self.assertIn("| case | pi | adrc | mpc |", self.lines)

    def test_mean_and_half_width_and_the_claimed_best(self):
        self.assertEqual(self.row(0, "a"), ["a", "90.00 +/- 0.50", "91.00 +/- 0.50", "**95.00 +/- 0.50** best"])

    def test_violations_beside_the_ce(self):
        self.assertEqual(self.row(0, "b")[2], "99.00 +/- 0.10 (W/dW violations 12/0)")

    def test_a_failed_seed_shows_no_ce_and_no_effort(self):
        self.assertEqual(self.row(0, "c")[2], "failed: seed 12")
        self.assertEqual(self.row(1, "c")[2], "-")

    def test_effort(self):
        self.assertEqual(self.row(1, "a")[1], "26.2 / 31.0 / 0.56")

    def test_mpc_against_the_best_eligible_paper_controller(self):
        self.assertIn("- a: mpc 95.00 against adrc 91.00, +4.00 points (above, intervals apart)", self.lines)
        # adrc's 99 broke the limits: pi is the best eligible one
        self.assertIn("- b: mpc 80.00 against pi 90.00, -10.00 points (below, intervals apart)", self.lines)
        self.assertIn("- c: mpc 91.00 against pi 90.00, +1.00 points (intervals overlap: neither is above)",
                      self.lines)

    def test_same_table_same_bytes(self):
        self.assertEqual(run(TABLE, "--controllers", "pi,adrc,mpc").stdout, self.out)

    def test_not_a_table_is_exit_2_with_the_file(self):
        for bad in ("{", "{}", json.dumps([{"scenario": "a"}])):
            r = run(bad)
            self.assertEqual(r.returncode, 2, bad)
            self.assertIn("table.json", r.stderr)
            self.assertEqual(r.stdout, "")


if __name__ == "__main__":
    unittest.main()

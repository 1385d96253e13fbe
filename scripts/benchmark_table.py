#!/usr/bin/python3
"""The README's benchmark tables from a `heavesim compare --seeds` table.json.

usage: benchmark_table.py TABLE.json [--controllers pi,adrc,...]

Writes Markdown to standard output: the CE table (a row per case, a column per controller:
mean CE +/- the half-width of its 95 % interval, **bold** where compare claimed the win), the
effort table (rms current, peak power, rms dW/dt of the rope), and a line per case comparing the
mpc with the best of the paper's controllers. A cell with a failed seed shows no CE (a failed run
is never shown as a result) but the seeds that failed; a cell whose seeds broke Formula (37)'s
limits shows its CE with the violations beside it, and is never the best. The output depends on
table.json alone, so the same runs give the same bytes.
"""

import json
import sys

PAPER_CONTROLLERS = ("pi", "adrc", "mptp", "pso-mptp")


def fixed(value, digits):
    return f"{value:.{digits}f}"


def eligible(cell):
    """What compare --seeds may claim a win for (src/sim/compare_seeds.cc, Eligible)."""
    return (cell["n_failed"] == 0 and "ce_ci95_low_percent" in cell
            and cell["W_violations"] == 0 and cell["dW_violations"] == 0)


def ce_text(cell):
    if cell["n_failed"] > 0:
        return "failed: seed%s %s" % ("s" if cell["n_failed"] > 1 else "",
                                      ", ".join(str(s) for s in cell["failed_seeds"]))
    if "ce_mean_percent" not in cell:
        return "no run"
    text = fixed(cell["ce_mean_percent"], 2)
    if "ce_ci95_half_width_percent" in cell:
        text += " +/- " + fixed(cell["ce_ci95_half_width_percent"], 2)
    if cell["claimed_best"]:
        text = "**" + text + "** best"
    if cell["W_violations"] or cell["dW_violations"]:
        text += " (W/dW violations %d/%d)" % (cell["W_violations"], cell["dW_violations"])
    return text


def effort_text(cell):
    if cell["n_failed"] > 0 or "effort" not in cell:
        return "-"
    e = cell["effort"]
    return "%s / %s / %s" % (fixed(e["rms_current_A"], 1), fixed(e["peak_power_kW"], 1),
                             fixed(e["rms_dW_dt_mps2"], 2))


def mpc_line(scenario, cells):
    """The mpc against the best paper controller of one case: the difference of the means and
    whether the intervals leave each other (the only case in which one is above the other)."""
    mpc = cells.get("mpc")
    paper = [cells[c] for c in PAPER_CONTROLLERS if c in cells and eligible(cells[c])]
    if mpc is None or not paper:
        return None
    best = max(paper, key=lambda c: c["ce_mean_percent"])
    name = "%s %s" % (best["controller"], fixed(best["ce_mean_percent"], 2))
    if not eligible(mpc):
        return "- %s: mpc not comparable (%s); best paper controller %s" % (
            scenario, ce_text(mpc), name)
    diff = mpc["ce_mean_percent"] - best["ce_mean_percent"]
    if mpc["ce_ci95_low_percent"] > best["ce_ci95_high_percent"]:
        verdict = "above, intervals apart"
    elif mpc["ce_ci95_high_percent"] < best["ce_ci95_low_percent"]:
        verdict = "below, intervals apart"
    else:
        verdict = "intervals overlap: neither is above"
    return "- %s: mpc %s against %s, %+.2f points (%s)" % (
        scenario, fixed(mpc["ce_mean_percent"], 2), name, diff, verdict)


def format_tables(table, controllers=None):
    scenarios, by_scenario = [], {}
    for cell in table:
        s = cell["scenario"]
        if s not in by_scenario:
            scenarios.append(s)
            by_scenario[s] = {}
        by_scenario[s][cell["controller"]] = cell
    if controllers is None:
        controllers = []
        for cell in table:
            if cell["controller"] not in controllers:
                controllers.append(cell["controller"])
    seeds = sorted({row["seed"] for cell in table for row in cell.get("per_seed", [])})
    seed_text = "%d..%d" % (seeds[0], seeds[-1]) if seeds else "none"

    out = []
    out.append("CE %% over seeds %s (mean +/- half-width of the 95 %% interval):" % seed_text)
    out.append("")
    out.append("| case | " + " | ".join(controllers) + " |")
    out.append("|---" * (len(controllers) + 1) + "|")
    for s in scenarios:
        row = [ce_text(by_scenario[s][c]) if c in by_scenario[s] else "-" for c in controllers]
        out.append("| " + s + " | " + " | ".join(row) + " |")
    out.append("")
    out.append("Effort, the seeds' mean rms current A / largest peak power kW / mean rms dW/dt "
               "of the rope m/s^2:")
    out.append("")
    out.append("| case | " + " | ".join(controllers) + " |")
    out.append("|---" * (len(controllers) + 1) + "|")
    for s in scenarios:
        row = [effort_text(by_scenario[s][c]) if c in by_scenario[s] else "-" for c in controllers]
        out.append("| " + s + " | " + " | ".join(row) + " |")
    lines = [mpc_line(s, by_scenario[s]) for s in scenarios]
    lines = [line for line in lines if line]
    if lines:
        out.append("")
        out.append("The mpc against the best of " + ", ".join(PAPER_CONTROLLERS) + ":")
        out.append("")
        out.extend(lines)
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) < 2:
        sys.stderr.write("usage: benchmark_table.py TABLE.json [--controllers a,b,...]\n")
        return 2
    controllers = None
    if len(argv) == 4 and argv[2] == "--controllers":
        controllers = argv[3].split(",")
    try:
        with open(argv[1], encoding="utf-8") as f:
            table = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("%s: %s\n" % (argv[1], e))
        return 2
    if not isinstance(table, list):
        sys.stderr.write("%s: not a compare --seeds table (a list of cells)\n" % argv[1])
        return 2
    try:
        sys.stdout.write(format_tables(table, controllers))
    except (KeyError, TypeError, ValueError) as e:
        sys.stderr.write("%s: not a compare --seeds table: missing or bad %s\n" % (argv[1], e))
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

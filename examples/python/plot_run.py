"""A run of the paper's Case 1 plotted with matplotlib: boom-tip heave (what the
barge does) against load heave (what the compensated winch leaves).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_run.py --out runs/plot_run.png
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import heavesim  # noqa: E402



def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=30.0, help="simulated seconds")
    p.add_argument("--out", default="runs/plot_run.png")
    args = p.parse_args()

    case1 = heavesim.data_path("scenarios", "paper", "case1.yaml")
    model = heavesim.Model.from_yaml(case1, overrides={"duration_s": args.duration})
    data = heavesim.Data(model)
    cols = heavesim.run(model, data)
    print(f"{model.name}: {len(cols['time_s'])} rows, CE {heavesim.ce_percent(model, data):.1f} % ({model.controller})")

    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(cols["time_s"], cols["boom_tip_heave_m"], label="boom tip heave")
    ax.plot(cols["time_s"], cols["load_heave_m"], label="load heave")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("heave (m)")
    ax.set_title(f"{model.name}, {model.controller}")
    ax.legend()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

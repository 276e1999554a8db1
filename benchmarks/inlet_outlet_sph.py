"""SPH two-phase inlet/outlet buffer check (thesis §4.2, Figs. 4.5–4.7): particle count, outlet
pressure and inlet velocities against time, with the thesis' error bands.

Runs cases/inlet-outlet-check-sph.yaml (or reads a finished run with --run DIR), prints the
metrics and writes benchmarks/results/inlet-outlet-check-sph<suffix>.md and .png.

    python benchmarks/inlet_outlet_sph.py [--run DIR] [--set key=value ...] [--suffix S]
"""

from __future__ import annotations

import argparse
import csv
import json
import platform
import tempfile
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
CASE = ROOT / "cases" / "inlet-outlet-check-sph.yaml"


def read_series(run: Path) -> dict:
    with open(run / "series.csv") as f:
        rows = list(csv.DictReader(f))
    keys = ("time", "fluid_particles", "outlet_p_ratio", "inlet_u_ratio_fluid",
            "inlet_u_ratio_second_fluid")
    return {k: np.array([float(r[k]) if r.get(k) not in (None, "") else np.nan for r in rows])
            for k in keys}


def plot(series: dict, title: str, path: Path) -> None:
    fig = Figure(figsize=(9, 7.5), layout="constrained")
    FigureCanvasAgg(fig)
    t = series["time"]
    axes = fig.subplots(3, 1, sharex=True)
    axes[0].plot(t, series["fluid_particles"], color="0.2")
    axes[0].set_ylabel("fluid particles")
    axes[1].plot(t, series["outlet_p_ratio"], color="tab:red")
    axes[1].axhspan(0.99, 1.01, color="tab:red", alpha=0.12, label="±1 % (thesis)")
    axes[1].set_ylabel("outlet ⟨p⟩ / p^p")
    axes[2].plot(t, series["inlet_u_ratio_second_fluid"], color="tab:orange", label="light")
    axes[2].plot(t, series["inlet_u_ratio_fluid"], color="tab:blue", label="heavy")
    axes[2].axhspan(0.95, 1.05, color="tab:orange", alpha=0.12, label="±5 %")
    axes[2].axhspan(0.85, 1.15, color="tab:blue", alpha=0.06, label="±15 % (thesis heavy)")
    axes[2].set_ylabel("inlet ⟨u_x⟩ / u^p")
    axes[2].set_xlabel("t [s]")
    for ax in axes[1:]:
        ax.legend(loc="lower right", fontsize=8)
    fig.suptitle(title)
    fig.savefig(path, dpi=110)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", help="a finished run directory of the check case")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    if args.run:
        run_dir = Path(args.run)
    else:
        from taichi_flow.config import load_case
        from taichi_flow.simulation import run

        run_dir = Path(tempfile.mkdtemp(prefix="io-check-"))
        run(load_case(CASE, args.set), run_dir, overwrite=True)
    summary = json.loads((run_dir / "summary.json").read_text())
    metrics = summary["metrics"]
    series = read_series(run_dir)
    name = f"inlet-outlet-check-sph{args.suffix}"
    plot(series, f"{summary['case']}: SPH inlet/outlet buffers", RESULTS / f"{name}.png")
    lines = [f"# {name}", "",
             f"`python benchmarks/inlet_outlet_sph.py {' '.join(f'--set {s}' for s in args.set)}`"
             f" ({platform.machine()}, {summary.get('wall_time_s', 'n/a'):.0f} s wall)", "",
             "| metric | value |", "|---|---|"]
    lines += [f"| {k} | {v:.4g} |" if isinstance(v, float) else f"| {k} | {v} |"
              for k, v in metrics.items()]
    (RESULTS / f"{name}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

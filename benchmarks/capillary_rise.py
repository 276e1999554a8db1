"""Capillary rise between two plates against Jurin's law (thesis §4.3.4), both methods.

Runs cases/capillary-rise-<method>.yaml (or tabulates finished run directories with --runs) and
reports, per run, the rise of the narrow channel's mean liquid height over the outer channel's
(the exact 2D force balance, analysis/bubbles.py) against 2σ cos θ/(Δρ g)(1/D_gap − 1/D_outer),
the meniscus-centre rise, how far from steady the run ended (the rise's asymptote from an
exponential fit of its last outputs), wall time and speed; writes
benchmarks/results/capillary-rise<suffix>.md and .png (rise against time).

    python benchmarks/capillary_rise.py [--methods lbm sph] [--set key=value ...]
    python benchmarks/capillary_rise.py --runs RUN_DIR [RUN_DIR ...] [--suffix S]
"""

from __future__ import annotations

import argparse
import csv
import json
import platform
import time
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from slug_periodic import result_path

from taichi_flow.config import load_case
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"


def asymptote(t: np.ndarray, rise: np.ndarray) -> tuple[float, float]:
    """(asymptote, time constant) of rise(t) ≈ A − B e^{−t/τ} from the increments of the last
    half of the outputs (log-linear fit); NaN where they do not decay monotonically."""
    half = len(t) // 2
    steps = np.diff(rise[half:])
    if len(steps) < 3 or (steps <= 0).any():
        return float("nan"), float("nan")
    slope = np.polyfit(t[half + 1:], np.log(steps), 1)[0]
    if slope >= 0:
        return float("nan"), float("nan")
    ratio = np.exp(slope * (t[1] - t[0]))
    return float(rise[-1] + steps[-1] * ratio / (1 - ratio)), float(-1 / slope)


def table_row(out: Path) -> dict:
    summary = json.loads((out / "summary.json").read_text())
    m = summary["metrics"]
    with open(out / "series.csv") as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in rows])
    rise = np.array([float(r["capillary_mean_height_gap"]) - float(r["capillary_mean_height_outer"])
                     for r in rows])
    limit, tau = asymptote(t, rise)
    case = load_case(out / "case.yaml")
    wetting = case.lbm.colour_gradient.wetting if case.method == "lbm" else "CSF-Π wall phase"
    speed = (f"{summary['mlups']:.2f} MLUPS" if case.method == "lbm"
             else f"{summary['particle_steps_per_s']:.3g} particle-steps/s")
    return {"run": out.name, "method": case.method, "wetting": wetting,
            "theta": case.solids[0].contact_angle, "t": t, "rise_series": rise,
            "rise": m["capillary_rise"], "jurin": m["jurin_rise"],  # 0 at θ = 90°: errors None
            "error": m["jurin_rel_error"], "meniscus_error": m["meniscus_rel_error"],
            "asymptote": limit, "tau": tau, "t_end": float(t[-1]),
            "wall": summary["wall_time_s"], "speed": speed}


def _fmt(value, spec: str) -> str:
    return "n/a (Jurin 0)" if value is None else format(value, spec)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--methods", nargs="+", choices=("lbm", "sph"), default=["lbm", "sph"])
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--runs", nargs="+", type=Path, help="tabulate these finished runs instead")
    p.add_argument("--out", type=Path, default=Path("runs/capillary-rise"))
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    outs = args.runs or []
    if not outs:
        for method in args.methods:
            out = args.out / method
            run(load_case(ROOT / "cases" / f"capillary-rise-{method}.yaml",
                          ["output.frames=false", *args.set]), out, overwrite=True)
            outs.append(out)
    rows = [table_row(out) for out in outs]
    for r in rows:
        print(f"{r['run']}: rise {r['rise'] * 1e3:.3f} mm vs Jurin {r['jurin'] * 1e3:.3f} mm, "
              f"error {_fmt(r['error'], '.4f')} (asymptote {r['asymptote'] * 1e3:.3f} mm), "
              f"{r['wall']:.0f} s")
    command = "python benchmarks/capillary_rise.py " + (
        "--runs " + " ".join(str(o) for o in outs) if args.runs else
        "--methods " + " ".join(args.methods) + "".join(" --set " + s for s in args.set))
    lines = ["# Capillary rise between two plates against Jurin's law\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`{command}`",
             "- rise = mean liquid height (area / width) in the 2 cm gap minus that in the 7 cm "
             "outer channel; in 2D the force balance makes it 2σ cos θ/(Δρ g)(1/D_gap − "
             "1/D_outer) at any Bond number (Jurin). Meniscus error: the same with the heights "
             "of the interface at the channel centres.",
             "- asymptote: A of rise ≈ A − B e^{−t/τ} fitted to the increments of the last half "
             "of the outputs (n/a where they are not monotone): where the run was heading.",
             "- targets at θ = 60°: issue 4 (LBM) within 2.5 % of Jurin, issue 5 (SPH) within "
             "4 % (thesis, 50k nodes / particles: LBM 2.5 %, SPH 5 %)", "",
             "| run | method | wetting | θ [°] | t [s] | rise [mm] | Jurin [mm] | error | "
             "meniscus error | asymptote [mm] (error) | τ [s] | wall [s] | speed |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        tail = "n/a" if np.isnan(r["asymptote"]) else f"{r['asymptote'] * 1e3:.3f}" + (
            f" ({abs(r['asymptote'] / r['jurin'] - 1):.4f})" if r["jurin"] else "")
        tau = "n/a" if np.isnan(r["tau"]) else f"{r['tau']:.1f}"
        lines.append(f"| {r['run']} | {r['method']} | {r['wetting']} | {r['theta']:g} | "
                     f"{r['t_end']:.0f} | {r['rise'] * 1e3:.3f} | {r['jurin'] * 1e3:.3f} | "
                     f"{_fmt(r['error'], '.4f')} | {_fmt(r['meniscus_error'], '.3f')} | {tail} | "
                     f"{tau} | "
                     f"{r['wall']:.0f} | {r['speed']} |")
    RESULTS.mkdir(exist_ok=True)
    stem = RESULTS / f"capillary-rise{args.suffix}"
    result_path(stem, ".md").write_text("\n".join(lines) + "\n")
    fig = Figure(figsize=(6, 4), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    for r in (r for r in rows if r["jurin"]):  # θ = 90°: Jurin 0, in the table only
        ax.plot(r["t"], r["rise_series"] / r["jurin"],
                label=f"{r['run']}: {r['method'].upper()} θ = {r['theta']:g}° ({r['wetting']})")
    ax.axhline(1.0, color="k", ls="--", lw=0.8, label="Jurin")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("rise of the gap over the outer channel / Jurin")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.savefig(result_path(stem, ".png"), dpi=110)


if __name__ == "__main__":
    main()

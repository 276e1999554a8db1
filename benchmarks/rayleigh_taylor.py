"""Rayleigh–Taylor (thesis §4.3.2, Grenier 2009 set-up): bubble/spike tips vs time, 3 grids.

Runs cases/rayleigh-taylor-lbm.yaml at several resolutions with the lattice velocity held fixed
(acoustic scaling, u_lattice of the thesis' g = 1e-4 at 282 nodes), prints the tip heights at
t/t_g = 1…5 and their relative differences (of the amplitude |y − 1|) against the finest grid,
and writes benchmarks/results/rayleigh-taylor-lbm.md and .png.

    python benchmarks/rayleigh_taylor.py [--resolutions 142 200 282]
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from taichi_flow.config import load_case
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
T_G = (2.0 / 9.81) ** 0.5


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--resolutions", type=int, nargs="+", default=[142, 200, 282])
    args = p.parse_args()
    tips, walls = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.resolutions:
            case = load_case(ROOT / "cases" / "rayleigh-taylor-lbm.yaml",
                             [f"lbm.resolution={n}", "lbm.tau=null", "lbm.u_lattice=0.11874",
                              "output.frames=false", "output.vtk=false"])
            s = run(case, Path(tmp) / str(n), progress=False).summary
            tips[n] = np.array(s["metrics"]["tip_positions"])
            walls[n] = (s["wall_time_s"], s["mlups"])
            print(f"{n}: wall {s['wall_time_s']:.1f} s, {s['mlups']:.2f} MLUPS", flush=True)
    fine = max(args.resolutions)
    ref = tips[fine]
    lines = ["# Rayleigh–Taylor instability (LBM): tip heights and grid convergence\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`python benchmarks/rayleigh_taylor.py --resolutions "
             f"{' '.join(map(str, args.resolutions))}`",
             "- density ratio 1.8, Re 420, no surface tension, interface y = 1 − 0.15 sin 2πx; "
             "bubble tip = highest point of the light fluid, spike tip = lowest point of the "
             "heavy; Δ = |difference of the amplitude |y − 1|| relative to the finest grid. "
             "Grenier 2009 gives no tip table, so grid convergence is the check (issue 4: ≤ 2 %).",
             "", "| t/t_g | " + " | ".join(f"bubble N={n} | spike N={n}" for n in args.resolutions)
             + " | " + " | ".join(f"Δ bubble {n} | Δ spike {n}" for n in args.resolutions
                                  if n != fine) + " |",
             "|" + "---|" * (1 + 2 * len(args.resolutions) + 2 * (len(args.resolutions) - 1))]
    for k in range(0, len(ref), 5):
        t = ref[k, 0] / T_G
        cells = [f"{t:.1f}"]
        for n in args.resolutions:
            cells += [f"{tips[n][k, 1]:.4f}", f"{tips[n][k, 2]:.4f}"]
        for n in args.resolutions:
            if n == fine:
                continue
            db = abs(tips[n][k, 1] - ref[k, 1]) / max(abs(ref[k, 1] - 1), 1e-9)
            ds = abs(tips[n][k, 2] - ref[k, 2]) / max(abs(ref[k, 2] - 1), 1e-9)
            cells += [f"{100 * db:.2f} %", f"{100 * ds:.2f} %"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "| nodes (x × y) | wall [s] | MLUPS |", "|---|---|---|"]
    lines += [f"| {n // 2} × {n} | {w:.1f} | {m:.2f} |" for n, (w, m) in walls.items()]
    (RESULTS / "rayleigh-taylor-lbm.md").write_text("\n".join(lines) + "\n")
    fig = Figure(figsize=(6, 4.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    for n in args.resolutions:
        (line,) = ax.plot(tips[n][:, 0] / T_G, tips[n][:, 1], label=f"bubble tip, {n // 2}×{n}")
        ax.plot(tips[n][:, 0] / T_G, tips[n][:, 2], ls="--", color=line.get_color(),
                label=f"spike tip, {n // 2}×{n}")
    ax.set_xlabel("t / t_g")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.savefig(RESULTS / "rayleigh-taylor-lbm.png", dpi=110)


if __name__ == "__main__":
    main()

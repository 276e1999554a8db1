"""Droplet on a wall: observed vs prescribed contact angle (thesis §4.3.3, Fig. 4.31).

Runs cases/contact-angle-<method>.yaml for each prescribed angle, measures the angle of the
steady droplet (circle fitted to the interface, through the droplet), prints the table with the
linear fit (slope, R²) and the mean absolute error, and writes
benchmarks/results/contact-angle-<method>.md and .png.

    python benchmarks/contact_angle.py [--method lbm|sph] [--angles 30 60 90 120 150]
                                       [--set key=value ...]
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
from slug_periodic import result_path, save

from taichi_flow.config import load_case
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--angles", type=float, nargs="+", default=[30, 60, 90, 120, 150])
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--suffix", default="", help="appended to the result file names")
    p.add_argument("--method", choices=("lbm", "sph"), default="lbm")
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for theta in args.angles:
            case = load_case(ROOT / "cases" / f"contact-angle-{args.method}.yaml",
                             [f"boundaries.bottom.contact_angle={theta}", "output.frames=false",
                              "output.vtk=false", *args.set])
            s = run(case, Path(tmp) / f"a{theta:g}", progress=False).summary
            got, drift = (s["metrics"][k] for k in ("contact_angle_deg",
                                                     "contact_angle_drift_deg"))
            rows.append((theta, got, drift, s["wall_time_s"],
                         s["mlups"] if args.method == "lbm" else s["particle_steps_per_s"]))
            print(f"θ = {theta:6.1f}°  observed {got:7.2f}°  error {got - theta:+6.2f}°  "
                  f"drift over the last quarter {drift or 0:+.2f}°  wall {s['wall_time_s']:.1f} s",
                  flush=True)
    x, y = np.array([r[0] for r in rows]), np.array([r[1] for r in rows])
    mae = float(np.abs(y - x).mean())
    if len(set(x)) >= 3:
        slope, intercept = np.polyfit(x, y, 1)
        r2 = 1 - ((y - (slope * x + intercept)) ** 2).sum() / ((y - y.mean()) ** 2).sum()
        fit = (f"linear fit observed = {slope:.4f} θ + {intercept:.3f}°, **R² = {r2:.5f}**, "
               f"**mean |error| = {mae:.2f}°**")
    else:  # a fit through one or two angles says nothing
        slope = intercept = r2 = None
        fit = f"no linear fit (fewer than 3 angles), **mean |error| = {mae:.2f}°**"
    print(fit.replace("**", ""))
    model = {"lbm": "LBM, colour gradient, wetting per case", "sph": "SPH, three-phase CSF-Π, "
             "σ^{s,second} − σ^{s,fluid} = σ cos θ"}[args.method]
    speed = "MLUPS" if args.method == "lbm" else "particle-steps/s"
    lines = [f"# Contact angle ({model}): observed vs prescribed\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`python benchmarks/contact_angle.py --method {args.method} --angles "
             f"{' '.join(f'{a:g}' for a in x)}"
             f"{''.join(' --set ' + s for s in args.set)}"
             f"{' --suffix=' + args.suffix if args.suffix else ''}`",
             f"- case cases/contact-angle-{args.method}.yaml (density/viscosity ratio 1, La = 15); "
             "angle through the droplet from a circle fitted to the phase = ½ contour (SPH: of "
             "the particle phase on a grid of one spacing).",
             f"- {fit} (issue 4: R² ≥ 0.99, ≤ 3°; issue 5: R² ≥ 0.99, ≤ 5°; thesis R² ≥ 0.99)",
             "- drift: change of the observed angle over the last quarter of the run (how far "
             "from steady the droplet still is)", "",
             f"| prescribed θ [°] | observed θ [°] | error [°] | drift [°] | wall [s] | {speed} |",
             "|---|---|---|---|---|---|"]
    lines += [f"| {a:g} | {b:.2f} | {b - a:+.2f} | {d or 0:+.2f} | {w:.1f} | {m:.3g} |"
              for a, b, d, w, m in rows]
    stem = RESULTS / f"contact-angle-{args.method}{args.suffix}"
    save(stem, lines, {"rows": rows, "slope": slope, "intercept": intercept, "r2": r2,
                       "mae_deg": mae})
    fig = Figure(figsize=(5, 4.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.plot([0, 180], [0, 180], "k--", lw=0.8, label="observed = prescribed")
    ax.plot(x, y, "o", label=args.method.upper() + ("" if r2 is None else f", R² = {r2:.4f}"))
    ax.set_xlabel("prescribed θ [°]")
    ax.set_ylabel("observed θ [°]")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.savefig(result_path(stem, ".png"), dpi=110)


if __name__ == "__main__":
    main()

"""Dam break (SPH) against Martin & Moyce (1952): front errors vs resolution, release delay.

Runs cases/dam-break-sph.yaml at each resolution (particles across the tank's 3 m height) up to
t = 0.7 s (T = t √(2g/a) = 3.1), prints the relative front error at each of Martin & Moyce's
points with T ≤ 3, the largest, and the diagnosis that summary.json carries: the delay ΔT of the
experiment's start that would minimise the largest error, and that error. Writes
benchmarks/results/dam-break-sph<suffix>.md.

    python benchmarks/dam_break.py [--resolutions 75 150 300] [--set key=value ...] [--suffix=-x]
"""

from __future__ import annotations

import argparse
import math
import platform
import tempfile
import time
from pathlib import Path

from slug_periodic import save

from taichi_flow.analysis.references import martin_moyce
from taichi_flow.config import load_case
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--resolutions", type=int, nargs="+", default=[75, 150, 300])
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    t_ref, z_ref = martin_moyce()
    points = t_ref[t_ref <= 3.0]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.resolutions:
            case = load_case(ROOT / "cases" / "dam-break-sph.yaml",
                             [f"sph.resolution={n}", "time.t_end=0.7", "output.frames=false",
                              "output.vtk=false", "output.movie=false", *args.set])
            s = run(case, Path(tmp) / f"{n}", progress=False).summary
            m = s["metrics"]
            a = case.analysis.dam_break.column_width
            g = math.hypot(*case.body_force)
            delay_s = m["front_release_delay_T"] / math.sqrt(2.0 * g / a)
            rows.append({"resolution": n, "dp": s["sph"]["dp"], "particles": s["sph"]["particles"],
                         "errors": m["front_rel_errors"], "max": m["front_rel_error"],
                         "delay_T": m["front_release_delay_T"], "delay_s": delay_s,
                         "delayed": m["front_rel_error_delayed"], "steps": s["steps"],
                         "wall": s["wall_time_s"], "rate": m["particle_steps_per_s"],
                         "neighbours": m["mean_neighbours"]})
            print(f"{n:4d}  errors {[round(e, 4) for e in m['front_rel_errors']]}  max "
                  f"{m['front_rel_error']:.4f}  delay ΔT {m['front_release_delay_T']:.3f} "
                  f"({delay_s:.4f} s) → {m['front_rel_error_delayed']:.4f}  steps {s['steps']}  "
                  f"wall {s['wall_time_s']:.0f} s", flush=True)
    header = " | ".join(f"T {t:.3f}" for t in points)
    lines = ["# Dam break (SPH): surge front against Martin & Moyce (1952) vs resolution\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`python benchmarks/dam_break.py --resolutions "
             f"{' '.join(map(str, args.resolutions))}{''.join(' --set ' + s for s in args.set)}`",
             "- error = |Z − Z_MM| / Z_MM at Martin & Moyce's points with T ≤ 3 (Z = x_front / a, "
             "front = largest fluid x + Δp/2); delay = the start delay ΔT of the experiment that "
             "minimises the largest error (a diagnosis, not the metric).", "",
             f"| resolution | Δp [m] | particles | {header} | max | delay ΔT (s) | max, delayed "
             "| steps | wall [s] | particle-steps/s | neighbours |",
             "|" + "---|" * (10 + len(points))]
    for r in rows:
        errs = " | ".join(f"{e:.4f}" for e in r["errors"])
        lines.append(f"| {r['resolution']} | {r['dp']:.4g} | {r['particles']} | {errs} | "
                     f"**{r['max']:.4f}** | {r['delay_T']:.3f} ({r['delay_s']:.4f}) | "
                     f"{r['delayed']:.4f} | {r['steps']} | {r['wall']:.0f} | {r['rate']:.3g} | "
                     f"{r['neighbours']:.1f} |")
    stem = RESULTS / f"dam-break-sph{args.suffix}"
    save(stem, lines, rows)


if __name__ == "__main__":
    main()

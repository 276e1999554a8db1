"""Static bubbles (square → circle): Laplace error vs resolution (thesis §4.3.3, Tab. 4.4).

Runs cases/static-bubble-<pair>-<method>.yaml at each resolution (LBM: β scaled as the thesis
does; viscosities and La fixed), prints Δp against σ/R, the relative error, the fitted
convergence slope next to the thesis' and the largest spurious current, and writes
benchmarks/results/static-bubble-<method>.md.

    python benchmarks/static_bubble.py [--method lbm|sph] [--pairs 1-1 5-2 1000-1000 1-100]
                                       [--resolutions 60 100 200] [--set key=value ...]
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

from slug_periodic import save

from taichi_flow.analysis.metrics import convergence_order
from taichi_flow.config import load_case
from taichi_flow.simulation import InstabilityError, run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
THESIS_SLOPE = {"lbm": {"1-1": 0.768, "5-2": 0.792, "1000-1000": 0.759, "1-100": 0.891},
                "sph": {"1-1": 0.838, "5-2": 0.392, "1000-1000": 0.778, "1-100": "oscillatory"}}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--method", choices=("lbm", "sph"), default="lbm")
    p.add_argument("--pairs", nargs="+", default=list(THESIS_SLOPE["lbm"]))
    p.add_argument("--resolutions", type=int, nargs="+", default=[60, 100, 200])
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--suffix", default="")
    p.add_argument("--keep", type=Path, default=None,
                   help="keep each run's directory (series, summary) under this folder and show "
                        "its progress line, for runs of hours")
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        runs = args.keep or Path(tmp)
        for pair in args.pairs:
            errors = []
            for n in args.resolutions:
                case = load_case(ROOT / "cases" / f"static-bubble-{pair}-{args.method}.yaml",
                                 [f"{args.method}.resolution={n}", "output.frames=false",
                                  "output.vtk=false", *args.set])
                try:
                    s = run(case, runs / f"{pair}-{n}", overwrite=True,
                            progress=args.keep is not None).summary
                except InstabilityError as exc:
                    rows.append((pair, n, "unstable", str(exc).split(" — ")[-1][:120]))
                    print(f"({pair}) {n}²: unstable — {exc}", flush=True)
                    continue
                m = s["metrics"]
                errors.append((n, m["laplace_rel_error"]))
                if args.method == "lbm":
                    rate = f"{s['mlups']:.2f} MLUPS"
                    extra = f"β {s['lbm']['beta']:.4f}, τ {s['lbm']['tau'][0]:.4g}/" \
                            f"{s['lbm']['tau'][1]:.4g}"
                else:
                    rate = f"{s['particle_steps_per_s']:.3g} particle-steps/s"
                    extra = f"c {s['sph']['sound_speed_phase'][0]:.4g}/" \
                            f"{s['sph']['sound_speed_phase'][1]:.4g} m/s, " \
                            f"{m['mean_neighbours']:.1f} neighbours"
                rows.append((pair, n, "ok", m["laplace_dp"], m["laplace_dp_expected"],
                             m["laplace_rel_error"], m["spurious_u_max"],
                             m["spurious_capillary_number"], s["steps"], s["wall_time_s"],
                             rate, extra))
                print(f"({pair}) {n:4d}²  Δp {m['laplace_dp']:.5g} vs σ/R "
                      f"{m['laplace_dp_expected']:.5g}  error {m['laplace_rel_error']:.4f}  "
                      f"u_max {m['spurious_u_max']:.3g} m/s  steps {s['steps']}  wall "
                      f"{s['wall_time_s']:.0f} s", flush=True)
            if len(errors) > 1:
                slope = convergence_order([e[0] for e in errors], [e[1] for e in errors])
                thesis = THESIS_SLOPE[args.method].get(pair)
                rows.append((pair, "slope", "", slope, thesis))
                print(f"({pair}) convergence slope {slope:.3f} (thesis {thesis})")
    write(rows, args)


def write(rows, args) -> None:
    method = {"lbm": "LBM, colour gradient", "sph": "SPH, Hu & Adams + CSF-Π"}[args.method]
    lines = [f"# Static bubbles ({method}): Laplace pressure jump vs resolution\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`python benchmarks/static_bubble.py --method {args.method} --pairs "
             f"{' '.join(args.pairs)} --resolutions "
             f"{' '.join(map(str, args.resolutions))}{''.join(' --set ' + s for s in args.set)}`",
             "- error = |Δp − σ/R| / (σ/R), Δp = mean p(r < R/2) − mean p(r > 1.5 R), R from the "
             "second fluid's area; slope = least-squares slope of log error vs log N"
             + ("; β scaled as β_60 (60/N)^(5/8) (thesis eq. 4.3.3)." if args.method == "lbm"
                else "."), "",
             "| pair (ρ, μ ratio) | N | status | Δp [Pa] | σ/R [Pa] | error | max |u| [m/s] "
             "| Ca_spurious | steps | wall [s] | speed | parameters |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r[1] == "slope":
            lines.append(f"| ({r[0]}) | slope | | **{r[3]:.3f}** (thesis {r[4]}) ||||||||| |")
        elif r[2] == "unstable":
            lines.append(f"| ({r[0]}) | {r[1]} | unstable: {r[3]} ||||||||| |")
        else:
            pair, n, _, dp, ex, err, umax, ca, steps, wall, rate, extra = r
            lines.append(f"| ({pair}) | {n} | ok | {dp:.5g} | {ex:.5g} | {err:.4f} | "
                         f"{umax:.3g} | {ca:.3g} | {steps} | {wall:.0f} | {rate} | {extra} |")
    stem = RESULTS / f"static-bubble-{args.method}{args.suffix}"
    save(stem, lines, rows)


if __name__ == "__main__":
    main()

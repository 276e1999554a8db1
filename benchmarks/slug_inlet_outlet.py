"""Inlet/outlet pipe at Re 125 and 312.5 (thesis §4.4.2): slugs, frequency, Δp, run time.

Runs cases/slug-inlet-outlet-re<Re>-<method>.yaml (or, with --runs, reads finished run
directories), prints and writes benchmarks/results/slug-inlet-outlet<suffix>.md/.json: the
detected regime, light regions, slugs, the periodogram's dominant frequency and the counted slug
passages at the outlet, mean slug length, the pressure drop (inlet-area mean − outlet-area mean over
0.1 m × D each, thesis §4.4.2/§5.4) in Pa and over p0, with p0 (LBM ρ0 c_s², set by u_lattice;
SPH the background pressure), bubble/mixture speed, mass balance, wall time and throughput, next
to the thesis' values (spec seed-cases §8).

    python benchmarks/slug_inlet_outlet.py [--re 125 312] [--method lbm sph] [--out DIR]
                                           [--set key=value ...] [--suffix=-x]
    python benchmarks/slug_inlet_outlet.py --runs RUN_DIR [RUN_DIR ...]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

from slug_periodic import fmt, run_case, save

from taichi_flow.analysis.compare import speed_context
from taichi_flow.config import load_case

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
# thesis §4.4.2 (Figs. 4.47-4.48): slugs in both methods at both Re
THESIS = {("lbm", 125): "slugs; Δp ≈ 0.01 p0", ("sph", 125): "slugs; Δp ≈ 0.01 p0",
          ("lbm", 312): "slugs, ≈ 1.52 Hz; Δp ≈ 0.003 p0",
          ("sph", 312): "slugs, ≈ 3.22 Hz; Δp ≈ 0.003 p0"}
KEYS = ("regime", "n_light_regions", "n_slugs", "slug_frequency_hz", "slug_passage_hz",
        "slug_length_mean", "dp_mean", "dp_over_p0_mean", "bubble_speed_ratio", "mass_balance_rel")


def row(summary: dict, status: str) -> dict:
    m = summary.get("metrics", {})
    method = summary["method"]
    re = 312 if "re312" in summary["case"] else 125
    speed = summary.get("mlups") if method == "lbm" else \
        (summary.get("particle_steps_per_s") or 0) / 1e6
    return {"case": summary["case"], "method": method, "re": re, "status": status,
            **{k: m.get(k) for k in KEYS}, "p0": summary.get(method, {}).get("p0"),
            "t": summary["simulated_time_s"],
            "steps": summary["steps"], "wall_s": summary["wall_time_s"], "speed": speed,
            "speed_context": speed_context(summary),
            "thesis": THESIS[(method, re)]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--re", type=int, nargs="+", default=[125, 312])
    p.add_argument("--method", nargs="+", default=["lbm", "sph"])
    p.add_argument("--runs", type=Path, nargs="+", help="finished run directories to tabulate")
    p.add_argument("--out", type=Path, default=ROOT / "runs" / "slug-inlet-outlet")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    rows = []
    if args.runs:
        for d in args.runs:
            s = json.loads((d / "summary.json").read_text())
            rows.append(row(s, s["status"]))
    else:
        for method in args.method:
            for re in args.re:
                name = f"slug-inlet-outlet-re{re}-{method}"
                case = load_case(ROOT / "cases" / f"{name}.yaml", args.set)
                rows.append(row(*run_case(case, args.out / f"{name}{args.suffix}")))
    for r in rows:
        print(f"{r['case']}: {r['status'][:60]}, regime {r['regime']}, slugs {r['n_slugs']}, "
              f"f {fmt(r['slug_frequency_hz'])} Hz (passages {fmt(r['slug_passage_hz'])} Hz), "
              f"Δp {fmt(r['dp_mean'])} Pa = {fmt(r['dp_over_p0_mean'])} p0, "
              f"wall {r['wall_s']:.0f} s "
              f"(thesis: {r['thesis']})", flush=True)
    write(rows, args)


def write(rows, args) -> None:
    command = ("--runs " + " ".join(str(d) for d in args.runs)) if args.runs else \
        (f"--re {' '.join(map(str, args.re))} --method {' '.join(args.method)}"
         f"{''.join(' --set ' + s for s in args.set)}")
    lines = ["# Inlet/outlet slug pipe (thesis §4.4.2): both methods, Re 125 and 312.5\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, 2 cores, command "
             f"`python benchmarks/slug_inlet_outlet.py {command}"
             f"{' --suffix=' + args.suffix if args.suffix else ''}`",
             "- detected by taichi_flow/analysis/slugs.py: slug = a cross-section ≥ "
             "slug_threshold liquid; frequency = periodogram peak of the outlet holdup, passages "
             "= rises of the outlet holdup through the threshold per second; both, and the "
             "averages, from analysis.slugs.statistics_from on; Δp = mean p over the first "
             "0.1 m × D − mean p over the last 0.1 m × D (the thesis' inlet value − outlet "
             "value).",
             "",
             "| case | status | regime | light regions | slugs | f peak [Hz] | passages [Hz] "
             "| slug length [m] | Δp [Pa] | p0 [Pa] | Δp/p0 | U_gas/U_mix | mass balance "
             "| t [s] | steps | wall [s] "
             "| MLUPS or M p-steps/s | roofline share or neighbours | thesis |",
             "|" + "---|" * 19]
    for r in rows:
        lines.append(f"| {r['case']} | {r['status'][:60]} | {fmt(r['regime'])} | "
                     f"{fmt(r['n_light_regions'])} | {fmt(r['n_slugs'])} | "
                     f"{fmt(r['slug_frequency_hz'])} | {fmt(r['slug_passage_hz'])} | "
                     f"{fmt(r['slug_length_mean'])} | {fmt(r['dp_mean'])} | {fmt(r['p0'])} | "
                     f"{fmt(r['dp_over_p0_mean'])} | "
                     f"{fmt(r['bubble_speed_ratio'])} | {fmt(r['mass_balance_rel'], '.2g')} | "
                     f"{fmt(r['t'])} | {r['steps']} | {r['wall_s']:.0f} | "
                     f"{fmt(r['speed'], '.3g')} | {r['speed_context']} | {r['thesis']} |")
    save(RESULTS / f"slug-inlet-outlet{args.suffix}", lines, rows)


if __name__ == "__main__":
    main()

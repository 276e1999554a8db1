"""Periodic gravity-driven pipe at Re 10/50/100/500 and 1000 (thesis §4.4.1): regime, run time.

Runs cases/slug-periodic-re<Re>-<method>.yaml with the given overrides, prints and writes
(benchmarks/results/slug-periodic-<method><suffix>.md) the automatically detected regime, the
number of separate light-phase regions, the bubble-to-mixture and gas-to-liquid speed ratios,
slug statistics, mass balance, wall time and throughput, next to the thesis' outcome. The run
directories (frames, movie, slugs.png) go under --out.

    python benchmarks/slug_periodic.py [--re 10 50 100 500] [--method lbm] [--out DIR]
                                       [--runs RUN_DIR ...]
                                       [--set key=value ...] [--suffix=-reduced]
"""

from __future__ import annotations

import argparse
import json
import platform
import re
import time
from pathlib import Path

from taichi_flow.analysis.compare import load_run, speed_context
from taichi_flow.config import load_case
from taichi_flow.simulation import InstabilityError, run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
THESIS = {10: "3 Taylor bubbles (slug)", 50: "3 Taylor bubbles (slug)",
          100: "3 Taylor bubbles (slug)", 500: "annular",
          1000: "not run (thesis LBM: outside its stability region above Re 500)"}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--re", type=int, nargs="+", default=[10, 50, 100, 500])
    p.add_argument("--method", default="lbm")
    p.add_argument("--runs", type=Path, nargs="+", help="finished run directories to tabulate")
    p.add_argument("--out", type=Path, default=ROOT / "runs" / "slug-periodic")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    rows = []
    if args.runs:
        for d in args.runs:
            s, series = load_run(d)
            found = re.search(r"-re(\d+)", s["case"])
            if found is None:
                raise SystemExit(f"{d}: case name {s['case']!r} has no -re<Re> in it")
            rows.append(row(s, s["status"], int(found.group(1)), history(series)))
    else:
        for reynolds in args.re:
            name = f"re{reynolds}-{args.method}"
            case = load_case(ROOT / "cases" / f"slug-periodic-{name}.yaml", args.set)
            out = args.out / f"{name}{args.suffix}"
            rows.append(row(*run_case(case, out), reynolds, history(load_run(out)[1])))
    for r in rows:
        print(f"Re {r['re']:4d}: {r['status'][:60]}, regime {r['regime']}, "
              f"{r['n_light_regions']} light regions, U_gas/U_mix {r['bubble_speed_ratio']}, "
              f"wall {r['wall_s']:.0f} s, {r['speed']:.2f} "
              f"{'MLUPS' if args.method == 'lbm' else 'M p-steps/s'} (thesis: {r['thesis']})",
              flush=True)
    write(rows, args)


def history(series: dict) -> str:
    """When the light-region / Taylor-bubble counts of series.csv change: "t: regions/Taylor"
    at the first output of each new pair (the final counts alone hide a transient such as
    three Taylor bubbles for a while)."""
    changes, last = [], None
    for t, regions, taylor in zip(series.get("time", ()), series.get("n_light_regions", ()),
                                  series.get("n_taylor_bubbles", ()), strict=True):
        if regions != regions or taylor != taylor:  # NaN: no count at this output
            continue
        if (regions, taylor) != last:
            changes.append(f"{t:.3g}: {regions:.0f}/{taylor:.0f}")
            last = (regions, taylor)
    return ", ".join(changes) or "—"


def row(s: dict, status: str, reynolds: int, counts: str) -> dict:
    """One table row from a run's summary and its count history."""
    m = s.get("metrics", {})
    speed = s.get("mlups") or (s.get("particle_steps_per_s") or 0) / 1e6
    return {"re": reynolds, "status": status, "regime": m.get("regime"),
            "n_light_regions": m.get("n_light_regions"),
            "n_taylor_bubbles": m.get("n_taylor_bubbles"), "count_history": counts,
            "bubble_speed_ratio": m.get("bubble_speed_ratio"),
            "gas_over_liquid_speed": m.get("gas_over_liquid_speed"),
            "slug_frequency_hz": m.get("slug_frequency_hz"),
            "slug_length_mean": m.get("slug_length_mean"),
            "mass_balance_rel": m.get("mass_balance_rel"),
            "t": s["simulated_time_s"], "steps": s["steps"], "wall_s": s["wall_time_s"],
            "speed": speed, "speed_context": speed_context(s),
            "nodes": s.get("lbm", {}).get("nx", 0) * s.get("lbm", {}).get("ny", 0),
            "tau": s.get("lbm", {}).get("tau"), "thesis": THESIS.get(reynolds)}


def run_case(case, out: Path) -> tuple[dict, str]:
    """(summary, status) of one run; an unstable run gives the summary it kept and why."""
    try:
        s = run(case, out, overwrite=True, progress=False).summary
        return s, s["status"]
    except InstabilityError as exc:
        return json.loads((out / "summary.json").read_text()), f"unstable: {exc}"


def fmt(v, spec=".4g"):
    return "—" if v is None else (format(v, spec) if isinstance(v, float) else str(v))


def write(rows, args) -> None:
    unit = "MLUPS" if args.method == "lbm" else "M particle-steps/s"
    command = ("--runs " + " ".join(str(d) for d in args.runs)) if args.runs else \
        f"--re {' '.join(map(str, args.re))}{''.join(' --set ' + s for s in args.set)}"
    lines = [f"# Periodic slug pipe ({args.method.upper()}): regime and run time per Re\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, 2 cores, command "
             f"`python benchmarks/slug_periodic.py --method {args.method} {command}"
             f"{' --suffix=' + args.suffix if args.suffix else ''}`",
             "- regime, regions and speeds detected by taichi_flow/analysis/slugs.py from the "
             "final state (speeds averaged over the last quarter of the outputs); "
             "U_gas/U_mix = mean u_x of the gas over the area-mean u_x (thesis ≈ 1.3); "
             "counts over time: at the first output [s] of each new pair, light regions / Taylor "
             "bubbles (series.csv).", "",
             f"| Re | status | regime | light regions | Taylor bubbles | U_gas/U_mix | U_gas/U_liq "
             "| slug f [Hz] "
             f"| slug length [m] | mass balance | t [s] | steps | nodes | wall [s] | {unit} "
             "| roofline share or neighbours | τ (liquid, gas) | thesis | counts over time |",
             "|" + "---|" * 19]
    for r in rows:
        tau = ", ".join(f"{t:.4g}" for t in r["tau"]) if r["tau"] else "—"
        lines.append(f"| {r['re']} | {r['status'][:60]} | {fmt(r['regime'])} | "
                     f"{fmt(r['n_light_regions'])} | {fmt(r['n_taylor_bubbles'])} | "
                     f"{fmt(r['bubble_speed_ratio'])} | "
                     f"{fmt(r['gas_over_liquid_speed'])} | {fmt(r['slug_frequency_hz'])} | "
                     f"{fmt(r['slug_length_mean'])} | {fmt(r['mass_balance_rel'], '.2g')} | "
                     f"{fmt(r['t'])} | {r['steps']} | {r['nodes']} | {r['wall_s']:.0f} | "
                     f"{fmt(r['speed'], '.3g')} | {r['speed_context']} | {tau} | "
                     f"{r['thesis']} | {r['count_history']} |")
    save(RESULTS / f"slug-periodic-{args.method}{args.suffix}", lines, rows)


def result_path(stem: Path, extension: str) -> Path:
    """stem + extension (Path.with_suffix would cut a --suffix that holds a dot, e.g. -0.03)."""
    return stem.with_name(stem.name + extension)


def save(stem: Path, lines: list[str], rows) -> None:
    """The table as stem.md and the rows (any JSON-able data) as stem.json."""
    result_path(stem, ".md").write_text("\n".join(lines) + "\n")
    result_path(stem, ".json").write_text(json.dumps(rows, default=str, indent=1))


if __name__ == "__main__":
    main()

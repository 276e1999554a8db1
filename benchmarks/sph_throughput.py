"""SPH throughput: particle-steps per second, mean neighbour count and the split by pass.

Measures, in one process per precision (f32, f64):
  * the lid-driven cavity (walls + moving lid, summation density) at about 10⁴, 10⁵ and 10⁶
    particles (fluid + wall): whole fused steps (one kernel launch per step, as a run does), the
    median of ``--repeats`` timings, and a second pass-by-pass timing (each pass its own launch
    and synchronised: neighbour build, density + EOS, wall extrapolation, forces, integration);
  * the 2D dam break of cases/dam-break-sph.yaml (24 032 particles: continuity density, δ-SPH,
    artificial viscosity, Adami walls), timed in the developed flow (after 0.15 s, when the
    surge runs along the floor; the column at rest runs ~25 % faster), with the neighbour grid
    at 2 and at 1 cells per κh, interleaved in one process; the set-up of PySPH's figure in
    shared/spec/taichi-cpu-performance.md (2.30 M particle-steps/s with 2 threads, its
    predictor-evaluate-corrector doing two force evaluations per step; ours does one).
Writes benchmarks/results/sph_throughput.md (and .json).

    python benchmarks/sph_throughput.py [--sizes 1e4 1e5 1e6] [--repeats 3] [--precisions f32 f64]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import time
from pathlib import Path

from taichi_flow import backend
from taichi_flow.config import load_case
from taichi_flow.sph.solver import SPHSolver

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
PYSPH_DAM_BREAK = 2.30e6  # particle-steps/s, 2 threads, same machine type (spec)


def cavity_resolution(total: float, layers: int = 4) -> int:
    """Fluid particles across so that fluid + walls ≈ total: (r + 2 layers)² + ... ≈ total."""
    return max(8, int(round(math.sqrt(total) - 2 * layers)))


def timed_steps(solver: SPHSolver, seconds: float, repeats: int, develop: float = 0.0
                ) -> tuple[float, int]:
    """Median particle-steps/s of ``repeats`` timings of about ``seconds`` each, after
    ``develop`` seconds of simulated time."""
    solver.step(max(2, int(round(develop / solver.dt))))  # compile + first steps
    t0 = time.perf_counter()
    solver.step(3)
    per_step = (time.perf_counter() - t0) / 3
    n = max(3, int(seconds / per_step))
    rates = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        solver.step(n)
        rates.append(n * solver.work_per_step / (time.perf_counter() - t0))
    return statistics.median(rates), n


def measure(case, label: str, seconds: float, repeats: int, develop: float = 0.0) -> dict:
    solver = SPHSolver(case)
    rate, n = timed_steps(solver, seconds, repeats, develop)
    diag = solver.diagnostics()
    split = solver.profile(max(3, n // 2))
    total = sum(split.values())
    row = {"case": label, "particles": solver.work_per_step, "fluid": solver.n_fluid,
           "steps_timed": n, "particle_steps_per_s": rate,
           "ns_per_particle_step": 1e9 / rate, "mean_neighbours": diag["mean_neighbours"],
           "pass_share": {k: v / total for k, v in split.items()},
           "separate_launches_particle_steps_per_s":
               max(3, n // 2) * solver.work_per_step / total}
    print(f"{label:28s} {row['particles']:8d} particles  {rate / 1e6:6.3f} M p-steps/s  "
          f"{row['ns_per_particle_step']:6.1f} ns/p-step  neighbours {diag['mean_neighbours']:.1f}"
          "  split " + " ".join(f"{k} {100 * v:.0f}%" for k, v in row["pass_share"].items()),
          flush=True)
    return row


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=float, nargs="+", default=[1e4, 1e5, 1e6])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--seconds", type=float, default=3.0, help="per timing")
    p.add_argument("--precisions", nargs="+", default=["f32", "f64"])
    p.add_argument("--threads", type=int, default=None)
    p.add_argument("--arch", choices=("cpu", "gpu"), default="cpu")
    p.add_argument("--transport-velocity", action="store_true", help=(
        "one more cavity row per size with sph.transport_velocity (its cost)"))
    p.add_argument("--no-dam-break", action="store_true", help="cavity rows only")
    p.add_argument("--out", default=str(RESULTS / "sph_throughput.md"))
    args = p.parse_args()
    rows = []
    for precision in args.precisions:
        cpu = backend.init(arch=args.arch, precision=precision, threads=args.threads)
        for size in args.sizes:
            r = cavity_resolution(size)
            for transport in (False, True) if args.transport_velocity else (False,):
                case = load_case(ROOT / "cases" / "cavity-re1000-sph.yaml", [
                    f"sph.resolution={r}", f"backend.precision={precision}",
                    f"sph.transport_velocity={str(transport).lower()}"])
                label = f"cavity {r}²" + (", transport velocity" if transport else "")
                rows.append({"precision": precision, "arch": cpu.arch,
                             **measure(case, label, args.seconds, args.repeats)})
        for cells in () if args.no_dam_break else (2, 1):
            case = load_case(ROOT / "cases" / "dam-break-sph.yaml",
                             [f"backend.precision={precision}",
                              f"sph.cells_per_support={cells}"])
            row = measure(case, f"dam break, {cells} cell(s)/κh", args.seconds, args.repeats,
                          develop=0.15)
            row["vs_pysph_2_threads"] = row["particle_steps_per_s"] / PYSPH_DAM_BREAK
            rows.append({"precision": precision, "arch": cpu.arch, **row})
    RESULTS.mkdir(exist_ok=True)
    out = Path(args.out)
    threads = args.threads or os.cpu_count()
    lines = [
        "# SPH throughput (particle-steps per second)", "",
        f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, {platform.processor()}"
        f" {os.cpu_count()} cores, {threads} threads, Taichi arch {rows[0]['arch']}, command "
        f"`python benchmarks/sph_throughput.py"
        f" {' '.join(os.sys.argv[1:])}`",
        f"- median of {args.repeats} timings of ≈{args.seconds} s of fused steps (one launch per "
        "step); pass shares from a separate run with one synchronised launch per pass",
        "- particles = fluid + wall; neighbours = mean over fluid particles including itself",
        "- cavity: cases/cavity-re1000-sph.yaml (summation density, kernel-gradient correction, "
        "whose extra pass is counted under forces)",
        f"- target: dam break ≥ {PYSPH_DAM_BREAK / 1e6:.2f} M particle-steps/s (PySPH, 2 threads,"
        " two force evaluations per step; ours does one)", "",
        "| precision | case | particles | M p-steps/s | ns / p-step | neighbours | build |"
        " density | walls | forces | integration | vs PySPH |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        sh = r["pass_share"]
        lines.append(
            f"| {r['precision']} | {r['case']} | {r['particles']} | "
            f"{r['particle_steps_per_s'] / 1e6:.3f} | {r['ns_per_particle_step']:.1f} | "
            f"{r['mean_neighbours']:.1f} | " + " | ".join(
                f"{100 * sh[k]:.0f}%" for k in ("neighbour_build", "density", "walls", "forces",
                                                 "integration"))
            + f" | {r.get('vs_pysph_2_threads', float('nan')):.2f} |".replace("nan", "–"))
    out.write_text("\n".join(lines) + "\n")
    out.with_suffix(".json").write_text(json.dumps(rows, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

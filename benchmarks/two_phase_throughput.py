"""Two-phase (colour-gradient) LBM throughput against its own memory roofline, same process.

Per precision (one process each): the two-phase solver on an N² periodic box with a bubble
(surface tension on, Galilean correction on), median MLUPS over repeats, then the copy bandwidth
that every case run measures too (taichi_flow/lbm/roofline.py: read + write over as many bytes
as the populations hold, in their streaming layout, median over repeats) over the least traffic
of a node update (ColourGradientSolver.values_per_node).
Single-phase scenes never reach this solver (no second fluid: the single-phase LBMSolver runs,
see benchmarks/lbm_throughput.py).

    python benchmarks/two_phase_throughput.py [--sizes 512 1024] [--precisions f32 f64]
                                              [--threads 1 2]
"""


import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "two_phase_throughput.md"


def one_pass(precision: str, sizes: list[int], repeats: int, threads: int | None) -> list[dict]:
    import taichi as ti

    from taichi_flow import backend
    from taichi_flow.config import case_from_dict
    from taichi_flow.lbm import roofline
    from taichi_flow.lbm.two_phase import ColourGradientSolver

    info = backend.init(arch="cpu", precision=precision, threads=threads)
    rows = []
    for n in sizes:
        case = case_from_dict({
            "name": "throughput", "method": "lbm", "backend": {"precision": precision},
            "domain": {"size": [1.0, 1.0]}, "fluid": {"density": 5.0, "viscosity": 0.0909},
            "second_fluid": {"density": 1.0, "viscosity": 0.2274, "regions": [
                {"shape": "circle", "centre": [0.5, 0.5], "radius": 0.2}]},
            "surface_tension": 1.88,
            "boundaries": {s: {"type": "periodic"} for s in ("left", "right", "bottom", "top")},
            "time": {"t_end": 1.0}, "reference": {"velocity": 0.01, "length": 0.33},
            "lbm": {"resolution": n, "tau": 1.5}, "output": {"interval": 1.0}})
        solver = ColourGradientSolver(case)
        solver.step(2)
        ti.sync()
        steps = max(2, int(2e7 / (n * n)))
        mlups = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            solver.step(steps)
            ti.sync()
            mlups.append(steps * n * n / (time.perf_counter() - t0) / 1e6)
        ml_med = statistics.median(mlups)
        roof = roofline.measure(solver, ml_med)  # the copy every case run measures too
        fits = roof["populations_fit_in_cache"]
        cache = {True: "fits in LLC", False: "exceeds LLC", None: "LLC unknown"}[fits]
        rows.append({"precision": precision, "n": n,
                     "bandwidth_gb_s": roof["copy_bandwidth_gb_s"], "mlups": ml_med,
                     "roofline_mlups": roof["roofline_mlups"], "fraction": roof["share"],
                     "cache": cache, "threads": info.threads or os.cpu_count(),
                     "mlups_spread": [min(mlups), max(mlups)],
                     "values": roof["values_per_node"]})
        print(f"{precision} {n}²: copy {roof['copy_bandwidth_gb_s']:.1f} GB/s, two-phase "
              f"{ml_med:.2f} MLUPS (spread {min(mlups):.2f}–{max(mlups):.2f}), roofline "
              f"{roof['roofline_mlups']:.1f} MLUPS, {100 * roof['share']:.1f} % ({cache})",
              flush=True)
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[512, 1024])
    p.add_argument("--precisions", nargs="+", default=["f32", "f64"])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--threads", type=int, nargs="+", default=[0], help=(
        "Taichi CPU threads, one process each (0: all cores; 1 runs the loops serialised)"))
    p.add_argument("--pass", dest="one", default=None, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.one:
        threads = args.threads[0] or None
        print("JSON" + json.dumps(one_pass(args.one, args.sizes, args.repeats, threads)))
        return
    rows = []
    for prec in args.precisions:
        for threads in args.threads:
            out = subprocess.run([sys.executable, __file__, "--pass", prec, "--sizes",
                                  *map(str, args.sizes), "--repeats", str(args.repeats),
                                  "--threads", str(threads)],
                                 capture_output=True, text=True, check=True).stdout
            for line in out.splitlines():
                if line.startswith("JSON"):
                    rows += json.loads(line[4:])
                else:
                    print(line)
    lines = ["# Two-phase colour-gradient LBM throughput vs its memory roofline\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, "
             f"{platform.processor() or platform.machine()}, command "
             "`python benchmarks/two_phase_throughput.py --sizes "
             f"{' '.join(map(str, args.sizes))} --precisions {' '.join(args.precisions)} "
             f"--threads {' '.join(map(str, args.threads))}`",
             f"- roofline = copy bandwidth / ({rows[0]['values']} values × bytes per value): both "
             "population sets read and written plus the colour field; medians of "
             f"{args.repeats} repeats, bandwidth measured in the same process.", "",
             "| precision | N² | cache | copy GB/s | MLUPS | roofline MLUPS | share | threads |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['precision']} | {r['n']}² | {r['cache']} | "
                     f"{r['bandwidth_gb_s']:.1f} | {r['mlups']:.2f} | {r['roofline_mlups']:.1f} | "
                     f"{100 * r['fraction']:.1f} % | {r['threads']} |")
    RESULTS.write_text("\n".join(lines) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()

"""Multiphase SPH throughput at ~10⁵ particles, with and without each optional term.

The static bubble of cases/static-bubble-5-2-sph.yaml (periodic box, no walls) at 316² = 99 856
particles, f64 and f32, one process: one phase (no second fluid, no σ: the single-phase path),
two phases without σ (harmonic-mean viscosity and the phase field only), + CSF-Π surface tension
(normals and Π pass), + interface correction, + kernel-gradient correction; then the
inlet/outlet check channel (10:1, resolution/√10 across: ~10⁵ particles at the default) with
wall ends and periodic ends against inlet/outlet buffers (the pool's spawn/compaction kernel and the
boundary sampling included; the rate counts all particles). Median of
``--repeats`` timings of whole fused steps after compilation, particle-steps/s and the mean
neighbour count. Writes benchmarks/results/sph-multiphase-throughput.md.

    python benchmarks/sph_multiphase_throughput.py [--resolution 316] [--repeats 3] [--arch cpu|gpu]
                                                   [--out FILE]
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from pathlib import Path

from sph_throughput import timed_steps

from taichi_flow import backend
from taichi_flow.config import load_case
from taichi_flow.sph.solver import SPHSolver

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
VARIANTS = [  # label, overrides
    ("one phase (single-phase path)", ["second_fluid=null", "surface_tension=0.0",
                                       "analysis.laplace=false"]),
    ("two phases, σ = 0", ["surface_tension=0.0"]),
    ("two phases + CSF-Π", []),
    ("+ interface correction", ["sph.interface_correction=auto"]),
    ("+ kernel-gradient correction", ["sph.interface_correction=auto",
                                      "sph.kernel_correction=true"]),
]
# the inlet/outlet check channel (walls top and bottom), periodic ends against buffers
CHANNEL = ROOT / "cases" / "inlet-outlet-check-sph.yaml"
CHANNEL_VARIANTS = [
    ("channel, wall ends", ["boundaries.left={type: wall}", "boundaries.right={type: wall}",
                            "analysis.inlet_outlet=false"]),
    ("channel, periodic ends", ["boundaries.left={type: periodic}",
                                "boundaries.right={type: periodic}",
                                "analysis.inlet_outlet=false"]),
    ("channel + inlet/outlet buffers", []),
]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--resolution", type=int, default=316)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--seconds", type=float, default=4.0)
    p.add_argument("--precisions", nargs="+", default=["f64", "f32"])
    p.add_argument("--arch", choices=("cpu", "gpu"), default="cpu")
    p.add_argument("--out", type=Path, default=RESULTS / "sph-multiphase-throughput.md")
    args = p.parse_args()
    rows = []
    for precision in args.precisions:
        arch = backend.init(arch=args.arch, precision=precision).arch
        across = round(args.resolution / 10**0.5)  # a 10:1 channel of as many particles
        channel = [(CHANNEL, label, [f"sph.resolution={across}", *sets])
                   for label, sets in CHANNEL_VARIANTS]
        bubble = [(ROOT / "cases" / "static-bubble-5-2-sph.yaml", label,
                   [f"sph.resolution={args.resolution}", *sets]) for label, sets in VARIANTS]
        for path, label, sets in bubble + channel:
            case = load_case(path, sets)
            solver = SPHSolver(case)
            rate, n = timed_steps(solver, args.seconds, args.repeats)
            neighbours = solver.diagnostics()["mean_neighbours"]
            rows.append((precision, label, solver.work_per_step, rate, neighbours, n))
            print(f"{precision} {label:32s} {solver.work_per_step} particles  "
                  f"{rate / 1e6:.3f} M particle-steps/s  neighbours {neighbours:.1f}", flush=True)
    lines = ["# Multiphase SPH throughput by feature (static bubble, periodic, no walls; then "
             "the inlet/outlet channel)\n",
             f"- {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, {os.cpu_count()} "
             f"cores, Taichi arch {arch}; `python benchmarks/sph_multiphase_throughput.py "
             f"{' '.join(sys.argv[1:])}`; median of the repeats, whole fused "
             "steps after compilation.", "",
             "| precision | variant | particles | M particle-steps/s | relative to one phase "
             "| mean neighbours | steps per timing |", "|---|---|---|---|---|---|---|"]
    base = {}
    for precision, label, n, rate, neighbours, steps in rows:
        base.setdefault(precision, rate)
        lines.append(f"| {precision} | {label} | {n} | {rate / 1e6:.3f} | "
                     f"{rate / base[precision]:.2f} | {neighbours:.1f} | {steps} |")
    args.out.parent.mkdir(exist_ok=True)
    args.out.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

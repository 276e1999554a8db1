"""Mirror symmetry of the colour-gradient LBM on odd lattices against the recolouring
direction's floor (lbm.colour_gradient.direction_floor; thesis eq. 3.12.26).

A 0.2 × 0.1 m piece of cases/slug-periodic-re50-lbm.yaml (walls at 10°, body force, Poiseuille
start) with a mirror pair of bubbles in contact range and one bubble on the axis, 400 steps in
f64 on one thread: the largest |phase(x, y) − phase(x, D − y)| and |u_y(x, y) + u_y(x, D − y)|
every 100 steps, and the largest |u_y| (how far the floor changes the flow itself), for each
floor and resolution. Writes benchmarks/results/recolouring-direction-floor<suffix>.md.

    python benchmarks/recolouring_direction_floor.py [--resolutions 24 25]
                                                     [--floors 0 1e-6 1e-3 1e-2 3e-2 1e-1]
"""

from __future__ import annotations

import argparse
import platform
import time
from pathlib import Path

import numpy as np

from taichi_flow import backend
from taichi_flow.config import case_from_dict, load_case

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"


def mirror_pipe(resolution: int, floor: float):
    data = load_case(ROOT / "cases" / "slug-periodic-re50-lbm.yaml").model_dump()
    data["domain"]["size"] = [0.2, 0.1]
    data["lbm"]["resolution"] = resolution
    data["lbm"]["colour_gradient"]["direction_floor"] = floor
    data["second_fluid"]["regions"] = [
        {"shape": "circle", "centre": [0.05, 0.05 + s * 0.024], "radius": 0.02}
        for s in (-1, 1)] + [{"shape": "circle", "centre": [0.14, 0.05], "radius": 0.0125}]
    return case_from_dict(data)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--resolutions", type=int, nargs="+", default=[24, 25])
    p.add_argument("--floors", type=float, nargs="+", default=[0, 1e-6, 1e-3, 1e-2, 3e-2, 1e-1])
    p.add_argument("--steps", type=int, default=400)
    p.add_argument("--every", type=int, default=100)
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    backend.init("cpu", "f64", threads=1)
    from taichi_flow.lbm.two_phase import ColourGradientSolver

    marks = list(range(args.every, args.steps + 1, args.every))
    lines = ["# Mirror symmetry against the recolouring direction's floor\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, f64, one thread, "
             f"command `python benchmarks/recolouring_direction_floor.py --resolutions "
             f"{' '.join(map(str, args.resolutions))} --floors "
             f"{' '.join(f'{f:g}' for f in args.floors)} --steps {args.steps}`",
             "- the script's docstring: a mirror pair of bubbles and one on the axis in a 0.2 m "
             "piece of the Re 50 pipe; phase / u_y: largest |phase − its mirror image| and "
             "|u_y + its mirror image| after each number of steps; max |u_y| in lattice units.",
             "", "| nodes across | floor | " + " | ".join(
                 f"phase / u_y asymmetry, {m} steps" for m in marks)
             + f" | max \\|u_y\\|, {marks[0]} / {marks[-1]} steps |",
             "|" + "---|" * (len(marks) + 3)]
    for n in args.resolutions:
        for floor in args.floors:
            solver = ColourGradientSolver(mirror_pipe(n, floor))
            cells, peaks = [], []
            for _ in marks:
                solver.step(args.every)
                lf = solver.lattice_fields()
                phase = solver.fluid_fraction()
                cells.append(f"{np.abs(phase[:, ::-1] - phase).max():.1e} / "
                             f"{np.abs(lf['uy'][:, ::-1] + lf['uy']).max():.1e}")
                peaks.append(np.abs(lf["uy"]).max())
            row = (f"| {n} | {floor:g} | " + " | ".join(cells)
                   + f" | {peaks[0]:.3e} / {peaks[-1]:.3e} |")
            print(row, flush=True)
            lines.append(row)
    out = RESULTS / f"recolouring-direction-floor{args.suffix}.md"
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

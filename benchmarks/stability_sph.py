"""Stability map of multiphase SPH (issue 5), in the format of benchmarks/stability_lbm.py.

For the static bubble and the layered Poiseuille flow, every (density ratio, dynamic viscosity
ratio) runs a fixed number of steps at n particles across a 1 m box (h/Δp = 2, f64, CSF-Π,
default options); a cell is stable when the run completes without NaN, Mach above sph.max_mach,
density variation above sph.max_density_variation or a particle through a wall, else the first
failure and its step are recorded. The heavier, more viscous fluid is `fluid` (ρ = ratio, light
ρ = 1). A fixed step count, not a fixed time: the light phase's c grows as √(density ratio), so
Δt shrinks with it. Writes benchmarks/results/stability-sph.md and .png.

    python benchmarks/stability_sph.py [--steps 4000] [--n 32] [--variant shifting|rkl2]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from stability_lbm import DENSITY, VISCOSITY, stability_panel

from taichi_flow import backend
from taichi_flow.config import case_from_dict
from taichi_flow.sph.solver import SPHSolver

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
MU_LIGHT = 0.02  # Pa s


def case_for(scene: str, gamma: float, mu_ratio: float, n: int, extra: dict):
    periodic = {"type": "periodic"}
    mu_heavy = mu_ratio * MU_LIGHT
    common = {
        "method": "sph", "domain": {"size": [1.0, 1.0]},
        "fluid": {"density": float(gamma), "viscosity": mu_heavy / gamma},
        "time": {"t_end": 1.0}, "output": {"interval": 1.0},
        "sph": {"resolution": n, "h_over_dp": 2.0, "check_interval": 200, **extra},
    }
    if scene == "bubble":
        return case_from_dict({
            **common, "name": "stability-bubble-sph",
            "second_fluid": {"density": 1.0, "viscosity": MU_LIGHT, "regions": [
                {"shape": "circle", "centre": [0.5, 0.5], "radius": 0.25}]},
            "surface_tension": 0.1,
            "boundaries": {s: periodic for s in ("left", "right", "bottom", "top")},
            "reference": {"velocity": 0.01, "length": 0.5}})
    u_max = 0.01
    g = 8 * u_max * mu_heavy / gamma / 0.5**2  # heavy layer: Poiseuille scale
    return case_from_dict({
        **common, "name": "stability-layered-sph",
        "second_fluid": {"density": 1.0, "viscosity": MU_LIGHT, "regions": [
            {"shape": "layer", "level": 0.5, "above": True}]},
        "surface_tension": 1e-3, "body_force": [g, 0.0],
        "boundaries": {"left": periodic, "right": periodic, "bottom": {"type": "wall"},
                       "top": {"type": "wall"}},
        "reference": {"velocity": u_max, "length": 1.0}})


def run_cell(scene, gamma, mu_ratio, n, steps, extra):
    try:
        case = case_for(scene, gamma, mu_ratio, n, extra)
    except Exception as exc:  # a parameter the loader refuses is a result too
        return "refused", 0, str(exc).split(": ", 1)[-1][:80], 0.0
    solver = SPHSolver(case)
    t0 = time.perf_counter()
    done = 0
    while done < steps:
        solver.step(200)
        done += 200
        problem = solver.stability_problem()
        if problem:
            mode = ("NaN" if "NaN" in problem else "Mach" if "Mach" in problem
                    else "density variation" if "density variation" in problem
                    else "through a wall" if "wall" in problem else problem[:40])
            return "unstable", done, mode, time.perf_counter() - t0
    d = solver.diagnostics()
    return ("stable", done, f"max speed {d['max_speed']:.2g} m/s, max |ρ/ρ0 − 1| "
            f"{d['max_density_variation']:.2g}, simulated {solver.time:.3g} s",
            time.perf_counter() - t0)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--n", type=int, default=32)
    p.add_argument("--variant", choices=("default", "shifting", "interface_correction", "rkl2"),
                   default="default", help="rkl2: RKL2 viscous stages (sph/viscous_stepping.py)")
    args = p.parse_args()
    extra = {"default": {}, "shifting": {"shifting": True},
             "interface_correction": {"interface_correction": "auto"},
             "rkl2": {"viscous_time_stepping": "rkl2"}}[args.variant]
    suffix = "" if args.variant == "default" else f"-{args.variant}"
    backend.init(arch="cpu", precision="f64")
    RESULTS.mkdir(exist_ok=True)
    rows = []
    for scene in ("bubble", "layered"):
        for gamma in DENSITY:
            for mu in VISCOSITY:
                status, step, note, wall = run_cell(scene, gamma, mu, args.n, args.steps, extra)
                rows.append((scene, gamma, mu, status, step, note, round(wall, 1)))
                print(f"{scene:8s} ρ ratio {gamma:5d} μ ratio {mu:4d}: {status} ({note}, "
                      f"{step} steps, {wall:.0f} s)", flush=True)
    lines = [f"# Stability map of multiphase SPH{' (' + args.variant + ')' if suffix else ''}\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`python benchmarks/stability_sph.py --steps {args.steps} --n {args.n} "
             f"--variant {args.variant}`",
             f"- {args.n}² particles in a 1 m box, {args.steps} steps, f64, h/Δp = 2, Wendland "
             "C2, CSF-Π, equal-B sound speeds; μ_light = 0.02 Pa s; stable = no NaN, Mach ≤ 0.5, "
             "|ρ/ρ0 − 1| ≤ 0.2, no particle through a wall.", "",
             "| scene | ρ ratio | μ ratio | result | steps | note | wall [s] |",
             "|---|---|---|---|---|---|---|"]
    lines += [f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {r[5]} | {r[6]} |" for r in rows]
    (RESULTS / f"stability-sph{suffix}.md").write_text("\n".join(lines) + "\n")
    (RESULTS / f"stability-sph{suffix}.json").write_text(json.dumps(rows))
    fig = Figure(figsize=(8, 3.2), layout="constrained")
    FigureCanvasAgg(fig)
    for k, scene in enumerate(("bubble", "layered")):
        stability_panel(fig.add_subplot(1, 2, k + 1),
                        [(r[1], r[2], r[3]) for r in rows if r[0] == scene], f"SPH {scene}")
    fig.savefig(RESULTS / f"stability-sph{suffix}.png", dpi=100)


if __name__ == "__main__":
    main()

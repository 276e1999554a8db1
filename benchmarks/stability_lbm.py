"""Stability map of the two-phase colour-gradient LBM (issue 4).

For the static bubble and the layered Poiseuille flow, every (density ratio, dynamic viscosity
ratio, smallest τ) runs for a fixed number of steps on a small lattice; a cell is stable when the
run completes without NaN, negative density or Mach above lbm.max_mach, else the first failure
and its step are recorded. The heavier, more viscous fluid is `fluid`; the light one's τ is the
smallest τ of the pair (τ_heavy − ½ = μ ratio × (τ_light − ½) under the measured viscosity law).
Writes benchmarks/results/stability-lbm.md and .png.

    python benchmarks/stability_lbm.py [--steps 20000] [--n 48]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from taichi_flow import backend
from taichi_flow.config import case_from_dict
from taichi_flow.lbm.two_phase import ColourGradientSolver

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
DENSITY = (1, 10, 100, 1000)
VISCOSITY = (1, 10, 100)
TAU_MIN = (1.0, 0.6, 0.51)


def case_for(scene: str, gamma: float, mu_ratio: float, tau_light: float, n: int):
    """Lattice-unit scene (Δx = Δt = 1 m, s; light ρ = 1) with the requested τ pair."""
    p0 = 0.48  # ρ_b c_sb² with α_b = 0.2
    mu_light = p0 * (tau_light - 0.5)
    mu_heavy = mu_ratio * mu_light
    periodic = {"type": "periodic"}
    common = {
        "method": "lbm", "domain": {"size": [float(n), float(n)]},
        "fluid": {"density": float(gamma), "viscosity": mu_heavy / gamma},
        "time": {"t_end": 1.0}, "output": {"interval": 1.0},
        "lbm": {"resolution": n, "tau": 0.5 + mu_heavy / p0, "allow_high_mach": True,
                "check_interval": 100},
    }
    if scene == "bubble":
        return case_from_dict({
            **common, "name": "stability-bubble",
            "second_fluid": {"density": 1.0, "viscosity": mu_light, "regions": [
                {"shape": "circle", "centre": [n / 2, n / 2], "radius": n / 4}]},
            "surface_tension": 5e-3,
            "boundaries": {s: periodic for s in ("left", "right", "bottom", "top")},
            "reference": {"velocity": 1e-3, "length": n / 2.0}})
    u_max = float(1e-3 * min(1.0, 1.0 / np.sqrt(gamma)))  # keep the heavy-phase Mach small
    g = float(8 * u_max * mu_heavy / gamma / (n / 2) ** 2)  # heavy layer: Poiseuille scale
    return case_from_dict({
        **common, "name": "stability-layered",
        "second_fluid": {"density": 1.0, "viscosity": mu_light, "regions": [
            {"shape": "layer", "level": n / 2, "above": True}]},
        "surface_tension": 1e-3, "body_force": [g, 0.0],
        "boundaries": {"left": periodic, "right": periodic, "bottom": {"type": "wall"},
                       "top": {"type": "wall"}},
        "reference": {"velocity": u_max, "length": float(n)}})


def stability_panel(ax, cells, title: str) -> None:
    """Green/red map of (density ratio, μ ratio, result) cells (refused = amber)."""
    grid = np.zeros((len(VISCOSITY), len(DENSITY)))
    for gamma, mu, status in cells:
        grid[VISCOSITY.index(mu), DENSITY.index(gamma)] = \
            {"stable": 1.0, "unstable": 0.0}.get(status, 0.5)
    ax.imshow(grid, cmap="RdYlGn", vmin=0, vmax=1, origin="lower")
    ax.set_xticks(range(len(DENSITY)), [str(d) for d in DENSITY])
    ax.set_yticks(range(len(VISCOSITY)), [str(v) for v in VISCOSITY])
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("density ratio", fontsize=8)
    ax.set_ylabel("μ ratio", fontsize=8)


def run_cell(scene, gamma, mu_ratio, tau_light, n, steps):
    try:
        case = case_for(scene, gamma, mu_ratio, tau_light, n)
    except Exception as exc:  # a parameter the loader refuses is a result too
        return "refused", 0, str(exc).split(": ", 1)[-1][:80]
    solver = ColourGradientSolver(case)
    done = 0
    while done < steps:
        solver.step(500)
        done += 500
        problem = solver.stability_problem()
        if problem:
            mode = ("NaN" if "NaN" in problem else "negative density" if "negative" in problem
                    else "Mach" if "Mach" in problem else problem[:40])
            return "unstable", done, mode
    d = solver.diagnostics()
    return "stable", done, f"max speed {d['max_speed']:.2g}"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=20000)
    p.add_argument("--n", type=int, default=32)
    args = p.parse_args()
    backend.init(arch="cpu", precision="f64")
    RESULTS.mkdir(exist_ok=True)
    rows = []
    for scene in ("bubble", "layered"):
        for gamma in DENSITY:
            for mu in VISCOSITY:
                for tau in TAU_MIN:
                    status, step, note = run_cell(scene, gamma, mu, tau, args.n, args.steps)
                    rows.append((scene, gamma, mu, tau, status, step, note))
                    print(f"{scene:8s} ρ ratio {gamma:5d} μ ratio {mu:4d} τ_min {tau:5.3f}: "
                          f"{status} ({note}, {step} steps)", flush=True)
    lines = ["# Stability map of the colour-gradient LBM\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
             f"`python benchmarks/stability_lbm.py --steps {args.steps} --n {args.n}`",
             f"- {args.n}² lattice, {args.steps} steps, f64, default model options (Hermite "
             "equilibrium + C_7 source, magic q-rate, λ = 0.8, β = 0.99); τ_min = τ of the "
             "light fluid; stable = no NaN, negative density or local Mach |u|/√(p/ρ) > 0.5.",
             "", "| scene | ρ ratio | μ ratio | τ_min | result | steps | note |",
             "|---|---|---|---|---|---|---|"]
    lines += [f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {r[5]} | {r[6]} |" for r in rows]
    (RESULTS / "stability-lbm.md").write_text("\n".join(lines) + "\n")
    (RESULTS / "stability-lbm.json").write_text(json.dumps(rows))
    fig = Figure(figsize=(12, 4.5), layout="constrained")
    FigureCanvasAgg(fig)
    for k, scene in enumerate(("bubble", "layered")):
        for j, tau in enumerate(TAU_MIN):
            cells = [(r[1], r[2], r[4]) for r in rows if r[0] == scene and r[3] == tau]
            stability_panel(fig.add_subplot(2, 3, 3 * k + j + 1), cells,
                            f"{scene}, τ_min = {tau}")
    fig.savefig(RESULTS / "stability-lbm.png", dpi=100)


if __name__ == "__main__":
    main()

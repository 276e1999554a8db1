"""Momentum budget of periodic-pipe runs: where the mixture's speed goes (thesis §4.4.1 case).

In a periodic pipe the internal forces (pressure, viscosity, surface tension, recolouring) conserve
momentum, so the mixture's momentum per unit volume, M = ρ_l H u_l + ρ_g (1 − H) u_g (H the
heavy-phase holdup, u_l / u_g the phase-mean speeds of series.csv), changes only by the body force,
ρ̄ g per unit volume, and by the walls' friction. Two runs of one case (same phases, same start)
that lose M at different rates therefore differ in their wall friction; runs with the same M and
different u_mixture differ only in how the momentum is split between the phases.

Prints, for each run directory, u_mixture and M at the given times, and the friction per unit
volume averaged over the first interval, F = ρ̄ g − ΔM/Δt (the initial liquid Poiseuille profile
has F = ρ_l g), as a markdown table.

    python benchmarks/slug_periodic_momentum.py RUN_DIR ... [--times 0 0.2 0.4 0.8 1.2]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import yaml

from taichi_flow.analysis.compare import load_run


def budget(run: Path, times: list[float]) -> dict:
    """u_mixture and M at the output nearest each time, and the case's phases and g_x."""
    case = yaml.safe_load((run / "case.yaml").read_text())
    rho_l, rho_g = case["fluid"]["density"], case["second_fluid"]["density"]
    _, series = load_run(run)
    held = series["holdup_mean"]
    momentum = rho_l * held * series["u_liquid"] + rho_g * (1 - held) * series["u_gas"]
    out = {"name": run.name, "method": case["method"], "g": case["body_force"][0],
           "rho_mean": rho_l * held[0] + rho_g * (1 - held[0]), "at": {}}
    for t in times:
        k = int(np.argmin(np.abs(series["time"] - t)))
        if abs(series["time"][k] - t) <= 1e-3:
            out["at"][t] = (series["u_mixture"][k], momentum[k])
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--times", type=float, nargs="+", default=[0.0, 0.2, 0.4, 0.8, 1.2])
    args = p.parse_args()
    rows = [budget(run, args.times) for run in args.runs]
    head = " | ".join(f"{r['name']} ({r['method']})" for r in rows)
    print(f"| t [s] | {head} |\n|---|" + "---|" * len(rows))
    for t in args.times:
        cells = [f"{r['at'][t][0]:.3f} / {r['at'][t][1]:.3f}" if t in r["at"] else "—"
                 for r in rows]
        print(f"| {t:g} | " + " | ".join(cells) + " |")
    t0, t1 = args.times[0], args.times[1]
    cells = []
    for r in rows:
        if t0 in r["at"] and t1 in r["at"]:
            rate = (r["at"][t1][1] - r["at"][t0][1]) / (t1 - t0)
            cells.append(f"{r['rho_mean'] * r['g'] - rate:.2f}")
        else:
            cells.append("—")
    print(f"| wall friction per volume over [{t0:g}, {t1:g}] s [N/m³] | " + " | ".join(cells)
          + " |")
    print("cells: u_mixture [m/s] / momentum per volume M [kg/(m² s)]")


if __name__ == "__main__":
    main()

"""U-tube between the capillary-rise plates: how small a pressure difference each method lets flow.

The geometry and fluids of cases/capillary-rise-{method}.yaml (Δρ = 1 kg/m³, g = 0.0694 m/s²,
a 2 cm gap and a 7 cm outer channel between two plates), but with neutral plates (θ = 90°, so no
capillary rise) and the outer channel's liquid starting ``--head`` above the gap's (default 7 mm,
the Jurin rise at 60°). Gravity must level the two: the head's hydrostatic pressure
Δρ g Δh = 4.9e-4 Pa is the size of the capillary drive 2σ cos θ/D = 6.9e-4 Pa that lifts the
capillary-rise column, so a method that cannot level this U-tube cannot reach Jurin either.
Prints the level difference Δ(t) = h̄_outer − h̄_gap (mean liquid heights over the plates' span,
analysis.bubbles.capillary_rise_errors; Δ → 0 at rest) every ``--sample`` seconds, the share
of the head left at the end, and for SPH the head's pressure over the background pressure p0.

    python benchmarks/u_tube.py [--methods lbm sph] [--t-end 14] [--set K=V]
        [--variant 'sph.background_pressure=0' ...] [--suffix -name]
"""

from __future__ import annotations

import argparse
import math
import platform
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
LEVEL = 0.02  # the gap's initial liquid level [m], as in the capillary-rise cases


def u_tube(method: str, head: float, t_end: float, sample: float, overrides=()):
    """The case; `overrides` are ``key.path=value`` strings, the other method's block skipped."""
    from taichi_flow.config import case_from_dict

    data = yaml.safe_load((ROOT / "cases" / f"capillary-rise-{method}.yaml").read_text())
    (lx, ly), channels = data["domain"]["size"], data["analysis"]["capillary_rise"]
    gap, outer = channels["gap"], channels["outer"]
    top = max(s["upper"][1] for s in data["solids"])
    data["name"] = f"u-tube-{method}"
    data["second_fluid"]["regions"] = [
        {"shape": "box", "lower": [gap[0], LEVEL], "upper": [gap[1], ly]},
        {"shape": "box", "lower": [outer[0], LEVEL + head], "upper": [outer[1], ly]},
        {"shape": "box", "lower": [0.0, top], "upper": [lx, ly]}]
    for solid in data["solids"]:
        solid["contact_angle"] = 90.0
    data["time"]["t_end"] = t_end
    data["output"]["interval"] = sample
    data.setdefault("backend", {})["threads"] = 1
    other = "lbm." if method == "sph" else "sph."
    return case_from_dict(data, [o for o in overrides if not o.startswith(other)])


def level_series(case, sample: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(t, Δ(t) = h̄_outer − h̄_gap, wall seconds)."""
    from taichi_flow import backend
    from taichi_flow.analysis.bubbles import capillary_rise_errors
    from taichi_flow.simulation import make_solver

    backend.init(arch="cpu", precision=case.backend.precision, threads=case.backend.threads)
    solver = make_solver(case)

    def difference():
        m = capillary_rise_errors(solver.snapshot(), case)
        return m["capillary_mean_height_outer"] - m["capillary_mean_height_gap"]

    ts, diff = [0.0], [difference()]
    t0 = time.perf_counter()
    for k in range(1, int(round(case.time.t_end / sample)) + 1):  # the same samples every run
        solver.step(max(1, int(round(k * sample / solver.dt)) - solver.steps))
        ts.append(solver.time)
        diff.append(difference())
    return np.array(ts), np.array(diff), time.perf_counter() - t0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--methods", nargs="+", default=["lbm", "sph"])
    p.add_argument("--head", type=float, default=0.007, help="initial level difference [m]")
    p.add_argument("--t-end", type=float, default=14.0)
    p.add_argument("--sample", type=float, default=2.0)
    p.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="case override (lbm./sph. keys go to that method)")
    p.add_argument("--variant", action="append", default=[], metavar="'K=V K=V'",
                   help="one more SPH row per variant: overrides on top of --set (repeatable)")
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    from taichi_flow.config.sph_params import derive_sph

    variants = [v.split() for v in args.variant] or [[]]
    rows = []
    for method in args.methods:
        for variant in variants if method == "sph" else [[]]:
            case = u_tube(method, args.head, args.t_end, args.sample, args.set + variant)
            drho = case.fluid.density - case.second_fluid.density
            drive = drho * math.hypot(*case.body_force) * args.head
            p0 = derive_sph(case).p0 if method == "sph" else math.nan
            t, d, wall = level_series(case, args.sample)
            label = " ".join(variant) or "—"
            rows.append((method, label, p0, drive, t, d, wall))
            print(f"{method} {label}: Δ/Δ0 = " + " ".join(f"{x / d[0]:.3f}" for x in d) +
                  f" at t = {' '.join(f'{x:g}' for x in t)} s; head {drive:.3g} Pa"
                  + (f" = {drive / p0:.4f} p0" if p0 > 0 else "") + f"; {wall:.0f} s wall",
                  flush=True)
    t = rows[0][4]
    lines = [f"# U-tube between the capillary-rise plates: the head {args.head * 1e3:g} mm "
             "levelling under gravity", "",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, one thread, "
             f"command `python benchmarks/u_tube.py --methods {' '.join(args.methods)} "
             f"--head {args.head:g} --t-end {args.t_end:g} --sample {args.sample:g}"
             + "".join(f" --set {o}" for o in args.set)
             + "".join(f" --variant '{v}'" for v in args.variant) + "`",
             "- Δ = h̄_outer − h̄_gap (mean liquid heights over the plates' span), shown as Δ/Δ(0); "
             "neutral plates, so Δ → 0 at rest. head = Δρ g Δh(0), for SPH also over p0.", "",
             "| method | variant | p0 [Pa] | head / p0 | " +
             " | ".join(f"t = {x:.0f} s" for x in t) + " | wall [s] |",
             "|---|---|---|---|" + "---|" * len(t) + "---|"]
    for method, label, p0, drive, _, d, wall in rows:
        cells = " | ".join(f"{x / d[0]:.3f}" for x in d)
        lines.append(f"| {method} | {label} | {'—' if math.isnan(p0) else f'{p0:.3g}'} | "
                     f"{'—' if not p0 > 0 else f'{drive / p0:.4f}'} | {cells} | {wall:.0f} |")
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / f"u-tube{args.suffix}.md"
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

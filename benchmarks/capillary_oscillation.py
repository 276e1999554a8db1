"""Square drop relaxing to a circle, both methods: capillary oscillation period and damping.

A square of side a = 0.04 m of the second fluid in a periodic 0.1 m box, both fluids ρ = 5 kg/m³
and the same ν, σ = 0.051 N/m (the Re 50 pipe's fluids at matched density and viscosity). The
square relaxes through a damped n = 4 oscillation; the linear inviscid 2D frequency is
ω² = n(n² − 1)σ/((ρ_i + ρ_o)R³) with R = a/√π (Lamb). The viscous dissipation of the potential
flows inside (φ ∝ rⁿ) and outside (r⁻ⁿ) gives the amplitude damping rate 2n²ν/R² for matched
fluids (inside alone 2n(n − 1)ν/R², outside (n + 1)/(n − 1) times that, kinetic energy shared
equally); the vortex sheet the two potential flows leave at the interface adds a boundary-layer
share of order √(νω), so this is a lower estimate. Measured from the drop's n = 4 shape-mode
amplitude a₄ (all of the second fluid, see mode_amplitude), sampled every 0.5 ms: the period
(median of the zero crossings of a₄ minus its late mean) and the damping rate γ (log-linear fit
of the largest deviation of each half-period). Compares how much each method dissipates capillary
motion, which sets how strongly bubbles brake a pipe flow (the SPH mixture of the Re 50 pipe
is slower than the LBM's).

    python benchmarks/capillary_oscillation.py [--resolutions 80 120] [--nu 1e-4] [--set K=V]
        [--variant 'sph.background_pressure=0.5 sph.tension_pressure_floor=0' ...]
"""

from __future__ import annotations

import argparse
import math
import platform
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
L, SIDE, RHO, SIGMA, T_END, SAMPLE = 0.1, 0.04, 5.0, 0.051, 0.2, 5e-4


def square_drop(method: str, resolution: int, nu: float, overrides=()):
    """The case; `overrides` are ``key.path=value`` strings, those of the other method's block
    (``lbm.``/``sph.``) skipped."""
    from taichi_flow.config import case_from_dict

    lo, hi = 0.5 * (L - SIDE), 0.5 * (L + SIDE)
    data = {"name": f"square-drop-{method}", "method": method, "domain": {"size": [L, L]},
            "fluid": {"density": RHO, "viscosity": nu},
            "second_fluid": {"density": RHO, "viscosity": nu, "regions": [
                {"shape": "box", "lower": [lo, lo], "upper": [hi, hi]}]},
            "surface_tension": SIGMA,
            "boundaries": {s: {"type": "periodic"} for s in ("left", "right", "bottom", "top")},
            "time": {"t_end": T_END}, "reference": {"velocity": 0.3, "length": SIDE},
            "output": {"interval": T_END}, "backend": {"threads": 1, "precision": "f64"}}
    data[method] = {"resolution": resolution} if method == "sph" else \
        {"resolution": resolution, "u_lattice": 0.02}
    other = "lbm." if method == "sph" else "sph."
    return case_from_dict(data, [o for o in overrides if not o.startswith(other)])


def tension_margin(case) -> tuple[float, float]:
    """SPH: (p0 [Pa], margin 1 − σδ_flat/(2p0)), the share of the background pressure left to
    CSF-Π's tangential stress at a flat interface of the initial lattice (config.sph_params)."""
    from taichi_flow.config.sph_params import derive_sph, flat_interface_delta

    setup = derive_sph(case)
    p0, delta = setup.p0, flat_interface_delta(case, setup.dp)
    return p0, (1.0 - case.surface_tension * delta / (2.0 * p0) if p0 > 0 else -math.inf)


def mode_amplitude(snapshot: dict) -> float:
    """a₄ = Σ w r⁴ cos 4θ / Σ w r⁴ of the second fluid (w = its share of a node or of a fluid
    particle) about its centroid: the square's n = 4 shape mode, 0 for a circle. Every node or
    particle counts, so the signal is smooth where an extent along one row moves in steps of
    one cell."""
    f = snapshot["fields"]
    w = 1.0 - np.asarray(f["phase"], dtype=np.float64)  # phase: 1 = fluid, 0 = second fluid
    if snapshot["kind"] == "particles":
        xy = np.asarray(snapshot["positions"], dtype=np.float64)
        w = np.where(np.asarray(f["kind"]) == 0, w, 0.0)
    else:
        (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
        gx, gy = np.meshgrid(x0 + dx * np.arange(w.shape[0]), y0 + dy * np.arange(w.shape[1]),
                             indexing="ij")
        xy, w = np.stack([gx.ravel(), gy.ravel()], axis=1), np.clip(w.ravel(), 0.0, 1.0)
    d = xy - (w[:, None] * xy).sum(axis=0) / w.sum()  # the drop stays clear of the box sides
    r4 = (d * d).sum(axis=1) ** 2
    cos4 = np.cos(4.0 * np.arctan2(d[:, 1], d[:, 0]))
    return float((w * r4 * cos4).sum() / (w * r4).sum())


def mode_series(case) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(t, a₄(t), Δt, wall seconds)."""
    from taichi_flow import backend
    from taichi_flow.simulation import make_solver

    backend.init(arch="cpu", precision="f64", threads=case.backend.threads)
    solver = make_solver(case)
    ts, amp = [], []
    t0 = time.perf_counter()
    while solver.time < T_END - 1e-12:
        solver.step(max(1, int(round(SAMPLE / solver.dt))))
        ts.append(solver.time)
        amp.append(mode_amplitude(solver.snapshot()))
    return np.array(ts), np.array(amp), solver.dt, time.perf_counter() - t0


def period_and_damping(t: np.ndarray, e: np.ndarray) -> tuple[float, float]:
    """Median period between upward zero crossings of the signal minus its late mean, and γ of
    a log-linear fit of the largest |deviation| of each half-period (one extremum per half,
    half-periods shorter than 0.3 periods skipped as noise). The late mean of a damped cosine
    over this record (0.2 s, ≈ 4.5 periods) is not its offset: on a clean signal of period
    45 ms, γ comes out 0.23–0.31 1/s low for γ = 3…10 1/s, alike for every row of a
    table (tests/test_capillary_oscillation_measure.py)."""
    x = e - e[len(e) // 2:].mean()
    sign = np.signbit(x)
    cross = np.flatnonzero(sign[:-1] != sign[1:])
    t_cross = t[cross] - x[cross] / (x[cross + 1] - x[cross]) * (t[cross + 1] - t[cross])
    up = t_cross[~sign[cross + 1]]
    period = float(np.median(np.diff(up)))
    halves = [(a + 1, b + 1) for a, b in zip(cross[:-1], cross[1:], strict=True)
              if t[b] - t[a] > 0.3 * period]  # not the noise's own crossings
    peak_t = [t[a + np.argmax(np.abs(x[a:b]))] for a, b in halves]
    peak_x = [np.abs(x[a:b]).max() for a, b in halves]
    gamma = -float(np.polyfit(peak_t, np.log(peak_x), 1)[0])
    return period, gamma


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--resolutions", type=int, nargs="+", default=[80, 120])
    p.add_argument("--methods", nargs="+", default=["lbm", "sph"])
    p.add_argument("--nu", type=float, default=1e-4, help="m²/s, both fluids")
    p.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="case override, e.g. sph.h_over_dp=3 (lbm./sph. keys go to that method)")
    p.add_argument("--variant", action="append", default=[], metavar="'K=V K=V'",
                   help="one more SPH row per variant: overrides on top of --set (repeatable)")
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    variants = [v.split() for v in args.variant] or [[]]
    R = SIDE / math.sqrt(math.pi)
    n = 4
    period_linear = 2 * math.pi / math.sqrt(n * (n * n - 1) * SIGMA / (2 * RHO * R**3))
    gamma_potential = 2 * n * n * args.nu / R**2
    rows = []
    for res in args.resolutions:
        for method in args.methods:
            for variant in variants if method == "sph" else [[]]:
                case = square_drop(method, res, args.nu, args.set + variant)
                p0, margin = tension_margin(case) if method == "sph" else (math.nan, math.nan)
                t, e, dt, wall = mode_series(case)
                period, gamma = period_and_damping(t, e)
                label = " ".join(o for o in variant if o.startswith(method + ".")) or "—"
                rows.append((method, res, label, p0, margin, period, gamma, dt, wall))
                print(f"{method} {res} {label}: period {period * 1e3:.2f} ms (linear "
                      f"{period_linear * 1e3:.2f}), damping {gamma:.2f} 1/s (potential-flow "
                      f"estimate {gamma_potential:.2f}), p0 {p0:.3g} Pa, margin {margin:.2f}, "
                      f"{wall:.0f} s wall", flush=True)
    lines = [f"# Capillary oscillation of a square drop (matched ρ = {RHO:g}, ν = {args.nu:g}, "
             f"σ = {SIGMA:g})", "",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, one thread, "
             f"command `python benchmarks/capillary_oscillation.py --resolutions "
             f"{' '.join(map(str, args.resolutions))} --nu {args.nu:g}"
             + "".join(f" --set {o}" for o in args.set)
             + "".join(f" --variant '{v}'" for v in args.variant) + "`",
             f"- side {SIDE} m in a periodic {L} m box, R = a/√π = {R:.4f} m; linear inviscid "
             f"n = 4 period {period_linear * 1e3:.2f} ms (the square's large amplitude, ±13 % "
             f"of 2R, lengthens it); potential-flow viscous damping 2n²ν/R² = "
             f"{gamma_potential:.2f} 1/s (a lower estimate)", "",
             "- SPH p0: the background pressure; margin = 1 − σδ_flat/(2 p0), the share of p0 "
             "left to CSF-Π's tangential stress −σδ/2 at a flat interface (< 0: tensile)", "",
             "| method | nodes / particles across the box | variant | p0 [Pa] | margin | "
             "period [ms] | damping γ [1/s] | Δt [s] | wall [s] |",
             "|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {m} | {r} | {lab} | {'—' if math.isnan(p0) else f'{p0:.3g}'} | "
              f"{'—' if math.isnan(mg) else f'{mg:.2f}'} | {per * 1e3:.2f} | {g:.2f} | "
              f"{dt:.3g} | {w:.0f} |" for m, r, lab, p0, mg, per, g, dt, w in rows]
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / f"capillary-oscillation{args.suffix}.md"
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

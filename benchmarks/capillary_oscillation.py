"""Square drop relaxing to a circle, both methods: capillary oscillation period and damping.

A square of side a = 0.04 m of the second fluid in a periodic 0.1 m box, both fluids ρ = 5 kg/m³
and the same ν, σ = 0.051 N/m (the Re 50 pipe's fluids at matched density and viscosity). The
square relaxes through a damped n = 4 oscillation; the linear inviscid 2D frequency is
ω² = n(n² − 1)σ/((ρ_i + ρ_o)R³) with R = a/√π (Lamb), and 2n(n − 1)ν/R² is the viscous
damping rate of the drop alone (an estimate: the outer fluid adds to it). Measured from the
drop's extent along the centre row, sampled every 0.5 ms: the period (median of the zero
crossings of the extent minus its late mean) and the damping rate γ (log-linear fit of the
largest deviation of each half-period). Compares how much each method dissipates capillary
motion, which sets how strongly bubbles brake a pipe flow (the SPH mixture of the Re 50 pipe
is slower than the LBM's).

    python benchmarks/capillary_oscillation.py [--resolutions 80 120] [--nu 1e-4]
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


def square_drop(method: str, resolution: int, nu: float):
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
    return case_from_dict(data)


def extent_series(case) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(t, extent of the drop along the centre row, Δt, wall seconds)."""
    from taichi_flow import backend
    from taichi_flow.analysis.particles import particle_grid
    from taichi_flow.simulation import make_solver

    backend.init(arch="cpu", precision="f64", threads=case.backend.threads)
    solver = make_solver(case)
    ts, ext = [], []
    t0 = time.perf_counter()
    while solver.time < T_END - 1e-12:
        solver.step(max(1, int(round(SAMPLE / solver.dt))))
        snapshot = solver.snapshot()
        if snapshot["kind"] == "particles":  # SPH: the phase on cells of one spacing
            snapshot = particle_grid(snapshot, case.domain.size)
        fields = snapshot["fields"]
        second = 1.0 - np.asarray(fields["phase"], dtype=np.float64)
        ts.append(solver.time)
        ext.append(second[:, second.shape[1] // 2].sum() * L / second.shape[0])
    return np.array(ts), np.array(ext), solver.dt, time.perf_counter() - t0


def period_and_damping(t: np.ndarray, e: np.ndarray) -> tuple[float, float]:
    """Median period between upward zero crossings of the extent minus its late mean, and γ of
    a log-linear fit of the largest |deviation| of each half-period (one extremum per half,
    half-periods shorter than 0.3 periods skipped as noise)."""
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
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    R = SIDE / math.sqrt(math.pi)
    n = 4
    period_linear = 2 * math.pi / math.sqrt(n * (n * n - 1) * SIGMA / (2 * RHO * R**3))
    gamma_drop = 2 * n * (n - 1) * args.nu / R**2
    rows = []
    for res in args.resolutions:
        for method in args.methods:
            t, e, dt, wall = extent_series(square_drop(method, res, args.nu))
            period, gamma = period_and_damping(t, e)
            rows.append((method, res, period, gamma, dt, wall))
            print(f"{method} {res}: period {period * 1e3:.2f} ms (linear {period_linear * 1e3:.2f}"
                  f"), damping {gamma:.2f} 1/s (drop-alone estimate {gamma_drop:.2f}), "
                  f"{wall:.0f} s wall", flush=True)
    lines = [f"# Capillary oscillation of a square drop (matched ρ = {RHO:g}, ν = {args.nu:g}, "
             f"σ = {SIGMA:g})", "",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, one thread, "
             f"command `python benchmarks/capillary_oscillation.py --resolutions "
             f"{' '.join(map(str, args.resolutions))} --nu {args.nu:g}`",
             f"- side {SIDE} m in a periodic {L} m box, R = a/√π = {R:.4f} m; linear inviscid "
             f"n = 4 period {period_linear * 1e3:.2f} ms (the square's large amplitude, ±13 % "
             f"of 2R, lengthens it); drop-alone viscous damping 2n(n−1)ν/R² = "
             f"{gamma_drop:.2f} 1/s", "",
             "| method | nodes / particles across the box | period [ms] | damping γ [1/s] | "
             "Δt [s] | wall [s] |", "|---|---|---|---|---|---|"]
    lines += [f"| {m} | {r} | {per * 1e3:.2f} | {g:.2f} | {dt:.3g} | {w:.0f} |"
              for m, r, per, g, dt, w in rows]
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / f"capillary-oscillation{args.suffix}.md"
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

"""Every-step record of the SPH inlet check band (thesis §4.2): the mean u_x of each phase and
the mean p of the heavy fluid within κh of the inlet, and the mean p at mid-pipe; prints the
statistics of the check's 10-step means and the strongest spectral lines of each signal.

Used to find where the heavy phase's inlet error comes from (row releases, start-up acoustics,
the interface correction): the check itself samples a 10-step mean once per output interval,
too rarely to tell these apart.

    python benchmarks/inlet_band_spectrum.py [--warm 2] [--record 6] [--interval 0.5]
        [--set key=value ...]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CASE = ROOT / "cases" / "inlet-outlet-check-sph.yaml"


def record(case, warm: float, duration: float) -> dict:
    from taichi_flow import backend
    from taichi_flow.geometry import FLUID
    from taichi_flow.simulation import make_solver

    backend.init(arch=case.backend.arch, precision=case.backend.precision,
                 threads=case.backend.threads)
    solver = make_solver(case)
    support, mid = solver.setup.support, 0.5 * case.domain.size[0]
    solver.step(int(round(warm / solver.dt)))
    rows = []
    for _ in range(int(round(duration / solver.dt))):
        solver.step(1)
        st, n = solver.state, solver.state.n
        x, u = st.x.to_numpy()[:n], st.u.to_numpy()[:n]
        kind, phase, p = st.kind.to_numpy()[:n], st.phase.to_numpy()[:n], st.p.to_numpy()[:n]
        band = (kind == FLUID) & (x[:, 0] < support)
        heavy, light = band & (phase == 0), band & (phase == 1)
        centre = (kind == FLUID) & (np.abs(x[:, 0] - mid) < support)
        rows.append((solver.time, u[heavy, 0].mean(), u[light, 0].mean(), heavy.sum(),
                     p[heavy].mean(), p[centre].mean()))
    a = np.array(rows)
    return {"t": a[:, 0], "u_heavy": a[:, 1], "u_light": a[:, 2], "n_heavy": a[:, 3],
            "p_inlet": a[:, 4], "p_mid": a[:, 5]}


def lines(signal: np.ndarray, dt: float, count: int = 5) -> str:
    """The strongest spectral lines between 0.2 and 20 Hz (Hann window), relative amplitude."""
    x = signal - signal.mean()
    amp = np.abs(np.fft.rfft(x * np.hanning(len(x))))
    f = np.fft.rfftfreq(len(x), dt)
    keep = (f > 0.2) & (f < 20.0)
    f, amp = f[keep], amp[keep]
    top = np.argsort(amp)[::-1][:count]
    return " ".join(f"{f[k]:.2f} Hz ({amp[k] / amp.max():.2f})" for k in top)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--warm", type=float, default=2.0, help="s simulated before recording")
    ap.add_argument("--record", type=float, default=6.0, help="s recorded, every step")
    ap.add_argument("--interval", type=float, default=0.5, help=(
        "s between the check's samples: prints its max-error statistic for every sampling "
        "phase (0 = off)"))
    ap.add_argument("--save", type=Path, help="write the record to this .npz")
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    from taichi_flow.config import load_case

    case = load_case(CASE, args.set)
    left = case.boundaries.left
    r = record(case, args.warm, args.record)
    if args.save:
        np.savez_compressed(args.save, **r)
    dt = r["t"][1] - r["t"][0]
    window = np.ones(10) / 10  # the thesis' "normalized average" over 10 steps
    print(f"{CASE.name} {' '.join(args.set)}: t = {r['t'][0]:.2f}…{r['t'][-1]:.2f} s, "
          f"{len(r['t'])} steps")
    for name, u0 in (("heavy", left.velocity[0]), ("light", left.second_fluid_velocity[0])):
        mean10 = np.convolve(r[f"u_{name}"] / u0, window, "valid")
        print(f"  {name} 10-step mean / u^p: mean {mean10.mean():.4f}, std {mean10.std():.4f}, "
              f"max |err| {np.abs(mean10 - 1).max():.4f}")
        if args.interval:  # the check's statistic, for every phase of its sampling clock
            every = int(round(args.interval / dt))
            maxima = [np.abs(mean10[k::every] - 1).max() for k in range(min(every, len(mean10)))]
            print(f"  {name} check max |err| (one 10-step mean per {args.interval:g} s, "
                  f"{len(mean10[::every])} samples) over {len(maxima)} sampling phases: median "
                  f"{np.median(maxima):.4f}, 10–90 % {np.percentile(maxima, 10):.4f}–"
                  f"{np.percentile(maxima, 90):.4f}")
    print(f"  heavy particles in the band: {r['n_heavy'].mean():.1f} ± {r['n_heavy'].std():.1f}")
    print(f"  p std: inlet band {r['p_inlet'].std():.3f} Pa, mid-pipe {r['p_mid'].std():.3f} Pa")
    rate = left.velocity[0] * case.sph.resolution / case.domain.size[1]
    print(f"  row release rate of the heavy phase u_l/Δp = {rate:.2f} Hz")
    for key in ("u_heavy", "u_light", "p_inlet", "p_mid"):
        print(f"  lines {key}: {lines(r[key], dt)}")


if __name__ == "__main__":
    main()

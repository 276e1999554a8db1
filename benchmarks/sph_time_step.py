"""Does an SPH run need a variable time step? Its constant Δt against the limits it measured.

The solver takes one Δt for the whole run, the minimum of the acoustic, viscous, body-force and
surface-tension limits (config/sph_params.py, thesis eq. 2.6.4-2.6.5 and 4.2.7). A variable step
would re-evaluate the two limits that depend on the flow: the force limit 0.25 √(h/|a|) with the
largest acceleration |a| of a fluid particle (the kernel keeps its maximum over every step of the
run), and the acoustic limit with c + |u|max instead of c. This script runs each case (shortened
by --set where given) and tabulates the constant Δt and its binding limit, the run's max |a| and
its force limit over Δt (below 1 the run would stop with a diagnosis), and 1/(1 + Ma_max), the
factor by which c + |u|max would shorten the acoustic step. Writes
benchmarks/results/sph-time-step<suffix>.md.

    python benchmarks/sph_time_step.py [--cases dam-break-sph ...] [--suffix S]
"""

from __future__ import annotations

import argparse
import csv
import math
import platform
import shlex
import sys
import tempfile
import time
from pathlib import Path

from taichi_flow.config import load_case
from taichi_flow.config.sph_params import derive_sph
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"

# case → overrides that keep the run short enough for this machine (each ≲ 10 min on 2 cores)
DEFAULT_CASES = {
    "dam-break-sph": ["time.t_end=0.7", "backend.precision=f32"],  # surge to T = 3.1
    "hydrostatic-sph": [],
    "cavity-re1000-sph": ["sph.resolution=50", "time.t_end=10.0"],
    "static-bubble-1-1-sph": ["time.t_end=1.0"],
    "static-bubble-1000-1000-sph": ["time.t_end=0.05"],
    "rayleigh-taylor-sph": ["time.t_end=1.0"],
    "contact-angle-sph": ["time.t_end=2.0"],
    "layered-poiseuille-100-10-sph": ["time.t_end=2.0"],
    "inlet-outlet-check-sph": ["time.t_end=5.0"],
    "slug-periodic-re50-quick-sph": ["time.t_end=2.0"],
}


def max_speed(series: Path) -> float:
    """Largest max |u| of the fluid over the outputs of a run."""
    with series.open() as fh:
        values = [float(r["max_speed"]) for r in csv.DictReader(fh)
                  if r["max_speed"] not in ("", "inf")]
    return max(values) if values else math.nan


def measure(name: str, overrides: list[str]) -> dict:
    case = load_case(ROOT / "cases" / f"{name}.yaml",
                     overrides + ["output.frames=false", "output.vtk=false"])
    setup = derive_sph(case)
    binding = min(setup.dt_limits, key=setup.dt_limits.get)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        result = run(case, Path(tmp) / name, progress=False)
        wall = time.perf_counter() - t0
        summary = result.summary
        # the acoustic limit takes the largest sound speed (the light phase's with two fluids)
        mach = max_speed(Path(tmp) / name / "series.csv") / max(setup.c_phase)
    diag = summary["diagnostics"]
    return {"case": name, "overrides": " ".join(overrides) or "—", "status": summary["status"],
            "dt": setup.dt, "binding": binding, "t": summary["simulated_time_s"],
            "steps": summary["steps"], "max_acceleration": diag["max_acceleration"],
            "force_ratio": diag["dt_force_ratio"], "mach": mach,
            "acoustic_factor": 1.0 / (1.0 + mach), "wall": wall}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", default=list(DEFAULT_CASES))
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="extra override for every case")
    ap.add_argument("--suffix", default="")
    args = ap.parse_args()
    rows = []
    for name in args.cases:
        row = measure(name, DEFAULT_CASES.get(name, []) + args.set)
        rows.append(row)
        print(f"{name}: Δt {row['dt']:.4g} s ({row['binding']}), max |a| "
              f"{row['max_acceleration']:.4g} m/s² → force limit / Δt {row['force_ratio']:.3g}; "
              f"Ma max {row['mach']:.3f} → acoustic factor {row['acoustic_factor']:.3f}; "
              f"{row['steps']} steps, {row['wall']:.0f} s, {row['status']}", flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"sph-time-step{args.suffix}.md"
    lines = [
        "# SPH: the constant time step against the limits each run measured",
        "",
        f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, command "
        f"`python benchmarks/sph_time_step.py {shlex.join(sys.argv[1:])}`",
        "- Δt = min of the constant limits (acoustic 0.25 h/c, viscous 0.125 h²/ν_max, body force "
        "0.25 √(h/|g|), surface tension 0.25 √(ρ_light h³/(2πσ))); max |a| = the largest "
        "acceleration of a fluid particle over every step of the run (kernel maximum).",
        "- force limit / Δt = 0.25 √(h / max|a|) / Δt: what a variable step would allow for the "
        "forces the run produced (< 1: the run stops with a diagnosis); acoustic factor "
        "1/(1 + Ma_max): the acoustic step with c + |u|max over the one with c (Ma over the "
        "outputs, against the largest phase sound speed, the one the acoustic limit uses).",
        "",
        "| case | overrides | status | Δt [s] | binding limit | t [s] | steps | max \\|a\\| [m/s²] "
        "| force limit / Δt | Ma max | acoustic factor | wall [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['case']} | {r['overrides']} | {r['status']} | {r['dt']:.4g} | "
                     f"{r['binding']} | {r['t']:.4g} | {r['steps']} | "
                     f"{r['max_acceleration']:.4g} | {r['force_ratio']:.3g} | {r['mach']:.3f} | "
                     f"{r['acoustic_factor']:.3f} | {r['wall']:.0f} |")
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

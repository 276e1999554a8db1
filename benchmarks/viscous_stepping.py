"""Explicit viscous limit vs RKL2 viscous stages on one case: run time against the difference.

Runs a case twice, with ``sph.viscous_time_stepping`` explicit and rkl2 (sph/viscous_stepping.py),
to the same time, and prints per scheme: steps, RKL2 stages, compute seconds, kinetic energy,
max |u|, and for a bubble the Laplace jump and the n = 4 shape moment ⟨r⁴ cos 4φ⟩/⟨r⁴⟩ of the
second fluid (the square's corners relaxing). Example (benchmarks/results/
static-bubble-sph-1-100-rkl2-vs-explicit.md):

    python benchmarks/viscous_stepping.py cases/static-bubble-1-100-sph.yaml --t-end 0.5 \
        --set backend.threads=1
"""

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from taichi_flow.analysis.bubbles import shape_moment
from taichi_flow.config.loading import load_case
from taichi_flow.simulation import run


def bubble_shape(snapshot: dict) -> float:
    """analysis.bubbles.shape_moment of the second fluid (phase field 0) of a snapshot."""
    f = snapshot["fields"]
    second = (np.asarray(f["phase"]) < 0.5) & (np.asarray(f["kind"]) == 0)
    return shape_moment(np.asarray(snapshot["positions"])[second])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", type=Path)
    p.add_argument("--t-end", type=float, default=0.5)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--json", type=Path, default=None, help="also write the rows here")
    args = p.parse_args()
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scheme in ("explicit", "rkl2"):
            case = load_case(args.case, [f"time.t_end={args.t_end}", "output.frames=false",
                                         "output.vtk=false", "output.movie=false",
                                         f"sph.viscous_time_stepping={scheme}", *args.set])
            t0 = time.perf_counter()
            result = run(case, Path(tmp) / scheme, progress=False)
            s, m = result.summary, result.summary["metrics"]
            row = {"steps": s["steps"], "stages": s["sph"].get("viscous_rkl2_stages", 0),
                   "dt": s["sph"]["dt"], "compute_s": s["compute_time_s"],
                   "wall_s": time.perf_counter() - t0,
                   "kinetic_energy": s["diagnostics"]["kinetic_energy"],
                   "max_speed": s["diagnostics"]["max_speed"]}
            if "laplace_dp" in m:
                row.update(laplace_dp=m["laplace_dp"], laplace_rel_error=m["laplace_rel_error"],
                           shape_moment=bubble_shape(result.snapshot))
            rows[scheme] = row
            print(scheme, json.dumps(row), flush=True)
    e, r = rows["explicit"], rows["rkl2"]
    print(f"rkl2 / explicit: steps {r['steps'] / e['steps']:.4f}, compute "
          f"{r['compute_s'] / e['compute_s']:.3f}, kinetic energy "
          f"{r['kinetic_energy'] / e['kinetic_energy'] - 1:+.2e}, max |u| "
          f"{r['max_speed'] / e['max_speed'] - 1:+.2e}"
          + (f", Laplace Δp {r['laplace_dp'] / e['laplace_dp'] - 1:+.2e}, shape moment "
             f"{r['shape_moment'] - e['shape_moment']:+.2e}" if "laplace_dp" in e else ""))
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()

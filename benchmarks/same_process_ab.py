"""Speed of the working tree against an earlier commit, both solvers in one process, interleaved.

This shared host drifts 2-3x within minutes (spec taichi-cpu-performance.md item 6), so timings of
two separate runs say little about a change. Here the package of ``--base`` (``git archive``,
renamed ``taichi_flow_base``) and the working tree's ``taichi_flow`` are imported side by side
under one ``backend.init``; each builds its solver for the same case, and ``--rounds`` chunks of
``--steps`` steps alternate between them. Prints the median time per step of each (MLUPS or
particle-steps/s) and the speed-up, and appends a row to
benchmarks/results/same-process-ab.md.

    python benchmarks/same_process_ab.py CASE --base REV [--set key=value ...] [--threads 1]
                                         [--precision f64] [--rounds 15] [--steps 300]
                                         [--state RUN_DIR/checkpoint.npz]

Both solvers take the same steps, so the script also prints the largest difference between
their common fields at the end, over the field's largest value (0: the change is bit for bit;
meaningful on one thread only: with more, atomic sums and buffer spawns order particles and
sums differently from run to run).
``--state`` starts both solvers from a run's checkpoint instead of the case's start (a developed
flow: particles off their start lattice cost more per step in some code paths); fields one
version has and the checkpoint lacks keep that solver's own start values.
"""

from __future__ import annotations

import argparse
import importlib
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from datetime import datetime
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "same-process-ab.md"
BASE_NAME = "taichi_flow_base"


def base_package(rev: str, into: Path) -> str:
    """Extract taichi_flow/ of ``rev`` under ``into`` as BASE_NAME; returns the commit."""
    commit = subprocess.run(["git", "rev-parse", "--short", rev], cwd=ROOT, check=True,
                            capture_output=True, text=True).stdout.strip()
    archive = subprocess.run(["git", "archive", commit, "taichi_flow"], cwd=ROOT, check=True,
                             capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    package = into / BASE_NAME
    (into / "taichi_flow").rename(package)
    for path in package.rglob("*.py"):  # absolute imports of the package point at the copy
        text = path.read_text()
        fixed = re.sub(r"\btaichi_flow\.", f"{BASE_NAME}.", text)
        if fixed != text:
            path.write_text(fixed)
    return commit


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", type=Path)
    p.add_argument("--base", required=True, help="git revision to compare against")
    p.add_argument("--set", dest="overrides", action="append", default=[])
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--precision", choices=("f32", "f64"), default="f64")
    p.add_argument("--rounds", type=int, default=15)
    p.add_argument("--steps", type=int, default=0, help="steps per chunk (0: ~0.3 s of work)")
    p.add_argument("--state", type=Path, help="start both from this checkpoint.npz")
    p.add_argument("--out", type=Path, default=RESULTS)
    args = p.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        commit = base_package(args.base, Path(tmp))
        sys.path.insert(0, tmp)
        versions = {"base": importlib.import_module(BASE_NAME),
                    "new": importlib.import_module("taichi_flow")}
        modules = {k: (importlib.import_module(f"{v.__name__}.backend"),
                       importlib.import_module(f"{v.__name__}.config"),
                       importlib.import_module(f"{v.__name__}.simulation"),
                       importlib.import_module(f"{v.__name__}.checkpoint"))
                   for k, v in versions.items()}
        backend, _, _, checkpoint = modules["new"]
        saved = checkpoint.read(args.state) if args.state else None
        info = backend.init(arch="cpu", precision=args.precision, threads=args.threads)
        modules["base"][0]._info = backend._info  # one Taichi runtime serves both packages
        solvers = {}
        for name, (own_backend, config, simulation, own_checkpoint) in modules.items():
            case = config.load_case(args.case, [f"backend.precision={args.precision}"]
                                    + args.overrides)
            solvers[name] = simulation.make_solver(case)
            if saved is not None:
                fields = own_backend.device_fields(solvers[name])
                device = {k: saved.device.get(k, f.to_numpy()) for k, f in fields.items()}
                own_checkpoint.restore(solvers[name], replace(saved, device=device))
        work = {k: s.work_per_step for k, s in solvers.items()}
        for solver in solvers.values():
            solver.step(20)  # compile
        steps = args.steps
        if steps <= 0:
            t0 = time.perf_counter()
            solvers["new"].step(20)
            steps = max(2, int(0.3 * 20 / (time.perf_counter() - t0)))
        seconds = {k: [] for k in solvers}
        for _ in range(args.rounds):
            for name, solver in solvers.items():
                t0 = time.perf_counter()
                solver.step(steps)
                seconds[name].append((time.perf_counter() - t0) / steps)
        fields = {k: modules[k][0].device_fields(s) for k, s in solvers.items()}
        common = sorted(set(fields["base"]) & set(fields["new"]))
        differ = {}
        for path in common:
            a, b = (fields[k][path].to_numpy() for k in ("base", "new"))
            if a.shape == b.shape and a.dtype.kind == "f":  # relative to the field's largest
                scale = float(np.abs(a).max(initial=0.0)) or 1.0
                differ[path] = float(np.abs(a.astype(np.float64) - b).max(initial=0.0)) / scale
    median = {k: statistics.median(v) for k, v in seconds.items()}
    lattice = case.method == "lbm"
    unit = "MLUPS" if lattice else "M particle-steps/s"
    rate = {k: work[k] / median[k] / 1e6 for k in median}
    speedup = median["base"] / median["new"]
    for name in ("base", "new"):
        print(f"{name}: {median[name] * 1e3:.3f} ms/step, {rate[name]:.3g} {unit} "
              f"({work[name]} {'nodes' if lattice else 'particles'})")
    largest = max(differ, key=differ.get, default=None)
    print(f"largest relative difference after {args.rounds * steps + 20} steps: "
          + (f"{differ[largest]:.3g} in {largest}" if largest else "no common float field")
          + f" ({sum(v == 0.0 for v in differ.values())} of {len(differ)} fields identical)")
    print(f"speed-up {speedup:.3f} (new over base {commit}, {args.rounds} interleaved chunks of "
          f"{steps} steps, {info.threads or 'all'} thread(s), {args.precision})")

    sets = " ".join(f"--set {o}" for o in args.overrides)
    state = f" --state {args.state}" if args.state else ""
    command = (f"python benchmarks/same_process_ab.py {args.case} --base {args.base} {sets} "
               f"--threads {args.threads} --precision {args.precision}{state}"
               ).replace("  ", " ")
    header = ("# Same-process A/B: working tree against an earlier commit\n\n"
              "Both packages in one process, interleaved chunks, medians "
              "(benchmarks/same_process_ab.py).\n\n"
              "| date | host | command | base | base ms/step | new ms/step | base rate | "
              "new rate | unit | speed-up |\n|---|---|---|---|---|---|---|---|---|---|\n")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    text = args.out.read_text() if args.out.exists() else header
    text += (f"| {datetime.now():%Y-%m-%d %H:%M} | {platform.machine()} | `{command}` | {commit} | "
             f"{median['base'] * 1e3:.3f} | {median['new'] * 1e3:.3f} | {rate['base']:.3g} | "
             f"{rate['new']:.3g} | {unit} | {speedup:.3f} |\n")
    args.out.write_text(text)


if __name__ == "__main__":
    main()

"""A checkpoint.npz for an SPH run made before checkpoints existed, from the VTU of its last
step, so that ``taichi-flow run --resume RUN_DIR --set time.t_end=...`` can extend it.

The VTU holds x^{n+1}, the predicted u^{n+1}, ρ, p, kind, id and neighbour count of every
particle; mass, phase and the wall data come from the case's initial particles by id (they never
change). The leapfrog's half-step velocity, not written, is u^{n+1/2} = u^{n+1} − ½Δt a^n; it is
rebuilt with a^{n+1}, computed from (x^{n+1}, u^{n+1}) by the solver's own passes: a one-off
difference of ½Δt (a^{n+1} − a^n) ≈ ½Δt² da/dt per particle, the order of the scheme's local
error. So the continued run is not bit-identical to one made in one go (a resume from a real
checkpoint is). With RKL2 viscous stages the predictor is off and u^{n+1/2} = u^{n+1} exactly.
The series, frame and VTK lists and the run clock come from series.csv, frames/, vtk/ and
summary.json. Refused: inlet/outlet buffers (their pool state is not in the VTU), the continuity
equation (ρ̇^n), the transport-velocity formulation (ũ − u), live controls, a run still in its
settling phase, a run whose last VTU is not its last step.

    python benchmarks/checkpoint_from_vtu.py RUN_DIR
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path

import meshio
import numpy as np

from taichi_flow import backend, checkpoint
from taichi_flow.config.loading import load_case
from taichi_flow.geometry import FLUID
from taichi_flow.simulation import make_solver


def _value(text: str):
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    args = parser.parse_args()
    run_dir = args.run
    case = load_case(run_dir / "case.yaml")
    if case.method != "sph" or case.boundaries.left.type == "velocity" \
            or case.sph.density == "continuity" or case.sph.transport_velocity:
        raise SystemExit("only SPH runs without inlet/outlet buffers, with the summation "
                         "density and without the transport velocity can be rebuilt from a VTU")
    vtu = sorted((run_dir / "vtk").glob("fields_*.vtu"))[-1]
    step = int(vtu.stem.split("_")[-1])
    summary = json.loads((run_dir / "summary.json").read_text())
    with (run_dir / "series.csv").open(newline="") as handle:
        rows = [{k: _value(v) for k, v in row.items()} for row in csv.DictReader(handle)]
    if summary["steps"] != step or rows[-1]["step"] != step:
        raise SystemExit(f"{vtu.name} is not the run's last step ({summary['steps']}) or "
                         "series.csv does not end there")
    if any(k.startswith("control_") for k in rows[0]):
        raise SystemExit("the run had live controls (--replay): not rebuilt")
    if summary["particle_steps_per_s"] is None or summary["first_call_s"] is None:
        raise SystemExit("summary.json has no throughput (a one-call run): not rebuilt")

    info = backend.init(arch="cpu", precision=case.backend.precision, threads=1)
    solver = make_solver(case)
    st = solver.state
    initial = {name: st.numpy(name) for name in ("m", "phase", "kind", "wall_u", "wall_n")
               + (("wall_sigma",) if "wall_sigma" in st.scalar_fields else ())
               + (("wall_side",) if st.wall_side is not None else ())}
    mesh = meshio.read(vtu)
    pid = np.asarray(mesh.point_data["id"], dtype=np.int64)
    by_id = {name: values[pid] for name, values in initial.items()}
    if not np.array_equal(by_id["kind"], mesh.point_data["kind"]):
        raise SystemExit(f"{vtu}: particle kinds differ from the case's initial particles")
    x = mesh.points[:, :2]
    u = mesh.point_data["u"][:, :2]
    rho = mesh.point_data["rho"]
    st.load(x=x, u=u, v_half=u, a=np.zeros_like(u), rho=rho, theta=rho / by_id["m"],
            vol=by_id["m"] / rho, p=mesh.point_data["p"], pid=pid.astype(np.int32),
            neighbours=mesh.point_data["neighbours"].astype(np.int32), **by_id)
    solver.steps, solver.time = step, step * solver.dt
    if solver.time < case.sph.settling_time:
        raise SystemExit("the run is still in its settling phase (velocities damped)")
    for name in ("neighbour_build", "density", "walls", "forces"):  # a^n at (x^n, u^n)
        solver._passes[name](st.n, solver.dt, 0)
    a = st.numpy("a")
    fluid = by_id["kind"] == FLUID
    if case.sph.viscous_time_stepping != "rkl2":  # with RKL2, u is the half-step velocity
        st.load(v_half=np.where(fluid[:, None], u - 0.5 * solver.dt * a, u))
    solver._max_acc2[None] = float(rows[-1]["max_acceleration"]) ** 2
    solver.restore_host_state({"steps": step, "particles": st.n, "controls": {}})

    compute, first = summary["compute_time_s"], summary["first_call_s"]
    rate = summary["particle_steps_per_s"]
    timed_steps = round(rate * (compute - first) / st.n)
    frames = sorted(p.relative_to(run_dir).as_posix()
                    for p in (run_dir / "frames").glob("frame_*.png"))
    times = {r["step"]: r["time"] for r in rows}
    vtk = [[p.relative_to(run_dir).as_posix(), times[int(p.stem.split("_")[-1])]]
           for p in sorted((run_dir / "vtk").glob("fields_*.vtu"))]
    history = [{k: v for k, v in r.items() if k != "steady_change"} for r in rows]
    meta = {"step": step, "time": solver.time, "live": False, "pending": [],
            "history": history, "steady_change": math.inf,
            "clock": {"compute_time_s": compute, "timed_steps": timed_steps,
                      "timed_s": compute - first, "first_call_s": first,
                      "wall_before_s": summary["wall_time_s"],
                      "segments": [{"from_step": 0, "threads": summary["threads"],
                                    "arch": summary["arch"], "to_step": step,
                                    "wall_time_s": summary["wall_time_s"],
                                    "timed_steps": timed_steps, "timed_s": compute - first,
                                    "rebuilt_from": vtu.name}]},
            "profiles": [], "profile_times": [], "steady_previous": [], "slugs": None,
            "frames": {"files": frames, "limits": None} if frames else None,
            "vtk": vtk}
    meta = json.loads(json.dumps(meta, default=float))
    path = checkpoint.write(run_dir / checkpoint.FILENAME, checkpoint.capture(solver, meta))
    speed = np.hypot(*a[fluid].T)
    print(f"{path}: step {step}, t = {solver.time:.6g} s, {st.n} particles on {info.arch}; "
          f"|a^n| of the fluid: median {np.median(speed):.3g}, max {speed.max():.3g} m/s², "
          f"so ½Δt|a| ≤ {0.5 * solver.dt * speed.max():.3g} m/s against max |u| "
          f"{np.hypot(*u[fluid].T).max():.3g} m/s")


if __name__ == "__main__":
    main()

"""Checkpoint and ``--resume``: a run stopped at its checkpoint (or killed after it) and resumed
ends bit for bit where the same run made in one go ends (one thread, so that no atomic sums
reorder), for each solver; what a resume refuses."""

import json
from pathlib import Path

import numpy as np
import pytest

from taichi_flow.checkpoint import FILENAME, CheckpointError
from taichi_flow.cli import main
from taichi_flow.config.cgm_params import derive_colour_gradient
from taichi_flow.config.loading import load_case
from taichi_flow.config.sph_params import derive_sph
from taichi_flow.config.units import derive
from taichi_flow.simulation import run

CASES = Path(__file__).resolve().parents[1] / "cases"
SCENES = {  # what each exercises besides the solver's own state
    "sph-tension-wetting-solids": ("capillary-rise-sph.yaml", ["sph.resolution=24"]),
    "sph-inlet-outlet-buffers": ("inlet-outlet-check-sph.yaml", ["sph.resolution=16"]),
    "sph-transport-velocity": ("cavity-re1000-sph.yaml", [  # ũ − u carried to the next step
        "sph.resolution=16", "sph.transport_velocity=true",
        "steady={quantity: velocity, tolerance: 1.0e-30, interval: 1.0}"]),
    "lbm-colour-gradient-slugs": ("slug-periodic-re50-quick-lbm.yaml", ["lbm.resolution=16"]),
    "lbm-cavity-ghia-average": ("cavity-re100-lbm.yaml", [
        "lbm.resolution=16", "steady.tolerance=1e-30"]),
}
STEPS = 24  # in one go; the interrupted run stops at its checkpoint after STEPS / 2


def _case(name, sets, t_end_steps=None, dt=None, more=()):
    sets = [*sets, "backend.threads=1", "output.movie=false", *more]
    if dt is not None:  # t_end, outputs and checkpoints on whole steps
        sets += [f"time.t_end={t_end_steps * dt!r}", f"output.interval={STEPS // 4 * dt!r}",
                 f"output.checkpoint_interval={STEPS // 2 * dt!r}"]
        if "cavity" in name:  # averaging window: the last two outputs of the whole run
            sets += [f"steady.interval={STEPS // 8 * dt!r}",
                     f"analysis.average_last={1.5 * (STEPS // 4) * dt!r}"]
    return load_case(CASES / name, sets)


def _dt(name, sets) -> float:
    case = _case(name, sets)
    if case.method == "sph":
        return derive_sph(case).dt
    return (derive_colour_gradient(case) if case.second_fluid else derive(case)).units.dt


@pytest.fixture(scope="module", params=list(SCENES))
def runs(request, tmp_path_factory):
    name, sets = SCENES[request.param]
    dt = _dt(name, sets)
    base = tmp_path_factory.mktemp(request.param)
    whole = run(_case(name, sets, STEPS, dt), base / "whole", progress=False)
    run(_case(name, sets, STEPS // 2, dt), base / "split", progress=False)
    resumed = run(load_case(base / "split" / "case.yaml", [f"time.t_end={STEPS * dt!r}"]),
                  base / "split", resume=True, progress=False)
    return whole, resumed, base


def test_resumed_run_ends_bit_for_bit_where_the_uninterrupted_run_does(runs):
    whole, resumed, base = runs
    assert whole.summary["steps"] == resumed.summary["steps"] == STEPS
    a, b = whole.snapshot, resumed.snapshot
    if "positions" in a:
        assert np.array_equal(a["positions"], b["positions"])
    assert set(a["fields"]) == set(b["fields"])
    for key, values in a["fields"].items():
        assert np.array_equal(np.asarray(values), np.asarray(b["fields"][key])), key
    # the series, the metrics (history-based ones included) and the output lists go on
    assert (base / "whole/series.csv").read_text() == (base / "split/series.csv").read_text()
    timing = {"particle_steps_per_s"}
    ma, mb = whole.summary["metrics"], resumed.summary["metrics"]
    assert {k: v for k, v in ma.items() if k not in timing} == \
        {k: v for k, v in mb.items() if k not in timing}
    assert [s["to_step"] for s in resumed.summary["segments"]] == [STEPS // 2, STEPS]
    for folder, pattern in (("frames", "frame_*.png"), ("vtk", "fields_*")):
        names = sorted(p.name for p in (base / "whole" / folder).glob(pattern))
        assert names == sorted(p.name for p in (base / "split" / folder).glob(pattern))
    pvd = [(base / run_dir / "vtk/fields.pvd").read_text().count("<DataSet")
           for run_dir in ("whole", "split")]
    assert pvd[0] == pvd[1] == STEPS // (STEPS // 4) + 1


def test_resume_refuses_a_changed_case_a_past_t_end_and_a_missing_checkpoint(runs, capsys):
    _, _, base = runs
    split = base / "split"
    case_yaml = split / "case.yaml"
    before = case_yaml.read_text()
    stored = load_case(case_yaml)
    other = {"f32": "f64", "f64": "f32"}[stored.backend.precision]
    refused = {"fluid.density": load_case(case_yaml, [
                   f"fluid.density={1.25 * stored.fluid.density!r}"]),
               "time.t_end": load_case(case_yaml, ["time.t_end=1e-9"]),
               "backend.precision": load_case(case_yaml, [f"backend.precision={other}"]),
               "output.frame_quantity": load_case(case_yaml, ["output.frame_quantity=pressure"])}
    for name, case in refused.items():
        with pytest.raises(ValueError, match=name.replace(".", r"\.")):
            run(case, split, resume=True, progress=False)
    assert case_yaml.read_text() == before  # a refused resume leaves the run as it was
    empty = base / "empty"
    empty.mkdir(exist_ok=True)
    (empty / "case.yaml").write_text(before)
    with pytest.raises(CheckpointError, match="checkpoint_interval"):
        run(stored, empty, resume=True, progress=False)
    (empty / FILENAME).write_bytes(b"not a zip file")
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        run(stored, empty, resume=True, progress=False)
    # the command line: exit code 2 and one line naming the problem, no traceback
    (empty / FILENAME).unlink()
    assert main(["run", "--resume", str(empty), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: no checkpoint at") and "Traceback" not in err
    assert main(["run", "cases/x.yaml", "--resume", str(split)]) == 2
    assert "takes neither a case file nor --out" in capsys.readouterr().err


def test_checkpoint_holds_the_solver_fields_and_the_run_state(runs):
    _, resumed, base = runs
    with np.load(base / "split" / FILENAME) as data:
        meta = json.loads(str(data["meta"]))
        device = [k for k in data.files if k.startswith("device/")]
    assert meta["step"] == STEPS and len(meta["history"]) == STEPS // (STEPS // 4) + 1
    expected = {"sph": {"device/state.x", "device/state.v_half", "device/state.a"},
                "lbm": {"device/f.0"}}[resumed.summary["method"]]
    assert expected <= {k.rsplit(".", 1)[0] if k.startswith("device/f.") else k
                        for k in device} | set(device)
    assert all(not Path(p).is_absolute() for p in meta["frames"]["files"])


def test_checkpoint_without_a_newer_optional_field_restores(f64):
    """An SPH checkpoint written before grid.most_neighbours existed still resumes; a missing
    field the solver does not name optional is refused."""
    from dataclasses import replace

    from taichi_flow import checkpoint
    from taichi_flow.simulation import make_solver

    case = _case("inlet-outlet-check-sph.yaml", ["sph.resolution=16"])
    solver = make_solver(case)
    solver.step(2)
    saved = checkpoint.capture(solver, {})
    old = replace(saved, device={k: v for k, v in saved.device.items()
                                 if k != "grid.most_neighbours"})
    again = make_solver(case)
    checkpoint.restore(again, old)
    assert np.array_equal(again.state.x.to_numpy(), solver.state.x.to_numpy())
    assert again.steps == solver.steps
    del old.device["state.x"]
    with pytest.raises(CheckpointError, match="fields it lacks: state.x"):
        checkpoint.restore(make_solver(case), old)


class Killed(RuntimeError):
    pass


def test_run_killed_after_its_checkpoint_resumes_bit_for_bit(tmp_path, monkeypatch):
    """LBM two-phase inlet/outlet with a ramped inlet (open-side fluxes, ramp factors and the
    ramping flag cross the checkpoint): killed three quarters in, after an output written past
    the half-way checkpoint; the resume drops that output's row, frame and VTK file, rewrites
    them, and ends where the run in one go ends."""
    import taichi_flow.simulation as simulation

    name, sets = "inlet-outlet-check-lbm.yaml", ["lbm.resolution=10"]
    dt = _dt(name, sets)
    more = [f"boundaries.left.ramp_time={2 * STEPS * dt!r}"]
    whole = run(_case(name, sets, STEPS, dt, more), tmp_path / "whole", progress=False)
    build = simulation.make_solver

    def doomed(case, live=False):
        solver = build(case, live=live)
        step = solver.step

        def step_until_killed(n=1):
            if solver.steps >= 3 * STEPS // 4:
                raise Killed
            step(n)

        solver.step = step_until_killed
        return solver

    monkeypatch.setattr(simulation, "make_solver", doomed)
    with pytest.raises(Killed):
        run(_case(name, sets, STEPS, dt, more), tmp_path / "killed", progress=False)
    monkeypatch.setattr(simulation, "make_solver", build)
    killed = tmp_path / "killed"
    assert (killed / "vtk" / f"fields_{3 * STEPS // 4:07d}.vti").is_file()  # past the checkpoint
    resumed = run(load_case(killed / "case.yaml"), killed, resume=True, progress=False)
    for key, values in whole.snapshot["fields"].items():
        assert np.array_equal(values, resumed.snapshot["fields"][key]), key
    assert (tmp_path / "whole/series.csv").read_text() == (killed / "series.csv").read_text()
    assert whole.summary["metrics"] == resumed.summary["metrics"]
    assert sorted(p.name for p in (killed / "vtk").iterdir()) == \
        sorted(p.name for p in (tmp_path / "whole/vtk").iterdir())

"""End-to-end runs through the CLI: the run directory, its outputs and the instability stop."""

import csv
import json
import os
import signal
import xml.etree.ElementTree as ET

import pytest
import yaml
from conftest import cavity_dict

from taichi_flow import simulation
from taichi_flow.cli import main


def write_case(tmp_path, **sections):
    data = cavity_dict(analysis={"ghia": {"re": 100}}, **sections)
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_run_writes_every_output(tmp_path, capsys):
    case = write_case(tmp_path)
    out = tmp_path / "run"
    assert main(["run", str(case), "--out", str(out), "--arch", "cpu", "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["method"] == "lbm"
    assert summary["arch"] == "x64" and summary["precision"] == "f64"
    assert summary["steps"] == 160 and summary["node_updates"] == 160 * 16 * 16
    assert summary["mlups"] > 0
    roof = summary["roofline"]  # measured in the same run: MLUPS over the copy-bandwidth ceiling
    assert roof["values_per_node"] == 18
    assert roof["share"] == pytest.approx(summary["mlups"] / roof["roofline_mlups"])
    assert set(summary["metrics"]) >= {"ghia_l2_u", "ghia_l2_v"}
    assert 0 < summary["metrics"]["ghia_l2_u"] < 1
    rows = list(csv.DictReader((out / "series.csv").open()))
    assert len(rows) == 3 and float(rows[-1]["time"]) > 0.99
    assert abs(float(rows[-1]["mass"]) - float(rows[0]["mass"])) < 1e-10
    pvd = ET.parse(out / "vtk" / "fields.pvd").getroot()
    assert len(pvd.findall(".//DataSet")) == 3
    assert len(list((out / "vtk").glob("*.vti"))) == 3
    assert len(list((out / "frames").glob("*.png"))) == 3
    assert (out / summary["movie"]).stat().st_size > 0
    resolved = yaml.safe_load((out / "case.yaml").read_text())
    assert resolved["lbm"]["resolution"] == 16 and resolved["backend"]["precision"] == "f64"
    # a second run into the same directory is refused without --overwrite
    assert main(["run", str(case), "--out", str(out), "--quiet"]) == 4
    assert "not empty" in capsys.readouterr().err


def test_unstable_run_stops_with_diagnosis_and_keeps_outputs(tmp_path, capsys):
    case = write_case(tmp_path, fluid={"viscosity": 1e-5},
                      lbm={"collision": "bgk", "u_lattice": 0.9, "allow_high_mach": True,
                           "check_interval": 20},
                      output={"interval": 0.05, "movie": False, "streamlines": False})
    out = tmp_path / "run"
    assert main(["run", str(case), "--out", str(out), "--quiet"]) == 3
    err = capsys.readouterr().err
    assert "unstable" in err and "step" in err and "τ" in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "unstable" and "step" in summary["diagnosis"]
    assert (out / "series.csv").read_text().count("\n") >= 2
    assert (out / "vtk" / "fields.pvd").exists()


def test_killed_run_keeps_summary_and_metrics(tmp_path, monkeypatch, capsys):
    """`kill` (SIGTERM) or Ctrl-C mid-run: status interrupted, exit 130, the summary and the
    metrics of what ran are written, and the SIGTERM handler is given back."""
    make_solver = simulation.make_solver

    def solver_that_gets_killed(case, live=False):
        solver, calls = make_solver(case, live=live), []
        step = solver.step

        def step_then_kill(n):
            step(n)
            calls.append(n)
            if len(calls) == 2:
                os.kill(os.getpid(), signal.SIGTERM)

        solver.step = step_then_kill
        return solver

    monkeypatch.setattr(simulation, "make_solver", solver_that_gets_killed)
    case = write_case(tmp_path, output={"interval": 0.25, "movie": False, "streamlines": False})
    out = tmp_path / "run"
    before = signal.getsignal(signal.SIGTERM)
    assert main(["run", str(case), "--out", str(out), "--quiet"]) == 130
    assert signal.getsignal(signal.SIGTERM) is before
    assert "stopped at step" in capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "interrupted" and 0 < summary["steps"] < 160
    assert 0 < summary["metrics"]["ghia_l2_u"] < 1
    rows = list(csv.DictReader((out / "series.csv").open()))
    assert 2 <= len(rows) < 5 and float(rows[-1]["time"]) < 1.0


def test_sph_run_writes_every_output(tmp_path):
    from conftest import SPH_CAVITY

    data = dict(SPH_CAVITY, analysis={"ghia": {"re": 100}, "average_last": 0.03},
                sph={"resolution": 16})
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(data))
    out = tmp_path / "run"
    assert main(["run", str(path), "--out", str(out), "--arch", "cpu", "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["method"] == "sph" and summary["status"] == "completed"
    n = summary["sph"]["particles"]
    assert summary["particle_steps"] == summary["steps"] * n
    m = summary["metrics"]
    assert m["particle_steps_per_s"] > 0 and 40 < m["mean_neighbours"] < 60
    assert 0 < m["ghia_l2_u"] < 1.5 and 0 < m["ghia_l2_v"] < 1.5
    assert m["ghia_profiles_averaged"] == 2  # outputs at t = 0.025 and 0.05
    rows = list(csv.DictReader((out / "series.csv").open()))
    assert len(rows) == 3 and float(rows[0]["mass"]) == float(rows[-1]["mass"])
    assert len(list((out / "vtk").glob("*.vtu"))) == 3
    assert len(list((out / "frames").glob("*.png"))) == 3
    assert (out / summary["movie"]).stat().st_size > 0

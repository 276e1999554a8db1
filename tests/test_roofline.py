"""The memory roofline every lattice run reports next to its MLUPS (taichi_flow/lbm/roofline.py)."""

import itertools

import pytest
from conftest import bubble_case, cavity_dict

from taichi_flow.config import case_from_dict
from taichi_flow.lbm import roofline
from taichi_flow.lbm.solver import LBMSolver
from taichi_flow.lbm.two_phase import ColourGradientSolver
from taichi_flow.simulation import segment_roofline


def _population_fields(solver):
    f = solver.f
    return [g for pair in f for g in pair] if isinstance(f[0], list) else list(f)


def test_copy_bandwidth_counts_every_copy_read_and_written(f64, monkeypatch):
    ticks = itertools.count()  # each timed sample then lasts exactly 1 s and one launch
    monkeypatch.setattr(roofline.time, "perf_counter", lambda: float(next(ticks)))
    bandwidth = roofline.copy_bandwidth((9, 10, 16), repeats=3, min_seconds=0.5)
    assert bandwidth == pytest.approx(2 * 9 * 10 * 16 * 8 * roofline.COPIES_PER_LAUNCH / 1e9)


@pytest.mark.parametrize("make, least, moved", [
    (lambda: LBMSolver(case_from_dict(cavity_dict())), 18, 18),
    # collide: pull 18, read ρ_r ρ_b u_x u_y ψ (+ q_x q_y), write 18; moments: pull 18, write them
    (lambda: ColourGradientSolver(bubble_case()), 38, None),
])
def test_roofline_is_the_copy_bandwidth_over_the_traffic_of_a_node(f64, make, least, moved):
    solver = make()
    solver.step(4)
    if moved is None:
        moved = 64 + (4 if "qx" in solver.fields else 0)
    report = roofline.measure(solver, mlups=2.0)
    # the working set it names is the memory the solver's populations really hold
    held = sum(g.to_numpy().nbytes for g in _population_fields(solver))
    assert report["population_bytes"] == held
    assert (report["values_per_node"], report["values_moved_per_node"]) == (least, moved)
    assert 0 < report["copy_bandwidth_gb_s"] < 1e4  # tiny lattice on shared cores: can be slow
    assert report["roofline_mlups"] == pytest.approx(
        report["copy_bandwidth_gb_s"] * 1e9 / (least * 8) / 1e6)
    assert report["share"] == pytest.approx(2.0 / report["roofline_mlups"])
    assert report["share_of_moved"] == pytest.approx(report["share"] * moved / least)
    llc = report["last_level_cache_bytes"]
    assert report["populations_fit_in_cache"] == (held <= llc if llc else None)
    # a segment that timed nothing, or was interrupted, measures nothing
    timed = {"timed_steps": 10, "timed_s": 1.0}
    assert segment_roofline(solver, {"timed_steps": 0, "timed_s": 0.0}, "completed") is None
    assert segment_roofline(solver, timed, "interrupted") is None
    assert segment_roofline(solver, timed, "completed")["mlups"] == pytest.approx(
        10 * solver.work_per_step / 1e6)

"""The memory roofline every lattice run reports next to its MLUPS (taichi_flow/lbm/roofline.py)."""

import pytest
from conftest import cavity_dict
from test_colour_gradient import bubble_case

from taichi_flow.config import case_from_dict
from taichi_flow.lbm import roofline
from taichi_flow.lbm.solver import LBMSolver
from taichi_flow.lbm.two_phase import ColourGradientSolver


def _population_fields(solver):
    f = solver.f
    return [g for pair in f for g in pair] if isinstance(f[0], list) else list(f)


@pytest.mark.parametrize("make, values", [
    (lambda: LBMSolver(case_from_dict(cavity_dict())), 18),
    (lambda: ColourGradientSolver(bubble_case()), 38),
])
def test_roofline_is_the_copy_bandwidth_over_the_least_traffic_of_a_node(f64, make, values):
    solver = make()
    solver.step(4)
    report = roofline.measure(solver, mlups=2.0)
    # the working set it names is the memory the solver's populations really hold
    held = sum(g.to_numpy().nbytes for g in _population_fields(solver))
    assert report["population_bytes"] == held
    assert report["values_per_node"] == values
    assert 0.1 < report["copy_bandwidth_gb_s"] < 1e4
    assert report["roofline_mlups"] == pytest.approx(
        report["copy_bandwidth_gb_s"] * 1e9 / (values * 8) / 1e6)
    assert report["share"] == pytest.approx(2.0 / report["roofline_mlups"])
    llc = report["last_level_cache_bytes"]
    assert report["populations_fit_in_cache"] == (held <= llc if llc else None)

"""Velocity inlets: the soft-start ramp (boundaries.<side>.ramp_time) for SPH, single-phase
LBM and two-phase LBM, and the sheared SPH inlet lattice (geometry/box.py)."""

import math

import numpy as np
import pytest

from taichi_flow import backend
from taichi_flow.config import case_from_dict
from taichi_flow.config.loading import CaseError
from taichi_flow.geometry import FLUID, INLET, box_particles
from taichi_flow.geometry.box import INLET_ROW_SHEAR
from taichi_flow.geometry.disturbance import ramp_factor


def _case(method="sph", ramp=0.1, two_phase=False, **extra):
    left = {"type": "velocity", "velocity": [1.0, 0.0], "ramp_time": ramp}
    data = {"name": "ramp", "method": method, "domain": {"size": [1.0, 0.2]},
            "fluid": {"density": 1.0, "viscosity": 0.01},
            "boundaries": {"left": left, "right": {"type": "pressure", "pressure": 0.0},
                           "bottom": {"type": "wall", "slip": True},
                           "top": {"type": "wall", "slip": True}},
            "time": {"t_end": 0.5}, "reference": {"velocity": 1.0, "length": 0.2},
            "output": {"interval": 0.1}}
    if method == "sph":
        data["sph"] = {"resolution": 10}
    else:  # LBM: no-slip walls (free slip is an SPH and two-phase LBM option)
        data["boundaries"]["bottom"] = data["boundaries"]["top"] = {"type": "wall"}
    if two_phase:
        data["second_fluid"] = {"density": 0.5, "viscosity": 0.02,
                                "regions": [{"shape": "layer", "level": 0.1, "above": True}]}
        data["surface_tension"] = 0.001
        left.update(second_fluid_velocity=[0.5, 0.0], second_fluid_span=[0.1, 0.2])
    data.update(extra)
    return case_from_dict(data)


def _sheared(case):
    """The case with sph.inlet_row_shear on (inlet rows cross x = 0 one at a time)."""
    return case.model_copy(update={"sph": case.sph.model_copy(update={"inlet_row_shear": True})})


def test_ramp_factor_is_a_half_cosine_from_zero_to_one():
    assert ramp_factor(0.0, 2.0) == 0.0
    assert ramp_factor(1.0, 2.0) == pytest.approx(0.5)
    assert ramp_factor(0.5, 2.0) == pytest.approx(0.5 * (1 - math.cos(math.pi / 4)))
    assert ramp_factor(2.0, 2.0) == ramp_factor(5.0, 2.0) == 1.0
    assert ramp_factor(0.0, 0.0) == 1.0  # no ramp


def test_ramp_time_only_on_velocity_sides():
    with pytest.raises((CaseError, ValueError), match="boundaries.right.ramp_time"):
        _case(boundaries={"left": {"type": "velocity", "velocity": [1.0, 0.0]},
                          "right": {"type": "pressure", "pressure": 0.0, "ramp_time": 1.0},
                          "bottom": {"type": "wall"}, "top": {"type": "wall"}})
    with pytest.raises((CaseError, ValueError), match="ramp_time"):
        _case(ramp=-1.0)


def test_sph_ramped_inlet_moves_its_particles_at_the_ramp_and_lets_in_its_integral():
    from taichi_flow.sph.solver import SPHSolver

    backend.init(arch="cpu", precision="f64")
    solver = SPHSolver(_sheared(_case(initial_velocity=[0.0, 0.0])))  # enter one at a time
    T, dt, H = 0.1, solver.dt, 0.2
    inlet = solver.state.numpy("kind") == INLET
    assert np.abs(solver.state.numpy("wall_u")[inlet]).max() == 0.0  # at rest at t = 0
    steps = round(0.5 * T / dt)
    solver.step(steps)
    kind, wall_u = solver.state.numpy("kind"), solver.state.numpy("wall_u")
    np.testing.assert_allclose(wall_u[kind == INLET, 0], ramp_factor(steps * dt, T), rtol=1e-12)
    solver.step(round(0.3 / dt) - steps)
    t = solver.time
    kind, wall_u = solver.state.numpy("kind"), solver.state.numpy("wall_u")
    np.testing.assert_allclose(wall_u[kind == INLET, 0], 1.0, rtol=1e-12)
    # mass in = ρ H U ∫ ramp dt = ρ H U (t − T/2); a particle carries ρ Δp² (here 4e-4 kg/m)
    expected = H * (t - 0.5 * T)
    particle = solver.setup.dp ** 2
    assert solver.diagnostics()["mass_in"] == pytest.approx(expected, abs=4 * particle)
    assert abs(solver.diagnostics()["mass_in"] - H * t) > 10 * particle  # not the unramped


def test_lbm_ramped_inlet_nodes_follow_the_ramp():
    from taichi_flow.lbm.solver import LBMSolver

    backend.init(arch="cpu", precision="f64")
    case = _case("lbm", ramp=0.2, lbm={"resolution": 20, "tau": 0.8})
    solver = LBMSolver(case)
    U = solver.units.velocity_to_lattice(1.0)
    n = 2 * max(1, round(0.05 / solver.dt))  # even: whole launches
    solver.step(n)
    ux = solver.lattice_fields()["ux"][0, 2:-2]  # inlet column, off the corner nodes
    lo, hi = ramp_factor((n - 2) * solver.dt, 0.2), ramp_factor(n * solver.dt, 0.2)
    assert 0.0 < lo <= ux.min() / U and ux.max() / U <= hi < 1.0
    solver.step(round(0.25 / solver.dt))
    np.testing.assert_allclose(solver.lattice_fields()["ux"][0, 2:-2], U, rtol=1e-9)


def test_two_phase_lbm_ramped_inlet_scales_both_phases():
    from taichi_flow.lbm.two_phase import ColourGradientSolver

    backend.init(arch="cpu", precision="f64")
    case = _case("lbm", ramp=0.2, two_phase=True, lbm={"resolution": 20, "tau": 0.8})
    solver = ColourGradientSolver(case)
    steps = max(1, round(0.1 / solver.dt))
    solver.step(steps)
    ramped = solver.lattice_fields()["ux"][0].copy()
    solver.step(round(0.2 / solver.dt))
    full = solver.lattice_fields()["ux"][0]
    np.testing.assert_allclose(ramped, ramp_factor(steps * solver.dt, 0.2) * full, rtol=1e-9)


def test_sph_inlet_rows_are_sheared_so_they_cross_one_at_a_time():
    case = _sheared(_case())
    dp, layers, ny = 0.02, 4, 10
    layout = box_particles(case, dp, 50, ny, layers)
    inlet = layout.kind == INLET
    x, y = layout.positions[:, 0], layout.positions[:, 1]
    assert inlet.sum() == layers * ny
    assert x[inlet].min() >= -layers * dp and x[inlet].max() < 0.0
    # one crossing phase per row: the fractional positions of the rows are all different
    phase = np.round((x[inlet] / dp) % 1.0, 9)
    rows = np.round(y[inlet] / dp - 0.5).astype(int)
    assert len(np.unique(phase)) == ny
    np.testing.assert_allclose(phase, (rows * INLET_ROW_SHEAR) % 1.0, atol=1e-9)
    # fluid and buffers form one sheared lattice: no two particles closer than Δp
    interior = (layout.kind == FLUID) | inlet
    pts = layout.positions[interior]
    dist = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    np.fill_diagonal(dist, np.inf)
    assert dist.min() == pytest.approx(dp, rel=1e-9)


def test_sph_inlet_lattice_is_square_by_default():
    """Without sph.inlet_row_shear every column of the inlet channel crosses x = 0 at once."""
    case = _case()
    dp, layers, ny = 0.02, 4, 10
    square = box_particles(case, dp, 50, ny, layers)
    np.testing.assert_allclose((square.positions[:, 0] / dp) % 1.0, 0.5, atol=1e-9)
    sheared = box_particles(_sheared(case), dp, 50, ny, layers)
    assert len(square.positions) == len(sheared.positions)

"""SPH inlet/outlet buffers (sph/buffers.py, thesis §4.2): the particle pool and the buffer
states on a plug flow through a free-slip channel, where the exact answer is known: uniform
u = U, p = p0 everywhere, and as many particles leave as come in."""

import numpy as np
import pytest

from taichi_flow import backend
from taichi_flow.config.loading import CaseError, load_case
from taichi_flow.geometry import FLUID, INLET, OUTLET

PLUG = """
name: plug
method: sph
domain: {size: [1.0, 0.2]}
fluid: {density: 1.0, viscosity: 0.01}
initial_velocity: [1.0, 0.0]
boundaries:
  left: {type: velocity, velocity: [1.0, 0.0]}
  right: {type: pressure, pressure: 0.0}
  bottom: {type: wall, slip: true}
  top: {type: wall, slip: true}
time: {t_end: 0.5}
reference: {velocity: 1.0, length: 0.2}
sph: {resolution: 10}
output: {interval: 0.1}
"""

TWO_PHASE = """
second_fluid:
  density: 0.5
  viscosity: 0.02
  regions: [{shape: layer, level: 0.1, above: true}]
"""


def _solver(tmp_path, text, sets=()):
    from taichi_flow.sph.solver import SPHSolver

    path = tmp_path / "case.yaml"
    path.write_text(text)
    backend.init(arch="cpu", precision="f64")
    return SPHSolver(load_case(path, list(sets)))


def _kinds(solver):
    kind = solver.state.numpy("kind")
    return {k: int((kind == k).sum()) for k in (FLUID, INLET, OUTLET)}


def test_plug_flow_through_buffers_conserves_particles_mass_and_spacing(tmp_path):
    solver = _solver(tmp_path, PLUG)
    ny, layers, dp = solver.setup.ny, solver.setup.wall_layers, solver.setup.dp
    before = _kinds(solver)
    d0 = solver.diagnostics()
    steps = 300  # the flow moves 0.3 m = 15 columns: ~150 particles in, ~150 out
    solver.step(steps)
    after = _kinds(solver)
    d = solver.diagnostics()
    assert d["mass_in"] == pytest.approx(steps * solver.dt * 1.0 * 0.2, rel=0.05)
    # the inlet buffer stays full, the fluid count stationary to one column
    assert after[INLET] == before[INLET] == layers * ny
    assert abs(after[FLUID] - before[FLUID]) <= ny
    assert abs(after[OUTLET] - before[OUTLET]) <= ny
    # bookkeeping: the fluid mass changed by exactly what crossed inlet and outlet
    assert d["mass"] - d0["mass"] == pytest.approx(d["mass_in"] - d["mass_out"], abs=1e-9)
    assert d["mass_out"] == pytest.approx(d["mass_in"], rel=0.1)
    # no particle created inside another, none duplicated
    x = solver.state.numpy("x")
    dist = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    np.fill_diagonal(dist, np.inf)
    pair_min = dist.min()
    assert pair_min > 0.5 * dp
    pid = solver.state.numpy("pid")
    assert len(np.unique(pid)) == len(pid)
    # plug flow is the exact answer: uniform u = U, p = p0 at inlet and outlet
    assert d["inlet_u_ratio_fluid"] == pytest.approx(1.0, abs=0.02)
    assert d["outlet_p_ratio"] == pytest.approx(1.0, abs=0.01)
    u = solver.state.numpy("u")[solver.state.numpy("kind") == FLUID]
    assert np.abs(u[:, 0] - 1.0).max() < 0.05 and np.abs(u[:, 1]).max() < 0.05


def test_two_phase_inlet_injects_each_phase_by_its_span_and_velocity(tmp_path):
    text = PLUG + TWO_PHASE
    text = text.replace("left: {type: velocity, velocity: [1.0, 0.0]}",
                        "left: {type: velocity, velocity: [1.0, 0.0], second_fluid_velocity: "
                        "[1.2, 0.0], second_fluid_span: [0.1, 0.2]}")
    solver = _solver(tmp_path, text)
    solver.step(200)
    st = solver.state
    kind, phase, x, wall_u, m = (st.numpy(k) for k in ("kind", "phase", "x", "wall_u", "m"))
    inlet = kind == INLET
    upper = x[:, 1] >= 0.1
    assert (phase[inlet & upper] == 1).all() and (phase[inlet & ~upper] == 0).all()
    assert np.allclose(wall_u[inlet & upper, 0], 1.2) and np.allclose(wall_u[inlet & ~upper, 0],
                                                                      1.0)
    masses = solver.setup.mass_phase
    assert np.allclose(m[phase == 1], masses[1]) and np.allclose(m[phase == 0], masses[0])
    # fluid that came in through the inlet kept its phase: the layer stays above 0.1 m
    fresh = (kind == FLUID) & (x[:, 0] < 0.1)
    assert (phase[fresh & (x[:, 1] > 0.13)] == 1).all()
    assert (phase[fresh & (x[:, 1] < 0.07)] == 0).all()


@pytest.mark.parametrize("change, message", [
    ("right: {type: velocity, velocity: [1.0, 0.0]}", "left: {type: velocity}"),
    ("left: {type: velocity, velocity: [-1.0, 0.0]}", "boundaries.left.velocity"),
    ("bottom: {type: periodic}", "boundaries.bottom"),
])
def test_buffer_sides_are_checked_before_any_kernel(tmp_path, change, message):
    key = change.split(":")[0]
    lines = ["  " + change if line.strip().startswith(f"{key}:") else line
             for line in PLUG.splitlines()]
    if key == "bottom":
        lines = [line.replace("top: {type: wall, slip: true}", "top: {type: periodic}")
                 for line in lines]
    path = tmp_path / "bad.yaml"
    path.write_text("\n".join(lines))
    with pytest.raises(CaseError, match=message.replace("{", r"\{").replace("}", r"\}")):
        load_case(path)

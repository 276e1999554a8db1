"""Transport-velocity formulation (Adami, Hu & Adams 2013): operator checks on small scenes.

The periodic 30² box of the (5, 2) bubble without its surface tension: two fluids (density
ratio 5), no walls, so the pair sums can be checked against numpy over all particle pairs.
"""

from pathlib import Path

import numpy as np
import pytest
from conftest import sph_solver

from taichi_flow.config.loading import CaseError, load_case
from taichi_flow.simulation import run
from taichi_flow.sph.kernels import kernel_gradient_factor

CASES = Path(__file__).resolve().parents[1] / "cases"
BUBBLE = "static-bubble-5-2-sph.yaml"
BOX = ["sph.resolution=30", "surface_tension=0.0", "sph.transport_velocity=true"]
QUICK = ["output.frames=false", "output.vtk=false", "output.movie=false"]


def _pairs(x, solver):
    """x_ab (periodic minimum image, unit box) and ∇_a W_ab over all pairs."""
    xab = x[:, None, :] - x[None, :, :]
    xab -= np.round(xab)
    r = np.hypot(xab[..., 0], xab[..., 1])
    factor = np.where(r < solver.setup.support,
                      kernel_gradient_factor(solver.case.sph.kernel, r, solver.setup.h), 0.0)
    return factor[..., None] * xab


def _displaced(solver, fraction=0.2):
    """The initial lattice with one particle moved by fraction Δp along x."""
    solver.reset()
    x = solver.state.numpy("x")
    x[len(x) // 2 + 7, 0] += fraction * solver.setup.dp
    solver.state.load(x=x)
    return x


def test_transport_velocity_conserves_momentum_with_two_fluids():
    # with the kernel-gradient correction: its ½(L_a + L_b) enters the A term too
    solver = sph_solver(BUBBLE, BOX + ["sph.kernel_correction=true"])
    st = solver.state
    rng = np.random.default_rng(5)
    u0 = 1e-3 * rng.standard_normal((st.n, 2))
    m = st.numpy("m")
    u0 -= (m[:, None] * u0).sum(axis=0) / m.sum()
    st.load(u=u0, v_half=u0)
    solver.step(40)
    m, u = st.numpy("m"), st.numpy("u")  # reordered by the steps
    assert np.abs(st.numpy("transport")).max() > 0  # the particles left their material paths
    momentum = (m[:, None] * u).sum(axis=0)
    scale = (m[:, None] * np.abs(u)).sum()
    assert scale > 0 and np.abs(momentum).max() / scale < 1e-12


@pytest.mark.parametrize("stepping", ["explicit", "rkl2"])
def test_transport_offset_is_half_a_step_of_the_background_acceleration(stepping):
    solver = sph_solver(BUBBLE, BOX + [f"sph.viscous_time_stepping={stepping}"])
    st, dt, p0 = solver.state, solver.dt, solver.setup.p0
    solver.step(1)
    assert np.abs(st.numpy("transport")).max() < 1e-12 * solver.setup.dp / dt  # lattice: none
    x0 = _displaced(solver)
    solver.step(1)
    pid, m, vol = st.numpy("pid"), st.numpy("m"), st.numpy("vol")  # vol: V(x⁰)
    grad = _pairs(x0[pid], solver)
    # ũ − u = ½Δt a_b, a_b = −(p0/m_a) Σ_b (V_a² + V_b²) ∇_a W_ab
    v2 = vol**2
    a_b = -p0 / m[:, None] * ((v2[:, None] + v2[None, :])[..., None] * grad).sum(axis=1)
    offset = st.numpy("transport")
    assert np.abs(a_b).max() > 0
    np.testing.assert_allclose(offset, 0.5 * dt * a_b, rtol=0, atol=1e-10 * np.abs(offset).max())
    moved = np.flatnonzero(pid == len(x0) // 2 + 7)[0]
    assert offset[moved, 0] < 0  # back towards its lattice site
    if stepping == "rkl2":
        return
    # p0 left the momentum equation: the velocities are those of the standard form at p0 = 0
    u_transport = st.numpy("u")[np.argsort(pid)]
    plain = sph_solver(BUBBLE, ["sph.resolution=30", "surface_tension=0.0",
                                "sph.background_pressure=0.0",
                                f"sph.viscous_time_stepping={stepping}"])
    plain.state.load(x=x0)
    plain.step(1)
    u_plain = plain.state.numpy("u")[np.argsort(plain.state.numpy("pid"))]
    assert np.abs(u_plain).max() > 0
    np.testing.assert_allclose(u_transport, u_plain, rtol=0, atol=1e-12 * np.abs(u_plain).max())


def test_stress_term_is_the_divergence_of_rho_u_times_the_offset():
    # a uniform velocity U on top translates the periodic box: pressure, viscous term and a_b
    # stay, so at the second step a(U) − a(0) is the A term alone,
    # (1/m_a) Σ_b (ρ_a V_a² (o_a·∇W) + ρ_b V_b² (o_b·∇W)) U, with o = ũ − u of the first step
    solver = sph_solver(BUBBLE, BOX)
    st = solver.state
    velocity = np.array([0.1 * solver.setup.c, 0.03 * solver.setup.c])
    results = []
    for u in (np.zeros(2), velocity):
        x0 = _displaced(solver)
        st.load(u=np.tile(u, (len(x0), 1)), v_half=np.tile(u, (len(x0), 1)))
        solver.step(1)
        offset, x1 = st.numpy("transport"), st.numpy("x")
        solver.step(1)
        results.append((offset, x1, st.numpy("a"), st.numpy("vol"), st.numpy("rho"),
                        st.numpy("m")))
    (o0, x1, a0, vol, rho, m), (o_u, _, a_u, _, _, _) = results
    np.testing.assert_allclose(o_u, o0, rtol=0, atol=1e-9 * np.abs(o0).max())
    grad = _pairs(x1, solver)
    weight = rho * vol**2
    along = np.einsum("ac,abc->ab", weight[:, None] * o0, grad) + \
        np.einsum("bc,abc->ab", weight[:, None] * o0, grad)
    expected = (along.sum(axis=1) / m)[:, None] * velocity[None, :]
    assert np.abs(expected).max() > 1e-6 * np.abs(a0).max()  # not lost in the round-off
    np.testing.assert_allclose(a_u - a0, expected, rtol=0, atol=1e-6 * np.abs(expected).max())


def test_poiseuille_profile_with_the_transport_velocity(tmp_path):
    # walls (in a_b, with A = 0) and a body force: as accurate as the standard form (0.0076)
    case = load_case(CASES / "poiseuille-sph.yaml", QUICK + [
        "sph.transport_velocity=true", "sph.resolution=20", "domain.size=[0.012, 0.01]"])
    summary = run(case, tmp_path, progress=False).summary
    assert summary["metrics"]["profile_l2"] < 0.008, summary["metrics"]


@pytest.mark.parametrize("sets, message", [
    (["sph.shifting=true"], "sph.transport_velocity: true and sph.shifting: true"),
    ([], "sph.transport_velocity: needs surface_tension: 0"),
    (["surface_tension=0.0", "sph.background_pressure=0.0"],
     "sph.transport_velocity: needs sph.background_pressure > 0"),
])
def test_transport_velocity_refuses_what_it_cannot_do(sets, message):
    with pytest.raises(CaseError, match=message):
        load_case(CASES / "layered-poiseuille-sph.yaml", ["sph.transport_velocity=true", *sets])


def test_transport_velocity_refuses_continuity_free_surfaces_and_buffers():
    with pytest.raises(CaseError, match="needs sph.density: summation"):
        load_case(CASES / "poiseuille-sph.yaml",
                  ["sph.transport_velocity=true", "sph.density=continuity"])
    with pytest.raises(CaseError, match="boundaries.top is 'open'"):
        load_case(CASES / "dam-break-sph.yaml",
                  ["sph.transport_velocity=true", "sph.background_pressure=0.1",
                   "sph.density=summation", "sph.density_diffusion=0.0"])
    with pytest.raises(CaseError, match="boundaries.left is 'velocity'"):
        load_case(CASES / "inlet-outlet-check-sph.yaml",
                  ["sph.transport_velocity=true", "surface_tension=0.0", "sph.shifting=false"])

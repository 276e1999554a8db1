"""SPH kernel checks: smoothing kernels, neighbour search, pair terms, EOS and time step."""

import math

import numpy as np
import pytest
import taichi as ti
from conftest import CASES, sph_case

from taichi_flow import backend
from taichi_flow.config import load_case
from taichi_flow.config.sph_params import derive_sph, sound_speed_terms
from taichi_flow.geometry import FLUID
from taichi_flow.sph.kernels import (
    KERNELS,
    kernel_gradient_factor,
    kernel_value,
    lattice_number_density,
)


def lattice_offsets(h_over_dp, support):
    reach = int(math.ceil(support * h_over_dp)) + 1
    i, j = np.meshgrid(np.arange(-reach, reach + 1), np.arange(-reach, reach + 1))
    return np.column_stack([i.ravel(), j.ravel()]).astype(float)


@pytest.mark.parametrize("name", KERNELS)
def test_kernel_normalisation(name):
    # the lattice sum converges to the integral (= 1) as h/Δp grows ...
    assert abs(lattice_number_density(name, 4.0) - 1.0) < 1e-4
    # ... and at the thesis's h/Δp it is within the discrete error O((Δp/h)^N) of 1
    for hd in (1.5, 2.0):
        assert abs(lattice_number_density(name, hd) - 1.0) < 6e-3
    assert kernel_value(name, KERNELS[name].support * 1.0001, 1.0) == 0.0


def test_wendland_lattice_values_match_spec():
    """spec seed-sph §1.2: Θ_lattice Δp² = 1.0051 (h/Δp = 1.5) and 1.0012 (2)."""
    assert lattice_number_density("wendland_c2", 1.5) == pytest.approx(1.0051, abs=1e-4)
    assert lattice_number_density("wendland_c2", 2.0) == pytest.approx(1.0012, abs=1e-4)


@pytest.mark.parametrize("name", KERNELS)
def test_kernel_gradient(name):
    r = np.linspace(1e-3, KERNELS[name].support * 1.2, 400)
    fd = (kernel_value(name, r + 1e-6, 1.3) - kernel_value(name, r - 1e-6, 1.3)) / 2e-6
    assert np.allclose(kernel_gradient_factor(name, r, 1.3) * r, fd, atol=1e-7)
    for hd in (1.5, 2.0):
        off = lattice_offsets(hd, KERNELS[name].support)  # x_b - x_a on a full lattice
        f = kernel_gradient_factor(name, np.hypot(*off.T), hd)
        grad = -off * f[:, None]  # ∇_a W_ab = F x_ab with x_ab = -(x_b - x_a)
        assert np.abs(grad.sum(axis=0)).max() < 1e-14  # zero sum
        moment = np.einsum("ki,kj->ij", off, grad)  # Σ (x_b - x_a) ⊗ ∇W ≈ I
        assert np.allclose(moment, np.eye(2), atol=2e-2)


@pytest.mark.parametrize("name", KERNELS)
def test_taichi_kernels_match_numpy_and_are_antisymmetric(f64, name):
    from taichi_flow.sph.kernels import make_kernel

    h = 0.7
    W, F = make_kernel(name, h)
    rng = np.random.default_rng(1)
    xa = rng.random((300, 2)) * 2.0
    xb = xa + rng.normal(0, 0.8, (300, 2))
    a, b = ti.Vector.field(2, ti.f64, 300), ti.Vector.field(2, ti.f64, 300)
    a.from_numpy(xa)
    b.from_numpy(xb)
    w = ti.field(ti.f64, 300)
    gab, gba = ti.Vector.field(2, ti.f64, 300), ti.Vector.field(2, ti.f64, 300)

    @ti.kernel
    def probe():
        for k in range(300):
            d = a[k] - b[k]
            r = d.norm()
            w[k] = W(r)
            gab[k] = F(r) * d
            gba[k] = F(r) * -d

    probe()
    r = np.hypot(*(xa - xb).T)
    assert np.allclose(w.to_numpy(), kernel_value(name, r, h), rtol=1e-12, atol=1e-15)
    assert np.allclose(gab.to_numpy(), kernel_gradient_factor(name, r, h)[:, None] * (xa - xb),
                       rtol=1e-12, atol=1e-15)
    assert np.array_equal(gab.to_numpy(), -gba.to_numpy())


def _neighbour_probe(solver_like_grid, x, n):
    """Per particle: count, Σ j and Σ j² of the neighbours the grid finds."""
    count = ti.field(ti.i32, n)
    s1 = ti.field(ti.i64, n)
    s2 = ti.field(ti.i64, n)

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        acc += ti.Vector([1, j, j * j], dt=ti.i64)

    @ti.kernel
    def probe(n: ti.i32):
        solver_like_grid.build_cells(n)
        for i in range(n):
            acc = ti.Vector([0, 0, 0], dt=ti.i64)
            solver_like_grid.for_each_neighbour(i, pair, acc)
            count[i], s1[i], s2[i] = ti.cast(acc[0], ti.i32), acc[1], acc[2]

    probe(n)
    return count.to_numpy(), s1.to_numpy(), s2.to_numpy()


def _brute_force(pos, support, lengths, periodic):
    d = pos[:, None, :] - pos[None, :, :]
    for axis in range(2):
        if periodic[axis]:
            d[..., axis] -= lengths[axis] * np.round(d[..., axis] / lengths[axis])
    near = (d**2).sum(-1) < support**2
    j = np.arange(len(pos))
    return near.sum(1), (near * j).sum(1), (near * j**2).sum(1)


@pytest.mark.parametrize("cells", [1, 2, 3])
@pytest.mark.parametrize("periodic", [(False, False), (True, False), (True, True)])
def test_neighbour_search_matches_brute_force(f64, periodic, cells):
    from taichi_flow.sph.neighbours import CellGrid
    from taichi_flow.sph.state import ParticleState

    rng = np.random.default_rng(7)
    n, lengths, support = 1500, (1.0, 0.7), 0.08
    pos = rng.random((n, 2)) * lengths
    pos[:20] = rng.random((20, 2)) * 0.05  # a clump sharing cells
    if not periodic[1]:
        pos[20:30, 1] = lengths[1] + 0.1 * rng.random(10)  # outside the grid: clamped cells
    state = ParticleState(n, ti.f64)
    state.load(x=pos, pid=np.arange(n, dtype=np.int32))
    grid = CellGrid(state.x, n, (0.0, 0.0), lengths, support, periodic, cells, max_neighbours=n)
    expected = _brute_force(pos, support, lengths, periodic)
    for got, want in zip(_neighbour_probe(grid, state.x, n), expected, strict=True):
        assert np.array_equal(got, want)
    # after reordering into cell order the same sets are found (ids mapped through pid)
    grid.sort(n)
    state.reorder(grid.order)
    pid = state.numpy("pid")
    assert sorted(pid) == list(range(n))
    count, _, _ = _neighbour_probe(grid, state.x, n)
    assert np.array_equal(count, expected[0][pid])
    assert np.allclose(state.numpy("x"), pos[pid])


def test_neighbour_list_reports_more_neighbours_than_slots(f64):
    """A particle with more neighbours than its list holds keeps the first slots and raises
    most_neighbours to its true count, which the solver's stability check names."""
    from taichi_flow.sph.neighbours import CellGrid
    from taichi_flow.sph.state import ParticleState

    rng = np.random.default_rng(11)
    n, lengths, support = 400, (1.0, 1.0), 0.15
    pos = rng.random((n, 2))
    state = ParticleState(n, ti.f64)
    state.load(x=pos, pid=np.arange(n, dtype=np.int32))
    grid = CellGrid(state.x, n, (0.0, 0.0), lengths, support, (True, True), 2, max_neighbours=8)
    expected = _brute_force(pos, support, lengths, (True, True))[0]
    count, _, _ = _neighbour_probe(grid, state.x, n)
    assert expected.max() > 8
    assert np.array_equal(count, np.minimum(expected, 8))
    assert grid.most_neighbours[None] == expected.max()

    solver = _periodic_solver()
    solver.step(1)
    slots = solver.neighbour_slots
    assert slots == 98  # 2 × the 49 lattice sites within κh = 4Δp
    assert 45 <= solver.grid.most_neighbours[None] <= 49
    assert solver.stability_problem() is None
    st = solver.state
    x = st.numpy("x")
    x[:slots + 1] = 0.5 + rng.uniform(0, 0.1 * solver.setup.dp, (slots + 1, 2))  # a clump
    st.load(x=x, u=st.numpy("u"), v_half=st.numpy("v_half"), m=st.numpy("m"),
            kind=st.numpy("kind"), pid=st.numpy("pid"))
    solver.step(1)
    problem = solver.stability_problem()
    assert f"more than its {slots} list slots" in problem and "sph.neighbour_capacity" in problem


def test_periodic_grid_needs_enough_cells(f64):
    from taichi_flow.sph.neighbours import CellGrid

    x = ti.Vector.field(2, ti.f64, 4)
    with pytest.raises(ValueError, match="need 3"):
        CellGrid(x, 4, (0.0, 0.0), (0.2, 1.0), 0.08, (True, False), cells_per_support=1)
    with pytest.raises(ValueError, match="need 5"):
        CellGrid(x, 4, (0.0, 0.0), (0.15, 1.0), 0.08, (True, False), cells_per_support=2)


def _periodic_solver(viscosity=0.01, **sph):
    from taichi_flow.sph.solver import SPHSolver

    case = sph_case(
        boundaries={s: {"type": "periodic"} for s in ("left", "right", "bottom", "top")},
        sph={"resolution": 24, **sph}, fluid={"density": 1000.0, "viscosity": viscosity})
    return SPHSolver(case)


def test_pressure_and_viscous_terms_conserve_momentum(f64):
    solver = _periodic_solver()
    st = solver.state
    rng = np.random.default_rng(3)
    x = st.numpy("x") + rng.normal(0, 0.1 * solver.setup.dp, (st.n, 2))
    u = rng.normal(0, 0.3, (st.n, 2))
    st.load(x=x % 1.0, u=u, v_half=u, m=st.numpy("m"), kind=st.numpy("kind"),
            pid=st.numpy("pid"))
    solver.step(1)
    a, m = st.numpy("a"), st.numpy("m")
    total = (m[:, None] * a).sum(axis=0)
    scale = (m[:, None] * np.abs(a)).sum(axis=0)
    assert np.all(np.abs(total) < 1e-12 * scale)
    assert scale.min() > 0  # the perturbation did produce forces


def test_initial_lattice_has_reference_density(f64):
    from taichi_flow.sph.solver import SPHSolver

    solver = SPHSolver(sph_case())
    fluid = solver.state.numpy("kind") == FLUID
    rho = solver.state.numpy("rho")[fluid]
    assert np.allclose(rho, 1000.0, rtol=1e-12)  # full support everywhere thanks to the walls
    assert np.allclose(solver.state.numpy("p")[fluid], solver.setup.p0, rtol=1e-12)


def test_eos_sound_speed_and_time_step():
    case = sph_case()
    s = derive_sph(case)
    # Morris rule (eq. 4.2.2): c = max(U/sqrt(Δρ), sqrt(g L/Δρ), sqrt(ν U/(L Δρ))) = 10 m/s
    terms = sound_speed_terms(case)
    assert terms["velocity"] == pytest.approx(10.0)
    assert terms["viscous"] == pytest.approx(math.sqrt(0.01 / 0.01))
    assert s.c == pytest.approx(10.0)
    assert s.B == pytest.approx(100.0 * 1000.0 / 7.0)
    assert s.p0 == pytest.approx(s.B)  # C = 1 by default
    h = 2.0 / 20
    assert s.dt_limits["acoustic"] == pytest.approx(0.25 * h / 10.0)
    assert s.dt_limits["viscous"] == pytest.approx(0.125 * h * h / 0.01)
    assert s.dt == pytest.approx(min(0.25 * h / 10.0, 0.125 * h * h / 0.01))
    assert s.mass * s.theta_lattice == pytest.approx(1000.0)
    g = derive_sph(sph_case(body_force=[0.0, -9.81], reference={"velocity": 0.1,
                                                                  "length": 1.0}))
    assert g.c == pytest.approx(math.sqrt(9.81 / 0.01))
    assert g.dt_limits["body_force"] == pytest.approx(0.25 * math.sqrt(h / 9.81))
    assert g.wall_layers == 4  # ceil(κh/Δp) at h/Δp = 2


def test_eos_values(f64):
    from taichi_flow.sph.density import make_eos

    pressure, density = make_eos(B=5.0e4, rho0=1000.0, gamma=7.0, p0=1.0e3)
    out = ti.field(ti.f64, 3)

    @ti.kernel
    def probe():
        out[0] = pressure(1000.0)
        out[1] = pressure(1010.0)
        out[2] = density(pressure(1010.0))

    probe()
    p = out.to_numpy()
    assert p[0] == pytest.approx(1.0e3, rel=1e-14)
    assert p[1] == pytest.approx(5.0e4 * (1.01**7 - 1) + 1.0e3, rel=1e-13)
    assert p[2] == pytest.approx(1010.0, rel=1e-13)


def test_hydrostatic_tank_short(f64):
    """30² open tank (cases/hydrostatic-sph.yaml at lower resolution): after settling, p within
    1 % of ρg(H − y) and max |u| < 1e-3 sqrt(gH)."""
    from taichi_flow.simulation import hydrostatic_errors
    from taichi_flow.sph.solver import SPHSolver

    case = sph_case(
        "time.t_end=1.6", "sph.settling_time=0.8", "sph.density_variation=0.001",
        "sph.density=continuity", "sph.density_diffusion=0.1",
        "sph.background_pressure=0.0", "sph.wall_pressure=adami", "sph.resolution=30",
        boundaries={"left": {"type": "wall"}, "right": {"type": "wall"},
                    "bottom": {"type": "wall"}, "top": {"type": "open"}},
        body_force=[0.0, -9.81], reference={"velocity": 3.132, "length": 1.0},
        fluid={"density": 1000.0, "viscosity": 1.0e-3})
    solver = SPHSolver(case)
    solver.step(solver.total_steps)
    err = hydrostatic_errors(case, solver.snapshot())
    assert err["hydrostatic_p_l2"] < 0.01
    assert err["max_speed_over_sqrt_gh"] < 1e-3


def _channel(bottom, top, viscosity, u0=(0.0, 0.0), n=16):
    from taichi_flow.sph.solver import SPHSolver

    case = sph_case(f"sph.resolution={n}", "time.t_end=1.0",
                    domain={"size": [0.75, 1.0]}, initial_velocity=list(u0),
                    boundaries={"left": {"type": "periodic"}, "right": {"type": "periodic"},
                                "bottom": bottom, "top": top},
                    fluid={"density": 1000.0, "viscosity": viscosity})
    return SPHSolver(case)


def test_free_slip_walls_keep_a_uniform_stream(f64):
    """Plug flow between free-slip walls has no shear: it stays uniform (no-slip would brake)."""
    slip = {"type": "wall", "slip": True}
    solver = _channel(slip, slip, 0.05, u0=(1.0, 0.0))
    solver.step(400)
    u = solver.snapshot()["fields"]["u"][solver.state.numpy("kind") == 0]
    assert np.abs(u[:, 0] - 1.0).max() < 5e-3 and np.abs(u[:, 1]).max() < 5e-3
    noslip = _channel({"type": "wall"}, {"type": "wall"}, 0.05, u0=(1.0, 0.0))
    noslip.step(400)
    u_ns = noslip.snapshot()["fields"]["u"][noslip.state.numpy("kind") == 0]
    assert u_ns[:, 0].min() < 0.9  # the no-slip walls do brake the stream


def test_moving_wall_gives_couette_profile(f64):
    """Top wall at 1 m/s over a fixed bottom wall: steady linear profile u = U y / H (2 %)."""
    from taichi_flow.analysis.metrics import relative_l2
    from taichi_flow.analysis.particles import shepard_sample

    solver = _channel({"type": "wall"}, {"type": "wall", "velocity": [1.0, 0.0]}, 0.2)
    solver.step(int(round(2.0 / solver.dt)))  # 2 s = 0.4 H²/ν: the slowest mode decays to 2e-2
    y = (np.arange(16) + 0.5) / 16
    pts = np.column_stack([np.full_like(y, 0.375), y])
    u = shepard_sample(solver.snapshot(), pts, "u")[:, 0]
    assert relative_l2(u, y) < 0.02


def test_rkl2_coefficients_are_stable_and_second_order():
    """RKL2 (Meyer et al. 2014): the s-stage amplification R(x) of y' = −λy over τ (x = λτ)
    keeps |R| ≤ 1 up to the bound x = (s² + s − 2)/2 (forward Euler: 2) and matches e^{−x} to
    O(x³)."""
    from taichi_flow.sph.rkl2 import rkl2_coefficients, rkl2_stages

    def amplification(s, x):
        y0 = np.ones_like(x)
        coeffs = rkl2_coefficients(s)
        prev, y = y0, y0 - coeffs[0][2] * x * y0
        for mu, nu, mu_t, gamma_t in coeffs[1:]:
            prev, y = y, mu * y + nu * prev + (1 - mu - nu) * y0 - mu_t * x * y \
                - gamma_t * x * y0
        return y

    for s in (2, 5, 14, 22):
        x = np.linspace(0.0, (s * s + s - 2) / 2.0, 4001)
        assert np.abs(amplification(s, x)).max() <= 1.0 + 1e-12
        small = np.array([1e-2, 2e-2])
        err = np.abs(amplification(s, small) - np.exp(-small))
        assert err[1] / err[0] == pytest.approx(8.0, rel=0.05)  # third-order local error
    assert [rkl2_stages(r) for r in (0.5, 1.0, 1.01, 51.2, 119.0)] == [2, 2, 3, 14, 22]


def test_rkl2_viscous_stages_match_explicit_couette_start_up(f64):
    """Impulsively started Couette flow at 0.1 and 0.3 H²/ν, the viscous limit 16 × below the
    acoustic one: the RKL2 split (8 stages, 1/16 of the steps) follows the analytic series
    u/U = y/H − (2/π) Σ (−1)^{k+1}/k sin(kπy/H) e^{−k²π²νt/H²} as the explicit run does."""
    from taichi_flow.analysis.particles import shepard_sample
    from taichi_flow.sph.solver import SPHSolver

    nu, c, n = 5.0, 10.0, 32
    y = (np.arange(16) + 0.5) / 16
    pts = np.column_stack([np.full_like(y, 0.375), y])
    k = np.arange(1, 400)[:, None]
    results, times = {}, (0.1 / nu, 0.3 / nu)
    for scheme in ("rkl2", "explicit"):  # the explicit run stops at the RKL2 run's times
        case = sph_case(f"sph.resolution={n}", "time.t_end=1.0", f"sph.sound_speed={c}",
                        f"sph.viscous_time_stepping={scheme}",
                        domain={"size": [0.75, 1.0]},
                        boundaries={"left": {"type": "periodic"}, "right": {"type": "periodic"},
                                    "bottom": {"type": "wall"},
                                    "top": {"type": "wall", "velocity": [1.0, 0.0]}},
                        fluid={"density": 1000.0, "viscosity": nu})
        solver = SPHSolver(case)
        profiles, reached = [], []
        for t in times:
            solver.step(int(round(t / solver.dt)) - solver.steps)
            u = shepard_sample(solver.snapshot(), pts, "u")[:, 0]
            exact = y - 2 / np.pi * np.sum((-1.0) ** (k + 1) / k * np.sin(k * np.pi * y)
                                           * np.exp(-(k * np.pi) ** 2 * nu * solver.time), 0)
            profiles.append((u, exact))
            reached.append(solver.time)
        results[scheme] = (solver.setup, profiles)
        times = reached
    explicit_setup, rkl2_setup = results["explicit"][0], results["rkl2"][0]
    assert rkl2_setup.viscous_stages == 8 and explicit_setup.viscous_stages == 0
    assert rkl2_setup.dt / explicit_setup.dt == pytest.approx(16.0, rel=1e-9)
    for (u_e, exact), (u_r, _) in zip(results["explicit"][1], results["rkl2"][1], strict=True):
        assert np.abs(u_e - exact).max() < 3e-3  # measured 8.8e-4 / 4.8e-4
        assert np.abs(u_r - exact).max() < 3e-3
        assert np.abs(u_r - u_e).max() < 1e-3


def test_run_keeps_its_largest_acceleration_against_the_force_limit(f64):
    """The kernel keeps max |a| of the fluid over every step; a run whose forces outgrow the
    constant Δt (0.25 √(h/|a|) < Δt, eq. 2.6.5) stops with a diagnosis. Here the body-force
    limit nearly binds (c = 1.25 √(g h)) and the viewer's gravity control doubles g."""
    from taichi_flow.sph.solver import SPHSolver

    h = 2.0 / 16
    walls = {s: {"type": "wall"} for s in ("left", "right", "bottom", "top")}
    case = sph_case(f"sph.sound_speed={1.25 * math.sqrt(9.81 * h)}", "sph.resolution=16",
                    "sph.max_mach=2.0", boundaries=walls, body_force=[0.0, -9.81],
                    fluid={"density": 1000.0, "viscosity": 1.0e-3})
    solver = SPHSolver(case, live=True)
    solver.step(1)
    fluid = solver.state.numpy("kind") == FLUID
    first = np.linalg.norm(solver.state.numpy("a")[fluid], axis=1).max()
    assert solver.max_acceleration == pytest.approx(first, rel=1e-12)
    solver.step(1)
    assert solver.max_acceleration >= first
    assert solver.force_dt_ratio(solver.max_acceleration) == pytest.approx(
        0.25 * math.sqrt(h / solver.max_acceleration) / solver.dt)
    assert solver.stability_problem() is None  # |a| ≈ g: 1.25 × Δt
    solver.set_control("gravity_y", -2.0 * 9.81)
    solver.step(1)
    problem = solver.stability_problem()
    assert problem is not None and "eq. 2.6.5" in problem and "step 3" in problem


def test_one_thread_runs_the_particle_loops_serially_with_the_parallel_result():
    """backend.threads = 1 serialises the grid build and every particle pass (no thread-pool
    hand-off, backend.serial_loops): the same flow as the thread-pool run to round-off (the
    order of the particles inside a cell, and so of the sums, may differ)."""
    from taichi_flow.sph.solver import SPHSolver

    def velocities(threads):
        backend.init(arch="cpu", precision="f64", threads=threads)
        assert backend.serial_loops() == (threads == 1)
        solver = SPHSolver(load_case(CASES / "slug-periodic-re50-quick-sph.yaml",
                                     ["sph.resolution=12"]))
        solver.step(30)
        order = np.argsort(solver.state.numpy("pid"))
        return solver.state.numpy("u")[order]

    np.testing.assert_allclose(velocities(1), velocities(2), rtol=0, atol=1e-10)

"""Colour-gradient two-phase LBM: operator invariants (spec seed-lbm §10 hooks 1, 2, 3, 6)."""

import math

import numpy as np
import pytest
from conftest import BUBBLE, bubble_case

from taichi_flow.config import case_from_dict
from taichi_flow.config.cgm_params import derive_colour_gradient, rest_weights
from taichi_flow.lbm import colour, lattice
from taichi_flow.lbm.gradient import gradient_numpy
from taichi_flow.lbm.recolouring import recoloured_red_i
from taichi_flow.lbm.surface_tension import perturbation_i
from taichi_flow.lbm.two_phase import ColourGradientSolver

E = np.array(lattice.E, dtype=np.float64)
RNG = np.random.default_rng(7)

@pytest.mark.parametrize("alpha", [0.2, 4 / 9, 0.84, 0.9992])
def test_rest_weights_sum_to_one_and_give_isotropic_pressure(alpha):
    phi = np.array(colour.rest_weights_phi(alpha))
    assert phi.sum() == pytest.approx(1.0, abs=1e-15)
    second = np.einsum("i,ia,ib->ab", phi, E, E)
    np.testing.assert_allclose(second, colour.sound_speed2(alpha) * np.eye(2), atol=1e-15)


@pytest.mark.parametrize("gamma", [1.0, 1.8, 5.0, 1000.0])
def test_rest_weights_balance_the_pressure_of_the_two_phases(gamma):
    a_r, a_b = rest_weights(gamma, 0.2)
    assert gamma * colour.sound_speed2(a_r) == pytest.approx(colour.sound_speed2(a_b), rel=1e-12)
    assert 0 < a_b <= a_r < 1


def _feq(rho, alpha, ux, uy, hermite):
    return np.array([colour.equilibrium_i(i, rho, alpha, ux, uy, hermite) for i in range(9)])


@pytest.mark.parametrize("hermite", [False, True])
@pytest.mark.parametrize("alpha", [0.2, 4 / 9, 0.84])
def test_equilibrium_moments_equal_m_times_feq(alpha, hermite):
    rho, ux, uy = 1.7, 0.031, -0.047
    f = _feq(rho, alpha, ux, uy, hermite)
    np.testing.assert_allclose(lattice.matrix() @ f,
                               colour.equilibrium_moments(rho, alpha, ux, uy, hermite),
                               atol=1e-14)
    assert f.sum() == pytest.approx(rho, rel=1e-14)
    np.testing.assert_allclose(E.T @ f, [rho * ux, rho * uy], atol=1e-15)
    # third moment Q_xxy: c_s² ρ u_y with the Hermite correction, ρ u_y / 3 without
    qxxy = (E[:, 0] ** 2 * E[:, 1]) @ f
    expected = (colour.sound_speed2(alpha) if hermite else 1 / 3) * rho * uy
    assert qxxy == pytest.approx(expected, rel=1e-12)


def test_equilibrium_is_standard_d2q9_at_alpha_four_ninths():
    f = _feq(1.3, 4 / 9, 0.05, 0.02, True)
    np.testing.assert_allclose(f, lattice.equilibrium(1.3, 0.05, 0.02), atol=1e-15)


def test_interface_viscosity_is_continuous_and_bounded():
    psi = np.linspace(-1, 1, 20001)
    om = colour.interface_omega(psi, 1.6, 0.7, 0.1, np.where)
    assert om[0] == 0.7 and om[-1] == 1.6
    slope = np.diff(om) / np.diff(psi)
    assert np.abs(slope).max() < 13.0  # no jump: bounded slope, 2(ω_r − χ)/δ = 12.5 at ψ = 0
    near_edges = np.abs(np.abs(psi[1:]) - 0.1) < 1e-3
    assert np.abs(slope[near_edges]).max() < 0.3  # C¹: slope → 0 at ψ = ±δ
    assert om.min() >= 0.7 - 1e-12 and om.max() <= 1.6 + 1e-12
    chi = 2 * 1.6 * 0.7 / 2.3
    assert colour.interface_omega(0.0, 1.6, 0.7, 0.1, np.where) == pytest.approx(chi)


def test_perturbation_conserves_mass_and_momentum():
    for _ in range(20):
        fx, fy = RNG.normal(size=2)
        fn = math.hypot(fx, fy)
        d = np.array([perturbation_i(i, fx, fy, fn, 0.37) for i in range(9)])
        assert abs(d.sum()) < 1e-15
        np.testing.assert_allclose(E.T @ d, 0.0, atol=1e-15)
        assert np.abs(d).max() > 1e-3  # it does act
    zero = [perturbation_i(i, 0.0, 0.0, 0.0, 0.37) for i in range(9)]
    assert max(abs(z) for z in zero) == 0.0


def test_recolouring_keeps_each_colour_mass_and_the_sum():
    a_r, a_b = rest_weights(5.0, 0.2)
    phi_r, phi_b = colour.rest_weights_phi(a_r), colour.rest_weights_phi(a_b)
    for _ in range(20):
        rr, rb = RNG.uniform(0.1, 5.0), RNG.uniform(0.1, 1.0)
        f = _feq(rr, a_r, 0.01, 0.02, True) + _feq(rb, a_b, 0.01, 0.02, True)
        f += RNG.normal(scale=1e-3, size=9) * (1 - np.eye(9)[0])  # non-equilibrium part
        f[0] -= f.sum() - rr - rb  # keep Σ f = ρ_r + ρ_b
        fx, fy = RNG.normal(size=2)
        red = np.array([recoloured_red_i(i, f[i], rr, rb, fx, fy, math.hypot(fx, fy), 0.99,
                                         phi_r, phi_b) for i in range(9)])
        assert red.sum() == pytest.approx(rr, rel=1e-13)
        assert (f - red).sum() == pytest.approx(rb, rel=1e-13)
        # red momentum moves along F (phase separation), the total is untouched
        assert (E.T @ (red - rr / (rr + rb) * f)) @ [fx, fy] > 0


def test_s2i4_gradient_is_exact_on_linear_fields_and_isotropic():
    n = 32
    x, y = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    gx, gy = gradient_numpy(0.3 * x - 0.7 * y)
    np.testing.assert_allclose(gx[1:-1, 1:-1], 0.3, atol=1e-13)
    np.testing.assert_allclose(gy[1:-1, 1:-1], -0.7, atol=1e-13)
    # plane waves of one wavelength along different directions: the magnitude error is the same
    k = 2 * np.pi / 64
    errors = []
    for theta in np.linspace(0, np.pi / 4, 5):
        kx, ky = k * np.cos(theta), k * np.sin(theta)
        # evaluate the stencil analytically: Σ ξ_i e_i exp(i k·e_i) = i ∇̃
        sym = sum(colour_xi * np.array(e) * np.sin(kx * e[0] + ky * e[1])
                  for colour_xi, e in zip(_xi(), lattice.E, strict=True))
        errors.append(np.linalg.norm(sym) / k - 1.0)
    errors = np.array(errors)
    assert np.abs(errors).max() < 2e-3  # second order, small
    assert np.ptp(errors) < 1e-6  # isotropic to fourth order: same error in every direction


def _xi():
    from taichi_flow.lbm.gradient import XI

    return XI


def test_case_keys_and_parameters():
    case = bubble_case()
    s = derive_colour_gradient(case)
    assert s.red_is_fluid and s.rho0 == (5.0, 1.0)
    assert s.alpha[0] == pytest.approx(0.84) and s.cs2[0] == pytest.approx(0.096)
    assert s.tau[0] == pytest.approx(1.5)
    # measured viscosity law: μ = p0 (τ − ½) in both phases, so the μ ratio is (τ_h−½)/(τ_l−½)
    assert (s.tau[0] - 0.5) / (s.tau[1] - 0.5) == pytest.approx(5 * 0.09095 / 0.2274, rel=1e-9)
    scaled = derive_colour_gradient(bubble_case(
        "lbm.resolution=100", "lbm.colour_gradient.beta_reference_resolution=60"))
    assert scaled.beta == pytest.approx(0.7194, abs=1e-4)  # thesis eq. 4.3.3 (spec: 0.7194)
    literal = derive_colour_gradient(bubble_case("lbm.colour_gradient.viscosity_law="
                                                 "thesis_literal"))
    assert literal.tau[0] == pytest.approx(1.5)
    assert (literal.tau[1] - 0.5) / (literal.tau[0] - 0.5) == pytest.approx(0.2274 / 0.09095)


def test_solver_conserves_each_colour_mass_and_momentum(f64):
    solver = ColourGradientSolver(bubble_case(initial_velocity=[0.002, 0.001]))
    d0 = solver.diagnostics()
    lf = solver.lattice_fields()
    p0 = np.array([(lf["rho"] * lf["ux"]).sum(), (lf["rho"] * lf["uy"]).sum()])
    solver.step(60)
    d1 = solver.diagnostics()
    assert d1["mass_fluid"] == pytest.approx(d0["mass_fluid"], rel=1e-12)
    assert d1["mass_second_fluid"] == pytest.approx(d0["mass_second_fluid"], rel=1e-12)
    lf = solver.lattice_fields()
    p1 = np.array([(lf["rho"] * lf["ux"]).sum(), (lf["rho"] * lf["uy"]).sum()])
    np.testing.assert_allclose(p1, p0, rtol=1e-10)


def _translated_bubble(galilean_correction: str):
    """Bubble (density ratio 5) in a periodic box moving at u_lattice = 0.02 for 0.25 s."""
    case = bubble_case("lbm.colour_gradient.galilean_correction=" + galilean_correction,
                       initial_velocity=[0.6, 0.0], surface_tension=0.188,
                       reference={"velocity": 0.6, "length": 0.33},
                       lbm={"resolution": 32, "u_lattice": 0.02})
    solver = ColourGradientSolver(case)

    def centroid():
        second = 1.0 - solver.fluid_fraction()
        ang = 2 * np.pi * (np.arange(second.shape[0]) + 0.5) / second.shape[0]
        m = second.sum(axis=1)  # periodic centroid along x
        return (np.angle((m * np.exp(1j * ang)).sum()) % (2 * np.pi)) / (2 * np.pi)

    x0 = centroid()
    steps = int(0.25 / solver.dt)
    solver.step(steps)
    lf = solver.lattice_fields()
    error = np.hypot(lf["ux"] - 0.02, lf["uy"]).max() / 0.02
    return (centroid() - x0) % 1.0, 0.6 * steps * solver.dt, error


def test_bubble_translates_with_the_flow_galilean_invariance(f64):
    """A bubble in a uniformly moving periodic box moves with the box; the Ba (2016) correction
    cuts the velocity error at the interface (measured: 0.17 with, 1.1 without)."""
    moved, expected, error = _translated_bubble("true")
    assert moved == pytest.approx(expected, rel=0.02)
    assert error < 0.25
    _, _, error_uncorrected = _translated_bubble("false")
    assert error_uncorrected > 3 * error


@pytest.mark.parametrize("alpha_case", [("1.0", 4 / 9), ("5.0", 0.2)])
def test_shear_wave_decays_with_the_measured_viscosity_law(f64, alpha_case):
    """Decaying shear wave in one pure phase: ν = c_s²(τ − ½) with the Hermite equilibrium."""
    density, alpha_light = alpha_case
    case = bubble_case(
        "lbm.colour_gradient.alpha_light=" + str(alpha_light),
        fluid={"density": float(density), "viscosity": 0.01},
        second_fluid={"density": 1.0, "viscosity": 0.01,
                      "regions": [{"shape": "layer", "level": -1.0}]},
        surface_tension=0.0, lbm={"resolution": 32, "tau": 0.8})
    solver = ColourGradientSolver(case)
    n = solver.nx
    y = np.arange(n) + 0.5
    amp = 1e-3
    ux = amp * np.sin(2 * np.pi * y / n)[None, :] * np.ones((n, 1))
    rho_r0 = solver.setup.rho0[0]
    a_r, a_b = solver.setup.alpha
    fr = np.array([colour.equilibrium_i(i, rho_r0, a_r, ux, 0.0, True) for i in range(9)])
    fb = np.zeros_like(fr)
    solver.set_populations(fr, fb)
    steps = 200
    solver.step(steps)
    got = solver.lattice_fields()["ux"].mean(axis=0)
    decay = np.sum(got * np.sin(2 * np.pi * y / n)) / np.sum(np.sin(2 * np.pi * y / n) ** 2)
    k = 2 * np.pi / n
    nu = -np.log(decay / amp) / (k * k * steps)
    expected = solver.setup.cs2[0] * (solver.setup.tau[0] - 0.5)
    assert nu == pytest.approx(expected, rel=0.01)


def _run_case(name, tmp_path, *overrides):
    from taichi_flow.config import load_case
    from taichi_flow.simulation import run

    case = load_case(f"cases/{name}.yaml", list(overrides) + ["output.frames=false",
                                                              "output.vtk=false"])
    return run(case, tmp_path / name, progress=False).summary


def test_layered_poiseuille_density_ratio_5(tmp_path):
    """Two-layer channel flow, ρ ratio 5, μ ratio 2 (measured L2 0.00098 at 50 nodes)."""
    summary = _run_case("layered-poiseuille-lbm", tmp_path)
    assert summary["metrics"]["profile_l2"] < 0.02
    d = summary["diagnostics"]
    assert d["mass_fluid"] > 0 and d["mass_second_fluid"] > 0


def test_static_bubble_laplace_law_60(tmp_path):
    """Square bubble → circle at 60² (1, 1): Δp within 3 % of σ/R (measured 1.6 %)."""
    summary = _run_case("static-bubble-1-1-lbm", tmp_path)
    m = summary["metrics"]
    assert m["laplace_rel_error"] < 0.03
    assert m["bubble_radius"] == pytest.approx(0.33 / math.sqrt(math.pi), rel=0.02)
    assert m["spurious_capillary_number"] < 0.01


@pytest.mark.validation
def test_layered_poiseuille_density_ratio_100(tmp_path):
    """ρ ratio 100, μ ratio 10: L2 ≤ 2 % (measured 0.0033; 0.076 with the thesis' s_q = λω)."""
    summary = _run_case("layered-poiseuille-100-10-lbm", tmp_path)
    assert summary["metrics"]["profile_l2"] < 0.02


@pytest.mark.validation
def test_static_bubble_density_and_viscosity_ratio_1000_at_100(tmp_path):
    """(1000, 1000) bubble at 100², settled (12 s): Laplace within 1 % (measured 0.80 %, 50 s)."""
    summary = _run_case("static-bubble-1000-1000-lbm", tmp_path, "lbm.resolution=100")
    m = summary["metrics"]
    assert m["laplace_rel_error"] < 0.01
    assert m["bubble_radius"] == pytest.approx(0.33 / math.sqrt(math.pi), rel=0.02)
    assert summary["lbm"]["tau"][0] == pytest.approx(summary["lbm"]["tau"][1])


def _channel_case(**extra):
    data = {
        "name": "channel-test", "method": "lbm", "domain": {"size": [4.0, 1.0]},
        "fluid": {"density": 5.0, "viscosity": 0.02005},
        "second_fluid": {"density": 1.0, "viscosity": 0.050125,
                         "regions": [{"shape": "layer", "level": 0.5, "above": True}]},
        "surface_tension": 9.952e-4,
        "boundaries": {"left": {"type": "velocity", "velocity": [0.024, 0.0],
                                "second_fluid_velocity": [0.004, 0.0],
                                "second_fluid_span": [0.5, 1.0]},
                       "right": {"type": "pressure", "pressure": 0.0},
                       "bottom": {"type": "wall"}, "top": {"type": "wall"}},
        "time": {"t_end": 1.0}, "reference": {"velocity": 0.024, "length": 1.0},
        "lbm": {"resolution": 20, "tau": 1.19444}, "output": {"interval": 1.0}}
    data.update(extra)
    return case_from_dict(data)


def test_two_phase_zou_he_imposes_velocity_and_pressure(f64):
    """Inlet nodes carry each phase's imposed velocity, outlet nodes the imposed pressure, and
    the split keeps the inlet phase map (spec §8.5, A15)."""
    solver = ColourGradientSolver(_channel_case())
    m0 = solver.diagnostics()["mass"]
    solver.step(300)
    d = solver.diagnostics()
    # the mass that crossed the inlet and the outlet accounts for the change of the total
    assert d["mass_in"] > 0 and d["mass_out"] > 0
    assert d["mass"] - m0 == pytest.approx(d["mass_in"] - d["mass_out"], rel=1e-9, abs=1e-9)
    lf = solver.lattice_fields()
    u = solver.units
    heavy_u, light_u = u.velocity_to_lattice(0.024), u.velocity_to_lattice(0.004)
    inlet = lf["ux"][0]
    rows = np.arange(solver.ny)
    light = (rows + 0.5) / solver.ny >= 0.5
    np.testing.assert_allclose(inlet[~light], heavy_u, rtol=1e-10)
    np.testing.assert_allclose(inlet[light], light_u, rtol=1e-10)
    np.testing.assert_allclose(lf["uy"][0], 0.0, atol=1e-12)
    np.testing.assert_allclose(lf["p"][-1], solver.setup.pressure0, rtol=1e-10)
    phase = solver.fluid_fraction()[0]
    np.testing.assert_allclose(phase[~light], 1.0, atol=1e-12)
    np.testing.assert_allclose(phase[light], 0.0, atol=1e-12)


def test_wetting_targets_and_geometric_face_values():
    from taichi_flow.lbm.two_phase import geometric_faces, wetting_targets

    NX, NY = 8, 6
    mask = np.zeros((NX, NY), np.int8)
    mask[:, 0] = mask[:, -1] = 1  # bottom and top walls
    angle_map = np.full((NX, NY), np.nan)
    angle_map[:, 0], angle_map[:, -1] = 90.0, 60.0
    flag, t = wetting_targets(mask, angle_map, True, NX - 2, NY - 2, (True, False))
    assert flag[3, 1] == 1 and flag[3, 2] == 0 and flag[3, NY - 2] == 1
    # 90°: the two candidates are the wall tangents
    np.testing.assert_allclose(sorted([t[3, 1][0], t[3, 1][2]]), [-1.0, 1.0], atol=1e-12)
    np.testing.assert_allclose([t[3, 1][1], t[3, 1][3]], 0.0, atol=1e-12)
    mask[2:6, 1], angle_map[2:6, 1] = 1, 45.0  # a solid box on the bottom wall, x = 2..5
    direction, cot = geometric_faces(mask, angle_map, True, NX - 2, NY - 2, (True, False))
    assert direction[1, 0] == 1 and direction[3, NY - 1] == 2
    assert direction[0, 0] == 1  # periodic x: the ghost corner is the wall's periodic image
    open_sides, _ = geometric_faces(mask, angle_map, True, NX - 2, NY - 2, (False, False))
    assert open_sides[0, 0] == 0 and open_sides[1, 0] == 1  # open x: the corner is a corner
    assert direction[3, 1] == 1 and direction[4, 1] == 1  # the box's top face
    assert direction[2, 1] == 0 and direction[5, 1] == 0  # its corners: neutral extrapolation
    assert direction[3, 0] == 0  # the wall under the box touches no fluid
    assert direction[3, 2] == 0  # fluid
    assert cot[1, 0] == pytest.approx(0.0, abs=1e-12)
    assert cot[3, NY - 1] == pytest.approx(1 / math.tan(math.radians(60.0)))
    assert cot[3, 1] == pytest.approx(1.0)  # red is `fluid`: θ_red = θ = 45°


def test_geometric_wall_value_sits_on_the_wall_line(f64):
    """Free-slip walls at θ = 90° with the Ding & Spelt value imposed on the wall line are mirror
    planes: a half bubble on the wall evolves as the upper half of the whole bubble in a periodic
    box twice as tall, within 1e-6 (the whole bubble keeps its own up-down symmetry to 7e-8).
    Imposed at the first fluid node instead, the mirror plane sat half a node inside the wall:
    0.012 apart here, and the 150° droplet came out 159°."""
    wall = {"type": "wall", "slip": True, "contact_angle": 90.0}
    common = ["lbm.colour_gradient.galilean_correction=false"]
    half = bubble_case(*common, domain={"size": [1.0, 0.5]},
                       second_fluid={**BUBBLE["second_fluid"], "regions": [
                           {"shape": "circle", "centre": [0.5, 0.0], "radius": 0.2}]},
                       boundaries={**BUBBLE["boundaries"], "bottom": wall, "top": wall},
                       lbm={**BUBBLE["lbm"], "resolution": 16})
    whole = bubble_case(*common, second_fluid={**BUBBLE["second_fluid"], "regions": [
        {"shape": "circle", "centre": [0.5, 0.5], "radius": 0.2}]})
    snaps = []
    for case in (half, whole):
        solver = ColourGradientSolver(case)
        solver.step(150)
        snaps.append(solver.snapshot()["fields"])
    upper = np.s_[:, 16:]
    assert np.abs(snaps[1]["u"][upper]).max() > 1e-4  # the bubble is not at rest
    np.testing.assert_allclose(snaps[0]["phase"], snaps[1]["phase"][upper], atol=1e-6)
    np.testing.assert_allclose(snaps[0]["u"], snaps[1]["u"][upper], atol=1e-6)


@pytest.mark.parametrize("angle", [30.0, 60.0, 120.0, 150.0])
def test_geometric_wall_value_continues_a_flat_interface(f64, angle):
    """A flat tanh interface meeting the wall line at θ_r: the Ding & Spelt value at the solid
    nodes is the profile's own value there, to round-off, because the condition is imposed on
    artanh ψ, which is linear across the interface (imposed on ψ itself the value is off by
    0.037 at 60° and 0.096 at 30° on this profile: the tangential difference, two spacings
    wide, reads the tanh's slope lower than the half-spacing normal one)."""
    walls = {"bottom": {"type": "wall", "contact_angle": angle}, "top": {"type": "wall"},
             "left": {"type": "periodic"}, "right": {"type": "periodic"}}
    solver = ColourGradientSolver(bubble_case(boundaries=walls))
    nx, ny = solver.nx, solver.ny
    theta = math.atan2(1.0, solver.wall_cot.to_numpy()[nx // 2, 0])  # θ through red
    x = np.arange(1, nx + 1, dtype=float)[:, None]  # padded node coordinates; wall line y = ½
    k, x0 = 0.6, nx / 2 + 0.5

    def profile(y):
        return np.tanh(k * (-math.sin(theta) * (x - x0) - math.cos(theta) * (y - 0.5)))

    psi = profile(np.arange(1, ny + 1, dtype=float)[None, :])
    r0, b0 = solver.setup.rho0
    share = np.zeros((9, 1, 1))
    share[0] = 1.0  # all at rest, so that the moments' streaming pull leaves ψ in place
    solver.set_populations(share * r0 * (1.0 + psi) / 2.0, share * b0 * (1.0 - psi) / 2.0)
    ghost = solver.fields["psi"].to_numpy()[1:nx + 1, 0]
    expected = profile(0.0)[:, 0]
    band = (np.abs(expected) < 0.9) & (np.arange(nx) > 2) & (np.arange(nx) < nx - 3)
    assert band.sum() >= 3
    np.testing.assert_allclose(ghost[band], expected[band], atol=1e-9)


def test_solid_box_face_wets_as_a_wall(f64):
    """A droplet at θ = 60° on the top face of a solid box that fills the bottom rows evolves
    exactly as the same droplet on a wall with θ = 60° (the Ding & Spelt value on the box face,
    half-way bounce-back at both): fields equal to 1e-12 after 150 steps."""
    drop = {**BUBBLE["second_fluid"], "regions": [
        {"shape": "circle", "centre": [0.5, 0.0], "radius": 0.2}]}
    wetting = {"type": "wall", "contact_angle": 60.0}
    periodic_x = {"left": {"type": "periodic"}, "right": {"type": "periodic"}}
    on_wall = bubble_case(domain={"size": [1.0, 0.5]}, second_fluid=drop,
                          boundaries={**periodic_x, "bottom": wetting, "top": {"type": "wall"}},
                          lbm={**BUBBLE["lbm"], "resolution": 16})
    rows = 4  # Δx = 1/32
    drop_on_box = {**drop, "regions": [{**drop["regions"][0], "centre": [0.5, rows / 32]}]}
    on_box = bubble_case(domain={"size": [1.0, 0.5 + rows / 32]}, second_fluid=drop_on_box,
                         boundaries={**periodic_x, "bottom": {"type": "wall"},
                                     "top": {"type": "wall"}},
                         solids=[{"lower": [0.0, 0.0], "upper": [1.0, rows / 32],
                                  "contact_angle": 60.0}],
                         lbm={**BUBBLE["lbm"], "resolution": 16 + rows})
    snaps = []
    for case in (on_wall, on_box):
        solver = ColourGradientSolver(case)
        solver.step(150)
        snaps.append(solver.snapshot()["fields"])
    above = np.s_[:, rows:]
    assert snaps[1]["solid"][:, :rows].all() and not snaps[1]["solid"][above].any()
    assert np.abs(snaps[0]["u"]).max() > 1e-4  # the droplet spreads
    np.testing.assert_allclose(snaps[1]["phase"][above], snaps[0]["phase"], atol=1e-12)
    np.testing.assert_allclose(snaps[1]["u"][above], snaps[0]["u"], atol=1e-12)


def test_wetting_droplet_on_a_side_wall_is_the_transposed_floor_droplet(f64):
    """The lattice is symmetric under x ↔ y: a θ = 60° droplet on the left wall (periodic in y)
    evolves as the transposed droplet on the bottom wall (periodic in x), to 1e-12."""
    drop = {**BUBBLE["second_fluid"], "regions": [
        {"shape": "circle", "centre": [0.5, 0.0], "radius": 0.2}]}
    wetting, plain, periodic = {"type": "wall", "contact_angle": 60.0}, {"type": "wall"}, \
        {"type": "periodic"}
    floor = bubble_case(domain={"size": [1.0, 0.5]}, second_fluid=drop,
                        boundaries={"left": periodic, "right": periodic, "bottom": wetting,
                                    "top": plain}, lbm={**BUBBLE["lbm"], "resolution": 16})
    side = bubble_case(domain={"size": [0.5, 1.0]}, second_fluid={**drop, "regions": [
        {"shape": "circle", "centre": [0.0, 0.5], "radius": 0.2}]},
        boundaries={"left": wetting, "right": plain, "bottom": periodic, "top": periodic},
        lbm={**BUBBLE["lbm"], "resolution": 32})
    fields = []
    for case in (floor, side):
        solver = ColourGradientSolver(case)
        solver.step(150)
        fields.append(solver.snapshot()["fields"])
    assert np.abs(fields[0]["u"]).max() > 1e-4
    np.testing.assert_allclose(fields[1]["phase"].T, fields[0]["phase"], atol=1e-12)
    np.testing.assert_allclose(fields[1]["u"].transpose(1, 0, 2)[..., ::-1], fields[0]["u"],
                               atol=1e-12)


@pytest.mark.validation
def test_contact_angle_droplet_60(tmp_path):
    """Droplet at θ = 60° (measured 60.16° at 8 s; the sweep is benchmarks/contact_angle.py)."""
    summary = _run_case("contact-angle-lbm", tmp_path)
    assert summary["metrics"]["contact_angle_deg"] == pytest.approx(60.0, abs=1.0)


@pytest.mark.validation
def test_capillary_rise_60_against_jurin(tmp_path):
    """Rise between two plates at θ = 60° within 2.5 % of Jurin's law (issue 4; thesis 2.5 %):
    measured 7.159 mm against 7.143 mm, +0.22 %, at 60 s (412 s here; 30°: +0.07 %); the
    rise settles at +1.55 % by 120 s."""
    summary = _run_case("capillary-rise-lbm", tmp_path)
    assert summary["metrics"]["jurin_rel_error"] <= 0.025


@pytest.mark.validation
def test_periodic_slug_pipe_forms_taylor_bubbles(tmp_path):
    """The README main job: bubbly start coalesces into Taylor bubbles (slug regime)."""
    summary = _run_case("slug-periodic-re50-quick-lbm", tmp_path)
    m = summary["metrics"]
    assert m["regime"] == "slug"
    assert 1 <= m["n_light_regions"] <= 4
    assert 1.0 < m["bubble_speed_ratio"] < 1.6
    assert m["mass_balance_rel"] < 0.01


def test_free_slip_top_wall_gives_the_half_channel_profile(f64):
    """One phase, no-slip bottom, free-slip top, body force: u = g(2Hy − y²)/(2ν) (specular
    reflection at the top wall)."""
    case = bubble_case(
        fluid={"density": 5.0, "viscosity": 0.01},
        second_fluid={"density": 1.0, "viscosity": 0.02,
                      "regions": [{"shape": "layer", "level": -1.0}]},
        surface_tension=0.0, body_force=[1e-4, 0.0],
        boundaries={"left": {"type": "periodic"}, "right": {"type": "periodic"},
                    "bottom": {"type": "wall"}, "top": {"type": "wall", "slip": True}},
        reference={"velocity": 0.05, "length": 1.0},
        lbm={"resolution": 16, "tau": 1.0})
    solver = ColourGradientSolver(case)
    solver.step(20000)  # ~8 viscous times of the half channel
    snap = solver.snapshot()
    y = snap["origin"][1] + snap["spacing"][1] * np.arange(solver.ny)
    exact = 1e-4 * (2 * 1.0 * y - y**2) / (2 * 0.01)
    got = snap["fields"]["u"][..., 0].mean(axis=0)
    assert np.sqrt(((got - exact) ** 2).sum() / (exact**2).sum()) < 0.01


def test_solid_box_inside_the_domain(f64):
    """A wetting solid box in a periodic two-phase box: masses conserved, no flow inside the
    solid, the wall value on its faces (geometric wetting) or re-orientation targets on the
    fluid nodes around it."""
    box = dict(solids=[{"lower": [0.4, 0.1], "upper": [0.6, 0.3], "contact_angle": 45}],
               second_fluid={"density": 1.0, "viscosity": 0.2274, "regions": [
                   {"shape": "layer", "level": 0.5, "above": True}]})
    case = bubble_case(**box)
    solver = ColourGradientSolver(case)
    d0 = solver.diagnostics()
    solver.step(200)
    d1 = solver.diagnostics()
    assert d1["mass_fluid"] == pytest.approx(d0["mass_fluid"], rel=1e-12)
    assert d1["mass_second_fluid"] == pytest.approx(d0["mass_second_fluid"], rel=1e-12)
    snap = solver.snapshot()
    solid = snap["fields"]["solid"]
    assert solid.sum() == 7 * 6  # cells with centres inside the box at 32²
    assert np.abs(snap["fields"]["u"][solid]).max() == 0.0
    assert np.isfinite(snap["fields"]["u"][~solid]).all()
    assert solver.stability_problem() is None
    faces = solver.wall_dir.to_numpy()[1:solver.nx + 1, 1:solver.ny + 1]
    assert (faces != 0).sum() == 2 * (7 - 2) + 2 * (6 - 2)  # the box's faces, corners left out
    assert not (faces[~solid] != 0).any()
    reoriented = ColourGradientSolver(bubble_case("lbm.colour_gradient.wetting=reorientation",
                                                  **box))
    flags = reoriented.wet_flag.to_numpy()[1:solver.nx + 1, 1:solver.ny + 1].astype(bool)
    assert flags.sum() == 2 * (7 + 6) + 4  # the ring of fluid nodes around the box


@pytest.mark.parametrize("repeat", [3, 1])
def test_a_layout_repeated_along_the_pipe_stays_repeated(f64, repeat):
    """Translation invariance of the two-phase LBM on a periodic pipe: started from a bubble
    layout repeated three times (second_fluid.regions[].repeat), the phase field keeps three
    equal thirds as the bubbles move, deform and meet (how the thesis's LBM ends with three
    identical Taylor bubbles, §4.4.1), each node for node the pipe a third as long
    (benchmarks/slug_periodic_layouts.py runs that one); the layout drawn over the whole pipe
    gives three different thirds."""
    from taichi_flow.config import load_case

    def phase_after_half_a_second(length, counts, repeat):
        data = load_case("cases/slug-periodic-re50-lbm.yaml").model_dump()
        data["domain"]["size"] = [length, 0.1]
        for region, count in zip(data["second_fluid"]["regions"], counts, strict=True):
            region.update(count=count, repeat=repeat)
        data["lbm"]["resolution"] = 24  # 144 × 24 for the whole pipe, thirds of 48 columns
        solver = ColourGradientSolver(case_from_dict(data))
        solver.step(int(0.5 / solver.dt))
        return solver.fluid_fraction()

    thirds = phase_after_half_a_second(0.6, (12, 9), repeat).reshape(3, 48, 24)
    assert thirds.std() > 0.3  # bubbles, not a smeared-out field
    spread = np.abs(thirds - thirds[0]).max()
    if repeat == 1:
        assert spread > 0.5
        return
    assert spread < 1e-12
    short = phase_after_half_a_second(0.2, (4, 3), 1)
    np.testing.assert_allclose(short, thirds[0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("profile", ["uniform", "parabolic"])
def test_moments_at_t0_are_the_imposed_state(f64, profile):
    """The stored initial populations stream into the imposed equilibrium at every fluid node
    (periodic wrap, half-way bounce-back, specular reflection and a solid box's faces alike), so
    the t = 0 outputs are the initial condition: ρ_r, ρ_b and u to round-off. Pulled from a
    plain equilibrium start instead, the nodes next to a ratio-5 interface read the other
    phase's populations and the mean u of a pipe came out 5-9 % high."""
    from taichi_flow.geometry.regions import second_fluid_fraction

    case = bubble_case(
        second_fluid={"density": 1.0, "viscosity": 0.2274, "regions": [
            {"shape": "circle", "centre": [0.3, 0.5], "radius": 0.2},
            {"shape": "layer", "level": 0.85, "above": True}]},
        solids=[{"lower": [0.6, 0.2], "upper": [0.8, 0.4]}],
        body_force=[0.01, -0.02], initial_velocity=[0.01, 0.004], initial_profile=profile,
        boundaries={"left": {"type": "periodic"}, "right": {"type": "periodic"},
                    "bottom": {"type": "wall", "contact_angle": 60.0},
                    "top": {"type": "wall", "slip": True}})
    solver = ColourGradientSolver(case)
    nx, ny = solver.nx, solver.ny
    light = second_fluid_fraction(case, nx, ny, solver.units.dx)
    shape = np.ones((nx, ny))
    if profile == "parabolic":
        eta = (np.arange(ny) + 0.5) / ny
        shape = shape * (4.0 * eta * (1.0 - eta))[None, :]
    lf = solver.lattice_fields()
    fluid = ~solver.interior_solid
    rho_r0, rho_b0 = solver.setup.rho0
    red = 1.0 - light if solver.setup.red_is_fluid else light
    for name, imposed in (("rho_r", red * rho_r0), ("rho_b", (1.0 - red) * rho_b0),
                          ("ux", solver.units.velocity_to_lattice(0.01) * shape),
                          ("uy", solver.units.velocity_to_lattice(0.004) * shape)):
        np.testing.assert_allclose(lf[name][fluid], imposed[fluid], rtol=1e-12, atol=1e-15,
                                   err_msg=name)
    assert light[fluid].min() == 0.0 and light[fluid].max() == 1.0  # sharp interfaces tested


@pytest.mark.parametrize("resolution, floor, symmetric", [(24, 0.0, True), (25, 0.03, True),
                                                         (25, 0.0, False)])
def test_a_mirror_symmetric_pipe_stays_mirror_symmetric(f64, resolution, floor, symmetric):
    """Mirror invariance y ↔ D − y of the two-phase LBM (walls with a contact angle, body force,
    Poiseuille start): a layout symmetric about the pipe's axis, a mirror pair of bubbles in
    contact range and one on the axis, keeps the phase field and ρ symmetric and u_y odd, node
    for node, on an even lattice (the axis between two node rows). On an odd lattice the film
    between the pair has nodes on the axis where ∇ψ is small and its y component round-off; the
    recolouring's unit direction ∇ψ/|∇ψ| feeds that round-off back into the colours with a gain
    ≈ 1/|∇ψ|, so the symmetry breaks within 200 steps (asymmetry 7e-4) — unless the direction
    is ∇ψ / max(|∇ψ|, 0.03) (lbm.colour_gradient.direction_floor; 1e-6…1e-3 are not enough:
    benchmarks/results/recolouring-direction-floor.md)."""
    from taichi_flow.config import load_case

    data = load_case("cases/slug-periodic-re50-lbm.yaml").model_dump()
    data["domain"]["size"] = [0.2, 0.1]
    data["lbm"]["resolution"] = resolution
    data["lbm"]["colour_gradient"]["direction_floor"] = floor
    data["second_fluid"]["regions"] = [
        {"shape": "circle", "centre": [0.05, 0.05 + s * 0.024], "radius": 0.02} for s in (-1, 1)
    ] + [{"shape": "circle", "centre": [0.14, 0.05], "radius": 0.0125}]
    solver = ColourGradientSolver(case_from_dict(data))
    solver.step(400)
    lf = solver.lattice_fields()
    phase = solver.fluid_fraction()
    assert np.abs(lf["uy"]).max() > 1e-4  # the bubbles deform and move across the pipe
    if not symmetric:
        assert np.abs(phase[:, ::-1] - phase).max() > 1e-6
        return
    np.testing.assert_allclose(phase[:, ::-1], phase, rtol=0, atol=1e-11)
    np.testing.assert_allclose(lf["rho_r"][:, ::-1] + lf["rho_b"][:, ::-1],
                               lf["rho_r"] + lf["rho_b"], rtol=1e-12)
    np.testing.assert_allclose(-lf["uy"][:, ::-1], lf["uy"], rtol=0, atol=1e-13)


@pytest.mark.parametrize("case_file, resolution", [
    ("slug-periodic-re50-lbm.yaml", 20), ("capillary-rise-lbm.yaml", 18),
    ("slug-inlet-outlet-re312-lbm.yaml", 20), ("cavity-re100-lbm.yaml", 20)])
def test_one_thread_runs_the_loops_serially_with_the_parallel_result(case_file, resolution):
    """backend.threads = 1 compiles every lattice loop serialised (no thread-pool hand-off,
    backend.serial_loops); each node's update is independent of the loop order, so the fields
    equal the thread-pool run's to round-off (LLVM contracts the two loop forms differently):
    walls, solid boxes, inlet/outlet, single phase."""
    from taichi_flow import backend
    from taichi_flow.config import load_case
    from taichi_flow.simulation import make_solver

    def fields(threads):
        backend.init(arch="cpu", precision="f64", threads=threads)
        assert backend.serial_loops() == (threads == 1)
        solver = make_solver(load_case(f"cases/{case_file}", [f"lbm.resolution={resolution}"]))
        solver.step(40)
        return solver.lattice_fields()

    serial, parallel = fields(1), fields(2)
    for name in ("ux", "uy", "rho"):
        np.testing.assert_allclose(serial[name], parallel[name], rtol=1e-9, atol=1e-14)

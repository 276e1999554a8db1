"""Multiphase SPH (Hu & Adams number density, CSF-Π): parameters, operator checks, validation."""

from pathlib import Path

import numpy as np
import pytest
from conftest import sph_solver

from taichi_flow.config.loading import CaseError, load_case
from taichi_flow.config.sph_params import derive_sph
from taichi_flow.simulation import run

CASES = Path(__file__).resolve().parents[1] / "cases"
QUICK = ["output.frames=false", "output.vtk=false", "output.movie=false"]


def test_equal_background_pressure_sound_speeds_and_masses():
    case = load_case(CASES / "static-bubble-5-2-sph.yaml")
    s = derive_sph(case)
    rho = s.rho0_phase
    # corrected eq. 4.2.3: every phase has the heavy phase's B = c² ρ0 / γ
    b = [c * c * r / case.sph.gamma for c, r in zip(s.c_phase, rho, strict=True)]
    assert b[0] == pytest.approx(b[1], rel=1e-12) and b[0] == pytest.approx(s.B, rel=1e-12)
    assert s.c_phase[1] == pytest.approx(s.c_phase[0] * np.sqrt(5.0), rel=1e-12)
    # m_α = ρ0_α / Θ_lattice: ρ = ρ0 of each phase on the initial lattice
    assert s.mass_phase[0] / s.mass_phase[1] == pytest.approx(5.0)
    assert "surface_tension" in s.dt_limits and s.dt == min(s.dt_limits.values())
    assert s.mu_phase == pytest.approx((5.0 * 0.09095, 0.227375))


def test_capillary_normals_point_into_the_other_phase_and_vanish_in_the_bulk():
    solver = sph_solver("static-bubble-5-2-sph.yaml", ["sph.resolution=30"])
    solver.step(1)
    st = solver.state
    x, n = st.numpy("x"), st.numpy("normal")
    phase = st.numpy("phase")
    centre = x[phase == 1].mean(axis=0)
    r = np.hypot(*(x - centre).T)
    radial = ((x - centre) * n).sum(axis=1) / np.maximum(r, 1e-12)
    support = solver.setup.support
    near = np.linalg.norm(n, axis=1) > 0
    edge = 0.165  # the square's half side
    # second fluid (inside) points outwards, fluid (outside) inwards, wherever n ≠ 0
    assert (radial[near & (phase == 1)] > 0).all()
    assert (radial[near & (phase == 0)] < 0).all()
    # zero farther than κh from the other phase (the square's sides, max-norm distance)
    dist = np.abs(np.max(np.abs(x - centre), axis=1) - edge)
    assert not near[dist > support + solver.setup.dp].any()
    assert near[dist < 0.5 * solver.setup.dp].all()
    # Π is trace-free
    tension = st.numpy("tension")
    assert np.abs(np.trace(tension, axis1=1, axis2=2)).max() < 1e-9


def test_flat_interface_delta_and_the_tension_pressure_floor():
    from taichi_flow.sph.kernels import lattice_interface_delta

    solver = sph_solver("static-bubble-1-1-sph.yaml", ["sph.resolution=30"])
    solver.step(1)
    delta = np.linalg.norm(solver.state.numpy("normal"), axis=1).max()
    flat = lattice_interface_delta("wendland_c2", 2.0)
    assert flat == pytest.approx(0.34028, abs=1e-5)
    assert delta * solver.setup.dp == pytest.approx(flat, rel=1e-6)  # the square's flat sides
    # p0 = max(C B, k σ δ_flat): above B from 100² on, growing as 1/Δp; k = 0 is eq. 2.4.6
    name = CASES / "static-bubble-1-1-sph.yaml"
    for n in (60, 100, 200):
        s = derive_sph(load_case(name, [f"sph.resolution={n}"]))
        assert s.p0 == pytest.approx(max(s.B, 2.5 * 1.88 * flat * n), rel=1e-12)
        assert s.p0 - 0.5 * 1.88 * flat * n >= 0.8 * s.p0  # tangential stress stays compressive
    assert derive_sph(load_case(name, ["sph.resolution=200", "sph.tension_pressure_floor=0"])
                      ).p0 == pytest.approx(s.B)
    assert derive_sph(load_case(name, ["sph.resolution=200", "sph.background_pressure=0"])).p0 == 0


def test_surface_tension_and_pressure_conserve_momentum():
    solver = sph_solver("static-bubble-5-2-sph.yaml", ["sph.resolution=30"])
    st = solver.state
    rng = np.random.default_rng(3)
    u0 = 1e-3 * rng.standard_normal((st.n, 2))
    u0 -= (st.numpy("m")[:, None] * u0).sum(axis=0) / st.numpy("m").sum()
    st.load(u=u0, v_half=u0)
    solver.step(40)
    m, u = st.numpy("m"), st.numpy("u")
    momentum = (m[:, None] * u).sum(axis=0)
    scale = (m[:, None] * np.abs(u)).sum()
    assert scale > 0 and np.abs(momentum).max() / scale < 1e-12


def test_rkl2_viscous_stages_conserve_momentum_and_follow_the_explicit_bubble():
    """The (1, 100) bubble (ν_heavy 20.3 m²/s, viscous limit 20 × below the acoustic one at
    24²): the RKL2 kick (9 stages, 1/20 of the steps) conserves momentum to round-off, and its
    square relaxes as the explicit run's does (n = 4 shape moment and kinetic energy at 0.1 s;
    at 60² and 0.5 s the two agree to 4 digits, benchmarks/results/
    static-bubble-sph-1-100-rkl2-vs-explicit.md). A split "forces, then diffuse" step relaxed
    the shape ≈ 4 × too fast."""
    from taichi_flow.analysis.bubbles import shape_moment

    def shape_and_energy(solver):
        st = solver.state
        x, u, m, phase = (st.numpy(k) for k in ("x", "u", "m", "phase"))
        return shape_moment(x[phase == 1]), 0.5 * (m * (u ** 2).sum(1)).sum()

    sets = ["sph.resolution=24", "time.t_end=0.1"]
    runs = {}
    for scheme in ("explicit", "rkl2"):  # one at a time: backend.init resets the fields
        solver = sph_solver("static-bubble-1-100-sph.yaml",
                         sets + [f"sph.viscous_time_stepping={scheme}"])
        start = shape_and_energy(solver)[0]
        solver.step(solver.total_steps)
        runs[scheme] = (solver.setup.viscous_stages, solver.total_steps,
                        *shape_and_energy(solver))
    (stages_e, steps_e, a_e, ke_e), (stages_r, steps_r, a_r, ke_r) = runs.values()
    assert stages_r == 9 and stages_e == 0 and steps_e / steps_r > 19
    assert abs(start - a_e) > 0.03  # the square has relaxed measurably (0.042) ...
    assert abs(a_r - a_e) < 0.01 * abs(start - a_e)  # ... and both alike (0.2 %)
    assert ke_r == pytest.approx(ke_e, rel=5e-3)  # 0.05 %

    rkl2 = solver
    st = rkl2.state
    rng = np.random.default_rng(5)
    u0 = 1e-3 * rng.standard_normal((st.n, 2))
    st.load(u=u0, v_half=u0)
    m = st.numpy("m")
    p_before = (m[:, None] * u0).sum(axis=0)
    rkl2.step(20)
    u = st.numpy("u")
    p_after = (m[:, None] * u).sum(axis=0)
    assert np.abs(p_after - p_before).max() / (m[:, None] * np.abs(u)).sum() < 1e-12


def test_static_bubble_pressure_jump_short_run(tmp_path):
    case = load_case(CASES / "static-bubble-5-2-sph.yaml",
                     QUICK + ["sph.resolution=40", "time.t_end=0.6"])
    m = run(case, tmp_path, progress=False).summary["metrics"]
    # a 40² square relaxing for 0.6 s: within 10 % of Laplace already (60² at 1 s: 2.3 %)
    assert m["laplace_rel_error"] < 0.10, m
    assert m["spurious_capillary_number"] < 0.01


def test_multiphase_sph_rejects_what_it_does_not_have():
    with pytest.raises(CaseError, match="multiphase SPH supports fixed walls"):
        load_case(CASES / "layered-poiseuille-sph.yaml", [
            "boundaries.top={type: wall, velocity: [0.1, 0.0]}"])
    with pytest.raises(CaseError, match="sph.density: multiphase SPH uses the number-density"):
        load_case(CASES / "static-bubble-5-2-sph.yaml", ["sph.density=continuity"])


@pytest.mark.validation
def test_static_bubble_5_2_at_60(tmp_path):
    case = load_case(CASES / "static-bubble-5-2-sph.yaml", QUICK)
    m = run(case, tmp_path, progress=False).summary["metrics"]
    assert m["laplace_rel_error"] < 0.03, m


@pytest.mark.validation
def test_static_bubble_1_1_at_100_with_the_tension_pressure_floor(tmp_path):
    """(1, 1) at 100², 3 s: measured 0.35 % with p0 = k σ δ_flat (k = 2.5), 1.26 % with the
    thesis' p0 = B, 3.9 % with B/2 (the error grew with N before the floor), 431 s, 1 thread."""
    case = load_case(CASES / "static-bubble-1-1-sph.yaml", QUICK + ["sph.resolution=100"])
    m = run(case, tmp_path, progress=False).summary["metrics"]
    assert m["laplace_rel_error"] < 0.01, m


@pytest.mark.validation
def test_static_bubble_1000_1000_settled_at_60(tmp_path):
    """(1000, 1000) at 60², 12 s (μ_h R/σ = 9.6 s): measured 0.18 % (6.5 % at 1 s), 289 s."""
    case = load_case(CASES / "static-bubble-1000-1000-sph.yaml", QUICK)
    m = run(case, tmp_path, progress=False).summary["metrics"]
    assert m["laplace_rel_error"] < 0.02, m


@pytest.mark.validation
def test_layered_poiseuille_density_ratio_5(tmp_path):
    case = load_case(CASES / "layered-poiseuille-sph.yaml", QUICK)
    m = run(case, tmp_path, progress=False).summary["metrics"]
    assert m["profile_l2"] < 0.03, m


@pytest.mark.validation
def test_layered_poiseuille_density_ratio_100(tmp_path):
    case = load_case(CASES / "layered-poiseuille-100-10-sph.yaml", QUICK)
    m = run(case, tmp_path, progress=False).summary["metrics"]
    assert m["profile_l2"] < 0.03, m


def test_viscous_step_limit_uses_the_interface_pair_viscosity():
    """A light particle next to a viscous heavy phase diffuses with μ_harmonic/ρ_light."""
    case = load_case(CASES / "layered-poiseuille-100-10-sph.yaml")
    s = derive_sph(case)
    mu_pair = 2 * 0.1 * 0.01 / 0.11
    assert s.dt_limits["viscous"] == pytest.approx(0.125 * s.h**2 / (mu_pair / 1.0), rel=1e-9)


def test_interface_correction_pushes_unlike_phases_apart_and_only_there():
    sets = ["sph.resolution=30", "surface_tension=0.0"]
    plain = sph_solver("static-bubble-5-2-sph.yaml", sets)
    plain.step(1)
    a0, x, phase = plain.state.numpy("a"), plain.state.numpy("x"), plain.state.numpy("phase")
    pid0 = plain.state.numpy("pid")
    corrected = sph_solver("static-bubble-5-2-sph.yaml", sets + ["sph.interface_correction=auto"])
    assert corrected.setup.interface_epsilon == pytest.approx(0.33 / corrected.setup.h)
    corrected.step(1)
    a1 = corrected.state.numpy("a")[np.argsort(corrected.state.numpy("pid"))]
    a0 = a0[np.argsort(pid0)]
    x, phase = x[np.argsort(pid0)], phase[np.argsort(pid0)]
    da = a1 - a0
    centre = x[phase == 1].mean(axis=0)
    radial = ((x - centre) * da).sum(axis=1)
    touched = np.linalg.norm(da, axis=1) > 1e-9 * np.abs(a1).max()
    edge = np.abs(np.max(np.abs(x - centre), axis=1) - 0.165)
    assert not touched[edge > corrected.setup.support + corrected.setup.dp].any()
    # inside particles are pushed inwards, outside ones outwards: apart, across the interface
    assert (radial[touched & (phase == 1)] < 0).all()
    assert (radial[touched & (phase == 0)] > 0).all()
    m = corrected.state.numpy("m")[np.argsort(corrected.state.numpy("pid"))]
    assert np.abs((m[:, None] * da).sum(axis=0)).max() < 1e-12 * (m[:, None] * np.abs(da)).sum()


def test_shifting_keeps_particles_inside_the_walls_and_off_each_other():
    solver = sph_solver("layered-poiseuille-sph.yaml", ["sph.shifting=true"])
    solver.step(400)
    st = solver.state
    fluid = st.numpy("kind") == 0
    y = st.numpy("x")[fluid, 1]
    assert y.min() > 0.0 and y.max() < 0.1  # no fluid particle crossed a wall line
    # the shift really acted: the layers are sheared, and it stays small (≤ 0.1 Δp per step)
    assert np.abs(st.numpy("shift")[fluid]).max() <= 0.1 * solver.setup.dp * (1 + 1e-12)
    assert np.abs(st.numpy("shift")[fluid]).max() > 0.0
    x = st.numpy("x")[fluid]
    d = np.hypot(*(x[:, None, :] - x[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    assert d.min() > 0.5 * solver.setup.dp  # no two particles piled up


def test_wall_tension_follows_young_per_side():
    from taichi_flow.sph.solver import wall_contact_tension

    case = load_case(CASES / "contact-angle-sph.yaml", ["sph.resolution=30",
                                                         "boundaries.top.contact_angle=120"])
    solver = sph_solver("contact-angle-sph.yaml", ["sph.resolution=30",
                                                "boundaries.top.contact_angle=120"])
    layout = solver.layout
    sigma_wall = wall_contact_tension(case, layout, 1.88)
    bottom = (layout.kind != 0) & (layout.wall_normal[:, 1] == -1)
    top = (layout.kind != 0) & (layout.wall_normal[:, 1] == 1)
    np.testing.assert_allclose(sigma_wall[bottom], 1.88 * np.cos(np.radians(60.0)))
    np.testing.assert_allclose(sigma_wall[top], 1.88 * np.cos(np.radians(120.0)))
    assert (sigma_wall[layout.kind == 0] == 0).all() and solver.has_wetting
    solver.step(1)
    st = solver.state
    kind, tension = st.numpy("kind"), st.numpy("tension")
    x = st.numpy("x")
    wall_pi = np.abs(tension[kind != 0]).reshape(-1, 4).max(axis=1)
    # the bottom wall carries Π under the droplet's second fluid only (x outside [0.335, 0.665])
    xw = x[kind != 0][:, 0]
    yw = x[kind != 0][:, 1]
    under_drop = (yw < 0) & (xw > 0.335 + solver.setup.support) & \
        (xw < 0.665 - solver.setup.support)
    assert (wall_pi[under_drop] == 0).all()
    assert (wall_pi[(yw < 0) & (xw < 0.2)] > 0).any()


@pytest.mark.parametrize("angle, lower, upper", [
    (60.0, 40.0, 80.0), pytest.param(120.0, 100.0, 140.0, marks=pytest.mark.validation)])
def test_droplet_spreads_or_beads_towards_the_contact_angle(tmp_path, angle, lower, upper):
    case = load_case(CASES / "contact-angle-sph.yaml", QUICK + [
        "sph.resolution=40", "time.t_end=1.0", f"boundaries.bottom.contact_angle={angle}"])
    m = run(case, tmp_path, progress=False).summary["metrics"]
    assert lower < m["contact_angle_deg"] < upper, m  # from the 90° start towards θ


def test_solid_boxes_become_wetting_wall_particles():
    from taichi_flow.geometry import FLUID, NO_SLIP_WALL, SLIP_WALL, box_particles
    from taichi_flow.sph.solver import wall_contact_tension

    case = load_case(CASES / "capillary-rise-sph.yaml")
    s = derive_sph(case)
    layout = box_particles(case, s.dp, s.nx, s.ny, s.wall_layers)
    in_box = layout.solid_index >= 0
    assert in_box.sum() == 2 * 5 * 40  # two plates of 5 x 40 sites at Δp = 1 mm
    assert (layout.kind[in_box] == NO_SLIP_WALL).all()
    x, y = layout.positions.T
    for k, box in enumerate(case.solids):
        inside = (x > box.lower[0]) & (x < box.upper[0]) & (y > box.lower[1]) & \
            (y < box.upper[1])
        assert (layout.solid_index[inside] == k).all()
        assert not (layout.kind[inside] == FLUID).any()
    # nearest face: the first row inside the second plate's left face points into the plate
    row = in_box & np.isclose(x, 0.0255)
    np.testing.assert_allclose(layout.wall_normal[row], [[1.0, 0.0]] * row.sum())
    # side vector n_e / d, d the depth of the far face: 4.5 / 3.5 / 2.5 mm from the left face's
    # columns (the middle one's nearest face is the left), 3.5 / 4.5 mm from the right face's
    centre = in_box & (layout.solid_index == 1) & np.isclose(y, 0.0305)
    order = np.argsort(x[centre])
    np.testing.assert_allclose(layout.wall_side[centre][order][:, 0],
                               [1 / 0.0045, 1 / 0.0035, 1 / 0.0025, -1 / 0.0035, -1 / 0.0045])
    assert (layout.wall_side[~in_box] == 0).all()
    sigma = wall_contact_tension(case, layout, case.surface_tension)
    np.testing.assert_allclose(sigma[in_box], case.surface_tension * 0.5)
    assert (sigma[~in_box] == 0).all()  # top and bottom walls are neutral
    slippery = load_case(CASES / "capillary-rise-sph.yaml", [
        "solids=[{lower: [0.0, 0.01], upper: [0.005, 0.05], slip: true}]"])
    slip_layout = box_particles(slippery, s.dp, s.nx, s.ny, s.wall_layers)
    assert (slip_layout.kind[slip_layout.solid_index == 0] == SLIP_WALL).all()
    with pytest.raises(CaseError, match="solids.slip"):
        load_case(CASES / "capillary-rise-lbm.yaml", [
            "solids=[{lower: [0.0, 0.01], upper: [0.005, 0.05], slip: true}]"])


def test_solid_faces_off_the_particle_lattice_are_a_case_error():
    """90 across: Δp = 2/3 mm puts the 5 mm plates' faces on particle sites (a half-site shift
    that made the two gap faces differ); 60 and 84 across (Δp = 1, 5/7 mm) are on the lattice."""
    with pytest.raises(CaseError, match=r"solids\[0\] face at 0.005 m is not on the particle"):
        load_case(CASES / "capillary-rise-sph.yaml", ["sph.resolution=90"])
    load_case(CASES / "capillary-rise-sph.yaml", ["sph.resolution=84"])


def test_thin_plate_particles_take_their_own_sides_fluid(f64):
    """h = 2.5 Δp over the 5 Δp plates: every plate particle has fluid of both faces in its
    support, but its ghost velocity 2u_w − ⟨u⟩ averages its own face's fluid only: gap fluid
    moving up at 1 m/s, the rest at rest, gives −1 m/s on the gap faces and 0 on the others."""
    from taichi_flow.geometry import FLUID
    from taichi_flow.sph.solver import SPHSolver

    solver = SPHSolver(load_case(CASES / "capillary-rise-sph.yaml", ["sph.h_over_dp=2.5"]))
    st = solver.state
    x, kind = st.numpy("x"), st.numpy("kind")
    fluid = kind == FLUID
    gap = fluid & (x[:, 0] > 0.005) & (x[:, 0] < 0.025)
    u = st.u.to_numpy()
    u[: st.n][fluid] = 0.0
    u[: st.n][gap] = [0.0, 1.0]
    st.u.from_numpy(u)
    solver._fluid_state(st.n)
    ghost = st.numpy("u")
    mid = ~fluid & (x[:, 1] > 0.015) & (x[:, 1] < 0.045)  # clear of the plates' ends
    plate2 = mid & (x[:, 0] > 0.025) & (x[:, 0] < 0.03)
    gap_side, outer_side = plate2 & (x[:, 0] < 0.0276), plate2 & (x[:, 0] > 0.0276)
    assert gap_side.sum() == 3 * 30 and outer_side.sum() == 2 * 30
    np.testing.assert_allclose(ghost[gap_side], [[0.0, -1.0]] * gap_side.sum(), atol=1e-12)
    np.testing.assert_allclose(ghost[outer_side], 0.0, atol=1e-12)


def test_droplet_on_a_solid_box_moves_as_on_a_wall(f64):
    """A droplet at θ = 60° on a solid box filling the bottom wall_layers rows is the same particle
    system as on a wall with θ = 60° (box sites = ghost wall sites): fluid positions equal to
    1e-9 after 40 steps."""
    from taichi_flow.config import case_from_dict
    from taichi_flow.sph.solver import SPHSolver

    on_wall_case = load_case(CASES / "contact-angle-sph.yaml", ["sph.resolution=30"])
    base, layers = on_wall_case.model_dump(), derive_sph(on_wall_case).wall_layers
    lift = layers / 30
    boxed = {**base, "domain": {"size": [1.0, 1.0 + lift]},
             "boundaries": {**base["boundaries"], "bottom": {"type": "wall"}},
             "solids": [{"lower": [0.0, 0.0], "upper": [1.0, lift], "contact_angle": 60.0}],
             "second_fluid": {**base["second_fluid"], "regions": [
                 {**r, "lower": [r["lower"][0], r["lower"][1] + lift],
                  "upper": [r["upper"][0], r["upper"][1] + lift]}
                 for r in base["second_fluid"]["regions"]]},
             "sph": {**base["sph"], "resolution": 30 + layers}}
    def fluid_positions(snap):
        fluid = snap["fields"]["kind"] == 0
        return snap["positions"][fluid][np.argsort(snap["fields"]["id"][fluid])]

    moved = []
    for data in (base, boxed):
        solver = SPHSolver(case_from_dict(data, []))
        start = fluid_positions(solver.snapshot())
        solver.step(40)
        moved.append((start, fluid_positions(solver.snapshot())))
    (start, on_wall), (_, on_box) = moved
    assert on_wall.shape == on_box.shape
    assert np.abs(on_wall - start).max() > 1e-4 * 1 / 30  # the particles have moved
    np.testing.assert_allclose(on_box - [0.0, lift], on_wall, atol=1e-9)

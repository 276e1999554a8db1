"""Reference data and error metrics."""

from importlib.resources import files
from pathlib import Path

import numpy as np
import pytest

from taichi_flow.analysis import (
    GHIA_RE,
    convergence_order,
    ghia_errors,
    ghia_u,
    ghia_v,
    grid_line,
    poiseuille_velocity,
    relative_l2,
)

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize("re", GHIA_RE)
def test_ghia_tables(re):
    for table, doubtful_at in ((ghia_u, {10000: 0.5}), (ghia_v, {400: 0.9063})):
        coord, values, doubtful = table(re)
        assert coord.shape == values.shape == doubtful.shape == (17,)
        assert coord[0] == 1.0 and coord[-1] == 0.0
        assert values[-1] == 0.0
        assert values[0] == (1.0 if table is ghia_u else 0.0)
        assert np.all(np.diff(coord) < 0)
        expected = np.isclose(coord, doubtful_at[re]) if re in doubtful_at else np.zeros(17, bool)
        np.testing.assert_array_equal(doubtful, expected)
    assert ghia_u(10000)[1][8] == 0.03111
    assert ghia_v(400)[1][5] == -0.23827
    assert ghia_u(100)[1][1] == 0.84123 and ghia_v(1000)[1][6] == -0.42665


def test_ghia_bad_re():
    with pytest.raises(ValueError, match="100, 400, 1000, 10000"):
        ghia_u(3200)


@pytest.mark.parametrize("name", ["ghia1982_u.csv", "ghia1982_v.csv"])
def test_test_data_matches_package_data(name):
    package = (files("taichi_flow.analysis") / "data" / name).read_text(encoding="utf-8")
    assert (DATA / name).read_text(encoding="utf-8") == package


def test_relative_l2():
    assert relative_l2([3.0, 4.0], [3.0, 4.0]) == 0.0
    assert relative_l2([0.0, 0.0], [3.0, 4.0]) == 1.0
    assert relative_l2([3.0, 5.0], [3.0, 4.0]) == pytest.approx(0.2)
    with pytest.raises(ValueError):
        relative_l2([1.0], [0.0])


def test_poiseuille():
    y = np.linspace(0.0, 2.0, 5)
    u = poiseuille_velocity(y, height=2.0, body_accel=1e-3, nu=1e-6)
    assert u[0] == u[-1] == 0.0
    assert u[2] == pytest.approx(1e-3 / 2e-6 * 1.0)


def cavity_snapshot(n, re, lid=0.2, length=0.5, origin=(1.0, -0.5), zero=False):
    """Nodes at origin + (i + 1/2) L/N; u(y) and v(x) from the Ghia profiles.

    The piecewise-linear profiles have kinks at the Ghia points, which re-interpolation from the
    nodes cuts by O(1/N) (about 1.4e-2 at N = 200 for Re = 10000), hence the fine grid.
    """
    s = (np.arange(n) + 0.5) / n
    y, u_ref, _ = ghia_u(re)
    x, v_ref, _ = ghia_v(re)
    u = np.zeros((n, n, 2))
    if not zero:
        u[..., 0] = lid * np.interp(s, y[::-1], u_ref[::-1])[None, :]
        u[..., 1] = lid * np.interp(s, x[::-1], v_ref[::-1])[:, None]
    dx = length / n
    return {"kind": "grid", "time": 1.0, "step": 10,
            "origin": (origin[0] + dx / 2, origin[1] + dx / 2), "spacing": (dx, dx),
            "fields": {"rho": np.ones((n, n)), "p": np.zeros((n, n)), "u": u}}


@pytest.mark.parametrize("re", GHIA_RE)
def test_ghia_errors(re):
    kwargs = {"re": re, "lid_speed": 0.2, "length": 0.5, "origin": (1.0, -0.5)}
    errors = ghia_errors(cavity_snapshot(1000, re), **kwargs)
    assert set(errors) == {"ghia_l2_u", "ghia_l2_v", "ghia_l2_u_without_doubtful",
                           "ghia_l2_v_without_doubtful"}
    assert all(e < 1e-2 for e in errors.values())
    zero = ghia_errors(cavity_snapshot(1000, re, zero=True), **kwargs)
    assert all(e == 1.0 for e in zero.values())


def test_convergence_order():
    n = np.array([16, 32, 64, 128])
    assert convergence_order(n, 3.0 * n**-2.0) == pytest.approx(2.0, abs=1e-12)
    assert convergence_order(n, 0.7 / n) == pytest.approx(1.0, abs=1e-12)
    with pytest.raises(ValueError):
        convergence_order([16], [0.1])
    with pytest.raises(ValueError):
        convergence_order([16, 32], [0.1, 0.0])


def test_grid_line_linear_field():
    nx, ny, dx, dy = 10, 7, 0.1, 0.2
    x0, y0 = -0.3, 0.5
    x = x0 + dx * np.arange(nx)[:, None]
    y = y0 + dy * np.arange(ny)[None, :]
    u = np.stack([2.0 * x + 3.0 * y + 1.0, -x + 0.5 * y], axis=-1) * np.ones((nx, ny, 1))
    snap = {"kind": "grid", "time": 0.0, "step": 0, "origin": (x0, y0), "spacing": (dx, dy),
            "fields": {"u": u}}
    coords, values = grid_line(snap, 0, "x", 0.237)
    np.testing.assert_allclose(coords, y0 + dy * np.arange(ny))
    np.testing.assert_allclose(values, 2.0 * 0.237 + 3.0 * coords + 1.0)
    coords, values = grid_line(snap, 1, "y", 0.93)
    np.testing.assert_allclose(coords, x0 + dx * np.arange(nx))
    np.testing.assert_allclose(values, -coords + 0.5 * 0.93)
    with pytest.raises(ValueError):
        grid_line(snap, 0, "x", 5.0)


def test_self_convergence_order_recovers_second_order():
    """Profiles = smooth field + C/N²: the grids' own differences give order 2."""
    from taichi_flow.analysis.metrics import self_convergence_order

    def snapshot(n):
        x = (np.arange(n) + 0.5) / n
        X, Y = np.meshgrid(x, x, indexing="ij")
        u = np.stack([np.sin(np.pi * Y) + np.cos(3 * Y) / n**2,
                      np.sin(np.pi * X) + np.cos(2 * X) / n**2], axis=-1)
        return {"kind": "grid", "origin": (0.5 / n, 0.5 / n), "spacing": (1 / n, 1 / n),
                "fields": {"u": u}}

    ns = [50, 100, 200]
    su, sv = self_convergence_order([snapshot(n) for n in ns], ns, 100)
    assert abs(su - 2.0) < 0.1 and abs(sv - 2.0) < 0.1


def test_richardson_profiles_recover_the_limit():
    """p(N) = p_∞ + C/N^q on two grids extrapolates back to p_∞ for the given order."""
    from taichi_flow.analysis.metrics import richardson_profiles

    x = np.linspace(0.05, 0.95, 17)
    limit = {"u": np.sin(3 * x), "v": np.cos(2 * x)}
    orders = {"u": 1.2, "v": 2.0}

    def grid(n):
        return {k: limit[k] + np.exp(x) / n ** orders[k] for k in limit}

    got = richardson_profiles(grid(100), grid(200), 2.0, orders)
    for k in limit:
        np.testing.assert_allclose(got[k], limit[k], atol=1e-13)
        assert np.abs(grid(200)[k] - limit[k]).max() > 1e-6  # the fine grid alone is not it
    with pytest.raises(ValueError):
        richardson_profiles(grid(100), grid(200), 1.0, orders)
    with pytest.raises(ValueError):
        richardson_profiles(grid(100), grid(200), 2.0, {"u": -0.5, "v": 2.0})


def _capillary_case(method):
    from taichi_flow.config import load_case

    return load_case(Path(__file__).resolve().parents[1] / "cases" /
                     f"capillary-rise-{method}.yaml")


def test_capillary_rise_from_mean_heights_ignores_the_meniscus_shape():
    """Channels filled to z* + J/D (J = 2σ cos θ / (Δρ g)) under zero-mean wavy menisci: the
    mean-height rise is Jurin's to round-off, while the centre heights are off by the waves."""
    from taichi_flow.analysis.bubbles import capillary_rise_errors

    case = _capillary_case("lbm")
    cr = case.analysis.capillary_rise
    dx, (lx, ly) = 0.0005, case.domain.size
    xc, yc = (np.arange(round(lx / dx)) + 0.5) * dx, (np.arange(round(ly / dx)) + 0.5) * dx
    jurin = 2 * case.surface_tension * 0.5 / (1.0 * abs(case.body_force[1]))
    level = np.full_like(xc, 0.012)  # z*, the level below the plates
    for (x0, x1), amplitude in ((cr.gap, 0.002), (cr.outer, -0.003)):
        inside = (xc > x0) & (xc < x1)
        level[inside] += jurin / (x1 - x0) + amplitude * np.cos(2 * np.pi * (xc[inside] - x0)
                                                                / (x1 - x0))
    phase = np.clip((level[:, None] - (yc[None, :] - 0.5 * dx)) / dx, 0.0, 1.0)
    snap = {"kind": "grid", "origin": (0.5 * dx, 0.5 * dx), "spacing": (dx, dx),
            "fields": {"phase": phase}}
    m = capillary_rise_errors(snap, case)
    assert m["jurin_rise"] == pytest.approx(jurin * (1 / 0.02 - 1 / 0.07))
    assert m["jurin_rel_error"] < 1e-12
    assert m["meniscus_rel_error"] > 0.3  # centre heights: −2 mm − 3 mm of waves on 7.1 mm


def test_capillary_rise_with_neutral_plates_expects_no_rise():
    """Plates without a contact angle (a U-tube check with σ = 0) are neutral: Jurin's rise is 0,
    the mean heights are still measured, and no relative error is defined."""
    from taichi_flow.analysis.bubbles import capillary_rise_errors

    case = _capillary_case("lbm")
    case = case.model_copy(update={"solids": [s.model_copy(update={"contact_angle": None})
                                              for s in case.solids]})
    dx, (lx, ly) = 0.0005, case.domain.size
    yc = (np.arange(round(ly / dx)) + 0.5) * dx
    phase = np.repeat((yc < 0.02)[None, :].astype(float), round(lx / dx), axis=0)
    snap = {"kind": "grid", "origin": (0.5 * dx, 0.5 * dx), "spacing": (dx, dx),
            "fields": {"phase": phase}}
    m = capillary_rise_errors(snap, case)
    assert m["jurin_rise"] == 0.0 and m["jurin_rel_error"] is None
    assert m["capillary_mean_height_gap"] == pytest.approx(0.02)
    assert m["capillary_rise"] == pytest.approx(0.0, abs=1e-12)


def test_capillary_mean_height_of_particles_counts_their_volumes():
    """Particle snapshot: the liquid area of a channel is Σ m/ρ = Σ ρ0 Δp²/ρ; a top row with
    ρ = ρ0/f counts as f of a row."""
    from taichi_flow.analysis.bubbles import channel_mean_height

    dp, rho0 = 0.001, 2.0
    xs = (np.arange(20) + 0.5) * dp + 0.005  # the 2 cm gap
    rows = (np.arange(12) + 0.5) * dp + 0.01  # 12 rows above the plates' bottom
    x, y = (a.ravel() for a in np.meshgrid(xs, rows, indexing="ij"))
    rho = np.full(x.shape, rho0)
    rho[np.isclose(y, rows[-1])] = rho0 / 0.25  # the top row holds a quarter row of liquid
    snap = {"kind": "particles", "positions": np.column_stack([x, y]), "spacing": dp,
            "fields": {"kind": np.zeros(x.shape, int), "phase": np.ones(x.shape),
                       "rho": rho}}
    h = channel_mean_height(snap, (0.005, 0.025), (0.01, 0.05), rho0)
    assert h == pytest.approx(0.01 + 11.25 * dp, rel=1e-12)


@pytest.mark.parametrize("theta", [30.0, 60.0, 90.0, 120.0, 150.0])
def test_contact_angle_of_an_exact_cap(theta):
    """A circular cap of the contact-angle case's area with a tanh interface (width 1.5 nodes)
    on the bottom wall of a 100² grid: the fitted angle is the cap's to 0.1°."""
    from taichi_flow.analysis.bubbles import contact_angle_from_droplet

    n = 100
    dx = 1.0 / n
    x = (np.arange(n) + 0.5) * dx
    X, Y = np.meshgrid(x, x, indexing="ij")
    t = np.radians(theta)
    radius = np.sqrt(0.33 * 0.165 / (t - np.sin(t) * np.cos(t)))
    r = np.hypot(X - 0.5, Y + radius * np.cos(t))
    snap = {"kind": "grid", "origin": (0.5 * dx, 0.5 * dx), "spacing": (dx, dx),
            "fields": {"phase": 0.5 * (1.0 + np.tanh((radius - r) / (1.5 * dx)))}}
    got = contact_angle_from_droplet(snap, "bottom", (1.0, 1.0))
    assert got["contact_angle_deg"] == pytest.approx(theta, abs=0.1)
    assert got["droplet_radius"] == pytest.approx(radius, rel=2e-3)


def test_dam_break_errors_recover_a_release_delay():
    from types import SimpleNamespace

    from taichi_flow.analysis.references import martin_moyce
    from taichi_flow.simulation import dam_break_errors

    t_ref, z_ref = martin_moyce()
    a, g = 0.5, 9.81
    scale = np.sqrt(2.0 * g / a)
    case = SimpleNamespace(body_force=(0.0, -g), analysis=SimpleNamespace(
        dam_break=SimpleNamespace(column_width=a, until=3.0)))
    # a model front that is the experiment's started ΔT = 0.25 earlier (Z = 1 before the start)
    times = np.linspace(0.0, 4.0 / scale, 400)
    fronts = a * np.interp(times * scale + 0.25, np.r_[0.0, t_ref], np.r_[1.0, z_ref])
    history = [{"time": t, "front_x": x} for t, x in zip(times, fronts, strict=True)]
    m = dam_break_errors(case, history)
    assert m["front_points"] == 4 and m["front_rel_error"] > 0.05
    assert m["front_release_delay_T"] == pytest.approx(0.25, abs=0.006)
    assert m["front_rel_error_delayed"] < 2e-3

"""Static-bubble analysis: Laplace pressure jump and spurious currents (thesis §4.3.3).

Works on a grid snapshot with the ``phase`` field (volume fraction of ``fluid``; the bubble is the
second fluid). The radius is measured, R = √(A/π) with A the second fluid's area Σ(1 − phase)Δx²;
the jump is the mean pressure over r < R/2 minus the mean over r > 1.5 R (the far field), compared
with Laplace's law in 2D, Δp = σ/R.
"""

from __future__ import annotations

import numpy as np


def _particle_laplace(snapshot: dict) -> tuple[float, float, float]:
    """(Δp, R, max |u|) of a particle snapshot: R from the second fluid's area N Δp², Δp from
    the mean pressures of second-fluid particles within R/2 of its centroid and of fluid
    particles beyond 1.5 R."""
    fields = snapshot["fields"]
    fluid = np.asarray(fields["kind"]) == 0
    second = fluid & (np.asarray(fields["phase"]) < 0.5)
    x = np.asarray(snapshot["positions"], dtype=np.float64)
    p = np.asarray(fields["p"], dtype=np.float64)
    radius = float(np.sqrt(second.sum() * snapshot["spacing"] ** 2 / np.pi))
    r = np.hypot(*(x - x[second].mean(axis=0)).T)
    dp = float(p[second & (r < 0.5 * radius)].mean() - p[fluid & ~second &
                                                         (r > 1.5 * radius)].mean())
    speed = np.hypot(*np.asarray(fields["u"], dtype=np.float64)[fluid].T)
    return dp, radius, float(speed.max())


def shape_moment(positions: np.ndarray) -> float:
    """⟨r⁴ cos 4φ⟩/⟨r⁴⟩ of a bubble's particle positions about their centroid: the n = 4 shape
    mode of the square relaxing (−0.45 for the lattice square, 0 for a circle)."""
    d = np.asarray(positions, dtype=np.float64)
    d = d - d.mean(axis=0)
    r4, phi = np.hypot(*d.T) ** 4, np.arctan2(d[:, 1], d[:, 0])
    return float(np.mean(r4 * np.cos(4 * phi)) / np.mean(r4))


def laplace_errors(snapshot: dict, sigma: float, viscosity: float, density: float) -> dict:
    if snapshot["kind"] == "particles":
        dp, radius, u_max = _particle_laplace(snapshot)
        expected = sigma / radius
        return {"laplace_rel_error": abs(dp - expected) / expected, "laplace_dp": dp,
                "laplace_dp_expected": expected, "bubble_radius": radius,
                "spurious_u_max": u_max,
                "spurious_capillary_number": u_max * viscosity * density / sigma}
    fields = snapshot["fields"]
    second = 1.0 - np.asarray(fields["phase"], dtype=np.float64)
    p = np.asarray(fields["p"], dtype=np.float64)
    (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
    nx, ny = second.shape
    X, Y = np.meshgrid(x0 + dx * np.arange(nx), y0 + dy * np.arange(ny), indexing="ij")
    area = second.sum() * dx * dy
    xc, yc = (second * X).sum() / second.sum(), (second * Y).sum() / second.sum()
    radius = float(np.sqrt(area / np.pi))
    r = np.hypot(X - xc, Y - yc)
    dp = float(p[r < 0.5 * radius].mean() - p[r > 1.5 * radius].mean())
    expected = sigma / radius
    speed = np.hypot(*np.moveaxis(np.asarray(fields["u"], dtype=np.float64), -1, 0))
    u_max = float(speed.max())
    return {"laplace_rel_error": abs(dp - expected) / expected, "laplace_dp": dp,
            "laplace_dp_expected": expected, "bubble_radius": radius,
            "spurious_u_max": u_max,
            "spurious_capillary_number": u_max * viscosity * density / sigma}


def interface_points(snapshot: dict, level: float = 0.5) -> np.ndarray:
    """Points where the phase field crosses ``level`` along grid rows and columns, (n, 2)."""
    phase = np.asarray(snapshot["fields"]["phase"], dtype=np.float64)
    (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
    pts = []
    for axis in (0, 1):
        a, b = (phase[:-1, :], phase[1:, :]) if axis == 0 else (phase[:, :-1], phase[:, 1:])
        i, j = np.nonzero((a - level) * (b - level) < 0)
        frac = (level - a[i, j]) / (b[i, j] - a[i, j])
        xs = x0 + dx * (i + (frac if axis == 0 else 0.0))
        ys = y0 + dy * (j + (frac if axis == 1 else 0.0))
        pts.append(np.column_stack([xs, ys]))
    return np.concatenate(pts)


def contact_angle_from_droplet(snapshot: dict, wall: str, domain_size) -> dict:
    """Angle of a droplet of ``fluid`` sitting on ``wall``, measured through the droplet.

    A circle (Kåsa least squares) is fitted to the interface points more than three spacings
    from the wall; with d the signed distance of its centre from the wall line (positive into the
    fluid), cos θ = −d / R (θ = 90° for a centre on the wall). Particle snapshots are read
    through their phase on a grid of one particle spacing (analysis.particles.particle_grid).
    """
    if snapshot["kind"] == "particles":
        from .particles import particle_grid

        snapshot = particle_grid(snapshot, domain_size)
    pts = interface_points(snapshot)
    lx, ly = domain_size
    h = snapshot["spacing"][0]
    # coordinates (s along the wall, n normal into the fluid)
    s, n = {"bottom": (pts[:, 0], pts[:, 1]), "top": (pts[:, 0], ly - pts[:, 1]),
            "left": (pts[:, 1], pts[:, 0]), "right": (pts[:, 1], lx - pts[:, 0])}[wall]
    keep = n > 3 * h
    s, n = s[keep], n[keep]
    A = np.column_stack([2 * s, 2 * n, np.ones_like(s)])
    (cs, cn, c), *_ = np.linalg.lstsq(A, s**2 + n**2, rcond=None)
    radius = float(np.sqrt(c + cs**2 + cn**2))
    theta = float(np.degrees(np.arccos(np.clip(-cn / radius, -1.0, 1.0))))
    return {"contact_angle_deg": theta, "droplet_radius": radius,
            "interface_points": int(keep.sum())}


def tip_heights(snapshot: dict) -> tuple[float, float]:
    """Rayleigh–Taylor tips: (highest point of the second fluid, lowest point of ``fluid``).

    With ``fluid`` heavy on top, the first is the bubble tip and the second the spike tip;
    heights come from the phase = ½ crossings along each column; for particles they are the
    highest second-fluid and lowest fluid particle (± Δp/2, their share of the interface gap).
    """
    if snapshot["kind"] == "particles":
        f = snapshot["fields"]
        fluid = np.asarray(f["kind"]) == 0
        second = fluid & (np.asarray(f["phase"]) < 0.5)
        y = np.asarray(snapshot["positions"], dtype=np.float64)[:, 1]
        half = 0.5 * snapshot["spacing"]
        return float(y[second].max() + half), float(y[fluid & ~second].min() - half)
    pts = interface_points(snapshot)
    return float(pts[:, 1].max()), float(pts[:, 1].min())


def _side_column(arr: np.ndarray, side: str) -> np.ndarray:
    return {"left": arr[0], "right": arr[-1], "bottom": arr[:, 0], "top": arr[:, -1]}[side]


def inlet_outlet_errors(snapshot: dict, boundaries) -> dict:
    """Velocity error per phase on the velocity side and pressure error on the pressure side.

    Nodes within the mixed interface (0.1 < phase < 0.9) are left out; errors are the largest
    relative deviations over the remaining nodes of the side (thesis Tab. 4.2 check). Pressures
    are absolute (gauge + the reference pressure of the snapshot).
    """
    f = snapshot["fields"]
    phase = np.asarray(f["phase"], dtype=np.float64)
    u = np.asarray(f["u"], dtype=np.float64)
    p_abs = np.asarray(f["p"], dtype=np.float64) + float(snapshot.get("reference_pressure", 0))
    rho = np.asarray(f["rho"], dtype=np.float64)
    h = snapshot["spacing"][0]
    out = {}
    fluxes = {}
    for side in ("left", "right", "bottom", "top"):
        bc = getattr(boundaries, side)
        ph = _side_column(phase, side)
        if bc.type in ("velocity", "pressure"):
            normal = 0 if side in ("left", "right") else 1
            sign = 1.0 if side in ("left", "bottom") else -1.0  # inward
            fluxes[bc.type] = float(sign * (_side_column(rho * u[..., normal], side)).sum() * h)
        if bc.type == "velocity":
            normal = 0 if side in ("left", "right") else 1
            un = _side_column(u[..., normal], side)
            errors = {}
            for name, mask, target in (
                    ("fluid", ph > 0.9, bc.velocity[normal]),
                    ("second_fluid", ph < 0.1, (bc.second_fluid_velocity or bc.velocity)[normal])):
                if mask.any() and target != 0:
                    errors[name] = float(np.abs(un[mask] / target - 1.0).max())
            for name, e in errors.items():
                out[f"inlet_u_rel_error_{name}"] = e
            if errors:
                out["inlet_u_rel_error"] = max(errors.values())
        elif bc.type == "pressure":
            target = bc.pressure + float(snapshot.get("reference_pressure", 0))
            pure = (ph > 0.9) | (ph < 0.1)
            pc = _side_column(p_abs, side)
            out["outlet_p_rel_error"] = float(np.abs(pc[pure] / target - 1.0).max())
            out["outlet_p_rel_error_mean"] = float(abs(pc.mean() / target - 1.0))
    if len(fluxes) == 2:  # steady state: what comes in goes out (kg/s per m of depth)
        inflow, outflow = fluxes["velocity"], -fluxes["pressure"]
        out.update({"mass_flux_in": inflow, "mass_flux_out": outflow,
                    "mass_flux_balance_rel": abs(outflow - inflow) / abs(inflow)})
    return out


def meniscus_height(snapshot: dict, x: float) -> float:
    """Height of the highest phase = ½ crossing (fluid below, second fluid above) in the grid
    column nearest to x."""
    phase = np.asarray(snapshot["fields"]["phase"], dtype=np.float64)
    (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
    col = phase[int(round((x - x0) / dx))]
    below, above = col[:-1], col[1:]
    j = np.nonzero((below >= 0.5) & (above < 0.5))[0]
    if len(j) == 0:
        return float("nan")
    j = j[-1]
    return float(y0 + dy * (j + (below[j] - 0.5) / (below[j] - above[j])))


def channel_mean_height(snapshot: dict, x_range, y_range, density: float) -> float:
    """Mean height of ``fluid`` (rest density ``density``) in a vertical channel: the lower end
    of ``y_range`` plus the fluid's area inside the channel over its width. Grid snapshots: the
    phase (clipped to [0, 1]) summed over the cells inside the ranges; particle snapshots: the
    volumes m/ρ = ρ0 Δp²/ρ of the ``fluid`` particles inside them."""
    if snapshot["kind"] == "particles":
        f = snapshot["fields"]
        x, y = np.asarray(snapshot["positions"], dtype=np.float64).T
        inside = (np.asarray(f["kind"]) == 0) & (np.asarray(f["phase"]) >= 0.5) & \
            (x > x_range[0]) & (x < x_range[1]) & (y > y_range[0]) & (y < y_range[1])
        area = (density * float(snapshot["spacing"]) ** 2 /
                np.asarray(f["rho"], dtype=np.float64)[inside]).sum()
        return float(y_range[0] + area / (x_range[1] - x_range[0]))
    phase = np.clip(np.asarray(snapshot["fields"]["phase"], dtype=np.float64), 0.0, 1.0)
    (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
    xc = x0 + dx * np.arange(phase.shape[0])
    yc = y0 + dy * np.arange(phase.shape[1])
    cols = (xc > x_range[0]) & (xc < x_range[1])
    rows = (yc > y_range[0]) & (yc < y_range[1])
    if not cols.any() or not rows.any():
        return float("nan")
    y_lo = yc[rows][0] - 0.5 * dy
    return float(y_lo + phase[np.ix_(cols, rows)].sum(axis=1).mean() * dy)


def capillary_rise_errors(snapshot: dict, case) -> dict:
    """Capillary rise in two connected vertical channels against Jurin's law.

    In 2D the vertical force balance on the liquid of a channel of width D is exact at any Bond
    number: Δρ g D (h̄ − z*) = 2σ cos θ, with h̄ the liquid area per width and z* the level where
    the two phases' hydrostatic pressures meet — the same z* for both channels, since their
    liquids and gases are connected. Hence h̄_gap − h̄_outer = 2σ cos θ / (Δρ g)(1/D_gap −
    1/D_outer), ``jurin_rel_error``. Meniscus heights at the channel centres (Jurin's law only
    for D ≪ the capillary length) are reported too. θ of the solids, through ``fluid`` (90°, no
    rise, if none sets one); the mean heights are taken over the vertical span that all solids
    with an angle share (the plates; all solids if none has one).
    """
    cr = case.analysis.capillary_rise
    plates = [s for s in case.solids if s.contact_angle is not None] or list(case.solids)
    theta = 90.0 if plates[0].contact_angle is None else plates[0].contact_angle  # neutral
    span = (max(s.lower[1] for s in plates), min(s.upper[1] for s in plates))
    d_gap, d_out = cr.gap[1] - cr.gap[0], cr.outer[1] - cr.outer[0]
    grid = snapshot
    if snapshot["kind"] == "particles":
        from .particles import particle_grid

        grid = particle_grid(snapshot, case.domain.size)
    h_gap = meniscus_height(grid, 0.5 * (cr.gap[0] + cr.gap[1]))
    h_out = meniscus_height(grid, 0.5 * (cr.outer[0] + cr.outer[1]))
    mean_gap = channel_mean_height(snapshot, cr.gap, span, case.fluid.density)
    mean_out = channel_mean_height(snapshot, cr.outer, span, case.fluid.density)
    drho = case.fluid.density - case.second_fluid.density
    g = float(np.hypot(*case.body_force))
    cos = 0.0 if theta == 90.0 else float(np.cos(np.radians(theta)))
    jurin = 2 * case.surface_tension * cos / (drho * g)
    expected = jurin * (1 / d_gap - 1 / d_out)
    rise = mean_gap - mean_out

    def relative(value):  # none at θ = 90°, where Jurin's rise is 0
        return float(abs(value - expected) / abs(expected)) if expected != 0.0 else None

    return {"capillary_height_gap": h_gap, "capillary_height_outer": h_out,
            "capillary_mean_height_gap": mean_gap, "capillary_mean_height_outer": mean_out,
            "capillary_rise": rise, "meniscus_rise": h_gap - h_out,
            "jurin_rise": float(expected), "jurin_height_gap": float(jurin / d_gap),
            "jurin_rel_error": relative(rise), "meniscus_rel_error": relative(h_gap - h_out)}

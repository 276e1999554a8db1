"""Fields of a particle snapshot sampled at arbitrary points (SPH Shepard interpolation).

⟨A⟩(x) = Σ_b A_b V_b W(x − x_b) / Σ_b V_b W(x − x_b) with V_b = m_b/ρ_b ≈ 1/Θ_b, over every
particle, walls included: a wall particle carries the ghost velocity the solver used, so near a
no-slip wall the interpolant sees the wall's mirrored field rather than a truncated support.
"""

from __future__ import annotations

import numpy as np

from ..sph.kernels import kernel_value, spec


def shepard_sample(snapshot: dict, points, field: str) -> np.ndarray:
    """``field`` at ``points`` (k, 2) of a particle snapshot; shape (k,) or (k, 2)."""
    pos = np.asarray(snapshot["positions"], dtype=np.float64)
    values = np.asarray(snapshot["fields"][field], dtype=np.float64)
    rho = np.asarray(snapshot["fields"]["rho"], dtype=np.float64)
    h, kernel = float(snapshot["smoothing_length"]), snapshot["kernel"]
    volume = 1.0 / rho  # mass is uniform in a single-phase run, so ρ ∝ Θ and V ∝ 1/ρ
    points = np.atleast_2d(np.asarray(points, dtype=np.float64))
    reach = spec(kernel).support * h
    out = np.empty((len(points),) + values.shape[1:])
    for k, x in enumerate(points):
        d = pos - x
        near = np.abs(d[:, 0]) < reach
        near &= np.abs(d[:, 1]) < reach
        w = kernel_value(kernel, np.hypot(*d[near].T), h) * volume[near]
        if w.sum() <= 0:
            raise ValueError(f"no particle within κh of point {x.tolist()}")
        out[k] = np.tensordot(w, values[near], axes=1) / w.sum()
    return out


def particle_grid(snapshot: dict, domain_size) -> dict:
    """A grid snapshot of the fluid particles' phase (1 = fluid, 0 = second fluid), velocity and
    pressure on cells of one particle spacing over the domain: each particle counts in its cell,
    then a 3 × 3 binomial smoothing ([1, 2, 1] ⊗ [1, 2, 1], wrapped across periodic sides)
    fills the cells a particle left; a cell with no particle in reach gets the mean of the
    field. Lets the grid analyses (interface points, contact angle, slug statistics) read SPH
    runs."""
    f = snapshot["fields"]
    fluid = np.asarray(f["kind"]) == 0
    x = np.asarray(snapshot["positions"], dtype=np.float64)[fluid]
    dp = float(snapshot["spacing"])
    nx, ny = (max(1, int(round(length / dp))) for length in domain_size)
    periodic = snapshot.get("periodic", (False, False))
    ix = np.clip((x[:, 0] / dp).astype(int), 0, nx - 1)
    iy = np.clip((x[:, 1] / dp).astype(int), 0, ny - 1)
    u = np.asarray(f["u"], dtype=np.float64)[fluid]
    sources = {"phase": np.asarray(f["phase"], dtype=np.float64)[fluid],
               "ux": u[:, 0], "uy": u[:, 1], "p": np.asarray(f["p"], dtype=np.float64)[fluid]}
    weights = np.outer([1.0, 2.0, 1.0], [1.0, 2.0, 1.0])

    def smoothed(values):
        binned = np.zeros((nx, ny))
        np.add.at(binned, (ix, iy), values)
        padded = np.pad(binned, 1, mode="constant")
        if periodic[0]:
            padded[0, 1:-1], padded[-1, 1:-1] = binned[-1], binned[0]
        if periodic[1]:
            padded[1:-1, 0], padded[1:-1, -1] = binned[:, -1], binned[:, 0]
        out = np.zeros((nx, ny))
        for a in range(3):
            for b in range(3):
                out += weights[a, b] * padded[a:a + nx, b:b + ny]
        return out

    count = smoothed(np.ones(len(x)))
    grid = {}
    for name, values in sources.items():
        with np.errstate(invalid="ignore", divide="ignore"):
            field = np.where(count > 0, smoothed(values) / count, np.nan)
        grid[name] = np.where(np.isnan(field), np.nanmean(field), field)
    return {"kind": "grid", "time": snapshot["time"], "origin": (0.5 * dp, 0.5 * dp),
            "spacing": (dp, dp), "reference_pressure": snapshot.get("background_pressure", 0.0),
            "fields": {"phase": grid["phase"], "p": grid["p"],
                       "u": np.stack([grid["ux"], grid["uy"]], axis=-1)}}


def buffer_check_errors(history: list[dict], settle_fraction: float = 0.5) -> dict:
    """The thesis §4.2 inlet/outlet check from an SPH run's diagnostics rows (one per output).

    Each row holds the mean u_x per phase of the fluid within κh of the inlet over its
    prescribed value and the mean p within κh of the outlet over p^p (SPHSolver diagnostics).
    Over the outputs after the first ``settle_fraction`` of the run (the start from rest and the
    adjustment of the layers; measured in the thesis §4.2 check: stationary after ≈ 15 s of 30):
    largest and mean relative errors, the particle-count range over its mean, and the share of
    the inflowing fluid mass that did not leave (0 in a stationary state). Same metric names as
    the grid version (analysis.bubbles.inlet_outlet_errors).
    """
    rows = [r for r in history if "outlet_p_ratio" in r]
    if not rows:
        return {}
    t_end = rows[-1]["time"]
    tail = [r for r in rows if r["time"] >= settle_fraction * t_end] or rows[-1:]
    out = {}
    inlet = {}
    for name in ("fluid", "second_fluid"):
        ratios = np.array([r.get(f"inlet_u_ratio_{name}", np.nan) for r in tail], float)
        if np.isfinite(ratios).any():
            err = np.abs(ratios[np.isfinite(ratios)] - 1.0)
            inlet[name] = float(err.max())
            out[f"inlet_u_rel_error_{name}"] = inlet[name]
            out[f"inlet_u_rel_error_mean_{name}"] = float(np.abs(np.nanmean(ratios) - 1.0))
    if inlet:
        out["inlet_u_rel_error"] = max(inlet.values())
    p = np.array([r["outlet_p_ratio"] for r in tail], float)
    p = p[np.isfinite(p)]
    if len(p):
        out["outlet_p_rel_error"] = float(np.abs(p - 1.0).max())
        out["outlet_p_rel_error_mean"] = float(abs(p.mean() - 1.0))
    count = np.array([r["fluid_particles"] for r in tail], float)
    out["fluid_particles_rel_range"] = float((count.max() - count.min()) / count.mean())
    first, last = tail[0], tail[-1]
    inflow = last["mass_in"] - first["mass_in"]
    if len(tail) > 1 and inflow:
        outflow = last["mass_out"] - first["mass_out"]
        dt = last["time"] - first["time"]
        out.update({"mass_flux_in": inflow / dt, "mass_flux_out": outflow / dt,
                    "mass_flux_balance_rel": float(abs(inflow - outflow) / abs(inflow))})
    out["check_window_s"] = [float(first["time"]), float(last["time"])]
    return out

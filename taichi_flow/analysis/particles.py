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

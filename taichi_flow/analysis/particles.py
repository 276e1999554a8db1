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


def phase_grid(snapshot: dict, domain_size) -> dict:
    """A grid snapshot of the fluid particles' phase (1 = fluid, 0 = second fluid) on cells of
    one particle spacing over the domain: each particle counts in its cell, then a 3 × 3
    binomial smoothing ([1, 2, 1] ⊗ [1, 2, 1], periodic wrap ignored) fills the cells a
    particle left; cells with no particle in reach are NaN. Lets the grid analyses (interface
    points, contact angle) read SPH runs."""
    f = snapshot["fields"]
    fluid = np.asarray(f["kind"]) == 0
    x = np.asarray(snapshot["positions"], dtype=np.float64)[fluid]
    phase = np.asarray(f["phase"], dtype=np.float64)[fluid]
    dp = float(snapshot["spacing"])
    nx, ny = (max(1, int(round(length / dp))) for length in domain_size)
    ix = np.clip((x[:, 0] / dp).astype(int), 0, nx - 1)
    iy = np.clip((x[:, 1] / dp).astype(int), 0, ny - 1)
    count = np.zeros((nx + 2, ny + 2))
    total = np.zeros((nx + 2, ny + 2))
    np.add.at(count, (ix + 1, iy + 1), 1.0)
    np.add.at(total, (ix + 1, iy + 1), phase)
    weights = np.outer([1.0, 2.0, 1.0], [1.0, 2.0, 1.0])
    c_s = np.zeros((nx, ny))
    t_s = np.zeros((nx, ny))
    for a in range(3):
        for b in range(3):
            c_s += weights[a, b] * count[a:a + nx, b:b + ny]
            t_s += weights[a, b] * total[a:a + nx, b:b + ny]
    with np.errstate(invalid="ignore", divide="ignore"):
        values = np.where(c_s > 0, t_s / c_s, np.nan)
    return {"kind": "grid", "time": snapshot["time"], "origin": (0.5 * dp, 0.5 * dp),
            "spacing": (dp, dp), "fields": {"phase": values}}

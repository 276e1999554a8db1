"""Static-bubble analysis: Laplace pressure jump and spurious currents (thesis §4.3.3).

Works on a grid snapshot with the ``phase`` field (volume fraction of ``fluid``; the bubble is the
second fluid). The radius is measured, R = √(A/π) with A the second fluid's area Σ(1 − phase)Δx²;
the jump is the mean pressure over r < R/2 minus the mean over r > 1.5 R (the far field), compared
with Laplace's law in 2D, Δp = σ/R.
"""

from __future__ import annotations

import numpy as np


def laplace_errors(snapshot: dict, sigma: float, viscosity: float, density: float) -> dict:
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

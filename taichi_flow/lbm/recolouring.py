"""Latva-Kokko recolouring (Q^k)^(3) (thesis eq. 3.12.26; Latva-Kokko & Rothman 2005,
Leclaire 2012).

f_i^r = (ρ_r/ρ) f_i + β (ρ_r ρ_b/ρ²) cos φ_i f_i^{eq,0},  f_i^b = f_i − f_i^r, with
f_i^{eq,0} = Σ_k ρ_k φ_i^k and cos φ_i = e_i·F/(|e_i||F|). Keeps each colour's mass (φ_i is even in
e_i) and f^r + f^b = f; β sets the interface width. The separation term has the size
β ρ_r ρ_b/ρ² f^{eq,0} whatever |F|: only F = 0 exactly (or one colour alone) switches it off, so
where both colours meet at a small gradient (a saddle of ψ in a film between two bubbles) the
direction F/|F| amplifies round-off; an optional floor, F/max(|F|, floor), bounds that gain
(benchmarks/results/recolouring-direction-floor.md).
"""

from __future__ import annotations

import math
import warnings

from .lattice import EX, EY

# 1/|e_i| (1 at rest), so that the nine calls of a node share one reciprocal of |F|
INVERSE_LINK_LENGTH = tuple(1.0 / (math.hypot(ex, ey) or 1.0)
                            for ex, ey in zip(EX, EY, strict=True))


def recoloured_red_i(i: int, f_i, rho_r, rho_b, fx, fy, fnorm, beta: float, phi_r: tuple,
                     phi_b: tuple, floor: float = 0.0):
    """The red part of the colour-blind population f_i after recolouring; with ``floor`` > 0
    the direction is F / max(|F|, floor) (compile-time; lbm.colour_gradient.direction_floor)."""
    rho = rho_r + rho_b
    norm = fnorm + 1e-30
    if floor > 0.0:
        norm = 0.5 * (fnorm + floor + abs(fnorm - floor))  # max(|F|, floor) without a branch
    cos_phi = (EX[i] * fx + EY[i] * fy) * INVERSE_LINK_LENGTH[i] * (1.0 / norm)
    feq0 = rho_r * phi_r[i] + rho_b * phi_b[i]
    return rho_r / rho * f_i + beta * rho_r * rho_b / (rho * rho) * cos_phi * feq0


warnings.filterwarnings("ignore",
                        message=r'.*Calling non-taichi function "(\w+\.)?recoloured_red_i"')

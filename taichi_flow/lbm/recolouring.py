"""Latva-Kokko recolouring (Q^k)^(3) (thesis eq. 3.12.26; Latva-Kokko & Rothman 2005,
Leclaire 2012).

f_i^r = (ρ_r/ρ) f_i + β (ρ_r ρ_b/ρ²) cos φ_i f_i^{eq,0},  f_i^b = f_i − f_i^r, with
f_i^{eq,0} = Σ_k ρ_k φ_i^k and cos φ_i = e_i·F/(|e_i||F|). Keeps each colour's mass (φ_i is even in
e_i) and f^r + f^b = f; β sets the interface width. At |F| → 0 the separation term vanishes with
ρ_r ρ_b or with F, so no branch is needed.
"""

from __future__ import annotations

import math
import warnings

from .lattice import EX, EY

# 1/|e_i| (1 at rest), so that the nine calls of a node share one reciprocal of |F|
INVERSE_LINK_LENGTH = tuple(1.0 / (math.hypot(ex, ey) or 1.0)
                            for ex, ey in zip(EX, EY, strict=True))


def recoloured_red_i(i: int, f_i, rho_r, rho_b, fx, fy, fnorm, beta: float, phi_r: tuple,
                     phi_b: tuple):
    """The red part of the colour-blind population f_i after recolouring."""
    rho = rho_r + rho_b
    cos_phi = (EX[i] * fx + EY[i] * fy) * INVERSE_LINK_LENGTH[i] * (1.0 / (fnorm + 1e-30))
    feq0 = rho_r * phi_r[i] + rho_b * phi_b[i]
    return rho_r / rho * f_i + beta * rho_r * rho_b / (rho * rho) * cos_phi * feq0


warnings.filterwarnings("ignore",
                        message=r'.*Calling non-taichi function "(\w+\.)?recoloured_red_i"')

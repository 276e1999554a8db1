"""Colour-gradient perturbation operator (Q^k)^(2): surface tension (thesis eq. 3.12.24).

Δf_i = A |F| [w_i (F·e_i)²/|F|² − B_i] on the colour-blind populations, F = ∇ψ, with B_i = −4/27
(rest), 2/27 (axial), 5/108 (diagonal) (spec seed-lbm §7.7: Σ B_i = 1/3 = Σ w_i (F·e_i)²/|F|², so
mass is conserved; odd symmetry conserves momentum). σ = 4A/(9 ω_eff) (Leclaire 2012, eq. 3.12.25),
so A = 9 σ ω_eff / 4 per node. Written as A [w_i (F·e_i)²/|F| − B_i |F|]: it vanishes smoothly
with F, so the kernel needs no branch for bulk nodes.
"""

from __future__ import annotations

import warnings

from .lattice import EX, EY, W

B = (-4.0 / 27.0,) + (2.0 / 27.0,) * 4 + (5.0 / 108.0,) * 4
TINY = 1e-30


def perturbation_i(i: int, fx, fy, fnorm, amplitude):
    """Δf_i of the perturbation operator; ``fnorm`` = |F|."""
    fe = EX[i] * fx + EY[i] * fy
    # one reciprocal of |F| per node, shared by the nine calls (with recolouring.py's: 9 % of
    # a two-phase step, measured)
    return amplitude * (W[i] * fe * fe * (1.0 / (fnorm + TINY)) - B[i] * fnorm)


def amplitude(sigma: float, omega_eff):
    """A = 9 σ ω_eff / 4 (eq. 3.12.25)."""
    return 2.25 * sigma * omega_eff


warnings.filterwarnings("ignore", message=r'.*Calling non-taichi function "(\w+\.)?(perturbation_i|'
                                          r'amplitude)"')

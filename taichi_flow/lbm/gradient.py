"""Isotropic gradient S2I4 (thesis eq. 3.12.22, Leclaire 2013): ∇g(x) ≈ Σ_i ξ_i e_i g(x + e_i).

ξ = 1/3 on axial and 1/12 on diagonal links (= 3 w_i; the thesis lists them in Reis parity,
spec seed-lbm §7.6). Exact on linear fields; its error is isotropic to fourth order.
"""


import numpy as np
import taichi as ti

from .lattice import EX, EY, Q, W

XI = tuple(3.0 * w if i else 0.0 for i, w in enumerate(W))


def gradient_numpy(g: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """S2I4 gradient of a periodic 2D array (reference for the tests)."""
    gx, gy = np.zeros_like(g), np.zeros_like(g)
    for i in range(1, Q):
        shifted = np.roll(g, shift=(-EX[i], -EY[i]), axis=(0, 1))  # g(x + e_i)
        gx += XI[i] * EX[i] * shifted
        gy += XI[i] * EY[i] * shifted
    return gx, gy


@ti.func
def gradient(g: ti.template(), x, y):
    """(∂x g, ∂y g) at node (x, y) of a field whose neighbours (x ± 1, y ± 1) are filled."""
    gx, gy = 0.0, 0.0
    for i in ti.static(range(1, Q)):
        v = g[x + EX[i], y + EY[i]]
        if ti.static(EX[i] != 0):
            gx += XI[i] * EX[i] * v
        if ti.static(EY[i] != 0):
            gy += XI[i] * EY[i] * v
    return gx, gy

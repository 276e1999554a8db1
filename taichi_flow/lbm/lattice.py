"""D2Q9 lattice (spec seed-lbm §1, thesis Tab. 3.1) and the Lallemand–Luo MRT basis (thesis App. A).

Standard numbering: 0 rest, 1–4 axial (E, N, W, S), 5–8 diagonal (NE, NW, SW, SE). Everything
here is plain Python/numpy; kernels unroll these tuples with ``ti.static``, so zeros fold away.
"""

from __future__ import annotations

import numpy as np

Q = 9
CS2 = 1.0 / 3.0
E = ((0, 0), (1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, 1), (-1, -1), (1, -1))
EX = tuple(e[0] for e in E)
EY = tuple(e[1] for e in E)
W = (4 / 9, 1 / 9, 1 / 9, 1 / 9, 1 / 9, 1 / 36, 1 / 36, 1 / 36, 1 / 36)
OPP = (0, 3, 4, 1, 2, 7, 8, 5, 6)

# Moment order m = (rho, e, eps, j_x, q_x, j_y, q_y, p_xx, p_xy); thesis App. A with its garbled
# row 1 corrected (spec seed-lbm §3).
M = (
    (1, 1, 1, 1, 1, 1, 1, 1, 1),
    (-4, -1, -1, -1, -1, 2, 2, 2, 2),
    (4, -2, -2, -2, -2, 1, 1, 1, 1),
    (0, 1, 0, -1, 0, 1, -1, -1, 1),
    (0, -2, 0, 2, 0, 1, -1, -1, 1),
    (0, 0, 1, 0, -1, 1, 1, -1, -1),
    (0, 0, -2, 0, 2, 1, 1, -1, -1),
    (0, 1, -1, 1, -1, 0, 0, 0, 0),
    (0, 0, 0, 0, 0, 1, -1, 1, -1),
)
_M = np.array(M, dtype=np.float64)
# M^-1 computed, not copied: the thesis' printed row 7 is wrong (spec seed-lbm §3).
_MINV = np.linalg.inv(_M)
if not np.allclose(_M @ _MINV, np.eye(Q), atol=1e-14):
    raise AssertionError("D2Q9 MRT matrix is singular")
# Row-orthogonality gives M^-1 = M^T diag(1/|row|^2); rounding-free constants for the kernels.
MINV = tuple(tuple(float(v) for v in row) for row in _M.T / (_M**2).sum(axis=1))

# Moments a collision conserves: rho, j_x, j_y.
CONSERVED_MOMENTS = (0, 3, 5)


def standard_rates(tau: float, s_e: float = 1.4, s_eps: float = 1.4, s_q: float = 1.2) -> tuple:
    """MRT rates of thesis eq. 3.9.7: diag(1, s_e, s_eps, 1, s_q, 1, s_q, 1/tau, 1/tau)."""
    return (1.0, s_e, s_eps, 1.0, s_q, 1.0, s_q, 1.0 / tau, 1.0 / tau)


def matrix() -> np.ndarray:
    return _M.copy()


def inverse_matrix() -> np.ndarray:
    return np.array(MINV)


def equilibrium(rho, ux, uy) -> np.ndarray:
    """Second-order Hermite equilibrium (thesis eq. 3.6.6), numpy reference; shape (9, ...)."""
    rho, ux, uy = np.broadcast_arrays(np.asarray(rho, float), np.asarray(ux, float),
                                      np.asarray(uy, float))
    usq = ux * ux + uy * uy
    out = np.empty((Q,) + rho.shape)
    for i in range(Q):
        eu = EX[i] * ux + EY[i] * uy
        out[i] = W[i] * rho * (1 + 3 * eu + 4.5 * eu * eu - 1.5 * usq)
    return out

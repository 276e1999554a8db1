"""Runge–Kutta–Legendre RKL2 stage counts and coefficients (Meyer, Balsara & Aslam 2014,
J. Comput. Phys. 257, 594, eqs. 16–17), plain Python: config.sph_params picks the stage count
before any kernel exists, sph/viscous_stepping.py runs the stages."""


def rkl2_stages(ratio: float) -> int:
    """Fewest stages s ≥ 2 whose stability bound (s² + s − 2)/4 covers τ/Δt_ν = ``ratio``."""
    s = 2
    while (s * s + s - 2) / 4.0 < ratio:
        s += 1
    return s


def rkl2_coefficients(s: int) -> list[tuple[float, float, float, float]]:
    """(μ_j, ν_j, μ̃_j, γ̃_j) of stages j = 1 … s (eq. 17; stage 1 uses μ̃_1 only), with
    b_0 = b_1 = b_2 = 1/3, b_j = (j² + j − 2)/(2j(j + 1)), a_j = 1 − b_j, w_1 = 4/(s² + s − 2)."""
    if s < 2:
        raise ValueError(f"RKL2 needs s ≥ 2 stages, got {s}")
    b = [1.0 / 3.0] * 3 + [(j * j + j - 2) / (2.0 * j * (j + 1)) for j in range(3, s + 1)]
    w1 = 4.0 / (s * s + s - 2)
    out = [(0.0, 0.0, b[1] * w1, 0.0)]
    for j in range(2, s + 1):
        mu = (2.0 * j - 1.0) / j * b[j] / b[j - 1]
        nu = -(j - 1.0) / j * b[j] / b[j - 2]
        out.append((mu, nu, mu * w1, -(1.0 - b[j - 1]) * mu * w1))
    return out

"""Collision operators with the Guo body force, as Taichi functions on one node's 9 populations.

BGK (thesis eq. 3.7.1) with Guo's forcing term F_i = (1 − ω/2) w_i [3(e_i − u) + 9(e_i·u) e_i]·F
(Guo 2002; the thesis' eq. 3.10.5 lacks w_i, spec seed-lbm §5), and MRT (thesis eq. 3.9.2,
Lallemand–Luo basis) with the force added in moment space as (I − S/2) m_F. In both, the velocity
is u = (Σ f_i e_i + F/2)/ρ with F = ρ g. All products with the constant matrices are unrolled with
``ti.static`` so zero entries cost nothing.
"""


import warnings

import taichi as ti

from ..controls import constant_or_live
from .lattice import CONSERVED_MOMENTS, EX, EY, MINV, M, W


@ti.func
def relax_moments(f, s: ti.template(), meq: ti.template(), has_force: ti.template(),
                  m_force: ti.template(), source: ti.template(), source_moments: ti.template()):
    """Post-collision populations f* = f + M⁻¹ Δm in the Lallemand–Luo basis (eq. 3.9.2).

    Conserved moments: m = m_eq − m_F/2 (u carries F/2), so Δm = m_F for any rate; the others
    relax, Δm_k = −s_k (m_k − m_eq,k) + (1 − s_k/2) m_F,k + C_k. ``has_force`` False compiles
    no force (m_force is then never read); ``source`` (C) acts on the moments listed in
    ``source_moments``. Unrolled at compile time: zero matrix entries never appear in the code.
    """
    delta = [0.0] * 9
    for k in ti.static(range(9)):
        if ti.static(k in CONSERVED_MOMENTS):
            if ti.static(has_force):
                delta[k] = m_force[k]
        else:
            m = 0.0
            for i in ti.static(range(9)):
                if ti.static(M[k][i] != 0):
                    m += M[k][i] * f[i]
            delta[k] = -s[k] * (m - meq[k])
            if ti.static(has_force):
                delta[k] += (1.0 - 0.5 * s[k]) * m_force[k]
            if ti.static(k in source_moments):
                delta[k] += source[k]
    out = f
    for i in ti.static(range(9)):
        for k in ti.static(range(9)):
            if ti.static(MINV[i][k] != 0 and (has_force or k not in CONSERVED_MOMENTS)):
                out[i] += MINV[i][k] * delta[k]
    return out


def guo_moments(fx, fy, ux, uy) -> tuple:
    """m_F = M F̄ of Guo's forcing term (spec seed-lbm §5, checked with sympy)."""
    fu = fx * ux + fy * uy
    return (0.0, 6.0 * fu, -6.0 * fu, fx, -fx, fy, -fy, 2.0 * (ux * fx - uy * fy),
            ux * fy + uy * fx)


warnings.filterwarnings("ignore", message=r'.*Calling non-taichi function "guo_moments"')


def make_collide(collision: str, omega: float, rates: tuple, force, real):
    """Return ``(collide, moments)`` Taichi functions of a 9-vector of post-streaming populations:
    ``collide(f) -> (f_post, rho, ux, uy)`` and ``moments(f) -> (rho, ux, uy)``.

    ``force`` is the body acceleration in lattice units: a tuple (compiled in), a 0-D 2-vector
    field (read at run time, for live controls), or None to compile no forcing at all.
    """
    has_force = force is not None
    live_force = has_force and not isinstance(force, tuple)
    acceleration = constant_or_live(force if has_force and not live_force else (0.0, 0.0),
                                    force if live_force else None, real)
    s = tuple(float(r) for r in rates)

    @ti.func
    def moments(f):
        rho = f[0] + f[1] + f[2] + f[3] + f[4] + f[5] + f[6] + f[7] + f[8]
        jx = f[1] - f[3] + f[5] - f[6] - f[7] + f[8]
        jy = f[2] - f[4] + f[5] + f[6] - f[7] - f[8]
        if ti.static(has_force):
            g = acceleration()
            jx += 0.5 * rho * g[0]
            jy += 0.5 * rho * g[1]
        inv = 1.0 / rho
        return rho, jx * inv, jy * inv

    @ti.func
    def bgk(f):
        rho, ux, uy = moments(f)
        usq = 1.5 * (ux * ux + uy * uy)
        g = acceleration()
        fx, fy = rho * g[0], rho * g[1]
        out = ti.Vector([0.0] * 9, dt=real)
        for i in ti.static(range(9)):
            eu = EX[i] * ux + EY[i] * uy
            feq = W[i] * rho * (1.0 + 3.0 * eu + 4.5 * eu * eu - usq)
            out[i] = f[i] - omega * (f[i] - feq)
            if ti.static(has_force):
                out[i] += (1.0 - 0.5 * omega) * W[i] * (
                    (3.0 * (EX[i] - ux) + 9.0 * eu * EX[i]) * fx
                    + (3.0 * (EY[i] - uy) + 9.0 * eu * EY[i]) * fy)
        return out, rho, ux, uy

    @ti.func
    def mrt(f):
        rho, ux, uy = moments(f)
        jx, jy = rho * ux, rho * uy
        usq = ux * ux + uy * uy
        # Equilibrium moments = M f_eq for the second-order equilibrium (checked in the tests).
        meq = (rho, rho * (-2.0 + 3.0 * usq), rho * (1.0 - 3.0 * usq), jx, -jx, jy, -jy,
               rho * (ux * ux - uy * uy), rho * ux * uy)
        g = acceleration()
        out = relax_moments(f, s, meq, has_force, guo_moments(rho * g[0], rho * g[1], ux, uy),
                            (), ())
        return out, rho, ux, uy

    if collision == "bgk":
        return bgk, moments
    if collision == "mrt":
        return mrt, moments
    raise ValueError(f"collision must be 'bgk' or 'mrt', got {collision!r}")

"""D1Q3 LBGK for 1D advection–diffusion with its quadratic entropy tracked each step.

Thesis App. C (De Vuyst & Douillet-Grellier 2018; spec seed-ch5 §7, typos corrected there):
velocities (−c, 0, c), equilibrium f^eq = (ρ/3 − ρu/(2c), ρ/3, ρ/3 + ρu/(2c)) (the minimiser of
H(f) = Σ w_i f_i²/2 with w = (1/(1 − 3u/(2c)), 1, 1/(1 + 3u/(2c))) at fixed mass), BGK collision
f̂ = f + (f^eq − f)/τ and streaming at CFL 1 (h = c Δt) on a periodic lattice. Chapman–Enskog gives
ν = (2c²/3 − u²)(τ − ½)Δt.

Per step and node the kernel checks the discrete entropy identity (eq. C.3.17)

    H(f^{n+1}(x)) − H(f^n(x)) + [φ(x + h/2) − φ(x − h/2)]/c = −(τ − ½)/τ² ‖f^eq − f^n‖²_D,
    φ(x + h/2) = c h₊(f̂₊(x)) − c h₋(f̂₋(x + h)),

and keeps the largest residual, the largest local dissipation (≤ 0 iff τ > ½) and the global H.
"""

import math

import numpy as np
import taichi as ti


class AdvectionDiffusionD1Q3:
    """Periodic D1Q3 advection–diffusion of ρ on [0, length) with ``n`` cell-centred nodes."""

    def __init__(self, rho0: np.ndarray, length: float, u: float, c: float, tau: float):
        n = len(rho0)
        if not abs(u) < 2.0 * c / 3.0:
            raise ValueError(f"u = {u}: |u| must be < 2c/3 = {2 * c / 3} (convex entropy)")
        self.n, self.length, self.u, self.c, self.tau = n, length, u, c, tau
        self.h = length / n
        self.dt = self.h / c
        self.steps = 0
        wm, wp = 1.0 / (1.0 - 1.5 * u / c), 1.0 / (1.0 + 1.5 * u / c)
        self.weights = (wm, 1.0, wp)
        self.f = ti.field(ti.f64, shape=(3, n))
        self.fhat = ti.field(ti.f64, shape=(3, n))
        self.h_old = ti.field(ti.f64, shape=n)
        self.dissipation = ti.field(ti.f64, shape=n)
        self.stats = ti.field(ti.f64, shape=3)  # max |identity residual|, max dissipation, H
        f, fhat, h_old, diss, stats = self.f, self.fhat, self.h_old, self.dissipation, self.stats
        a = u / (2.0 * c)
        inv_tau = 1.0 / tau
        factor = (tau - 0.5) / tau**2

        @ti.func
        def entropy(fm, f0, fp):
            return 0.5 * (wm * fm * fm + f0 * f0 + wp * fp * fp)

        @ti.kernel
        def advance(steps: ti.i32):
            ti.loop_config(serialize=True)
            for _ in range(steps):
                for x in range(n):  # collision, H(f^n), local dissipation
                    fm, f0, fp = f[0, x], f[1, x], f[2, x]
                    rho = fm + f0 + fp
                    em, e0, ep = rho / 3.0 - a * rho, rho / 3.0, rho / 3.0 + a * rho
                    h_old[x] = entropy(fm, f0, fp)
                    diss[x] = -factor * (wm * (em - fm) ** 2 + (e0 - f0) ** 2
                                         + wp * (ep - fp) ** 2)
                    fhat[0, x] = fm + (em - fm) * inv_tau
                    fhat[2, x] = fp + (ep - fp) * inv_tau
                    fhat[1, x] = rho - fhat[0, x] - fhat[2, x]  # collision keeps ρ exactly
                total = 0.0
                for x in range(n):  # streaming, entropy identity
                    left, right = (x - 1 + n) % n, (x + 1) % n
                    f[0, x] = fhat[0, right]
                    f[1, x] = fhat[1, x]
                    f[2, x] = fhat[2, left]
                    h_new = entropy(f[0, x], f[1, x], f[2, x])
                    flux_right = 0.5 * (wp * fhat[2, x] ** 2 - wm * fhat[0, right] ** 2)
                    flux_left = 0.5 * (wp * fhat[2, left] ** 2 - wm * fhat[0, x] ** 2)
                    residual = h_new - h_old[x] + (flux_right - flux_left) - diss[x]
                    stats[0] = ti.max(stats[0], ti.abs(residual))
                    stats[1] = ti.max(stats[1], diss[x])
                    total += h_new
                stats[2] = total

        self._advance = advance
        rho0 = np.asarray(rho0, dtype=np.float64)
        self.f.from_numpy(np.stack([rho0 / 3 - a * rho0, rho0 / 3, rho0 / 3 + a * rho0]))
        self.stats.from_numpy(np.array([0.0, -math.inf, 0.0]))

    def step(self, n: int) -> None:
        self._advance(n)
        self.steps += n

    @property
    def time(self) -> float:
        return self.steps * self.dt

    @property
    def viscosity(self) -> float:
        """ν = (2c²/3 − u²)(τ − ½)Δt (Chapman–Enskog of this equilibrium)."""
        return (2 * self.c**2 / 3 - self.u**2) * (self.tau - 0.5) * self.dt

    def density(self) -> np.ndarray:
        return self.f.to_numpy().sum(axis=0)

    def entropy(self) -> float:
        f = self.f.to_numpy()
        return float(0.5 * sum(w * (fi**2).sum() for w, fi in zip(self.weights, f,
                                                                  strict=True)))

    def entropy_stats(self) -> dict:
        residual, dissipation, total = self.stats.to_numpy()
        return {"max_identity_residual": float(residual), "max_dissipation": float(dissipation),
                "entropy": float(total)}

"""Runge–Kutta–Legendre super time stepping of the viscous term (RKL2: Meyer, Balsara & Aslam
2014, J. Comput. Phys. 257, 594, eqs. 16–17), for scenes whose explicit viscous limit
Δt_ν = 0.125 h²/ν (eq. 2.6.4) lies far below the acoustic and capillary ones.

The viscous pair term of sph/momentum.py, (1/m_a) Σ_b k_ab u_ab with k_ab ≤ 0 symmetric
(momentum.make_viscous_coefficient), is a linear operator M u with a real non-positive spectrum.
With the step's other accelerations f (pressure, capillary, body force, evaluated once at x^n)
the stages are the leapfrog's kick: they advance dv/dt = M v + f from v^{n−1/2} over τ = Δt
(from u^0 over ½Δt on the first step) at second order,
  Y_1 = Y_0 + μ̃_1 τ (M Y_0 + f),
  Y_j = μ_j Y_{j−1} + ν_j Y_{j−2} + (1 − μ_j − ν_j) Y_0 + μ̃_j τ (M Y_{j−1} + f)
        + γ̃_j τ (M Y_0 + f),
with M at x^n, and the leapfrog takes a = (Y_s − Y_0)/τ, so that v^{n+1/2} = Y_s, and keeps
u^{n+1} = v^{n+1/2} (sph/integrator.py, predictor off). f stays inside the stages on purpose:
where viscosity balances the forcing (a viscous bubble relaxing, Stokes flow), a split "forces,
then diffuse" step settles at v = τ f instead of −M⁻¹f and under-damps every mode with
ν k² τ ≳ 1 (measured: the (1, 100) bubble's n = 4 shape mode relaxed 4 × too fast); a steady
M v + f = 0 leaves every stage at Y_0. Walls and inlet particles re-extrapolate their ghost
velocity from each stage, outlet particles keep theirs. Each stage is one launch: a wall sweep
(if the scene has walls; not in stage 1, whose ghosts the step has just set) and one neighbour
sweep of the viscous term alone; the step around them is two launches (state and other forces;
mean acceleration and leapfrog).
"""

import taichi as ti

from ..geometry import FLUID, OUTLET
from .momentum import make_viscous_coefficient
from .rkl2 import rkl2_coefficients


class ViscousStepping:
    """``stages(n, Δt, first)``: the RKL2 stages of one step's kick over the first n particles;
    ``mean_acceleration(n, τ)`` (ti.func) turns them into the leapfrog's a.
    ``boundary_update(i)`` is the solver's wall / inlet extrapolation of particle i."""

    def __init__(self, state, grid, F, setup, flags, boundary_update, stages: int, real):
        self.coefficients = rkl2_coefficients(stages)
        coefficient = make_viscous_coefficient(state, setup, flags, real)
        u, a, m, kind = state.u, state.a, state.m, state.kind
        # Y_0, M Y_0 + f, Y_{j−2} and M Y_{j−1} + f: per-step scratch, not carried by reorders
        y0, rate0, y_prev, rate = (ti.Vector.field(2, real, state.capacity) for _ in range(4))

        @ti.func
        def pair(i, j, xij, r, acc: ti.template()):
            force = coefficient(i, j, xij, r, F(r) * xij) * (u[i] - u[j])
            acc[0] += force[0]
            acc[1] += force[1]

        @ti.kernel
        def stage(n: ti.i32, first: ti.i32, mu: real, nu: real, mu_t: real, gamma_t: real):
            """Stage j: ghost velocities of Y_{j−1}, M Y_{j−1} + f, then Y_j (τ in μ̃, γ̃).
            Stage 1 starts from Y_0 = u^n, which is v^{n−1/2} (the leapfrog runs without its
            predictor) and whose ghost velocities the step has just extrapolated."""
            for i in range(n):
                if not first and kind[i] != FLUID and kind[i] != OUTLET:
                    boundary_update(i)
            for i in range(n):
                if kind[i] == FLUID:
                    acc = ti.Vector([0.0, 0.0], dt=real)
                    grid.for_each_neighbour(i, pair, acc)
                    rate[i] = acc / m[i] + a[i]
            for i in range(n):
                if kind[i] == FLUID:
                    if first:
                        y0[i] = u[i]
                        rate0[i] = rate[i]
                        y_prev[i] = u[i]
                        u[i] += mu_t * rate[i]
                    else:
                        y = mu * u[i] + nu * y_prev[i] + (1.0 - mu - nu) * y0[i] \
                            + mu_t * rate[i] + gamma_t * rate0[i]
                        y_prev[i] = u[i]
                        u[i] = y

        @ti.func
        def mean_acceleration(n, tau):
            """a = (Y_s − Y_0)/τ, the kick's mean acceleration, for the leapfrog (inlined in
            the solver's leapfrog launch)."""
            for i in range(n):
                if kind[i] == FLUID:
                    a[i] = (u[i] - y0[i]) / tau

        self._stage, self.mean_acceleration = stage, mean_acceleration

    @staticmethod
    def kick_length(dt: float, first: int) -> float:
        """τ: the leapfrog's kick, Δt, or ½Δt on the first step."""
        return 0.5 * dt if first else dt

    def stages(self, n: int, dt: float, first: int) -> None:
        """The kick's s stage launches (state.a: the other forces of x^n)."""
        tau = self.kick_length(dt, first)
        for j, (mu, nu, mu_t, gamma_t) in enumerate(self.coefficients):
            self._stage(n, int(j == 0), mu, nu, mu_t * tau, gamma_t * tau)

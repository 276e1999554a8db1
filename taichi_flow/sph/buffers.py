"""Inlet/outlet buffers for one or two phases (Tafuni 2018, Alvarado-Rodríguez 2017; thesis
§4.2, eqs. 4.2.8–4.2.15, spec seed-sph §1.10).

Buffers of ``layers`` columns (≥ κh) sit left of x = 0 (inlet, kind INLET) and right of x = L
(outlet, kind OUTLET), between the channel walls, which run on over them.

* Inlet particle i moves with its phase's prescribed velocity u^p (stored in ``wall_u``) and, for
  the pair terms, carries the Shepard means over its fluid neighbours p_i = ⟨p⟩, Θ_i = ⟨Θ⟩ and
  u_i = 2u^p − ⟨u⟩ (eqs. 4.2.8–4.2.10): the no-slip wall extrapolation of sph/boundaries.py,
  which is what the inlet update is.
* Outlet particle o moves with the convective velocity u^conv = Σ_a u_a V_a W_oa / Σ_a V_a W_oa
  over its whole support (fluid and outlet particles, eq. 4.2.11) and carries
  p_o = 2p^p − ⟨p⟩, Θ_o = 2Θ^p − ⟨Θ⟩ (Θ^p from the inverse EOS of p^p), u_o = (⟨u_x⟩, −⟨u_y⟩)
  (eqs. 4.2.12–4.2.15), the means over its fluid neighbours.
* Both keep their own phase, mass and viscosity (extrapolated from the fluid they came from or
  the inlet's phase map) and compute their colour normal and Π themselves (thesis: "explicitly
  inside the buffers"). With an interface disturbance the inlet's phase map moves: every step
  each inlet particle takes the phase, mass and velocity of the span of that instant at its
  height, so a row of the buffer always moves as one (no particle overtakes another) and the
  fluid entering at x = 0 follows the span as the LBM's inlet nodes do. With a soft start
  (``ramp_time``) every inlet particle's velocity is the ramp factor times its phase's.

Each step ends with :meth:`BufferPool.transfer` (one kernel): an inlet particle that crossed
x = 0 becomes fluid and a copy of it, moved back by the buffer width, takes its place (the inlet
lattice stays a lattice: no particle is ever created inside another); fluid past x = L becomes
outlet, outlet back before L becomes fluid; outlet particles past the buffer's end and fluid that
flowed back into the inlet buffer are removed. The pool has a fixed capacity: new particles are
appended, removed ones are filled by the last live particles (parallel compaction), so the
particles stay contiguous and nothing is reallocated. The fluid mass that crossed the inlet and
the outlet is summed in float64, and every step samples the boundary check (the thesis'
"normalized average": means within κh of the inlet and outlet over the last 10 steps).
"""

import numpy as np
import taichi as ti

from .. import backend
from ..geometry import FLUID, INLET, OUTLET


def make_outlet_update(state, grid, W, setup, theta_prescribed: float, p_prescribed: float,
                       real, block_backflow: bool = False):
    """``update(o)`` for an outlet particle: its pair-term p, Θ, ρ, u and, in state.a, u^conv.

    With ``block_backflow`` the x components of u^conv and u_o are kept ≥ 0: the outlet never
    moves back into the domain (``backflow: block``)."""
    u, p, theta, vol, rho, kind, m = state.u, state.p, state.theta, state.vol, state.rho, \
        state.kind, state.m
    wall_u, a = state.wall_u, state.a

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        w = W(r)
        vw = w * vol[j]
        if kind[j] == FLUID:
            acc[0] += vw
            acc[1] += p[j] * vw
            acc[2] += u[j][0] * vw
            acc[3] += u[j][1] * vw
            acc[4] += w
        elif kind[j] == OUTLET:  # the convective mean also runs over the outlet's own motion
            acc[5] += wall_u[j][0] * vw
            acc[6] += wall_u[j][1] * vw
            acc[7] += vw

    @ti.func
    def update(i):
        acc = ti.Vector([0.0] * 8, dt=real)
        grid.for_each_neighbour(i, pair, acc)
        conv = ti.Vector([acc[2] + acc[5], acc[3] + acc[6]]) / ti.max(acc[0] + acc[7], 1e-30)
        po, tho, uo = ti.cast(p_prescribed, real), ti.cast(theta_prescribed, real), conv
        if acc[0] > 0:
            po = 2.0 * p_prescribed - acc[1] / acc[0]
            tho = ti.max(2.0 * theta_prescribed - acc[4] / acc[0], 0.5 * theta_prescribed)
            uo = ti.Vector([acc[2], -acc[3]]) / acc[0]
        if ti.static(block_backflow):
            conv[0] = ti.max(conv[0], 0.0)
            uo[0] = ti.max(uo[0], 0.0)
        p[i] = po
        theta[i] = tho
        vol[i] = 1.0 / tho
        rho[i] = m[i] * tho
        u[i] = uo
        a[i] = conv

    return update


def make_buffer_motion(state, height: float):
    """``move(i, dt)``: inlet particles drift with u^p, outlet ones with u^conv (kept inside the
    channel's height)."""
    x, wall_u, a, kind = state.x, state.wall_u, state.a, state.kind

    @ti.func
    def move(i, dt):
        if kind[i] == INLET:
            x[i] += dt * wall_u[i]
        elif kind[i] == OUTLET:
            wall_u[i] = a[i]
            xi = x[i] + dt * a[i]
            xi[1] = ti.min(ti.max(xi[1], 0.0), height)
            x[i] = xi

    return move


class BufferPool:
    """Particle creation, conversion and removal at the buffers on a fixed-capacity pool."""

    SAMPLES = 10  # time steps in the thesis' "normalized average" (§4.2)

    def __init__(self, state, length: float, width: float, dp: float, support: float,
                 inlet_velocity, phase_masses=None, ramped: bool = False):
        """``inlet_velocity``: the inlet velocity of each phase; ``phase_masses``: the mass of
        each phase for a disturbed inlet, whose particles take their phase from the span passed
        to :meth:`transfer`; ``ramped``: the inlet velocities follow the factor passed to it."""
        self.state = state
        self.inlet_velocity, self.phase_masses, self.ramped = inlet_velocity, phase_masses, ramped
        capacity = state.capacity
        self.count = ti.field(ti.i32, ())  # live particles after the last transfer
        self.next_id = ti.field(ti.i32, ())
        self.overflow = ti.field(ti.i32, ())  # spawns refused because the pool was full
        # fluid mass: [in at the inlet, back out through the inlet, out at the outlet, back in]
        self.flux = backend.f64_field(4)
        self._dead = ti.field(ti.i32, capacity)
        self._holes = ti.field(ti.i32, capacity)
        self._movers = ti.field(ti.i32, capacity)
        self._tally = ti.field(ti.i32, 3)  # dead, holes, movers
        # per step (ring of SAMPLES rows): Σu_x, count of each phase within κh of the inlet,
        # Σp, count of the fluid within κh of the outlet
        self.samples = backend.f64_field((self.SAMPLES, 6))
        self._transfer = self._make_transfer(capacity, length, width, -0.5 * dp, support)

    def reset(self, n: int) -> None:
        self.count[None] = n
        self.next_id[None] = n
        self.overflow[None] = 0
        self.flux.fill(0.0)
        self.samples.fill(0.0)

    def transfer(self, n: int, step: int, span: tuple[float, float] = (0.0, 0.0),
                 scale: float = 1.0) -> int:
        """Apply the buffer transitions to particles 0..n-1 and sample the boundary check at
        this step; returns the new live count. ``span``: the second fluid's inlet span now (a
        disturbed inlet only); ``scale``: the inlet ramp factor now (a ramped inlet only)."""
        self._transfer(n, step % self.SAMPLES, span[0], span[1], scale)
        return int(self.count[None])

    def boundary_means(self) -> tuple[float, float, float]:
        """Mean u_x of each phase (fluid, second fluid) within κh of the inlet and mean p within
        κh of the outlet over the fluid particles of the last SAMPLES steps (NaN if none)."""
        total = self.samples.to_numpy().sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            return tuple(float(total[k] / total[k + 1]) if total[k + 1] else float("nan")
                         for k in (0, 2, 4))

    def mass_crossed(self) -> tuple[float, float]:
        """(net fluid mass in through the inlet, net fluid mass out through the outlet)."""
        f = self.flux.to_numpy()
        return float(f[0] - f[1]), float(f[2] - f[3])

    def _make_transfer(self, capacity, length, width, inlet_exit, support):
        st = self.state
        x, u, v_half, kind, m, pid, wall_u = st.x, st.u, st.v_half, st.kind, st.m, st.pid, \
            st.wall_u
        p, phase = st.p, st.phase
        copy = st.copy_particle
        count, next_id, overflow, flux = self.count, self.next_id, self.overflow, self.flux
        dead, holes, movers, tally = self._dead, self._holes, self._movers, self._tally
        samples = self.samples
        end, outlet_from = length + width, length - support
        disturbed, ramped = self.phase_masses is not None, self.ramped
        m0, m1 = self.phase_masses or (0.0, 0.0)
        u_first, u_second = (ti.Vector(u) for u in self.inlet_velocity)
        rho_field, theta = st.rho, st.theta
        real = wall_u.dtype

        @ti.kernel
        def transfer(n: ti.i32, slot: ti.i32, s0: ti.f64, s1: ti.f64, scale: ti.f64):
            count[None] = n
            for k in range(3):
                tally[k] = 0
            for i in range(n):  # conversions and inlet spawns (appended after n)
                k, xi = kind[i], x[i][0]
                dead[i] = 0
                if ti.static(disturbed or ramped):  # the inlet of this instant, row by row
                    if k == INLET:
                        second = phase[i] == 1
                        if ti.static(disturbed):  # the phase map
                            second = x[i][1] >= s0 and x[i][1] < s1
                            phase[i] = ti.select(second, 1, 0)
                            m[i] = ti.select(second, m1, m0)
                            rho_field[i] = m[i] * theta[i]
                        if second:
                            wall_u[i] = ti.cast(scale * u_second, real)
                        else:
                            wall_u[i] = ti.cast(scale * u_first, real)
                if k == INLET:
                    if xi >= 0.0:
                        j = ti.atomic_add(count[None], 1)
                        if j < capacity:
                            copy(i, j)
                            x[j][0] = xi - width
                            pid[j] = ti.atomic_add(next_id[None], 1)

                        else:
                            overflow[None] += 1
                        kind[i] = FLUID
                        u[i] = wall_u[i]
                        v_half[i] = wall_u[i]
                        flux[0] += ti.cast(m[i], ti.f64)
                elif k == FLUID:
                    if xi >= length:
                        kind[i] = OUTLET
                        wall_u[i] = u[i]
                        flux[2] += ti.cast(m[i], ti.f64)
                    elif xi < inlet_exit:
                        dead[i] = 1
                        flux[1] += ti.cast(m[i], ti.f64)
                elif k == OUTLET:
                    if xi >= end:
                        dead[i] = 1
                    elif xi < length:
                        kind[i] = FLUID
                        u[i] = wall_u[i]
                        v_half[i] = wall_u[i]
                        flux[3] += ti.cast(m[i], ti.f64)
            for i in range(n):
                if dead[i] == 1:
                    ti.atomic_add(tally[0], 1)
            for _ in range(1):
                count[None] = ti.min(count[None], capacity)
            for i in range(count[None]):  # holes below the new end, live particles above it
                alive = i >= n or dead[i] == 0
                if i < count[None] - tally[0]:
                    if not alive:
                        holes[ti.atomic_add(tally[1], 1)] = i
                elif alive:
                    movers[ti.atomic_add(tally[2], 1)] = i
            for k in range(tally[1]):
                copy(movers[k], holes[k])
            for _ in range(1):
                count[None] -= tally[0]
            for k in range(6):  # the boundary check of this step
                samples[slot, k] = 0.0
            for i in range(count[None]):
                if kind[i] == FLUID:
                    xi = x[i][0]
                    if xi < support:
                        column = 2 * phase[i]
                        samples[slot, column] += ti.cast(u[i][0], ti.f64)
                        samples[slot, column + 1] += 1.0
                    elif xi > outlet_from:
                        samples[slot, 4] += ti.cast(p[i], ti.f64)
                        samples[slot, 5] += 1.0

        return transfer

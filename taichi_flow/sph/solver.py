"""SPHSolver: weakly compressible Hu & Adams SPH on the solver protocol of shared/DESIGN.md.

One kernel launch per time step runs, as sequential parallel loops: the cell-grid build and
neighbour list (sph/neighbours.py), the number density and EOS of the fluid, the wall (ghost)
extrapolation, the optional gradient correction, the pair forces and the leapfrog update (with
sph.viscous_time_stepping: rkl2, the RKL2 viscous stages of sph/viscous_stepping.py run as
launches of their own between the other forces and the leapfrog). Every
``sph.reorder_interval`` steps the particles are permuted into cell order. Options a case does
not use (continuity equation, δ-SPH, artificial viscosity, gradient correction, Adami wall
pressure, periodic axes, gravity, transport velocity) are compile-time switches.
"""

import math
import time
from types import SimpleNamespace

import numpy as np
import taichi as ti

from .. import backend
from ..config.schema import SIDES
from ..config.sph_params import DT_BODY_FORCE, derive_sph
from ..controls import (
    constant_or_live,
    gravity_controls,
    update_control,
    wall_speed_control,
)
from ..geometry import FLUID, INLET, OUTLET, box_particles
from ..geometry.disturbance import DisturbanceSignal, ramp_factor
from ..geometry.regions import inside_second_fluid
from .boundaries import make_wall_update
from .buffers import BufferPool, make_buffer_motion, make_outlet_update
from .corrections import make_gradient_correction
from .density import make_eos, make_number_density, tait_density
from .integrator import make_leapfrog
from .kernels import lattice_neighbours, make_kernel
from .momentum import make_accelerations
from .neighbours import CellGrid
from .shifting import make_shifting
from .state import ParticleState
from .surface_tension import make_capillary_tensor
from .viscous_stepping import ViscousStepping


def wall_contact_tension(case, layout, sigma: float) -> np.ndarray:
    """σ^{s,second fluid} = σ cos θ per particle (Young with σ^{s,fluid} = 0, θ through ``fluid``,
    spec §4 item 9), from the contact angle of the wall or solid box a particle belongs to; 0
    elsewhere."""
    out = np.zeros(len(layout.positions))
    if sigma == 0.0:
        return out
    side_walls = (layout.kind != FLUID) & (layout.solid_index < 0)
    for side, normal in (("left", (-1, 0)), ("right", (1, 0)), ("bottom", (0, -1)),
                         ("top", (0, 1))):
        angle = getattr(case.boundaries, side).contact_angle
        if angle is not None:
            mine = side_walls & np.all(layout.wall_normal == normal, axis=1)
            out[mine] = sigma * np.cos(np.radians(angle))
    for k, box in enumerate(case.solids):
        if box.contact_angle is not None:
            out[layout.solid_index == k] = sigma * np.cos(np.radians(box.contact_angle))
    return out


class SPHSolver:
    """Single-phase WCSPH for one :class:`~taichi_flow.config.Case` (backend.init first)."""

    # checkpoints written before the neighbour list lack its run maximum (restarts at 0)
    checkpoint_optional = ("grid.most_neighbours",)

    def __init__(self, case, live: bool = False):
        self.case = case
        s = case.sph
        setup = derive_sph(case)
        self.setup = setup
        self.dt = setup.dt
        self.total_steps = setup.steps
        self.check_interval = s.check_interval
        self.mach_prescribed = case.reference.velocity / setup.c
        self.time = 0.0
        self.steps = 0
        real = backend.real()
        b = case.boundaries
        periodic = (b.left.type == "periodic", b.bottom.type == "periodic")
        self.periodic = periodic
        lengths = tuple(case.domain.size)
        self.continuity = s.density == "continuity"
        gravity = tuple(float(g) for g in case.body_force)
        self.controls = {}

        layout = box_particles(case, setup.dp, setup.nx, setup.ny, setup.wall_layers)
        self.layout = layout
        n = len(layout.positions)
        self.n_fluid = layout.n_fluid
        self.open_channel = b.left.type == "velocity"  # inlet/outlet buffers (sph/buffers.py)
        self.ramp_time = b.left.ramp_time if self.open_channel else 0.0
        self.n_wall = int(np.count_nonzero((layout.kind != FLUID) & (layout.kind != INLET)
                                           & (layout.kind != OUTLET)))
        self.two_phase = case.second_fluid is not None
        self.phase, self.buffer_velocity = self._buffer_phases(layout)
        has_tension = setup.sigma > 0
        self.wall_sigma = wall_contact_tension(case, layout, setup.sigma)
        has_wetting = has_tension and bool(np.any(self.wall_sigma != 0.0))
        capacity = n + int(s.buffer_capacity * (n - self.n_wall)) if self.open_channel else n
        self.state = st = ParticleState(capacity, real, correction=s.kernel_correction,
                                        continuity=self.continuity, tension=has_tension,
                                        shifting=s.shifting, wetting=has_wetting,
                                        wall_colour=has_tension and self.n_wall > 0,
                                        solids=bool(case.solids),
                                        transport=s.transport_velocity)
        self.has_wetting = has_wetting

        lo, hi = [], []
        for axis, (a, bnd) in enumerate(layout.bounds):
            if periodic[axis]:
                lo.append(0.0)
                hi.append(lengths[axis])
                continue
            sides = ("left", "right") if axis == 0 else ("bottom", "top")
            margin = [0.25 * lengths[axis] + setup.support
                      if getattr(b, side).type == "open" else 0.0 for side in sides]
            lo.append(a - margin[0])
            hi.append(bnd + margin[1])
        self.lattice_neighbours = lattice_neighbours(setup.support / setup.dp)
        self.neighbour_slots = math.ceil(s.neighbour_capacity * self.lattice_neighbours)
        self.grid = grid = CellGrid(st.x, capacity, lo, hi, setup.support, periodic,
                                    s.cells_per_support, self.neighbour_slots)

        W, F = make_kernel(s.kernel, setup.h)
        eos, inverse_eos = make_eos(setup.B, setup.rho0, setup.gamma, setup.p0,
                                    s.clamp_negative_pressure)
        flags = SimpleNamespace(eta=s.eta, artificial_viscosity=s.artificial_viscosity,
                                density_diffusion=s.density_diffusion,
                                kernel_correction=s.kernel_correction,
                                continuity=self.continuity,
                                transport_velocity=s.transport_velocity)
        wall_speed = float(np.abs(layout.wall_velocity).max(initial=0.0))
        if live:
            self.controls = {c.name: c for c in gravity_controls(gravity)
                             + wall_speed_control(wall_speed)}
        self._wall_speed0 = wall_speed
        self._live_gravity = None
        if "gravity_x" in self.controls:
            self._live_gravity = ti.Vector.field(2, real, shape=())
            self._live_gravity[None] = gravity
        acceleration = constant_or_live(gravity, self._live_gravity, real)
        number_density = make_number_density(grid, W, real)
        wall_update = make_wall_update(st, grid, W, inverse_eos, setup, acceleration,
                                       s.wall_pressure == "adami", real)
        correction = make_gradient_correction(st, grid, F, real) if s.kernel_correction \
            else None
        viscous_stages = setup.viscous_stages
        accelerations = make_accelerations(st, grid, F, setup, flags, real,
                                           viscous=viscous_stages == 0)
        transport = s.transport_velocity
        leapfrog = make_leapfrog(st, periodic, lengths, self.continuity, s.shifting,
                                 predictor=viscous_stages == 0, transport=transport)
        shifting = s.shifting
        displacement = make_shifting(st, grid, F, setup, s.shifting_coefficient,
                                     s.shifting_alpha_n, real) if shifting else None
        shift = st.shift
        summation, corrected = not self.continuity, s.kernel_correction
        kind, theta, vol, rho, p, m, a, nb, L = st.kind, st.theta, st.vol, st.rho, st.p, st.m, \
            st.a, st.neighbours, st.L
        background_acc = st.background_acc
        drho = st.drho if self.continuity else None
        # largest |a|² of a fluid particle over the run (the force limit, eq. 2.6.5)
        self._max_acc2 = max_acc2 = ti.field(real, shape=())

        mass_fluid = setup.mass
        serial = backend.serial_loops()  # one CPU thread: no thread-pool hand-off per loop

        @ti.func
        def density_loop(n):
            ti.loop_config(serialize=serial)
            for i in range(n):
                if kind[i] == FLUID:
                    if ti.static(summation):
                        theta[i] = number_density(i)
                        rho[i] = m[i] * theta[i]
                    else:
                        theta[i] = rho[i] / m[i]
                    vol[i] = 1.0 / theta[i]
                    p[i] = eos(theta[i] * mass_fluid)  # ρ/ρ0_α = Θ/Θ_lattice, any phase

        open_channel = self.open_channel
        self.pool, outlet_update, buffer_motion = None, None, None
        self.disturbance = None
        if open_channel:
            width = setup.wall_layers * setup.dp
            left = b.left
            self.disturbance = None if left.interface_disturbance is None else \
                DisturbanceSignal(left.interface_disturbance, left.second_fluid_span,
                                     lengths[1])
            self.pool = BufferPool(
                st, lengths[0], width, setup.dp, setup.support,
                (left.velocity, left.second_fluid_velocity or left.velocity),
                None if self.disturbance is None else setup.mass_phase, left.ramp_time > 0)
            self.outlet_pressure = setup.p0 + b.right.pressure  # p^p, absolute
            theta_out = tait_density(setup.rho0, setup.B, setup.gamma,
                                     b.right.pressure) / setup.mass  # Θ^p of p^p
            outlet_update = make_outlet_update(st, grid, W, setup, theta_out,
                                               self.outlet_pressure, real,
                                               b.right.backflow == "block")
            buffer_motion = make_buffer_motion(st, lengths[1])

        boundary_update = wall_update  # walls, and inlet particles (no-slip ghost form)
        if open_channel:
            @ti.func
            def boundary_update(i):
                if kind[i] == OUTLET:
                    outlet_update(i)
                else:
                    wall_update(i)

        @ti.func
        def wall_loop(n):
            ti.loop_config(serialize=serial)
            for i in range(n):
                if kind[i] != FLUID:
                    boundary_update(i)

        capillary = make_capillary_tensor(st, grid, F, setup.sigma, has_wetting, real) \
            if has_tension else None

        @ti.func
        def force_loop(n):
            if ti.static(has_tension):
                ti.loop_config(serialize=serial)
                for i in range(n):
                    capillary(i)
            if ti.static(corrected):
                ti.loop_config(serialize=serial)
                for i in range(n):
                    if kind[i] == FLUID:
                        L[i] = correction(i)
            ti.loop_config(serialize=serial)
            for i in range(n):
                if kind[i] == FLUID:
                    acc, rate, count, background = accelerations(i)
                    a[i] = acc + acceleration()
                    if ti.static(transport):
                        background_acc[i] = background
                    ti.atomic_max(max_acc2[None], a[i].norm_sqr())
                    if ti.static(not summation):
                        drho[i] = rate
                    nb[i] = count

        @ti.func
        def integrate_loop(n, dt, first, damping):
            if ti.static(shifting):  # δr at x^n for every particle, before any of them moves
                ti.loop_config(serialize=serial)
                for i in range(n):
                    if kind[i] == FLUID:
                        shift[i] = displacement(i, dt)
            ti.loop_config(serialize=serial)
            for i in range(n):
                if kind[i] == FLUID:
                    leapfrog(i, dt, first, damping)
                elif ti.static(open_channel):
                    buffer_motion(i, dt)

        @ti.kernel
        def advance(n: ti.i32, dt: real, first: ti.i32, damping: real):
            """One time step: grid, density + EOS, walls, forces, leapfrog (one launch)."""
            grid.build_cells(n)
            density_loop(n)
            wall_loop(n)
            force_loop(n)
            integrate_loop(n, dt, first, damping)

        @ti.kernel
        def fluid_state(n: ti.i32):
            grid.build_cells(n)
            density_loop(n)
            wall_loop(n)

        if viscous_stages:  # RKL2 viscous stages between the other forces and the leapfrog
            viscous = ViscousStepping(st, grid, F, setup, flags, boundary_update, viscous_stages,
                                      real)

            @ti.kernel
            def state_and_forces(n: ti.i32):
                grid.build_cells(n)
                density_loop(n)
                wall_loop(n)
                force_loop(n)

            @ti.kernel
            def kick_and_drift(n: ti.i32, dt: real, first: ti.i32, damping: real, tau: real):
                viscous.mean_acceleration(n, tau)
                integrate_loop(n, dt, first, damping)

            def split_advance(n, dt, first, damping):
                """One step: state and other forces, s viscous stages, leapfrog (s + 2
                launches)."""
                state_and_forces(n)
                viscous.stages(n, dt, first)
                kick_and_drift(n, dt, first, damping, viscous.kick_length(dt, first))

        @ti.kernel
        def pass_density(n: ti.i32):
            density_loop(n)

        @ti.kernel
        def pass_walls(n: ti.i32):
            wall_loop(n)

        @ti.kernel
        def pass_forces(n: ti.i32):
            force_loop(n)

        @ti.kernel
        def pass_integrate(n: ti.i32, dt: real, first: ti.i32, damping: real):
            integrate_loop(n, dt, first, damping)

        # the same passes as separate launches, compiled only if profile() is called
        self._passes = {"neighbour_build": lambda n, dt, first: grid.build(n),
                        "density": lambda n, dt, first: pass_density(n),
                        "walls": lambda n, dt, first: pass_walls(n),
                        "forces": lambda n, dt, first: pass_forces(n)}
        if viscous_stages:
            self._passes["viscous_stages"] = lambda n, dt, first: viscous.stages(n, dt, first)
            self._passes["integration"] = lambda n, dt, first: kick_and_drift(
                n, dt, first, 1.0, viscous.kick_length(dt, first))
        else:
            self._passes["integration"] = lambda n, dt, first: pass_integrate(n, dt, first, 1.0)
        self._advance = split_advance if viscous_stages else advance
        self._fluid_state = fluid_state
        self.reset()

    def _buffer_phases(self, layout):
        """Phase (0 fluid, 1 second fluid) of every layout particle, and the prescribed velocity
        of the inlet particles (the inlet's phase map: second_fluid_span of the left side)."""
        case = self.case
        n = len(layout.positions)
        phase = np.zeros(n, dtype=np.int32)
        velocity = np.zeros((n, 2))
        fluid_like = (layout.kind == FLUID) | (layout.kind == OUTLET)
        if self.two_phase:
            phase[fluid_like] = inside_second_fluid(case, *layout.positions[fluid_like].T)
        if self.open_channel:
            left = case.boundaries.left
            inlet = layout.kind == INLET
            y = layout.positions[:, 1]
            if left.second_fluid_span is not None:
                s0, s1 = left.second_fluid_span
                phase[inlet] = (y[inlet] >= s0) & (y[inlet] < s1)
            velocity[inlet] = left.velocity
            if left.second_fluid_velocity is not None:
                velocity[inlet & (phase == 1)] = left.second_fluid_velocity
            velocity[layout.kind == OUTLET] = case.initial_velocity
        return phase, velocity

    def reset(self) -> None:
        """Back to the initial particles at t = 0 (kernels kept; controls keep their values)."""
        setup, case, layout = self.setup, self.case, self.layout
        gravity = tuple(float(g) for g in case.body_force)
        n = len(layout.positions)
        fluid = layout.kind == FLUID
        u_init = np.asarray(case.initial_velocity, float)[None, :]
        if case.initial_profile == "parabolic":
            eta = layout.positions[:, 1:2] / case.domain.size[1]
            u_init = u_init * 4.0 * eta * (1.0 - eta)
        inlet_u = self.buffer_velocity * np.where(layout.kind == INLET,
                                                  ramp_factor(0.0, self.ramp_time), 1.0)[:, None]
        wall_u = layout.wall_velocity * self._wall_scale() + inlet_u
        u0 = np.where(fluid[:, None], u_init, wall_u)
        rho = np.full(n, setup.rho0)
        mass = np.asarray(setup.mass_phase)[self.phase]  # m_α = ρ0_α / Θ_lattice (walls: fluid's)
        if self.continuity and gravity[1] < 0 and gravity[0] == 0:
            # hydrostatic start under gravity: p = p0 + ρ0 |g| (y_surface − y), by the inverse EOS
            y_top = case.fluid_region[1][1] if case.fluid_region else case.domain.size[1]
            ph = setup.rho0 * -gravity[1] * np.clip(y_top - layout.positions[:, 1], 0, None)
            rho = tait_density(setup.rho0, setup.B, setup.gamma, ph)
        self.state.load(x=layout.positions, u=u0, v_half=u0, kind=layout.kind,
                        wall_u=wall_u, wall_n=layout.wall_normal,
                        m=mass, rho=rho * mass / setup.mass, theta=rho / setup.mass,
                        phase=self.phase,
                        **({"wall_sigma": self.wall_sigma} if self.has_wetting else {}),
                        **({"wall_side": layout.wall_side} if case.solids else {}),
                        **({"transport": np.zeros((n, 2))} if case.sph.transport_velocity
                           else {}),
                        pid=np.arange(n, dtype=np.int32))
        if self.pool is not None:
            self.pool.reset(n)
        self._fluid_state(n)
        self.steps, self.time = 0, 0.0
        self._max_acc2[None] = 0.0
        self.max_acceleration = 0.0
        self._host_cache = None

    def host_state(self) -> dict:
        """The counters a checkpoint keeps besides the fields (taichi_flow.checkpoint)."""
        return {"steps": self.steps, "particles": self.state.n,
                "controls": {name: c.value for name, c in self.controls.items()}}

    def restore_host_state(self, host: dict) -> None:
        """Counters of :meth:`host_state`, after the checkpoint's fields were loaded."""
        self.steps, self.state.n = int(host["steps"]), int(host["particles"])
        self.time = self.steps * self.dt
        for name, value in host["controls"].items():
            self.controls[name].value = value
        self._host_cache = None
        self._read_max_acceleration()

    def _wall_scale(self) -> float:
        """Live wall speed over the case's (1 without the control)."""
        control = self.controls.get("wall_speed")
        return 1.0 if control is None else control.value / self._wall_speed0

    def set_control(self, name: str, value: float) -> None:
        """Change a live control (see taichi_flow.controls); the next step uses it."""
        update_control(self.controls, name, value)
        if name.startswith("gravity_"):
            self._live_gravity[None] = [self.controls[f"gravity_{a}"].value for a in "xy"]
        else:  # wall particles are reordered: their case velocity is found through the id
            pid = self.state.numpy("pid")
            self.state.load(wall_u=self.layout.wall_velocity[pid] * self._wall_scale())

    # -- time stepping ---------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance n steps of constant Δt (one kernel launch each; sph.settling_time damps)."""
        reorder = self.case.sph.reorder_interval
        settle = self.case.sph.settling_time
        relax = math.exp(-self.dt / (0.1 * settle)) if settle > 0 else 1.0
        for _ in range(n):
            if self.steps % reorder == 0:
                self.grid.sort(self.state.n)
                self.state.reorder(self.grid.order)
            damping = relax if self.steps * self.dt < settle else 1.0
            self._advance(self.state.n, self.dt, int(self.steps == 0), damping)
            if self.pool is not None:
                t_next = (self.steps + 1) * self.dt
                span = (0.0, 0.0) if self.disturbance is None else \
                    self.disturbance.span_at(t_next)
                self.state.n = self.pool.transfer(self.state.n, self.steps, span,
                                                  ramp_factor(t_next, self.ramp_time))
            self.steps += 1
        self.time = self.steps * self.dt
        self._host_cache = None
        self._read_max_acceleration()

    def _read_max_acceleration(self) -> None:
        """``max_acceleration``: the largest |a| of a fluid particle so far in the run (the
        kernel keeps the maximum of its steps; read once per step() call)."""
        self.max_acceleration = math.sqrt(max(float(self._max_acc2[None]), 0.0))

    def force_dt_ratio(self, acceleration: float) -> float:
        """The force limit 0.25 √(h/|a|) of eq. 2.6.5 with a measured |a|, over the constant Δt:
        below 1 the step is too long for the forces the run produced."""
        if acceleration <= 0.0:
            return math.inf
        return DT_BODY_FORCE * math.sqrt(self.setup.h / acceleration) / self.dt

    def profile(self, n: int) -> dict:
        """Advance n steps with each pass launched and synchronised on its own; seconds per pass.

        Physics as :meth:`step` without settling damping; includes no memory reorder.
        """
        seconds = dict.fromkeys(self._passes, 0.0)
        for _ in range(n):
            first = int(self.steps == 0)
            for name, run in self._passes.items():
                ti.sync()
                t0 = time.perf_counter()
                run(self.state.n, self.dt, first)
                ti.sync()
                seconds[name] += time.perf_counter() - t0
            self.steps += 1
        self.time = self.steps * self.dt
        self._host_cache = None
        self._read_max_acceleration()
        return seconds

    @property
    def work_per_step(self) -> int:
        return self.state.n

    # -- outputs -------------------------------------------------------------------------
    def _host(self) -> dict:
        """Every field as numpy (float64), copied once per step count."""
        if self._host_cache is None or self._host_cache[0] != self.steps:
            st = self.state
            data = {name: st.numpy(name) for name in ("x", "u", "rho", "p", "kind", "pid",
                                                       "neighbours", "m", "phase", "theta")}
            for key in ("x", "u", "rho", "p", "m", "theta"):
                data[key] = data[key].astype(np.float64)
            self._host_cache = (self.steps, data)
        return self._host_cache[1]

    def steady_fields(self) -> dict:
        """ρ, u_x, u_y of the fluid averaged over bins of 4Δp (fixed points, for the steady test:
        particles move, so comparing them one by one would measure their circulation)."""
        d = self._host()
        fluid = d["kind"] == FLUID
        x, u, rho = d["x"][fluid], d["u"][fluid], d["rho"][fluid]
        lx, ly = self.case.domain.size
        width = 4.0 * self.setup.dp
        nbx, nby = max(1, int(lx / width)), max(1, int(ly / width))
        ix = np.clip((x[:, 0] / lx * nbx).astype(int), 0, nbx - 1)
        iy = np.clip((x[:, 1] / ly * nby).astype(int), 0, nby - 1)
        cell = ix * nby + iy
        count = np.maximum(np.bincount(cell, minlength=nbx * nby), 1)
        out = {}
        for name, values in (("rho", rho), ("ux", u[:, 0]), ("uy", u[:, 1])):
            out[name] = np.bincount(cell, values, minlength=nbx * nby) / count
        out["rho"][out["rho"] == 0] = self.setup.rho0  # empty bins (free surface)
        return out

    def snapshot(self) -> dict:
        """Particle snapshot (taichi_flow.output contract); wall u is the ghost velocity."""
        d = self._host()
        (x0, x1), (y0, y1) = self.layout.bounds
        return {"kind": "particles", "time": self.time, "step": self.steps,
                "positions": d["x"], "bounds": ((x0, x1), (y0, y1)),
                "smoothing_length": self.setup.h, "kernel": self.setup.kernel,
                "background_pressure": self.setup.p0,
                "fields": {"u": d["u"], "rho": d["rho"], "p": d["p"], "kind": d["kind"],
                           "id": d["pid"], "neighbours": d["neighbours"],
                           **({"phase": 1.0 - d["phase"]} if self.two_phase else {})},
                **({"spacing": self.setup.dp, "periodic": self.periodic} if self.two_phase
                   else {})}

    def diagnostics(self) -> dict:
        d = self._host()
        fluid = d["kind"] == FLUID
        u, rho, m = d["u"][fluid], d["rho"][fluid], d["m"][fluid]
        speed2 = (u**2).sum(axis=1)
        finite = bool(np.isfinite(d["x"]).all() and np.isfinite(speed2).all()
                      and np.isfinite(rho).all())
        umax = float(np.sqrt(speed2.max())) if finite else math.inf
        return {"time": self.time, "step": self.steps, "mass": float(m.sum()),
                "kinetic_energy": float(0.5 * (m * speed2).sum()) if finite else math.nan,
                "max_speed": umax, "mach": umax / self.setup.c,
                "max_density_variation": float(np.abs(self._density_ratio(d)[fluid] - 1).max())
                if finite else math.nan,
                **({"mass_fluid": float(m[d["phase"][fluid] == 0].sum()),
                    "mass_second_fluid": float(m[d["phase"][fluid] == 1].sum())}
                   if self.two_phase else {}),
                **(self._buffer_diagnostics(d) if self.pool is not None else {}),
                "mean_neighbours": float(d["neighbours"][fluid].mean()) if self.steps else None,
                "max_neighbours": int(self.grid.most_neighbours[None]) if self.steps else None,
                "max_acceleration": self.max_acceleration,
                "dt_force_ratio": self.force_dt_ratio(self.max_acceleration),
                "front_x": float(d["x"][fluid][:, 0].max()) + 0.5 * self.setup.dp
                if finite else math.nan,
                "finite": finite}

    def _buffer_diagnostics(self, d: dict) -> dict:
        """Particle count, the fluid mass that crossed inlet and outlet, and the thesis §4.2
        check: mean u_x per phase of the fluid within κh of the inlet over its prescribed value,
        mean p of the fluid within κh of the outlet over p^p, both over the last 10 steps."""
        mass_in, mass_out = self.pool.mass_crossed()
        u_fluid, u_second, p_out = self.pool.boundary_means()
        left = self.case.boundaries.left
        out = {"particles": int(len(d["x"])), "fluid_particles": int((d["kind"] == FLUID).sum()),
               "mass_in": mass_in, "mass_out": mass_out,
               "outlet_p_ratio": p_out / self.outlet_pressure,
               "inlet_u_ratio_fluid": u_fluid / left.velocity[0]}
        if left.second_fluid_velocity is not None:
            out["inlet_u_ratio_second_fluid"] = u_second / left.second_fluid_velocity[0]
        return out

    @property
    def series_columns(self) -> list[str]:
        """Extra series.csv columns of this solver: the run's max |a| and its force limit over
        Δt; the buffer check of open channels."""
        names = ["max_acceleration", "dt_force_ratio"]
        if self.pool is None:
            return names
        names += ["particles", "fluid_particles", "outlet_p_ratio", "inlet_u_ratio_fluid"]
        if self.case.boundaries.left.second_fluid_velocity is not None:
            names.append("inlet_u_ratio_second_fluid")
        return names

    def _density_ratio(self, d: dict) -> np.ndarray:
        """ρ/ρ0 of each particle's own phase (= Θ/Θ_lattice)."""
        return d["theta"] / self.setup.theta_lattice

    def stability_problem(self) -> str | None:
        """None if healthy, else a diagnosis naming step, time, particle, field and a remedy."""
        d = self._host()
        fluid = d["kind"] == FLUID
        s = self.case.sph
        where = f"step {self.steps} (t = {self.time:.6g} s)"
        knobs = (f"Δt = {self.dt:.4g} s, c = {self.setup.c:.4g} m/s, h = {self.setup.h:.4g} m; "
                 "raise sph.resolution, sph.sound_speed or sph.artificial_viscosity")
        most = int(self.grid.most_neighbours[None])
        if most > self.neighbour_slots:
            return (f"a particle had {most} neighbours within κh by {where}, more than its "
                    f"{self.neighbour_slots} list slots (sph.neighbour_capacity = "
                    f"{s.neighbour_capacity} × the start lattice's "
                    f"{self.lattice_neighbours}): the particles "
                    f"clumped; {knobs}, or raise sph.neighbour_capacity")
        if self.pool is not None and self.pool.overflow[None] > 0:
            return (f"the particle pool ({self.state.capacity} = initial count + "
                    f"sph.buffer_capacity × the fluid and buffer particles) is full at "
                    f"{where}: more fluid came in than left; raise sph.buffer_capacity")
        for name, arr in (("position", d["x"]), ("velocity", d["u"]), ("density", d["rho"])):
            bad = ~np.isfinite(arr.reshape(len(arr), -1)).all(axis=1)
            if bad.any():
                k = int(np.argmax(bad))
                return f"{name} is NaN/Inf at {where}, first particle id {d['pid'][k]}; {knobs}"
        ratio = self.force_dt_ratio(self.max_acceleration)
        if ratio < 1.0:
            return (f"the fluid reached |a| = {self.max_acceleration:.4g} m/s², whose force limit "
                    f"0.25 √(h/|a|) (eq. 2.6.5) is {ratio:.3f} of the constant Δt, by {where}; "
                    f"{knobs}")
        speed = np.sqrt((d["u"][fluid] ** 2).sum(axis=1))
        mach = speed / self.setup.c
        if mach.max() > s.max_mach:
            k = int(np.argmax(mach))
            return (f"Mach {mach.max():.3f} > sph.max_mach = {s.max_mach} at particle id "
                    f"{d['pid'][fluid][k]} (x = {d['x'][fluid][k].round(5).tolist()}) at "
                    f"{where}; {knobs}")
        var = np.abs(self._density_ratio(d)[fluid] - 1.0)
        if var.max() > s.max_density_variation:
            k = int(np.argmax(var))
            return (f"density variation {var.max():.3f} > sph.max_density_variation = "
                    f"{s.max_density_variation} at particle id {d['pid'][fluid][k]} at {where}; "
                    f"{knobs}")
        lx, ly = self.case.domain.size
        depth = 0.5 * self.setup.wall_layers * self.setup.dp  # half-way into the wall layers
        b = self.case.boundaries
        xf = d["x"][fluid]
        for side, out in (("left", xf[:, 0] < -depth), ("right", xf[:, 0] > lx + depth),
                          ("bottom", xf[:, 1] < -depth), ("top", xf[:, 1] > ly + depth)):
            if getattr(b, side).type == "wall" and out.any():
                k = int(np.argmax(out))
                return (f"fluid particle id {d['pid'][fluid][k]} went {depth:.3g} m into the "
                        f"{side} wall (x = {xf[k].round(5).tolist()}) at {where}; {knobs}")
        return None

    def describe(self) -> dict:
        s = self.setup
        return {"particles": self.state.n, "fluid_particles": self.n_fluid,
                **({"particle_capacity": self.state.capacity,
                    "buffer_layers": self.setup.wall_layers} if self.pool is not None else {}),
                "wall_particles": self.n_wall, "dp": s.dp, "h": s.h, "kernel": s.kernel,
                "support": s.support, "wall_layers": s.wall_layers, "sound_speed": s.c,
                "sound_speed_terms": s.sound_speed_terms, "B": s.B, "p0": s.p0,
                "mass": s.mass, "theta_lattice": s.theta_lattice, "dt": s.dt,
                "dt_limits": s.dt_limits, "density": self.case.sph.density,
                **({"viscous_rkl2_stages": s.viscous_stages} if s.viscous_stages else {}),
                **({"second_fluid_particles": int(self.phase.sum()), "sigma": s.sigma,
                    "sound_speed_phase": list(s.c_phase), "mass_phase": list(s.mass_phase),
                    "mu_phase": list(s.mu_phase)} if self.two_phase else {}),
                "grid_cells": [self.grid.ncx, self.grid.ncy],
                "neighbour_slots": self.neighbour_slots,
                "sides": {side: getattr(self.case.boundaries, side).type for side in SIDES}}

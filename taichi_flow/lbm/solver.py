"""Single-phase D2Q9 LBM solver: fused pull stream–collide over SoA populations.

Layout and loop form follow spec taichi-cpu-performance.md, measured again here: populations are
two ``(9, NX + 1, NY + 64 B)`` fields (y contiguous; padded so rows do not start at 4 KiB
multiples) ping-ponged by passing them as template arguments, so there is no copy kernel. The
loop ``for x: [bottom node]; for y: ...; [top node]`` keeps its inner loop branch-free (Taichi
1.7.4 emits scalar code for it here: the root pointer is reloaded after every store, which blocks
LLVM's vectoriser) and treats the bottom/top boundary nodes (walls, periodic wrap, Zou-He, solid
layer) while their column is in cache; a second, small loop does the left/right columns. Doing
the boundary rows in a separate strided pass cost 8 % of a step at 1024². One kernel launch
advances two time steps. Macroscopic fields are written only on the last step of
a :meth:`step` call. Every optional feature (force, MRT/BGK, moving walls, Zou-He sides, full-way
solid layer) is decided at compile time from the case.
"""


import math

import numpy as np
import taichi as ti

from .. import backend
from ..config.schema import SIDES
from ..config.units import derive
from ..controls import gravity_controls, update_control, wall_speed_control
from ..geometry.disturbance import load_side_ramps
from . import lattice
from .boundaries import SideSpec, make_boundaries
from .collision import make_collide
from .host_state import lattice_host_state, restore_lattice_host_state


def padded_extents(nx: int, ny: int, nbytes: int) -> tuple[int, int]:
    """Allocated (x, y) extents: rows and population planes land 64 B off a multiple of 4 KiB.

    With power-of-two extents every row and plane of both population sets starts at the same
    address modulo 4 KiB, and the 18 streams of a node update fight over the same cache sets;
    measured on this project's CPUs that costs 3-10x (benchmarks/lbm_throughput.py).
    """
    return nx + 1, ny + 64 // nbytes


class LBMSolver:
    """D2Q9 BGK/MRT solver for one :class:`~taichi_flow.config.Case` (backend.init first)."""

    def __init__(self, case, live: bool = False):
        self.case = case
        setup = derive(case)
        self.units, self.tau, self.nx, self.ny = setup.units, setup.tau, setup.nx, setup.ny
        self.dt = self.units.dt
        self.total_steps = setup.steps
        self.check_interval = case.lbm.check_interval
        self.mach_prescribed = setup.mach
        self.time = 0.0
        self.steps = 0
        real = backend.real()
        self.np_real = backend.numpy_real()
        u = self.units

        sides = {}
        for name in SIDES:
            bc = getattr(case.boundaries, name)
            vel = tuple(u.velocity_to_lattice(v) for v in (bc.velocity or (0.0, 0.0)))
            dens = u.pressure_to_lattice_density(bc.pressure) if bc.pressure is not None else 1.0
            sides[name] = SideSpec(kind=bc.type, velocity=vel, density=dens,
                                   fullway=bc.type == "wall" and case.lbm.bounce_back == "fullway",
                                   block_backflow=bc.backflow == "block",
                                   ramped=bc.type == "velocity" and bc.ramp_time > 0)
        self.sides = sides
        pad = {s: int(sides[s].fullway) for s in SIDES}
        self.offset = (pad["left"], pad["bottom"])
        NX = self.nx + pad["left"] + pad["right"]
        NY = self.ny + pad["bottom"] + pad["top"]
        NXP, NYP = padded_extents(NX, NY, np.dtype(self.np_real).itemsize)
        self.shape = (NX, NY)

        omega = 1.0 / self.tau
        if case.lbm.collision == "mrt":
            rates = lattice.standard_rates(self.tau, *(case.lbm.rates or ()))
        else:
            rates = (omega,) * 9
        self.rates = rates
        g = tuple(u.acceleration_to_lattice(a) for a in case.body_force)
        force = g if any(v != 0.0 for v in g) else None
        wall_speed = max((math.hypot(*getattr(case.boundaries, s).velocity) for s in SIDES
                          if sides[s].kind == "wall" and getattr(case.boundaries, s).velocity),
                         default=0.0)
        self.controls = {c.name: c for c in (gravity_controls(case.body_force)
                                             + wall_speed_control(wall_speed))} if live else {}
        self._wall_speed0 = wall_speed
        self._live_force = self._live_wall_scale = None
        if "gravity_x" in self.controls:
            self._live_force = force = ti.Vector.field(2, real, shape=())
            self._live_force[None] = g
        if "wall_speed" in self.controls:
            self._live_wall_scale = ti.field(real, shape=())
            self._live_wall_scale[None] = 1.0
        collide, moments = make_collide(case.lbm.collision, omega, rates, force, real)
        # soft-start ramps of velocity sides: one factor per side in a field
        ramps = any(spec.ramped for spec in sides.values())
        self._inlet_scale = ti.field(real, shape=len(SIDES)) if ramps else None
        self._ramping = False
        is_solid, solid_update, pull_boundary, open_boundary, has_fullway = make_boundaries(
            sides, NX, NY, real, self._live_wall_scale, self._inlet_scale)

        self.f = [ti.field(real, shape=(9, NXP, NYP)) for _ in range(2)]
        self.rho = ti.field(real, shape=(NXP, NYP))
        self.ux = ti.field(real, shape=(NXP, NYP))
        self.uy = ti.field(real, shape=(NXP, NYP))
        self._cur = 0
        rho_f, ux_f, uy_f = self.rho, self.ux, self.uy
        serial = backend.serial_loops()  # one CPU thread: no thread-pool hand-off per loop
        EX, EY = lattice.EX, lattice.EY

        @ti.func
        def store(dst, x, y, out, rho, ux, uy, macro: ti.template()):
            for i in ti.static(range(9)):
                dst[i, x, y] = out[i]
            if ti.static(macro):
                rho_f[x, y] = rho
                ux_f[x, y] = ux
                uy_f[x, y] = uy

        @ti.func
        def boundary_node(src, dst, x, y, macro: ti.template()):
            solid = False
            if ti.static(has_fullway):
                solid = is_solid(x, y)
            if solid:
                solid_update(src, dst, x, y)
            else:
                f = open_boundary(pull_boundary(src, x, y), x, y)
                out, rho, ux, uy = collide(f)
                store(dst, x, y, out, rho, ux, uy, macro)

        @ti.func
        def rows(src, dst, macro: ti.template()):
            """Columns 1..NX-2: branch-free interior run, then the bottom and top nodes.

            The bottom/top nodes are done with their column, while its cache lines are hot.
            """
            ti.loop_config(serialize=serial)
            for x in range(1, NX - 1):
                for y in range(1, NY - 1):
                    f = ti.Vector([src[i, x - EX[i], y - EY[i]] for i in ti.static(range(9))])
                    out, rho, ux, uy = collide(f)
                    store(dst, x, y, out, rho, ux, uy, macro)
                for j in range(2):  # a loop, not two calls: the boundary code is inlined once
                    boundary_node(src, dst, x, j * (NY - 1), macro)

        @ti.func
        def side_columns(src, dst, macro: ti.template()):
            """The left and right columns (x = 0, NX-1), corners included."""
            ti.loop_config(serialize=serial)
            for k in range(2 * NY):
                x, y = 0, k
                if k >= NY:
                    x, y = NX - 1, k - NY
                boundary_node(src, dst, x, y, macro)

        @ti.kernel
        def advance_one(src: ti.template(), dst: ti.template(), macro: ti.template()):
            rows(src, dst, macro)
            side_columns(src, dst, macro)

        @ti.kernel
        def advance_two(a: ti.template(), b: ti.template(), macro: ti.template()):
            rows(a, b, False)
            side_columns(a, b, False)
            rows(b, a, macro)
            side_columns(b, a, macro)

        @ti.kernel
        def macroscopic(src: ti.template()):
            ti.loop_config(serialize=serial)
            for x, y in ti.ndrange(NX, NY):
                if not is_solid(x, y):
                    rho, ux, uy = moments(ti.Vector([src[i, x, y] for i in ti.static(range(9))]))
                    rho_f[x, y] = rho
                    ux_f[x, y] = ux
                    uy_f[x, y] = uy

        @ti.kernel
        def initialise(dst: ti.template(), ux: real, uy: real):
            """Equilibrium at rest density and the initial velocity; solid nodes hold nothing."""
            for x, y in ti.ndrange(NX, NY):
                usq = 1.5 * (ux * ux + uy * uy)
                for i in ti.static(range(9)):
                    eu = EX[i] * ux + EY[i] * uy
                    feq = lattice.W[i] * (1.0 + 3.0 * eu + 4.5 * eu * eu - usq)
                    dst[i, x, y] = 0.0 if is_solid(x, y) else feq

        self._advance_one, self._advance_two, self._macroscopic = (
            advance_one, advance_two, macroscopic)
        self._initialise = initialise
        self.reset()

    def reset(self) -> None:
        """Back to the initial state at t = 0 (kernels are kept; controls keep their values)."""
        ux0, uy0 = (self.units.velocity_to_lattice(v) for v in self.case.initial_velocity)
        self._initialise(self.f[self._cur], ux0, uy0)
        self._macroscopic(self.f[self._cur])
        self.steps, self.time = 0, 0.0
        self._fields_cache = None
        self._set_ramp(0.0)

    host_state = lattice_host_state  # checkpoint counters (taichi_flow.checkpoint)
    restore_host_state = restore_lattice_host_state

    def _set_ramp(self, t: float) -> None:
        """The velocity sides' ramp factors at time t; ``_ramping`` while any is below 1."""
        if self._inlet_scale is not None:
            self._ramping = load_side_ramps(self._inlet_scale, self.case.boundaries, t,
                                            self.np_real)

    def set_control(self, name: str, value: float) -> None:
        """Change a live control (see taichi_flow.controls); the next step uses it."""
        control = update_control(self.controls, name, value)
        if name.startswith("gravity_"):
            acc = [self.controls[f"gravity_{a}"].value for a in "xy"]
            self._live_force[None] = [self.units.acceleration_to_lattice(a) for a in acc]
        else:
            self._live_wall_scale[None] = control.value / self._wall_speed0

    # -- state ---------------------------------------------------------------------------
    def set_populations(self, f: np.ndarray) -> None:
        """Set the post-collision populations, shape (9, NX, NY) including any solid layer."""
        NX, NY = self.shape
        if f.shape != (9, NX, NY):
            raise ValueError(f"populations must have shape {(9, NX, NY)}, got {f.shape}")
        full = np.zeros(self.f[0].shape, dtype=self.np_real)
        full[:, :NX, :NY] = f
        self.f[self._cur].from_numpy(full)
        self._macroscopic(self.f[self._cur])
        self._fields_cache = None

    def populations(self) -> np.ndarray:
        NX, NY = self.shape
        return self.f[self._cur].to_numpy()[:, :NX, :NY].astype(np.float64)

    def step(self, n: int = 1) -> None:
        """Advance n time steps (two per kernel launch); macroscopic fields are up to date and every
        launch has finished on return.

        While a velocity side ramps up, its factor is set before every launch (at the launch's
        first step)."""
        while n > 0 and self._ramping:
            self._set_ramp((self.steps + 1) * self.dt)
            chunk = min(n, 2)
            self._advance(chunk)
            n -= chunk
        if n > 0:
            self._advance(n)
        backend.synchronize()

    def _advance(self, n: int) -> None:
        a, b = self.f[self._cur], self.f[1 - self._cur]
        pairs, odd = divmod(n, 2)
        for k in range(pairs):
            self._advance_two(a, b, not odd and k == pairs - 1)
        if odd:
            self._advance_one(a, b, True)
            self._cur = 1 - self._cur
        self.steps += n
        self.time = self.steps * self.dt

    # -- outputs -------------------------------------------------------------------------
    def lattice_fields(self) -> dict:
        """ρ, u_x, u_y in lattice units on the fluid nodes, shape (nx, ny), float64.

        Copied from the device once per step count; diagnostics, stability check, steady test
        and snapshot of the same step share the copy.
        """
        if self._fields_cache is None or self._fields_cache[0] != self.steps:
            i0, j0 = self.offset
            crop = np.s_[i0 : i0 + self.nx, j0 : j0 + self.ny]
            self._fields_cache = (self.steps, {
                name: field.to_numpy()[crop].astype(np.float64)
                for name, field in (("rho", self.rho), ("ux", self.ux), ("uy", self.uy))})
        return self._fields_cache[1]

    def steady_fields(self) -> dict:
        """The fields the steady-state test compares (solver protocol)."""
        return self.lattice_fields()

    @property
    def work_per_step(self) -> int:
        return self.nx * self.ny

    values_per_node = 18  # least traffic of a node update: 9 populations read, 9 written
    values_moved_per_node = 18  # what the step moves (ρ, u are written once per step(n) call)
    population_sets = 2  # pull from one set into the other

    @property
    def population_shape(self) -> tuple[int, int, int]:
        return self.f[0].shape

    def snapshot(self) -> dict:
        """Grid snapshot in SI units (taichi_flow.output contract); nodes at (i + ½)Δx."""
        lf = self.lattice_fields()
        u = self.units
        vel = np.stack([lf["ux"], lf["uy"]], axis=-1) * u.velocity_scale
        return {"kind": "grid", "time": self.time, "step": self.steps,
                "origin": (0.5 * u.dx, 0.5 * u.dx), "spacing": (u.dx, u.dx),
                "fields": {"rho": u.density_to_physical(lf["rho"]),
                           "p": u.lattice_density_to_pressure(lf["rho"]), "u": vel}}

    def diagnostics(self) -> dict:
        """Mass, kinetic energy, max |u| and Mach (lattice mass; SI energy and speed)."""
        lf = self.lattice_fields()
        speed2 = lf["ux"] ** 2 + lf["uy"] ** 2
        u = self.units
        finite = bool(np.isfinite(lf["rho"]).all() and np.isfinite(speed2).all())
        umax_lu = float(np.sqrt(speed2.max())) if finite else math.inf
        return {"time": self.time, "step": self.steps,
                "mass": float(lf["rho"].sum()),
                "kinetic_energy": float(0.5 * u.rho0 * (lf["rho"] * speed2).sum()
                                        * u.velocity_scale**2 * u.dx**2),
                "max_speed": umax_lu * u.velocity_scale,
                "mach": umax_lu / math.sqrt(lattice.CS2),
                "min_density": float(lf["rho"].min()) if finite else math.nan,
                "finite": finite}

    def stability_problem(self) -> str | None:
        """None if the state is healthy, else a diagnosis naming step, time, where and a remedy."""
        lf = self.lattice_fields()
        rho, ux, uy = lf["rho"], lf["ux"], lf["uy"]
        where = f"step {self.steps} (t = {self.time:.6g} s)"
        knobs = (f"τ = {self.tau:.5g}; raise lbm.resolution, lower lbm.u_lattice, or use "
                 "collision: mrt")
        dx = self.units.dx
        for name, arr in (("density", rho), ("velocity x", ux), ("velocity y", uy)):
            bad = ~np.isfinite(arr)
            if bad.any():
                i, j = np.argwhere(bad)[0]
                return (f"{name} is NaN/Inf at {where}, first at node ({i}, {j}) "
                        f"(x = {(i + 0.5) * dx:.4g} m, y = {(j + 0.5) * dx:.4g} m); {knobs}")
        if rho.min() <= 0:
            i, j = np.unravel_index(np.argmin(rho), rho.shape)
            return f"negative density {rho.min():.4g} at node ({i}, {j}) at {where}; {knobs}"
        mach = np.sqrt(ux**2 + uy**2) / math.sqrt(lattice.CS2)
        if mach.max() > self.case.lbm.max_mach:
            i, j = np.unravel_index(np.argmax(mach), mach.shape)
            return (f"Mach {mach.max():.3f} > lbm.max_mach = {self.case.lbm.max_mach} at node "
                    f"({i}, {j}) at {where}; {knobs}")
        return None

    def describe(self) -> dict:
        return {"nx": self.nx, "ny": self.ny, "dx": self.units.dx, "dt": self.units.dt,
                "tau": self.tau, "collision": self.case.lbm.collision,
                "rates": list(self.rates), "bounce_back": self.case.lbm.bounce_back}

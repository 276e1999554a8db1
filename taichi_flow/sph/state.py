"""Particle state: Taichi fields sized once to a capacity, with the active count on the host.

Per particle: position, velocity u^n (predicted, used by the pair terms and output), half-step
velocity u^{n-1/2}, acceleration a^n, mass, number density Θ, volume 1/Θ (stored so that the pair
loops multiply instead of divide), density, pressure, density rate (continuity option only), kind
(geometry.FLUID / walls), a stable id, the prescribed wall velocity and wall normal
(walls), the side vector of a solid box's particle (scenes with solids), the first-order
gradient-correction matrix L (if enabled) and the neighbour count; with the transport-velocity
formulation the transport-velocity offset ũ − u of the last step (kept: the next step's stress A
needs it) and the background acceleration a_b of the current one.
Nothing is allocated inside the time loop; ``reorder`` permutes every field into cell order for
memory locality.
"""

import numpy as np
import taichi as ti

from ..geometry import FLUID, INLET

VECTOR_FIELDS = ("x", "u", "v_half", "a", "wall_u", "wall_n")
SCALAR_FIELDS = ("m", "theta", "vol", "rho", "p")
CONTINUITY_FIELDS = ("drho", "drho_prev")  # allocated only with the continuity equation
INT_FIELDS = ("kind", "pid", "neighbours", "phase")  # phase: 0 fluid, 1 second fluid


class ParticleState:
    def __init__(self, capacity: int, real, correction: bool = False, continuity: bool = False,
                 tension: bool = False, shifting: bool = False, wetting: bool = False,
                 wall_colour: bool = False, solids: bool = False, transport: bool = False):
        self.capacity = capacity
        self.n = 0
        self.scalar_fields = SCALAR_FIELDS + (CONTINUITY_FIELDS if continuity else ()) + \
            (("wall_sigma",) if wetting else ())  # σ^{s,second fluid} of a wall particle
        self.vector_fields = VECTOR_FIELDS + (("wall_side",) if solids else ()) + \
            (("transport",) if transport else ())  # ũ − u (sph.transport_velocity)
        self.transport = None
        self.wall_side = None  # n_e / d of a solid-box particle (geometry.box), with solids only
        for name in self.vector_fields:
            setattr(self, name, ti.Vector.field(2, real, capacity))
        for name in self.scalar_fields:
            setattr(self, name, ti.field(real, capacity))
        for name in INT_FIELDS:
            setattr(self, name, ti.field(ti.i32, capacity))
        self.L = ti.Matrix.field(2, 2, real, capacity) if correction else None
        # colour normal and capillary tensor Π, recomputed every step (not reordered)
        self.normal = ti.Vector.field(2, real, capacity) if tension else None
        self.tension = ti.Matrix.field(2, 2, real, capacity) if tension else None
        # wall particles: Shepard mean of the fluid neighbours' second-fluid fraction (colour)
        self.wall_colour = ti.field(real, capacity) if wall_colour else None
        self.shift = ti.Vector.field(2, real, capacity) if shifting else None  # δr, per step
        # a_b of sph.transport_velocity, per step
        self.background_acc = ti.Vector.field(2, real, capacity) if transport else None
        self._scratch = {"vector": ti.Vector.field(2, real, capacity),
                         "scalar": ti.field(real, capacity), "int": ti.field(ti.i32, capacity)}
        self._reorder = self._make_reorder()
        self.copy_particle = self._make_copy()

    def load(self, **arrays) -> None:
        """Set the first n entries of the named fields from numpy arrays of equal length."""
        lengths = {len(a) for a in arrays.values()}
        if len(lengths) != 1:
            raise ValueError(f"arrays of different lengths: {lengths}")
        n = lengths.pop()
        if n > self.capacity:
            raise ValueError(f"{n} particles exceed the capacity {self.capacity}")
        for name, values in arrays.items():
            field = getattr(self, name)
            full = field.to_numpy()
            full[:n] = values
            field.from_numpy(full)
        self.n = n

    def numpy(self, name: str) -> np.ndarray:
        """The first n entries of a field as a numpy array."""
        return getattr(self, name).to_numpy()[: self.n]

    def _persistent_fields(self) -> list:
        """Every field a particle carries from step to step (the rest is recomputed)."""
        return [getattr(self, name)
                for name in self.vector_fields + self.scalar_fields + INT_FIELDS]

    def _make_copy(self):
        fields = self._persistent_fields()

        @ti.func
        def copy_particle(src, dst):
            """Particle dst becomes a copy of particle src (buffer spawns and compaction)."""
            for field in ti.static(fields):
                field[dst] = field[src]

        return copy_particle

    def _make_reorder(self):
        scratch = [self._scratch["vector"]] * len(self.vector_fields) + \
            [self._scratch["scalar"]] * len(self.scalar_fields) + \
            [self._scratch["int"]] * len(INT_FIELDS)
        groups = list(zip(self._persistent_fields(), scratch, strict=True))

        @ti.kernel
        def reorder(n: ti.i32, order: ti.template()):
            for field, tmp in ti.static(groups):
                for k in range(n):
                    tmp[k] = field[order[k]]
                for k in range(n):
                    field[k] = tmp[k]

        return reorder

    def reorder(self, order) -> None:
        """Permute particles so that particle k becomes the old particle order[k]."""
        self._reorder(self.n, order)


@ti.func
def carries_phase(kind):
    """Fluid and buffer particles: their own phase, mass and colour take part in the two-phase
    terms (the interface stress is computed inside the buffers too, thesis §4.2); walls do not."""
    return kind == FLUID or kind >= INLET

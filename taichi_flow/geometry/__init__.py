"""Method-agnostic geometry: the case's box, its sides and the fluid region."""

from .box import (
    FLUID,
    INLET,
    NO_SLIP_WALL,
    OUTLET,
    SLIP_WALL,
    ParticleLayout,
    box_particles,
)

__all__ = ["FLUID", "INLET", "NO_SLIP_WALL", "OUTLET", "SLIP_WALL", "ParticleLayout",
           "box_particles"]

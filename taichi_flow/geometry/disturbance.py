"""Inlet time signals: the soft-start ramp of a velocity side and the interface disturbance
(the second_fluid_span of a velocity inlet moved in time).

Experiments never feed a pipe a perfectly flat interface, and a convectively unstable stratified
flow only shows its waves (and their growth into slugs) within the pipe length if something seeds
them. The span edges are displaced by

    δ(t) = A √(2/N) Σ_k sin(2π f_k t + φ_k),    f_k ~ U(f0, f1), φ_k ~ U(0, 2π),

a band-limited signal of RMS A (over times long against 1/f0) drawn from ``seed``, the same for
both methods. The frequencies are random, not evenly spaced: a comb of evenly spaced lines
(tried first, 0.25 Hz apart) imposes its own lines on the slug periodogram (the LBM pipe's peak
sat on the comb's 1.0 Hz line for two seeds). Edges at the side's ends stay there (the span is
clipped to the side).
"""

import math

import numpy as np

from ..config.schema import SIDES


def ramp_factor(t: float, ramp_time: float) -> float:
    """½(1 − cos πt/T) for t < T = ramp_time, then 1 (1 throughout for T = 0): the factor on a
    velocity side's velocities, smooth in u and in du/dt at t = T."""
    if t >= ramp_time:
        return 1.0
    return 0.5 * (1.0 - math.cos(math.pi * max(t, 0.0) / ramp_time))


def load_side_ramps(field, boundaries, t: float, dtype) -> bool:
    """Write each side's ramp factor at time t into ``field`` (one entry per SIDES, 1 for a side
    without a ramp); True while any is below 1."""
    factors = [ramp_factor(t, getattr(boundaries, side).ramp_time) for side in SIDES]
    field.from_numpy(np.array(factors, dtype=dtype))
    return min(factors) < 1.0


class DisturbanceSignal:
    """δ(t) of a case's ``interface_disturbance`` block and the displaced span."""

    def __init__(self, spec, span: tuple[float, float], side_length: float):
        self.amplitude = spec.amplitude
        rng = np.random.default_rng(spec.seed)
        self.frequencies = rng.uniform(*spec.band, spec.modes)
        self.phases = rng.uniform(0.0, 2.0 * np.pi, spec.modes)
        self.span, self.side_length = span, side_length

    def offset(self, t: float) -> float:
        """δ(t) in m."""
        waves = np.sin(2.0 * np.pi * self.frequencies * t + self.phases)
        return float(self.amplitude * np.sqrt(2.0 / len(waves)) * waves.sum())

    def span_at(self, t: float) -> tuple[float, float]:
        """The span [s0, s1] at time t; an edge on the side's end (0 or its length) stays."""
        d = self.offset(t)
        s0, s1 = self.span
        moved = [s if s <= 0.0 or s >= self.side_length else
                 min(max(s + d, 0.0), self.side_length) for s in (s0, s1)]
        return moved[0], moved[1]

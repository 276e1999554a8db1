"""Run-time controls: parameters a viewer may change while a case runs, without recompiling.

A solver built with ``live=True`` reads these from Taichi fields instead of compile-time constants
(so only a live session pays the one extra load per node or particle); ``solver.controls`` lists
them and ``solver.set_control(name, value)`` changes one. A :class:`ControlLog` records every change
as ``step,time,name,value`` rows; ``taichi-flow run CASE --replay LOG`` applies the same changes at
the same steps, so an interactive session can be replayed headless.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path


@dataclass
class Control:
    name: str
    label: str
    value: float
    low: float
    high: float

    def checked(self, value: float) -> float:
        value = float(value)
        if not (self.low <= value <= self.high) or not math.isfinite(value):
            raise ValueError(f"control {self.name!r} = {value:g} is outside its range "
                             f"[{self.low:g}, {self.high:g}]")
        return value


def update_control(controls: dict[str, Control], name: str, value: float) -> Control:
    """Set ``controls[name]`` to ``value`` after checking name and range; return it."""
    if name not in controls:
        raise ValueError(f"unknown control {name!r}; this run has: "
                         f"{', '.join(controls) or 'none (build the solver with live=True)'}")
    control = controls[name]
    control.value = control.checked(value)
    return control


def gravity_controls(body_force) -> list[Control]:
    """gravity_x / gravity_y within ±2|g| of the case's body force (none without gravity)."""
    g = math.hypot(*body_force)
    if g == 0.0:
        return []
    return [Control(f"gravity_{axis}", f"gravity {axis} [m/s^2]", float(v), -2.0 * g, 2.0 * g)
            for axis, v in zip("xy", body_force, strict=True)]


def wall_speed_control(speed: float) -> list[Control]:
    """wall_speed: the moving walls' speed, between −2U and 2U (none without a moving wall)."""
    if speed == 0.0:
        return []
    return [Control("wall_speed", "wall speed [m/s]", float(speed), -2.0 * abs(speed),
                    2.0 * abs(speed))]


def inlet_scale_control(has_inlet: bool) -> list[Control]:
    """inlet_scale: a factor on every velocity-inlet velocity (both phases), 0…2."""
    return [Control("inlet_scale", "inlet velocity ×", 1.0, 0.0, 2.0)] if has_inlet else []


class ControlLog:
    """Appends ``step,time,name,value`` rows to a CSV file (header written once)."""

    FIELDS = ("step", "time", "name", "value")

    def __init__(self, path: Path | str):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with self.path.open("w", newline="") as fh:
            csv.writer(fh).writerow(self.FIELDS)

    def append(self, step: int, time: float, name: str, value: float) -> None:
        with self.path.open("a", newline="") as fh:
            csv.writer(fh).writerow((step, repr(float(time)), name, repr(float(value))))


def read_log(path: Path | str) -> list[tuple[int, str, float]]:
    """(step, name, value) rows of a control log, in step order."""
    with Path(path).open(newline="") as fh:
        rows = [(int(r["step"]), r["name"], float(r["value"])) for r in csv.DictReader(fh)]
    return sorted(rows, key=lambda r: r[0])


def constant_or_live(constant, field, real):
    """A Taichi function returning the 2-vector ``constant`` (compiled in) or, when ``field`` (a
    0-D vector field) is given, the field's value read at run time."""
    import taichi as ti

    live = field is not None
    cx, cy = constant

    @ti.func
    def value():
        v = ti.Vector([cx, cy], dt=real)
        if ti.static(live):
            v = field[None]
        return v

    return value

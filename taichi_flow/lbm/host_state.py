"""Host-side counters of a lattice solver that a checkpoint keeps besides its Taichi fields."""


def lattice_host_state(solver) -> dict:
    """Step count, which population buffer is current, whether an inlet still ramps, controls."""
    return {"steps": solver.steps, "current": solver._cur, "ramping": solver._ramping,
            "controls": {name: c.value for name, c in solver.controls.items()}}


def restore_lattice_host_state(solver, host: dict) -> None:
    """Counters of :func:`lattice_host_state`, after the checkpoint's fields were loaded."""
    solver.steps, solver._cur = int(host["steps"]), int(host["current"])
    solver._ramping = bool(host["ramping"])
    solver.time = solver.steps * solver.dt
    for name, value in host["controls"].items():
        solver.controls[name].value = value
    solver._fields_cache = None

"""Simulation: build the solver a case names, run it to t_end with progress, outputs and checks.

The run directory gets ``case.yaml`` (the resolved case), ``series.csv``, ``vtk/`` (.vti + .pvd),
``frames/``, ``movie.mp4`` and ``summary.json``. Outputs see only snapshots, never the solver.
"""

from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import backend, checkpoint
from .analysis.bubbles import (
    capillary_rise_errors,
    contact_angle_from_droplet,
    inlet_outlet_errors,
    laplace_errors,
    tip_heights,
)
from .analysis.metrics import ghia_errors, ghia_profiles, relative_l2
from .analysis.particles import buffer_check_errors, shepard_sample
from .analysis.references import layered_poiseuille_velocity, martin_moyce, poiseuille_velocity
from .analysis.slugs import SlugMonitor
from .config.loading import case_to_yaml
from .lbm import roofline

SERIES_COLUMNS = ["time", "step", "mass", "kinetic_energy", "max_speed", "mach", "steady_change"]
SLUG_COLUMNS = ["holdup_mean", "holdup_probe", "n_light_regions", "n_taylor_bubbles", "n_slugs",
                "slug_length_mean", "u_mixture", "u_gas", "u_liquid", "dp", "dp_over_p0",
                "regime"]

CAPILLARY_SERIES = ("capillary_height_gap", "capillary_height_outer",
                    "capillary_mean_height_gap", "capillary_mean_height_outer")


class RunDirectoryError(RuntimeError):
    pass


class InstabilityError(RuntimeError):
    """The run went unstable; the message is the diagnosis, outputs so far are kept."""


@dataclass
class RunResult:
    directory: Path
    summary: dict
    snapshot: dict = field(repr=False)


def make_solver(case, live: bool = False):
    """The solver for ``case.method`` (backend.init must have been called); ``live`` builds the
    run-time controls (taichi_flow.controls) instead of compiling those parameters in."""
    if case.method == "lbm" and case.second_fluid is not None:
        from .lbm.two_phase import ColourGradientSolver

        return ColourGradientSolver(case, live=live)
    if case.method == "lbm":
        from .lbm.solver import LBMSolver

        return LBMSolver(case, live=live)
    if case.method == "sph":
        from .sph.solver import SPHSolver

        return SPHSolver(case, live=live)
    raise ValueError(f"method {case.method!r} is not implemented")


def prepare_directory(out: Path, overwrite: bool) -> Path:
    out = Path(out)
    if out.exists() and any(out.iterdir()) and not overwrite:
        raise RunDirectoryError(f"output directory {out} is not empty; pass --overwrite or "
                                "choose another --out")
    out.mkdir(parents=True, exist_ok=True)
    return out


def case_metrics(case, snapshot: dict, history: list[dict] | None = None,
                 rate: float | None = None, profiles: list[dict] | None = None,
                 slugs: SlugMonitor | None = None) -> dict:
    """Every metric the case defines, from the final snapshot, the diagnostics history (one row
    per output) and the Ghia profiles of the averaging window; same names for both methods."""
    metrics = {}
    history = history or []
    if case.analysis.ghia is not None:
        mean = None
        if profiles:
            mean = {k: np.mean([p[k] for p in profiles], axis=0) for k in profiles[0]}
            metrics["ghia_profiles_averaged"] = len(profiles)
        metrics.update(ghia_errors(snapshot, case.analysis.ghia.re, case.reference.velocity,
                                   case.reference.length, profiles=mean))
    if case.analysis.poiseuille:
        metrics["profile_l2"] = poiseuille_error(case, snapshot)
    if case.analysis.hydrostatic:
        metrics.update(hydrostatic_errors(case, snapshot))
    if case.analysis.laplace:
        metrics.update(laplace_errors(snapshot, case.surface_tension, case.fluid.viscosity,
                                      case.fluid.density))
    if case.analysis.layered_poiseuille:
        metrics["profile_l2"] = layered_poiseuille_error(case, snapshot)
    if slugs is not None:
        metrics.update(slugs.metrics(history))
    if case.analysis.capillary_rise is not None:
        metrics.update(capillary_rise_errors(snapshot, case))
    if case.analysis.inlet_outlet:
        metrics.update(buffer_check_errors(history) if snapshot["kind"] == "particles"
                       else inlet_outlet_errors(snapshot, case.boundaries))
    if case.analysis.rayleigh_taylor:
        metrics["tip_positions"] = [[h["time"], h["bubble_tip"], h["spike_tip"]]
                                    for h in history]
    if case.analysis.contact_angle is not None:
        metrics.update(contact_angle_from_droplet(snapshot, case.analysis.contact_angle.wall,
                                                  case.domain.size))
        metrics["contact_angle_drift_deg"] = contact_angle_drift(history)
    if case.analysis.dam_break is not None:
        metrics.update(dam_break_errors(case, history))
    if case.method == "sph":
        metrics["particle_steps_per_s"] = rate
        metrics["mean_neighbours"] = history[-1].get("mean_neighbours") if history else None
        ratio = history[-1].get("dt_force_ratio") if history else None
        metrics["dt_force_ratio"] = ratio if ratio is not None and math.isfinite(ratio) else None
    return metrics


def segment_roofline(solver, segment: dict, status: str) -> dict | None:
    """This segment's MLUPS (first, compiling call left out) against the copy-bandwidth ceiling
    measured now, on the same arch and threads (lbm/roofline.py); None where the segment timed
    no step or was interrupted, and the error where the measurement itself fails (the summary
    is still written)."""
    if segment["timed_s"] <= 0 or status == "interrupted":
        return None
    mlups = segment["timed_steps"] * solver.work_per_step / segment["timed_s"] / 1e6
    try:
        return roofline.measure(solver, mlups)
    except (RuntimeError, MemoryError) as exc:  # e.g. no device memory left for the copy
        return {"mlups": mlups, "error": f"{type(exc).__name__}: {exc}"}


def contact_angle_drift(history: list[dict]) -> float | None:
    """Change of the droplet angle over the last quarter of the run (the output nearest 3/4 of
    the time to the last one): how far from its steady state the measured angle still is."""
    rows = [h for h in history if h.get("contact_angle_deg") is not None]
    earlier = [h for h in rows if h["time"] < rows[-1]["time"]] if rows else []
    if not earlier:
        return None
    earlier = min(earlier, key=lambda h: abs(h["time"] - 0.75 * rows[-1]["time"]))
    return rows[-1]["contact_angle_deg"] - earlier["contact_angle_deg"]


def dam_break_errors(case, history: list[dict]) -> dict:
    """Largest relative error of the front x(t) against Martin & Moyce for T ≤ analysis.until.

    The front is interpolated linearly in time between outputs; data beyond the run's end are
    skipped and counted in ``front_points``. As a diagnosis (the experiment's release instant is
    uncertain), ``front_release_delay_T`` is the delay ΔT of the experiment's start, scanned in
    steps of 0.005 up to 1, that minimises the largest error of x(T − ΔT), and
    ``front_rel_error_delayed`` that error; ``front_rel_error`` stays the undelayed comparison.
    """
    db = case.analysis.dam_break
    a, g = db.column_width, math.hypot(*case.body_force)
    t_ref, z_ref = martin_moyce()
    keep = t_ref <= db.until
    times = np.array([row["time"] for row in history])
    fronts = np.array([row["front_x"] for row in history])
    t_data = t_ref[keep] / math.sqrt(2.0 * g / a)
    inside = t_data <= times[-1] if len(times) else np.zeros_like(t_data, bool)
    if not inside.any():
        return {"front_rel_error": None, "front_points": 0}
    z_data = z_ref[keep][inside]

    def errors(delay_T: float) -> np.ndarray:
        t_model = t_data[inside] - delay_T / math.sqrt(2.0 * g / a)
        return np.abs(np.interp(t_model, times, fronts) / a - z_data) / z_data

    rel = errors(0.0)
    delays = np.arange(0.0, 1.0 + 1e-9, 0.005)
    worst = [errors(d).max() for d in delays]
    best = int(np.argmin(worst))
    return {"front_rel_error": float(rel.max()), "front_points": int(inside.sum()),
            "front_rel_errors": [float(r) for r in rel],
            "front_release_delay_T": float(delays[best]),
            "front_rel_error_delayed": float(worst[best])}


def poiseuille_error(case, snapshot: dict) -> float:
    """Relative L2 of the x-averaged u_x(y) against the body-force Poiseuille profile."""
    lx, ly = case.domain.size
    if snapshot["kind"] == "grid":
        ux = snapshot["fields"]["u"][..., 0]
        y = snapshot["origin"][1] + snapshot["spacing"][1] * np.arange(ux.shape[1])
        profile = ux.mean(axis=0)
    else:  # Shepard samples on 8 vertical lines at the particle rows' heights
        rows = case.sph.resolution
        y = (np.arange(rows) + 0.5) * ly / rows
        xs = (np.arange(8) + 0.5) * lx / 8
        points = np.array([(x, yy) for x in xs for yy in y])
        profile = shepard_sample(snapshot, points, "u")[:, 0].reshape(len(xs), rows).mean(0)
    exact = poiseuille_velocity(y, ly, case.body_force[0], case.fluid.viscosity)
    return relative_l2(profile, exact)


def layered_poiseuille_error(case, snapshot: dict) -> float:
    """Relative L2 of the x-averaged u_x(y) against the two-layer analytic profile.

    The second fluid's first region must be a flat layer (its level is the interface).
    """
    layer = case.second_fluid.regions[0]
    if layer.shape != "layer" or layer.amplitude != 0:
        raise ValueError("analysis.layered_poiseuille: second_fluid.regions[0] must be a flat "
                         "layer")
    a, b = case.fluid, case.second_fluid
    fluid_props, second_props = ((f.density, f.density * f.viscosity) for f in (a, b))
    lower, upper = (fluid_props, second_props) if layer.above else (second_props, fluid_props)
    if snapshot["kind"] == "particles":  # mean u_x of the fluid particles in rows of Δp
        fields = snapshot["fields"]
        fluid = np.asarray(fields["kind"]) == 0
        rows = case.sph.resolution
        y_p = np.asarray(snapshot["positions"], dtype=np.float64)[fluid, 1]
        row = np.clip((y_p / case.domain.size[1] * rows).astype(int), 0, rows - 1)
        count = np.maximum(np.bincount(row, minlength=rows), 1)
        profile = np.bincount(row, np.asarray(fields["u"], dtype=np.float64)[fluid, 0],
                              minlength=rows) / count
        y = (np.arange(rows) + 0.5) * case.domain.size[1] / rows
    else:
        ux = snapshot["fields"]["u"][..., 0]
        y = snapshot["origin"][1] + snapshot["spacing"][1] * np.arange(ux.shape[1])
        profile = ux.mean(axis=0)
    exact = layered_poiseuille_velocity(y, case.domain.size[1], layer.level, case.body_force[0],
                                        lower, upper)
    return relative_l2(profile, exact)


def hydrostatic_errors(case, snapshot: dict) -> dict:
    """Fluid pressure against p0 + ρ0|g|(H − y) (relative L2) and max |u| / sqrt(|g| H)."""
    fields = snapshot["fields"]
    fluid = np.asarray(fields.get("kind", np.zeros(len(fields["p"]))), dtype=int) == 0
    y = np.asarray(snapshot["positions"])[fluid, 1]
    top = case.fluid_region[1][1] if case.fluid_region else case.domain.size[1]
    g = abs(case.body_force[1])
    p = np.asarray(fields["p"], dtype=np.float64)[fluid]
    p_top = float(snapshot.get("background_pressure", 0.0))
    exact = case.fluid.density * g * (top - y)
    speed = np.hypot(*np.asarray(fields["u"], dtype=np.float64)[fluid].T)
    return {"hydrostatic_p_l2": relative_l2(p - p_top, exact),
            "max_speed_over_sqrt_gh": float(speed.max() / np.sqrt(g * top))}


class _Progress:
    """tqdm bar on a terminal, plain lines (every ~10 %) otherwise."""

    def __init__(self, total_steps: int, dt: float, label: str, start: int = 0):
        self.total, self.dt, self.label, self.first = total_steps, dt, label, start
        self.tty = sys.stderr.isatty()
        self.start = time.perf_counter()
        self.next_line = 0.1 * (math.floor(10 * start / total_steps) + 1) if total_steps else 0.1
        self.bar = None
        if self.tty:
            from tqdm import tqdm

            self.bar = tqdm(total=total_steps, initial=start, unit="step", desc=label,
                            dynamic_ncols=True)

    def update(self, steps: int, extra: str = "") -> None:
        if self.bar is not None:
            self.bar.n = steps
            self.bar.set_postfix_str(f"t={steps * self.dt:.4g}s {extra}", refresh=True)
            return
        frac = steps / self.total
        if frac >= self.next_line or steps == self.total:
            elapsed = time.perf_counter() - self.start
            rate = (steps - self.first) / elapsed if elapsed > 0 else 0.0
            eta = (self.total - steps) / rate if rate > 0 else math.inf
            print(f"[{self.label}] {100 * frac:5.1f}%  t = {steps * self.dt:.4g} s  "
                  f"step {steps}/{self.total}  {rate:.0f} steps/s  ETA {eta:.0f} s {extra}",
                  file=sys.stderr, flush=True)
            while self.next_line <= frac:
                self.next_line += 0.1

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _steady_change(case, previous: dict | None, current: dict) -> float:
    """Thesis §4.3.1 density criterion, or the relative L2 change of the velocity field."""
    if previous is None:
        return math.inf
    if case.steady.quantity == "density":
        return float(np.sqrt(np.sum(np.abs(current["rho"] - previous["rho"]) / previous["rho"])))
    du = np.hypot(current["ux"] - previous["ux"], current["uy"] - previous["uy"])
    norm = np.sqrt(np.sum(current["ux"] ** 2 + current["uy"] ** 2))
    return float(np.sqrt(np.sum(du**2)) / norm) if norm > 0 else math.inf


def frame_limits(case, quantity: str) -> tuple[float, float] | None:
    """The fixed colour scale of a quantity: |u| on [0, 1.05 U_ref]; others from the data."""
    return (0.0, 1.05 * case.reference.velocity) if quantity == "speed" else None


def make_frame_writer(case, directory: Path, quantity: str | None = None):
    """The frame writer ``output.renderer`` names; GGUI falls back to matplotlib (one warning)
    where no Vulkan driver is usable."""
    from .output.frames import FrameWriter

    quantity = quantity or case.output.frame_quantity
    limits = frame_limits(case, quantity)
    if case.output.renderer == "ggui":
        from .output.ggui import GGUIRenderer, ggui_available

        if ggui_available():
            return GGUIRenderer(quantity=quantity, limits=limits, title=case.name,
                                directory=directory)
        print("warning: output.renderer = ggui but GGUI found no usable Vulkan driver "
              "(install mesa-vulkan-drivers); frames are drawn by matplotlib", file=sys.stderr)
    return FrameWriter(directory, quantity=quantity, streamlines=case.output.streamlines,
                       limits=limits, title=case.name)


# what a resumed run may change: not the physics, the precision or the frames' look
RESUMABLE_KEYS = ("time.t_end", "backend.arch", "backend.threads", "output.interval",
                  "output.checkpoint_interval", "output.vtk", "output.frames", "output.movie",
                  "output.fps")


def _differences(a, b, path: str = "") -> list[str]:
    """Dotted keys where two plain (JSON-like) case mappings differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        return [d for k in sorted(set(a) | set(b))
                for d in _differences(a.get(k), b.get(k), f"{path}.{k}" if path else k)]
    return [] if a == b else [path]


def check_resumable(case, out: Path, saved: checkpoint.Checkpoint) -> None:
    """A case may resume the run in ``out`` if it differs from the run's case.yaml only in
    RESUMABLE_KEYS, with t_end not a step before the checkpoint and the checkpoint's precision;
    ValueError naming the keys if not (before anything compiles)."""
    from .config.loading import load_case

    stored = load_case(out / "case.yaml").model_dump(mode="json")
    changed = [k for k in _differences(stored, case.model_dump(mode="json"))
               if k not in RESUMABLE_KEYS]
    if changed:
        raise ValueError(f"--resume {out}: the case differs from the run's case.yaml in "
                         f"{', '.join(changed)}; a resumed run may change only "
                         f"{', '.join(RESUMABLE_KEYS)}")
    if saved.meta["precision"] != case.backend.precision:
        raise ValueError(f"--resume {out}: backend.precision = {case.backend.precision}, but "
                         f"the checkpoint holds {saved.meta['precision']} fields")
    step, t = saved.meta["step"], saved.meta["time"]
    if step and case.time.t_end < t - t / step:  # the run's last step may pass t_end
        raise ValueError(f"--resume {out}: time.t_end = {case.time.t_end:g} s is before the "
                         f"checkpoint's t = {t:.6g} s")


def _restore_outputs(out: Path, meta: dict, frames, vtk) -> None:
    """A resumed run's frame and VTK lists (paths relative to ``out``); files a killed segment
    wrote after the checkpoint are deleted, so that the movie and .pvd hold no stale output."""
    if meta["frames"] is not None:
        kept = [out / p for p in meta["frames"]["files"]]
        for stale in set((out / "frames").glob("frame_*.png")) - set(kept):
            stale.unlink()
        if frames is not None:
            frames.frames = kept
            limits = meta["frames"]["limits"]
            frames.scale.limits = None if limits is None else tuple(limits)
    if meta["vtk"] is not None:
        kept = [(out / p, t) for p, t in meta["vtk"]]
        for stale in set((out / "vtk").glob("fields_*.vt[iu]")) - {p for p, _ in kept}:
            stale.unlink()
        if vtk is not None:
            vtk.written = kept


def _json_value(value):
    """numpy scalars and arrays as plain JSON values (checkpoint metadata)."""
    return value.tolist()


def run(case, out: Path, overwrite: bool = False, arch: str | None = None,
        progress: bool = True, replay: list[tuple[int, str, float]] | None = None,
        resume: bool = False) -> RunResult:
    """Run ``case`` into directory ``out``; raises InstabilityError after saving what it has.

    ``replay``: (step, control, value) changes (a viewer's controls.csv, taichi_flow.controls)
    applied when the run reaches each step; the solver is then built with live controls and the
    series gets a ``control_<name>`` column per control.
    ``resume``: continue the run in ``out`` from its checkpoint.npz (output.checkpoint_interval)
    with ``case`` = its case.yaml, t_end, backend and outputs possibly changed
    (:func:`check_resumable`); series, history, frames and VTK series go on where it stopped.
    """
    from .output.movie import write_movie
    from .output.series import SeriesWriter
    from .output.vtk import VtkSeries

    saved = None
    if resume:
        out = Path(out)
        saved = checkpoint.read(out / checkpoint.FILENAME)
        check_resumable(case, out, saved)
        if replay:
            raise ValueError("--replay cannot be combined with --resume: the checkpoint keeps "
                             "the replay's remaining changes")
        pending = [tuple(row) for row in saved.meta["pending"]]
        live = saved.meta["live"]
    else:
        out = prepare_directory(out, overwrite)
        pending = sorted(replay or [], key=lambda r: r[0])
        live = bool(replay)
        (out / "case.yaml").write_text(case_to_yaml(case))
    info = backend.init(arch=arch or case.backend.arch, precision=case.backend.precision,
                        threads=case.backend.threads)
    wall_start = time.perf_counter()
    solver = make_solver(case, live=live)
    if saved is not None:
        checkpoint.restore(solver, saved)
        (out / "case.yaml").write_text(case_to_yaml(case))  # the resumed run's t_end etc.
    unknown = sorted({name for _, name, _ in pending} - set(solver.controls))
    if unknown:
        raise ValueError(f"replay names controls this case does not have: {', '.join(unknown)}"
                         f" (it has: {', '.join(solver.controls) or 'none'})")
    total = solver.total_steps

    def to_steps(t: float) -> int:
        return max(1, int(round(t / solver.dt)))

    output_every = to_steps(case.output.interval)
    check_every = solver.check_interval
    steady_every = to_steps(case.steady.interval) if case.steady else None
    checkpoint_every = to_steps(case.output.checkpoint_interval) \
        if case.output.checkpoint_interval else None

    columns = SERIES_COLUMNS + (["front_x"] if case.analysis.dam_break else []) + \
        (["mass_fluid", "mass_second_fluid"] if case.second_fluid is not None else []) + \
        (["mass_in", "mass_out"] if case.second_fluid is not None and any(
            getattr(case.boundaries, s).type in ("velocity", "pressure") for s in
            ("left", "right", "bottom", "top")) else []) + \
        (SLUG_COLUMNS if case.analysis.slugs else []) + \
        (["bubble_tip", "spike_tip"] if case.analysis.rayleigh_taylor else []) + \
        (list(CAPILLARY_SERIES) if case.analysis.capillary_rise else []) + \
        (["contact_angle_deg"] if case.analysis.contact_angle else []) + \
        list(getattr(solver, "series_columns", [])) + \
        [f"control_{name}" for name in solver.controls]
    slugs = SlugMonitor(case, **case.analysis.slugs.model_dump()) if case.analysis.slugs \
        else None
    sample_every = to_steps(slugs.sample_interval) if slugs is not None else None
    series = SeriesWriter(out / "series.csv", columns,
                          resume_at_step=solver.steps if saved is not None else None)
    history, profiles, profile_times = [], [], []
    average_from = case.time.t_end - case.analysis.average_last - 1e-9 * case.time.t_end
    vtk = VtkSeries(out / "vtk") if case.output.vtk else None
    frames = make_frame_writer(case, out / "frames") if case.output.frames else None
    bar = _Progress(total, solver.dt, case.name, start=solver.steps) if progress else None
    status, diagnosis, steady_change, previous = "completed", None, math.inf, None
    # throughput excludes each segment's first call, which includes kernel compilation
    clock = {"compute_time_s": 0.0, "timed_steps": 0, "timed_s": 0.0, "first_call_s": None,
             "wall_before_s": 0.0, "segments": []}
    segment = {"from_step": solver.steps, "threads": info.threads, "arch": info.arch,
               "timed_steps": 0, "timed_s": 0.0}
    segment_first_call = None
    carried = {"frames": None, "vtk": None}  # output lists kept while a segment writes none

    if saved is not None:
        meta, arrays = saved.meta, saved.arrays
        history = meta["history"]
        steady_change = meta["steady_change"]
        clock.update(meta["clock"])
        # the averaging window of this run's t_end (a longer t_end moves it)
        times = meta.get("profile_times", [])
        keep = [i for i, t in enumerate(times) if t >= average_from]
        profile_times = [times[i] for i in keep]
        profiles = [{k: arrays[f"profile_{k}"][i] for k in meta["profiles"]} for i in keep]
        if meta["steady_previous"]:
            previous = {k: arrays[f"steady_{k}"] for k in meta["steady_previous"]}
        if slugs is not None:
            slugs.restore(meta["slugs"], arrays)
        _restore_outputs(out, meta, frames, vtk)
        carried = {"frames": meta["frames"], "vtk": meta["vtk"]}

    def save_checkpoint():
        arrays = {f"steady_{k}": v for k, v in (previous or {}).items()}
        if profiles:
            arrays.update({f"profile_{k}": np.stack([p[k] for p in profiles])
                           for k in profiles[0]})
        slug_meta = None
        if slugs is not None:
            slug_meta, slug_arrays = slugs.state()
            arrays.update(slug_arrays)
        wall = time.perf_counter() - wall_start
        meta = {"step": solver.steps, "time": solver.time, "live": live,
                "pending": [list(row) for row in pending], "history": history,
                "steady_change": steady_change,
                "clock": {**clock, "wall_before_s": clock["wall_before_s"] + wall,
                          "segments": clock["segments"] + [
                              {**segment, "to_step": solver.steps, "wall_time_s": wall}]},
                "profiles": list(profiles[0]) if profiles else [],
                "profile_times": profile_times,
                "steady_previous": list(previous or {}), "slugs": slug_meta,
                "frames": carried["frames"] if frames is None else {
                    "files": [str(p.relative_to(out)) for p in frames.frames],
                    "limits": None if frames.scale.limits is None else list(frames.scale.limits)},
                "vtk": carried["vtk"] if vtk is None else [
                    [str(p.relative_to(out)), t] for p, t in vtk.written]}
        meta = json.loads(json.dumps(meta, default=_json_value))
        checkpoint.write(out / checkpoint.FILENAME, checkpoint.capture(solver, meta, arrays))

    def record():
        diag = solver.diagnostics()
        history.append(diag)
        snap = solver.snapshot()
        extra = slugs.row(snap) if slugs is not None else {}
        if case.analysis.rayleigh_taylor:
            extra["bubble_tip"], extra["spike_tip"] = tip_heights(snap)
            diag.update(extra)
        if case.analysis.capillary_rise is not None:
            rise = capillary_rise_errors(snap, case)
            extra.update({k: rise[k] for k in CAPILLARY_SERIES})
        if case.analysis.contact_angle is not None:
            extra["contact_angle_deg"] = contact_angle_from_droplet(
                snap, case.analysis.contact_angle.wall, case.domain.size)["contact_angle_deg"] \
                if snap["time"] > 0 else None
            diag.update(extra)
        controls = {f"control_{c.name}": c.value for c in solver.controls.values()}
        series.append({**diag, **extra, **controls, "steady_change": steady_change})
        if case.analysis.ghia is not None and case.analysis.average_last > 0 and \
                snap["time"] >= average_from:
            profiles.append(ghia_profiles(snap, case.analysis.ghia.re, case.reference.velocity,
                                          case.reference.length))
            profile_times.append(float(snap["time"]))
        if vtk is not None:
            vtk.write(snap)
        if frames is not None:
            frames.write(snap)
        return snap

    snapshot = record() if saved is None else solver.snapshot()
    try:
        while solver.steps < total:
            while pending and pending[0][0] <= solver.steps:
                _, name, value = pending.pop(0)
                solver.set_control(name, value)
            targets = [total, (solver.steps // output_every + 1) * output_every,
                       (solver.steps // check_every + 1) * check_every]
            if pending:
                targets.append(pending[0][0])
            for every in (steady_every, sample_every, checkpoint_every):
                if every:
                    targets.append((solver.steps // every + 1) * every)
            n = min(targets) - solver.steps
            t0 = time.perf_counter()
            solver.step(n)
            seconds = time.perf_counter() - t0
            clock["compute_time_s"] += seconds
            if segment_first_call is None:
                segment_first_call = (n, seconds)
                if clock["first_call_s"] is None:
                    clock["first_call_s"] = seconds
            else:
                for tally in (clock, segment):
                    tally["timed_steps"] += n
                    tally["timed_s"] += seconds
            if solver.steps % check_every == 0 or solver.steps == total:
                problem = solver.stability_problem()
                if problem:
                    status, diagnosis = "unstable", problem
                    break
            steady_now = False
            if steady_every and solver.steps % steady_every == 0:
                current = solver.steady_fields()
                steady_change = _steady_change(case, previous, current)
                previous = current
                steady_now = steady_change < case.steady.tolerance
            output_now = solver.steps % output_every == 0 or solver.steps == total or steady_now
            if sample_every and solver.steps % sample_every == 0 and not output_now:
                slugs.sample(solver.snapshot())
            if output_now:
                snapshot = record()
            if checkpoint_every and (solver.steps % checkpoint_every == 0 or steady_now
                                     or solver.steps == total):
                problem = solver.stability_problem()  # never replace a good checkpoint by NaN
                if problem:
                    status, diagnosis = "unstable", problem
                    break
                save_checkpoint()
            if bar:
                bar.update(solver.steps, f"Ma={solver.diagnostics()['mach']:.3f}"
                           if output_now else "")
            if steady_now:
                status = "steady"
                break
    except KeyboardInterrupt:  # Ctrl-C (the CLI maps SIGTERM to it): keep what was written
        status = "interrupted"
        diagnosis = (f"stopped at step {solver.steps} (t = {solver.time:.6g} s); outputs and "
                     f"metrics up to the last output, t = {float(snapshot['time']):.6g} s")
    finally:
        if bar:
            bar.close()
        series.close()
        if vtk is not None:
            vtk.close()
        if frames is not None:
            frames.close()
    if slugs is not None and slugs.rows:
        slugs.write_plots(out / "slugs.png")
        slugs.write_samples(out / "slug_samples.csv")
    movie = None
    if frames is not None and case.output.movie and len(frames.frames) > 1:
        movie = write_movie(frames.frames, out / "movie", fps=case.output.fps)
    wall_segment = time.perf_counter() - wall_start
    timed_steps, timed_s = clock["timed_steps"], clock["timed_s"]
    if timed_s <= 0 and segment_first_call:  # one call only: its time, compilation included
        timed_steps, timed_s = segment_first_call
    rate = timed_steps * solver.work_per_step / timed_s if timed_s > 0 else None
    if case.method == "lbm":
        work = {"node_updates": solver.steps * solver.work_per_step,
                "mlups": rate / 1e6 if rate else None,
                "roofline": segment_roofline(solver, segment, status)}
    else:
        work = {"particle_steps": solver.steps * solver.work_per_step,
                "particle_steps_per_s": rate}
    segments = clock["segments"] + [{**segment, "to_step": solver.steps,
                                     "wall_time_s": wall_segment}]
    summary = {
        "case": case.name, "method": case.method, "status": status, "diagnosis": diagnosis,
        "arch": info.arch, "precision": info.precision, "threads": info.threads,
        "wall_time_s": clock["wall_before_s"] + wall_segment,
        "compute_time_s": clock["compute_time_s"],
        "steps": solver.steps, "simulated_time_s": solver.time, **work,
        "first_call_s": clock["first_call_s"],
        **({"segments": segments} if len(segments) > 1 else {}),
        "reynolds": case.reynolds, case.method: solver.describe(),
        "mach_prescribed": solver.mach_prescribed,
        "steady_change": steady_change if math.isfinite(steady_change) else None,
        "diagnostics": solver.diagnostics(),
        "metrics": case_metrics(case, snapshot, history, rate, profiles, slugs)
        if status != "unstable" else {},
        "movie": movie.name if movie else None,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=float))
    if status == "unstable":
        raise InstabilityError(f"{case.name}: run went unstable — {diagnosis}. Outputs up to the "
                               f"last healthy output are in {out}")
    return RunResult(directory=out, summary=summary, snapshot=snapshot)

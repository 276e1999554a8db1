"""``taichi-flow view``: a case running live in a Taichi GGUI window (or offscreen, headless).

The viewer is a client of the solver like any other: it calls ``solver.step(n)``,
``solver.snapshot()``, ``solver.reset()`` and ``solver.set_control()`` and draws with
:class:`~taichi_flow.output.ggui.GGUIRenderer`; no GUI code lives in a solver.

Keys: space pause/resume · n single step · r reset · ↑ / ↓ steps per frame ×2 / ÷2 ·
f next field (phase, |u|, p, ρ, vorticity) · p snapshot (PNG + VTK) · v record on/off · Esc quit.
The panel on the right has the same actions, the live controls (gravity, wall speed, inlet
velocity) as sliders, and the simulated time, steps/s and frames/s. Every control change is
appended to ``controls.csv`` (step, time, name, value) and to the run's ``series.csv``;
``taichi-flow run CASE --replay DIR/controls.csv`` repeats the session headless.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

from . import backend
from .config.loading import case_to_yaml
from .controls import ControlLog
from .output.ggui import GGUIRenderer, save_window
from .simulation import (
    SERIES_COLUMNS,
    InstabilityError,
    frame_limits,
    make_solver,
    prepare_directory,
)

FIELDS = ("phase", "speed", "pressure", "density", "vorticity")
PANEL_PX = 330  # width of the control panel at the window's right


class Viewer:
    """Runs ``case`` frame by frame; ``frame()`` advances (unless paused) and draws once."""

    def __init__(self, case, out: Path | str, show_window: bool = True,
                 steps_per_frame: int | None = None, quantity: str | None = None,
                 overwrite: bool = False, arch: str | None = None):
        from .output.series import SeriesWriter
        from .output.vtk import VtkSeries

        self.case = case
        self.out = prepare_directory(Path(out), overwrite)
        (self.out / "case.yaml").write_text(case_to_yaml(case))
        backend.init(arch=arch or case.backend.arch, precision=case.backend.precision,
                     threads=case.backend.threads)
        self.solver = make_solver(case, live=True)
        s = self.solver
        default = max(1, min(500, round(case.output.interval / s.dt / 10)))
        self.steps_per_frame = int(steps_per_frame or default)
        two_phase = case.second_fluid is not None
        self.fields = tuple(f for f in FIELDS if (two_phase or f != "phase")
                            and (case.method == "lbm" or f != "vorticity"))  # no SPH vorticity
        self.quantity = quantity or ("phase" if two_phase else case.output.frame_quantity)
        if self.quantity not in self.fields:
            raise ValueError(f"field {self.quantity!r} is not shown for this case; "
                             f"allowed: {', '.join(self.fields)}")
        buffers: dict = {}  # one image field and vertex buffers for every field's renderer
        self.renderers = {q: GGUIRenderer(q, title=case.name, limits=frame_limits(case, q),
                                          buffers=buffers) for q in self.fields}
        snapshot = s.snapshot()
        for r in self.renderers.values():
            r.prepare(snapshot, panel_px=PANEL_PX)
        self.window = self.renderers[self.quantity].open_window(show_window, case.name)
        self.show_window = show_window
        self.paused = False
        self.recording: list[Path] | None = None
        self.recordings: list[Path] = []
        self.snapshots = 0
        self.frames_drawn = 0
        self.log = ControlLog(self.out / "controls.csv")
        self.series = SeriesWriter(self.out / "series.csv", SERIES_COLUMNS + [
            f"control_{name}" for name in s.controls])
        self.vtk = VtkSeries(self.out / "snapshots" / "vtk")
        self.status = "running"
        self._frame_log: list[tuple[int, float, float]] = []  # (steps, step s, frame s)
        self._pending = [0, 0.0]  # steps and stepping seconds of the frame being drawn
        self.current = snapshot
        self._record_series()

    # -- actions (keys and panel call these; tests call them directly) ---------------------
    def toggle_pause(self) -> None:
        self.paused = not self.paused

    def single_step(self) -> None:
        self.paused = True
        self._advance(1)

    def reset(self) -> None:
        """Initial state at t = 0; the log restarts with the controls' current values."""
        self.solver.reset()
        self.log = ControlLog(self.out / "controls.csv")
        for c in self.solver.controls.values():
            self.log.append(0, 0.0, c.name, c.value)
        self.current = self.solver.snapshot()

    def set_steps_per_frame(self, n: int) -> None:
        self.steps_per_frame = int(min(max(n, 1), 100_000))

    def select(self, quantity: str) -> None:
        if quantity not in self.fields:
            raise ValueError(f"unknown field {quantity!r}; allowed: {', '.join(self.fields)}")
        self.quantity = quantity

    def set_control(self, name: str, value: float) -> None:
        """Change a live control now and log it (step, time, name, value)."""
        self.solver.set_control(name, value)
        self.log.append(self.solver.steps, self.solver.time, name, value)
        self._record_series()

    def snapshot(self) -> Path:
        """PNG (as drawn, without the panel) + VTK of the current state under snapshots/."""
        from .output.frames import FrameWriter

        directory = self.out / "snapshots"
        writer = FrameWriter(directory, quantity=self.quantity, title=self.case.name,
                             streamlines=False,
                             limits=self.renderers[self.quantity].scale.limits)
        png = writer.write(self.current).rename(
            directory / f"snapshot_{self.snapshots:03d}_{self.quantity}.png")
        self.vtk.write(self.current)
        self.snapshots += 1
        return png

    def toggle_recording(self) -> Path | None:
        """Start recording frames, or stop and encode them; returns the movie when stopping."""
        from .output.movie import write_movie

        if self.recording is None:
            self.recording = []
            return None
        frames, self.recording = self.recording, None
        if len(frames) < 2:
            return None
        movie = write_movie(frames, self.out / f"recording_{len(self.recordings):02d}",
                            fps=self.case.output.fps)
        self.recordings.append(movie)
        return movie

    # -- frame loop --------------------------------------------------------------------------
    def _advance(self, n: int) -> None:
        t0 = time.perf_counter()
        self.solver.step(n)
        self._pending[0] += n
        self._pending[1] += time.perf_counter() - t0
        problem = self.solver.stability_problem()
        self.current = self.solver.snapshot()
        self._record_series()
        if problem:
            self.paused, self.status = True, "unstable"
            raise InstabilityError(f"{self.case.name}: {problem}")

    def _record_series(self) -> None:
        controls = {f"control_{c.name}": c.value for c in self.solver.controls.values()}
        self.series.append({**self.solver.diagnostics(), **controls,
                            "steady_change": math.nan})

    def rates(self) -> dict:
        """Solver steps/s (stepping time only) and frames/s (median frame time), both over the
        frames after the first, whose time is mostly kernel compilation."""
        timed = self._frame_log[1:]
        steps, step_s = sum(f[0] for f in timed), sum(f[1] for f in timed)
        frame_s = sorted(f[2] for f in timed)
        return {"steps_per_s": steps / step_s if step_s > 0 else 0.0,
                "frames_per_s": 1.0 / frame_s[len(frame_s) // 2] if frame_s else 0.0,
                "draw_ms": 1e3 * sorted(f[2] - f[1] for f in timed)[len(timed) // 2]
                if timed else 0.0,
                "steps": self.solver.steps, "frames": self.frames_drawn}

    def frame(self) -> Path | None:
        """Advance steps_per_frame steps (unless paused), handle input, draw; the offscreen
        frame's path when headless or recording."""
        t0 = time.perf_counter()
        if self.show_window:
            self._keys()
        if not self.paused:
            left = self.solver.total_steps - self.solver.steps
            # stop once at the case's t_end; resuming (space) runs on past it
            n = self.steps_per_frame if left <= 0 else min(self.steps_per_frame, left)
            self._advance(n)
            if self.solver.steps == self.solver.total_steps:
                self.paused, self.status = True, "t_end reached (space runs on)"
        canvas = self.window.get_canvas()
        self.renderers[self.quantity].draw(canvas, self.current)
        self._panel()
        path = None
        if not self.show_window or self.recording is not None:
            frames = self.out / "frames"
            frames.mkdir(exist_ok=True)
            path = frames / f"view_{self.frames_drawn:05d}.png"
            save_window(self.window, path)
            if self.recording is not None:
                self.recording.append(path)
        if self.show_window:
            self.window.show()
        self.frames_drawn += 1
        self._frame_log.append((*self._pending, time.perf_counter() - t0))
        self._pending = [0, 0.0]
        return path

    def _keys(self) -> None:
        import taichi as ti

        for event in self.window.get_events(ti.ui.PRESS):
            key = event.key
            if key == ti.ui.SPACE:
                self.toggle_pause()
            elif key == "n":
                self.single_step()
            elif key == "r":
                self.reset()
            elif key == ti.ui.UP:
                self.set_steps_per_frame(2 * self.steps_per_frame)
            elif key == ti.ui.DOWN:
                self.set_steps_per_frame(self.steps_per_frame // 2)
            elif key == "f":  # GGUI reports letters, not digits: f steps through the fields
                k = self.fields.index(self.quantity)
                self.select(self.fields[(k + 1) % len(self.fields)])
            elif key == "p":
                self.snapshot()
            elif key == "v":
                self.toggle_recording()
            elif key == ti.ui.ESCAPE:
                self.window.running = False

    def _panel(self) -> None:
        w, _ = self.window.get_window_shape() if self.show_window else \
            self.renderers[self.quantity].layout.size
        gui = self.window.get_gui()
        x = 1.0 - PANEL_PX / w
        rates = self.rates()
        with gui.sub_window("taichi-flow", x, 0.0, PANEL_PX / w, 1.0):
            gui.text(f"t = {self.solver.time:.5g} s   step {self.solver.steps}")
            gui.text(f"{rates['steps_per_s']:.0f} steps/s   {rates['frames_per_s']:.1f} frames/s")
            gui.text(f"status: {'paused' if self.paused else self.status}"
                     + ("   [recording]" if self.recording is not None else ""))
            if gui.button("Resume (space)" if self.paused else "Pause (space)"):
                self.toggle_pause()
            if gui.button("Single step (n)"):
                self.single_step()
            if gui.button("Reset (r)"):
                self.reset()
            if gui.button("Snapshot PNG + VTK (p)"):
                self.snapshot()
            if gui.button("Stop recording (v)" if self.recording is not None
                          else "Record movie (v)"):
                self.toggle_recording()
            gui.text("steps per frame (up/down):")
            steps = gui.slider_int("##steps", self.steps_per_frame, 1, 2000)
            if steps != self.steps_per_frame:
                self.set_steps_per_frame(steps)
            gui.text("field (f):")
            for q in self.fields:
                if gui.checkbox(q, q == self.quantity) and q != self.quantity:
                    self.select(q)
            if self.solver.controls:
                gui.text("live controls (logged):")
            for c in self.solver.controls.values():
                gui.text(c.label)
                value = gui.slider_float(f"##{c.name}", c.value, c.low, c.high)
                if value != c.value:
                    self.set_control(c.name, value)

    def run(self, max_frames: int | None = None) -> dict:
        """Frames until the window closes (or max_frames); writes and returns view.json."""
        try:
            while (not self.show_window or self.window.running) and (
                    max_frames is None or self.frames_drawn < max_frames):
                self.frame()
        except InstabilityError as err:
            self.status = f"unstable: {err}"
        finally:
            if self.recording is not None:
                self.toggle_recording()
            self.series.close()
            self.vtk.close()
            self.window.destroy()
        summary = {"case": self.case.name, "status": self.status,
                   "steps_per_frame": self.steps_per_frame, "simulated_time_s": self.solver.time,
                   "grid" if self.current["kind"] == "grid" else "particles":
                       self.solver.work_per_step, **self.rates(),
                   "recordings": [p.name for p in self.recordings], "snapshots": self.snapshots}
        (self.out / "view.json").write_text(json.dumps(summary, indent=2))
        return summary

"""The GGUI viewer and renderer: headless frames against the matplotlib frames of the same state,
live controls, reset and replay. Needs GGUI with a Vulkan driver (mesa-vulkan-drivers gives a
software one); skipped with that reason where none is usable."""

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from taichi_flow.cli import main
from taichi_flow.config.loading import load_case
from taichi_flow.controls import read_log
from taichi_flow.output.frames import PHASE_COLOURS, FrameWriter
from taichi_flow.output.ggui import ggui_available

CASES = Path(__file__).resolve().parents[1] / "cases"
pytestmark = pytest.mark.skipif(
    not ggui_available(), reason="Taichi GGUI found no usable Vulkan driver "
    "(apt-get install mesa-vulkan-drivers)")

CAVITY = ["lbm.resolution=32", "backend.precision=f64"]
BUBBLE = ["lbm.resolution=40", "backend.precision=f64"]
# mean |ΔRGB| / 255 between the plot areas of the two renderers, resampled to one size. Measured:
# 0.003 (cavity |u|), 0.002 (bubble phase), 0.038 (SPH discs, whose edges differ); a frame of
# another field of the same state differs by 0.12-0.23
IMAGE_TOLERANCE = 0.01
PARTICLE_TOLERANCE = 0.06


def _plot_area(path: Path, box, size) -> np.ndarray:
    image = Image.open(path).convert("RGB").crop(box).resize(size, Image.Resampling.BILINEAR)
    return np.asarray(image, dtype=float) / 255.0


def _compare(ggui_png, ggui_plot, mpl_png, mpl_axes) -> float:
    size = (200, 200)
    return float(np.abs(_plot_area(ggui_png, ggui_plot, size)
                        - _plot_area(mpl_png, mpl_axes, size)).mean())


def _matplotlib_frame(tmp_path, viewer):
    r = viewer.renderers[viewer.quantity]
    writer = FrameWriter(tmp_path / "mpl", quantity=viewer.quantity, streamlines=False,
                         limits=r.scale.limits, title=viewer.case.name)
    return writer.write(viewer.current), writer.axes_px


def _viewer(tmp_path, name, sets, **kw):
    from taichi_flow.viewer import Viewer

    case = load_case(CASES / f"{name}.yaml", sets)
    return Viewer(case, tmp_path / "view", show_window=False, **kw)


def test_view_cli_headless_cavity_frames(tmp_path):
    out = tmp_path / "run"
    assert main(["view", str(CASES / "cavity-re100-lbm.yaml"), "--set", CAVITY[0],
                 "--headless", "--frames", "3", "--steps-per-frame", "20",
                 "--out", str(out)]) == 0
    frames = sorted((out / "frames").glob("view_*.png"))
    assert len(frames) == 3
    image = np.asarray(Image.open(frames[-1]).convert("RGB"), dtype=float)
    assert image.shape[1] > image.shape[0] > 200  # plot + colour bar + panel, landscape
    assert image.std() > 20.0  # not blank
    summary = (out / "view.json").read_text()
    assert '"steps": 60' in summary


def test_ggui_frame_matches_matplotlib_cavity(tmp_path):
    viewer = _viewer(tmp_path, "cavity-re100-lbm", CAVITY, steps_per_frame=50,
                     quantity="speed")
    for _ in range(2):
        path = viewer.frame()
    mpl, axes = _matplotlib_frame(tmp_path, viewer)
    diff = _compare(path, viewer.renderers["speed"].layout.plot, mpl, axes)
    assert diff < IMAGE_TOLERANCE, diff


def test_ggui_frame_matches_matplotlib_bubble_with_phase_colours(tmp_path):
    viewer = _viewer(tmp_path, "static-bubble-5-2-lbm", BUBBLE, steps_per_frame=40)
    assert viewer.quantity == "phase"
    path = viewer.frame()
    layout = viewer.renderers["phase"].layout
    pixels = np.asarray(Image.open(path).convert("RGB").crop(layout.plot), dtype=int)
    for colour in PHASE_COLOURS:
        rgb = np.array([int(colour[k:k + 2], 16) for k in (1, 3, 5)])
        share = (np.abs(pixels - rgb).sum(axis=-1) < 12).mean()
        assert share > 0.05, (colour, share)  # both phases are visible in their own colour
    mpl, axes = _matplotlib_frame(tmp_path, viewer)
    diff = _compare(path, layout.plot, mpl, axes)
    assert diff < IMAGE_TOLERANCE, diff


def test_ggui_particle_frame_matches_matplotlib(tmp_path):
    viewer = _viewer(tmp_path, "cavity-re100-sph", ["sph.resolution=24"], steps_per_frame=30,
                     quantity="speed")
    path = viewer.frame()
    mpl, axes = _matplotlib_frame(tmp_path, viewer)
    diff = _compare(path, viewer.renderers["speed"].layout.plot, mpl, axes)
    assert diff < PARTICLE_TOLERANCE, diff
    assert viewer.fields == ("speed", "pressure", "density")  # no phase, no SPH vorticity
    for field in viewer.fields:  # every field the panel offers draws
        viewer.select(field)
        assert viewer.frame().stat().st_size > 0
    viewer.run(max_frames=1)


def test_controls_are_checked_logged_and_replayed(tmp_path):
    from taichi_flow.simulation import run

    viewer = _viewer(tmp_path, "cavity-re100-lbm", CAVITY, steps_per_frame=25)
    control = viewer.solver.controls["wall_speed"]
    with pytest.raises(ValueError, match=r"wall_speed.*outside its range \[-2, 2\]"):
        viewer.set_control("wall_speed", 5.0)
    with pytest.raises(ValueError, match="unknown control 'gravity_x'"):
        viewer.set_control("gravity_x", 1.0)
    viewer.frame()
    viewer.set_control("wall_speed", 0.5)
    viewer.frame()
    viewer.set_control("wall_speed", -0.25)
    viewer.frame()
    viewer.run(max_frames=3)  # closes the series
    assert control.value == -0.25
    log = read_log(viewer.out / "controls.csv")
    assert log == [(25, "wall_speed", 0.5), (50, "wall_speed", -0.25)]
    final = viewer.current["fields"]["u"]
    # the same session, replayed headless by `run`, ends in the same state
    case = load_case(CASES / "cavity-re100-lbm.yaml",
                     CAVITY + [f"time.t_end={75 * viewer.solver.dt!r}", "output.frames=false",
                               "output.vtk=false", "steady=null", "analysis.ghia=null"])
    result = run(case, tmp_path / "replay", replay=log, progress=False)
    assert result.summary["steps"] == 75
    np.testing.assert_allclose(result.snapshot["fields"]["u"], final, rtol=0, atol=1e-12)
    # the lid really followed the slider: near the lid u_x is negative after u_w = -0.25
    assert final[:, -1, 0].mean() < 0.0
    header = (tmp_path / "replay" / "series.csv").read_text().splitlines()[0]
    assert "control_wall_speed" in header


def test_reset_returns_to_the_initial_state(tmp_path):
    viewer = _viewer(tmp_path, "static-bubble-5-2-lbm", BUBBLE, steps_per_frame=30)
    start = viewer.solver.populations()
    viewer.frame()
    assert viewer.solver.steps == 30
    viewer.reset()
    assert viewer.solver.steps == 0 and viewer.solver.time == 0.0
    for a, b in zip(viewer.solver.populations(), start, strict=True):
        np.testing.assert_array_equal(a, b)


def test_snapshot_and_recording(tmp_path):
    viewer = _viewer(tmp_path, "static-bubble-5-2-lbm", BUBBLE, steps_per_frame=10)
    viewer.toggle_recording()
    for _ in range(3):
        viewer.frame()
    movie = viewer.toggle_recording()
    assert movie is not None and movie.stat().st_size > 0
    png = viewer.snapshot()
    assert png.name == "snapshot_000_phase.png" and png.stat().st_size > 0
    viewer.run(max_frames=3)
    assert list((viewer.out / "snapshots" / "vtk").glob("*.vti"))


def test_run_with_ggui_renderer_and_fallback(tmp_path, monkeypatch, capsys):
    from taichi_flow.output import ggui
    from taichi_flow.simulation import run

    sets = CAVITY + ["time.t_end=0.3", "output.interval=0.1", "output.vtk=false",
                     "output.movie=false", "steady=null", "analysis.ghia=null",
                     "output.renderer=ggui"]
    case = load_case(CASES / "cavity-re100-lbm.yaml", sets)
    run(case, tmp_path / "gg", progress=False)
    frames = sorted((tmp_path / "gg" / "frames").glob("frame_*.png"))
    assert len(frames) == 4
    assert Image.open(frames[0]).size == (960, 820)  # the GGUI layout, not matplotlib's
    monkeypatch.setattr(ggui, "ggui_available", lambda: False)
    run(case, tmp_path / "mpl", progress=False)
    assert "frames are drawn by matplotlib" in capsys.readouterr().err
    assert Image.open(tmp_path / "mpl" / "frames" / "frame_00000.png").size != (960, 820)


def test_view_pauses_once_at_t_end(tmp_path):
    viewer = _viewer(tmp_path, "cavity-re100-lbm", CAVITY + ["time.t_end=0.05"],
                     steps_per_frame=200)
    total = viewer.solver.total_steps
    assert total < 200
    viewer.frame()
    assert viewer.solver.steps == total and viewer.paused
    assert viewer.status.startswith("t_end reached")
    viewer.toggle_pause()
    viewer.frame()  # runs on past t_end when resumed
    assert viewer.solver.steps == total + 200
    viewer.run(max_frames=2)

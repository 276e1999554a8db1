"""Slug analysis on synthetic pipe states with known answers (issue 6: recovered within 2 %)."""

import numpy as np
import pytest

from taichi_flow.analysis.slugs import SlugMonitor, label_regions, periodogram
from taichi_flow.config import CaseError, case_from_dict

LENGTH, D = 0.6, 0.04
NX, NY = 300, 20
DX = LENGTH / NX


def pipe_case(periodic=True):
    side = {"type": "periodic"} if periodic else {"type": "wall"}
    return case_from_dict({
        "name": "pipe-test", "method": "lbm", "domain": {"size": [LENGTH, D]},
        "fluid": {"density": 5.0, "viscosity": 1e-3},
        "second_fluid": {"density": 1.0, "viscosity": 2e-3,
                         "regions": [{"shape": "layer", "level": 0.02, "above": True}]},
        "boundaries": {"left": side, "right": side, "bottom": {"type": "wall"},
                       "top": {"type": "wall"}},
        "time": {"t_end": 1.0}, "reference": {"velocity": 0.1, "length": D},
        "lbm": {"resolution": NY, "u_lattice": 0.01}, "output": {"interval": 0.1},
        "analysis": {"slugs": {}}})


def snapshot(liquid, t=0.0, ux=None):
    ux = np.full(liquid.shape, 0.1) if ux is None else ux
    u = np.stack([ux, np.zeros_like(ux)], axis=-1)
    return {"kind": "grid", "time": t, "origin": (DX / 2, DX / 2), "spacing": (DX, DX),
            "reference_pressure": 1.0,
            "fields": {"phase": liquid, "u": u, "p": np.zeros_like(liquid)}}


def bubble_train(shift_columns=0, bubble=60, period=100):
    """Taylor bubbles `bubble` columns long every `period` columns, liquid films of 3 rows."""
    liquid = np.ones((NX, NY))
    cols = (np.arange(NX) - shift_columns) % period < bubble
    liquid[np.ix_(cols, np.arange(3, NY - 3))] = 0.0
    return liquid


def test_labels_count_separate_regions_and_join_across_periodic_ends():
    mask = np.zeros((10, 6), bool)
    mask[0:2, 1:3] = True
    mask[8:10, 1:3] = True  # touches the first blob across x = 0
    mask[4:6, 4:6] = True
    assert label_regions(mask, periodic_x=True)[1] == 2
    assert label_regions(mask, periodic_x=False)[1] == 3


def _flood_fill_labels(mask, periodic_x):
    """Reference labelling: breadth-first flood fill from each unlabelled cell in raster order."""
    nx, ny = mask.shape
    labels, n = np.zeros(mask.shape, int), 0
    for start in zip(*np.nonzero(mask), strict=True):
        if labels[start]:
            continue
        n += 1
        labels[start], queue = n, [start]
        while queue:
            x, y = queue.pop()
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                i, j = x + dx, y + dy
                if periodic_x:
                    i %= nx
                if 0 <= i < nx and 0 <= j < ny and mask[i, j] and not labels[i, j]:
                    labels[i, j] = n
                    queue.append((i, j))
    return labels, n


def test_labels_match_a_flood_fill_on_random_masks():
    rng = np.random.default_rng(7)
    for _ in range(40):
        mask = rng.random((rng.integers(2, 30), rng.integers(2, 20))) < rng.uniform(0.2, 0.7)
        for periodic in (True, False):
            labels, n = label_regions(mask, periodic)
            ref, n_ref = _flood_fill_labels(mask, periodic)
            assert n == n_ref
            np.testing.assert_array_equal(labels, ref)


def test_slug_length_count_and_regime_of_a_bubble_train():
    mon = SlugMonitor(pipe_case())
    row = mon.row(snapshot(bubble_train(shift_columns=30)))
    assert row["n_light_regions"] == row["n_taylor_bubbles"] == 3
    assert row["n_slugs"] == 3
    assert row["slug_length_mean"] == pytest.approx(40 * DX, rel=0.02)  # 100 - 60 columns
    assert row["regime"] == "slug"
    assert row["holdup_mean"] == pytest.approx(1 - 0.6 * (NY - 6) / NY, rel=1e-12)


@pytest.mark.parametrize("layout,regime", [("annular", "annular"), ("stratified", "stratified"),
                                           ("wavy", "wavy"), ("bubbles", "bubbly/dispersed")])
def test_regimes(layout, regime):
    liquid = np.ones((NX, NY))
    x = np.arange(NX)
    if layout == "annular":
        liquid[:, 4:NY - 4] = 0.0
    elif layout == "stratified":
        liquid[:, NY // 2:] = 0.0
    elif layout == "wavy":
        for i in x:
            liquid[i, int(NY / 2 + 5 * np.sin(2 * np.pi * i / 75)):] = 0.0
    else:
        for c in range(10, NX, 40):
            liquid[c:c + 4, 8:12] = 0.0
    assert SlugMonitor(pipe_case()).regime(liquid) == regime


@pytest.mark.parametrize("diameter,regime", [(0.8, "slug"), (0.5, "bubbly/dispersed")])
def test_round_bubbles_filling_the_pipe_are_taylor_bubbles(diameter, regime):
    """Three round bubbles shorter than D: Taylor (slug) bubbles when their area-equivalent
    diameter is ≥ 0.6 D (the thesis' three Taylor bubbles at Re 10 are such), else bubbly; a
    long bubble wrapped across the periodic ends counts as one Taylor bubble."""
    X, Y = np.meshgrid(np.arange(NX) + 0.5, np.arange(NY) + 0.5, indexing="ij")
    liquid = np.ones((NX, NY))
    for c in (50, 150, 250):
        liquid[np.hypot(X - c, Y - NY / 2) < diameter * NY / 2] = 0.0
    liquid[10:14, 2:5] = 0.0  # and a small bubble, which is not one
    mon = SlugMonitor(pipe_case())
    assert label_regions(liquid < 0.5, periodic_x=True)[1] == 4
    assert mon.regime(liquid) == regime
    assert mon.row(snapshot(liquid))["n_taylor_bubbles"] == (3 if regime == "slug" else 0)
    wrapped = np.ones((NX, NY))
    wrapped[np.r_[0:12, NX - 12:NX], 9:11] = 0.0  # a film 1.2 D long (24 columns) across x = 0
    assert mon.row(snapshot(wrapped))["n_taylor_bubbles"] == 1


def test_slug_frequency_from_the_periodogram_of_a_travelling_train():
    """Train of period 0.2 m moving at 0.3 m/s past the probe: f = 1.5 Hz."""
    mon = SlugMonitor(pipe_case())
    dt, speed = 0.04, 0.3
    for k in range(500):
        shift = speed * k * dt / DX  # columns travelled
        mon.row(snapshot(bubble_train(shift_columns=int(round(shift))), t=k * dt))
    assert mon.dominant_frequency() == pytest.approx(1.5, rel=0.02)
    m = mon.metrics([])
    assert m["regime"] == "slug" and m["slug_length_mean"] == pytest.approx(40 * DX, rel=0.02)
    assert m["slug_passage_hz"] == pytest.approx(1.5, rel=0.02)


def test_a_slug_flickering_at_the_threshold_passes_once():
    """Each slug's holdup crosses 0.9 three times on arrival (noise): one passage per slug
    (without the hysteresis it would count 7.5 Hz)."""
    mon = SlugMonitor(pipe_case())
    flicker = [0.2, 0.95, 0.85, 0.95, 0.85, 1.0, 1.0, 0.2]  # multiples of 1/NY
    for k in range(400):
        liquid = np.ones((NX, NY))
        level = flicker[k % len(flicker)]
        liquid[:, int(round(NY * level)):] = 0.0
        mon.row(snapshot(liquid, t=k * 0.05))
    # one slug per 8 samples of 0.05 s: 2.5 Hz
    assert mon.passage_rate() == pytest.approx(2.5, rel=0.02)


def test_statistics_window_leaves_the_start_up_transient_out():
    """A stratified start-up (the level sloshing at 0.2 Hz, a strong low-frequency holdup
    signal) then the 1.5 Hz train: from statistics_from on the peak is the train's, without it
    the start-up's."""
    dt, speed, settle = 0.04, 0.3, 400

    def run(statistics_from):
        mon = SlugMonitor(pipe_case(), statistics_from=statistics_from)
        for k in range(settle + 300):
            if k < settle:
                liquid = np.ones((NX, NY))
                liquid[:, int(NY * (0.5 + 0.45 * np.sin(2 * np.pi * 0.2 * k * dt))):] = 0.0
            else:
                liquid = bubble_train(shift_columns=int(round(speed * k * dt / DX)))
            mon.row(snapshot(liquid, t=k * dt))
        return mon

    mon = run(statistics_from=settle * dt)
    assert mon.dominant_frequency() == pytest.approx(1.5, rel=0.02)
    m = mon.metrics([])
    assert m["regime"] == "slug" and m["slug_length_mean"] == pytest.approx(40 * DX, rel=0.02)
    assert run(statistics_from=0.0).dominant_frequency() < 0.5


def test_periodogram_peak_of_a_sine():
    t = np.arange(2000) * 0.01
    f, p = periodogram(0.3 + 0.1 * np.sin(2 * np.pi * 3.25 * t), 0.01)
    assert f[np.argmax(p)] == pytest.approx(3.25, rel=0.02)


def test_bubble_speed_ratio_and_mass_balance():
    mon = SlugMonitor(pipe_case())
    liquid = bubble_train()
    ux = np.where(liquid < 0.5, 0.13, 0.1)
    mon.row(snapshot(liquid, ux=ux))
    history = [{"mass_fluid": 10.0, "mass_second_fluid": 2.0},
               {"mass_fluid": 10.0, "mass_second_fluid": 2.002}]
    m = mon.metrics(history)
    gas_share = (1 - liquid).mean()
    assert m["bubble_speed_ratio"] == pytest.approx(0.13 / (0.1 + 0.03 * gas_share), rel=1e-9)
    assert m["mass_balance_rel"] == pytest.approx(1e-3, rel=1e-6)


def test_pressure_drop_is_the_inlet_area_mean_minus_the_outlet_area_mean():
    """Thesis §4.4.2/§5.4: Δp = mean p over the first dp_length × D − mean p over the last, so a
    uniform gradient G gives G (L − dp_length D), with a hydrostatic part (the same in every
    column) and a step at the outlet's last columns kept out of the inlet mean."""
    mon = SlugMonitor(pipe_case(periodic=False), dp_length=0.5)
    x = (np.arange(NX) + 0.5) * DX
    y = (np.arange(NY) + 0.5) * DX
    gradient, p_out = 40.0, 1000.0
    p = p_out + gradient * (LENGTH - x)[:, None] + 5.0 * 9.81 * (D - y)[None, :]
    snap = snapshot(np.ones((NX, NY)))
    snap["fields"]["p"], snap["reference_pressure"] = p, 2.0e4
    row = mon.row(snap)
    n = int(round(0.5 * D / DX))  # 10 columns at each end
    assert row["dp"] == pytest.approx(gradient * (LENGTH - n * DX), rel=1e-12)
    assert row["dp_over_p0"] == pytest.approx(row["dp"] / 2.0e4, rel=1e-12)
    m = mon.metrics([])
    assert m["dp_mean"] == pytest.approx(row["dp"], rel=1e-12)


def test_compare_two_runs(tmp_path, capsys):
    """`taichi-flow compare`: metrics side by side and overlaid series."""
    import json

    from taichi_flow.cli import main

    for name, method, ratio in (("a", "lbm", 1.3), ("b", "sph", 1.2)):
        d = tmp_path / name
        d.mkdir()
        (d / "summary.json").write_text(json.dumps({
            "case": "pipe", "method": method, "status": "completed", "wall_time_s": 10.0,
            "metrics": {"bubble_speed_ratio": ratio, "regime": "slug",
                        "tip_positions": [[0, 1, 2]]}}))
        (d / "series.csv").write_text("time,holdup_probe,regime\n0,1.0,slug\n1,0.5,slug\n")
    assert main(["compare", str(tmp_path / "a"), str(tmp_path / "b"), "--out",
                 str(tmp_path / "cmp")]) == 0
    text = (tmp_path / "cmp" / "compare.md").read_text()
    assert "| metrics.bubble_speed_ratio | 1.3 | 1.2 |" in text
    assert "| metrics.regime | slug | slug |" in text
    assert (tmp_path / "cmp" / "compare.png").stat().st_size > 1000
    assert main(["compare", str(tmp_path / "a"), str(tmp_path / "nope")]) == 2
    assert "no summary.json" in capsys.readouterr().err


def _bubbly_pipe(length, counts, repeat=1):
    case = pipe_case().model_dump()
    case["domain"]["size"] = [length, 0.1]
    case["second_fluid"]["regions"] = [
        {"shape": "bubbles", "count": counts[0], "radius": 0.02, "seed": 1, "gap": 0.1,
         "repeat": repeat},
        {"shape": "bubbles", "count": counts[1], "radius": 0.02 / 3, "seed": 2, "gap": 0.3,
         "repeat": repeat}]
    return case_from_dict(case)


def test_a_repeated_bubble_layout_is_the_cell_layout_copied_along_the_pipe():
    """repeat: 3 in the 0.6 m pipe = the 0.2 m pipe's layout (4 + 3 bubbles) three times, each
    copy 0.2 m further on; with repeat 1 the layout is the one drawn over the whole pipe."""
    from taichi_flow.geometry.regions import inside_second_fluid, place_circles

    cell = np.array(place_circles(_bubbly_pipe(0.2, (4, 3))))
    full = np.array(place_circles(_bubbly_pipe(0.6, (12, 9), repeat=3)))
    assert full.shape == (21, 3)
    big, small = full[:12].reshape(4, 3, 3), full[12:].reshape(3, 3, 3)
    for copies, original in ((big, cell[:4]), (small, cell[4:])):
        for j in range(3):
            np.testing.assert_allclose(copies[:, j, 0], original[:, 0] + 0.2 * j, rtol=0,
                                       atol=1e-15)
            np.testing.assert_allclose(copies[:, j, 1:], original[:, 1:], rtol=0, atol=0)
    # no two bubbles overlap (across the periodic ends too): the gas area is 13 large bubbles
    X, Y = np.meshgrid((np.arange(600) + 0.5) * 1e-3, (np.arange(100) + 0.5) * 1e-3,
                       indexing="ij")
    area = inside_second_fluid(_bubbly_pipe(0.6, (12, 9), repeat=3), X, Y).mean() * 0.06
    assert area == pytest.approx(13 * np.pi * 0.02 ** 2, rel=0.02)
    random = np.array(place_circles(_bubbly_pipe(0.6, (12, 9))))
    assert not np.allclose(random[:4, 0] % 0.2, random[4:8, 0] % 0.2)


@pytest.mark.parametrize("repeat, periodic, message", [
    (5, True, "must divide 'count'"), (3, False, "needs boundaries.left/right periodic")])
def test_bad_repeats_are_refused(repeat, periodic, message):
    case = pipe_case(periodic).model_dump()
    case["second_fluid"]["regions"] = [{"shape": "bubbles", "count": 12, "radius": 0.002,
                                        "repeat": repeat}]
    with pytest.raises(CaseError, match=message):
        case_from_dict(case)

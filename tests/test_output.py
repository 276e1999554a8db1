"""Output writers: VTK series, PNG frames, movie and CSV series."""

import csv
import re
import xml.etree.ElementTree as ET

import imageio.v2 as imageio
import meshio
import numpy as np
import pytest

from taichi_flow.output.frames import FrameWriter
from taichi_flow.output.movie import write_movie
from taichi_flow.output.series import SeriesWriter
from taichi_flow.output.vtk import VtkSeries

NX, NY = 12, 8
DX = 0.01


def grid_snapshot(step=0, time=0.0, amplitude=1.0):
    """Taylor-Green vortex on a 12 x 8 grid, with a solid bottom row."""
    x = (np.arange(NX) * DX)[:, None]
    y = (np.arange(NY) * DX)[None, :]
    k = 2 * np.pi / (NX * DX)
    u = np.stack([amplitude * np.sin(k * x) * np.cos(k * y),
                  -amplitude * np.cos(k * x) * np.sin(k * y)], axis=-1)
    rho = 1000.0 + np.cos(k * x) * np.cos(k * y) * amplitude
    solid = np.zeros((NX, NY), bool)
    solid[:, 0] = True
    return {"kind": "grid", "time": time, "step": step, "origin": (0.0, 0.0),
            "spacing": (DX, DX),
            "fields": {"rho": rho, "p": (rho - 1000.0) * 100.0, "u": u, "solid": solid}}


def particle_snapshot(step=0, time=0.0, n=50):
    rng = np.random.default_rng(step)
    pos = rng.uniform(0.0, 1.0, (n, 2)) * [0.2, 0.1]
    kind = np.zeros(n, int)
    kind[:5] = 1
    return {"kind": "particles", "time": time, "step": step, "bounds": ((0.0, 0.2), (0.0, 0.1)),
            "positions": pos,
            "fields": {"rho": rng.uniform(990, 1010, n), "p": rng.uniform(0, 100, n),
                       "u": rng.normal(size=(n, 2)), "phase": (pos[:, 0] > 0.1).astype(float),
                       "kind": kind}}


def vtk_header(path):
    return path.read_bytes().split(b"<AppendedData")[0].decode()


def test_vtk_series_grid(tmp_path):
    series = VtkSeries(tmp_path / "vtk")
    paths = [series.write(grid_snapshot(step, time)) for step, time in ((0, 0.0), (10, 0.5))]
    pvd = series.close()
    assert [p.name for p in paths] == ["fields_0000000.vti", "fields_0000010.vti"]
    assert all(p.exists() for p in paths)
    datasets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    assert [d.get("file") for d in datasets] == [p.name for p in paths]
    assert [float(d.get("timestep")) for d in datasets] == [0.0, 0.5]
    header = vtk_header(paths[0])
    assert 'WholeExtent="0 12 0 8 0 1"' in header
    origin = [float(v) for v in re.search(r'Origin="([^"]+)"', header).group(1).split()]
    spacing = [float(v) for v in re.search(r'Spacing="([^"]+)"', header).group(1).split()]
    np.testing.assert_allclose(origin, [-DX / 2, -DX / 2, 0.0])
    np.testing.assert_allclose(spacing[:2], [DX, DX])
    cell_data = header.split("<CellData")[1].split("</CellData>")[0]
    names = re.findall(r'Name="([^"]+)"', cell_data)
    assert {"rho", "p", "u", "solid"} <= set(names)
    assert re.search(r'Name="u"[^>]*NumberOfComponents="3"|NumberOfComponents="3"[^>]*Name="u"',
                     cell_data)


def test_vtk_series_particles(tmp_path):
    series = VtkSeries(tmp_path, basename="sph")
    snap = particle_snapshot(step=3, time=0.25)
    path = series.write(snap)
    assert path.name == "sph_0000003.vtu"
    mesh = meshio.read(path)
    assert len(mesh.points) == 50
    np.testing.assert_allclose(mesh.points[:, :2], snap["positions"])
    np.testing.assert_allclose(mesh.point_data["rho"], snap["fields"]["rho"])
    np.testing.assert_allclose(mesh.point_data["u"][:, :2], snap["fields"]["u"])
    np.testing.assert_array_equal(mesh.point_data["u"][:, 2], 0.0)
    datasets = ET.parse(series.close()).getroot().findall("./Collection/DataSet")
    assert [(d.get("file"), float(d.get("timestep"))) for d in datasets] == [(path.name, 0.25)]


@pytest.mark.parametrize("quantity", ["speed", "density", "pressure", "vorticity"])
def test_frames_grid(tmp_path, quantity):
    writer = FrameWriter(tmp_path, quantity=quantity, title="Taylor-Green")
    first = writer.write(grid_snapshot(0, 0.0))
    limits = writer.scale.limits
    assert limits is not None and limits[0] < limits[1]
    if quantity == "vorticity":
        assert limits[0] == -limits[1]
    second = writer.write(grid_snapshot(1, 0.1, amplitude=0.3))
    assert writer.scale.limits == limits
    assert [first.name, second.name] == ["frame_00000.png", "frame_00001.png"]
    shapes = {imageio.imread(p).shape for p in (first, second)}
    assert len(shapes) == 1
    h, w = shapes.pop()[:2]
    assert h % 2 == 0 and w % 2 == 0


def test_frames_particles_and_given_limits(tmp_path):
    writer = FrameWriter(tmp_path, quantity="phase", limits=(0.0, 1.0))
    paths = [writer.write(particle_snapshot(s, 0.1 * s)) for s in range(2)]
    assert writer.scale.limits == (0.0, 1.0)
    assert imageio.imread(paths[0]).shape == imageio.imread(paths[1]).shape


def test_frames_bad_quantity(tmp_path):
    with pytest.raises(ValueError, match="speed"):
        FrameWriter(tmp_path, quantity="temperature")


def test_movie(tmp_path):
    writer = FrameWriter(tmp_path / "frames")
    for s in range(3):
        writer.write(grid_snapshot(s, 0.1 * s, amplitude=1.0 - 0.2 * s))
    path = write_movie(writer.frames, tmp_path / "movie", fps=5)
    assert path.suffix in (".mp4", ".gif") and path.stat().st_size > 0
    with imageio.get_reader(path) as reader:
        assert sum(1 for _ in reader) == 3


def test_movie_no_frames(tmp_path):
    with pytest.raises(ValueError):
        write_movie([], tmp_path / "movie")


def test_series(tmp_path):
    path = tmp_path / "series.csv"
    writer = SeriesWriter(path, ["step", "time", "mass"])
    writer.append({"step": 0, "time": 0.0, "mass": 1.5})
    writer.append({"step": 1, "time": 0.1, "mass": 1.5, "extra": 7})
    with pytest.raises(ValueError, match="mass"):
        writer.append({"step": 2, "time": 0.2})
    with path.open(newline="") as f:  # rows are on disk before close
        rows = list(csv.reader(f))
    writer.close()
    assert rows == [["step", "time", "mass"], ["0", "0.0", "1.5"], ["1", "0.1", "1.5"]]


def test_movie_gif_fallback(tmp_path, monkeypatch):
    monkeypatch.setattr("taichi_flow.output.movie._ffmpeg_available", lambda: False)
    writer = FrameWriter(tmp_path / "frames", streamlines=False)
    for s in range(3):
        writer.write(grid_snapshot(s, 0.1 * s))
    path = write_movie(writer.frames, tmp_path / "movie")
    assert path.suffix == ".gif"
    assert len(imageio.mimread(path)) == 3

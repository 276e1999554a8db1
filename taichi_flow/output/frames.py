"""PNG frames of one field per snapshot, for looking at a run and for making a movie.

Uses matplotlib's object API with the Agg canvas (no pyplot global state). The figure keeps one
size in pixels (even width and height, as the mp4 encoder needs) and one colour scale for the
whole run so that a movie does not flicker.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import matplotlib.patches
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import LinearSegmentedColormap, ListedColormap
from matplotlib.figure import Figure

QUANTITIES = {  # name: (colorbar label, colormap, streamline colour)
    "speed": ("|u| [m/s]", "viridis", "white"),
    "density": ("ρ [kg/m³]", "cividis", "white"),
    "pressure": ("p [Pa]", "plasma", "white"),
    "phase": ("phase [-]", "coolwarm", "black"),
    "vorticity": ("ω [1/s]", "RdBu_r", "black"),
}
_FIELD = {"density": "rho", "pressure": "p", "phase": "phase"}
# two clear colours for two-phase frames: light fluid (gas) pale sand, fluid (liquid) deep blue
PHASE_COLOURS = ("#f3e3bf", "#1d4f91")
PHASE_CMAP = LinearSegmentedColormap.from_list("phase", PHASE_COLOURS)
PARTICLE_PHASE_CMAP = ListedColormap(["#dcb45a", PHASE_COLOURS[1]])  # discs: a stronger sand
_WIDTH_IN = 8.0  # figure width [in]; the height follows the first snapshot's aspect ratio


def _even_pixels(inches: float, dpi: int) -> int:
    return max(2, 2 * round(inches * dpi / 2))


def grid_values(snapshot: dict, quantity: str) -> np.ndarray:
    """The quantity at every node, shape (nx, ny); solid nodes are NaN."""
    fields = snapshot["fields"]
    solid = fields.get("solid")
    u = np.array(fields["u"], dtype=np.float64)
    if solid is not None:
        u[np.asarray(solid, dtype=bool)] = 0.0
    if quantity == "speed":
        values = np.hypot(u[..., 0], u[..., 1])
    elif quantity == "vorticity":
        dx, dy = snapshot["spacing"]
        values = np.gradient(u[..., 1], dx, axis=0) - np.gradient(u[..., 0], dy, axis=1)
    else:
        values = np.array(fields[_FIELD[quantity]], dtype=np.float64)
    if solid is not None:
        values[np.asarray(solid, dtype=bool)] = np.nan
    return values


def particle_values(snapshot: dict, quantity: str) -> np.ndarray:
    """The quantity per particle, shape (n,)."""
    fields = snapshot["fields"]
    if quantity == "speed":
        u = np.asarray(fields["u"], dtype=np.float64)
        return np.hypot(u[:, 0], u[:, 1])
    name = _FIELD.get(quantity, quantity)
    if name not in fields:
        raise ValueError(f"particle snapshot has no field {name!r} for quantity {quantity!r}")
    return np.asarray(fields[name], dtype=np.float64)


def grid_bounds(snapshot: dict) -> tuple[tuple[float, float], tuple[float, float]]:
    nx, ny = np.shape(snapshot["fields"]["rho"])
    (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
    return (x0 - dx / 2, x0 + (nx - 0.5) * dx), (y0 - dy / 2, y0 + (ny - 0.5) * dy)


class ColourScale:
    """Colormap, label and limits of one frame quantity, shared by every renderer of a run.

    ``limits`` is the colour scale; when not given it is taken from the first snapshot whose
    quantity is not constant (symmetric about zero for vorticity) and then kept. Grid phase
    frames use the two phase colours on [0, 1]; particle phase frames two discrete colours.
    """

    def __init__(self, quantity: str, limits: tuple[float, float] | None = None):
        if quantity not in QUANTITIES:
            raise ValueError(f"unknown quantity {quantity!r}; allowed: {', '.join(QUANTITIES)}")
        self.quantity = quantity
        self.limits = None if limits is None else (float(limits[0]), float(limits[1]))

    def colormap(self, grid: bool):
        """(colormap with NaN as grey 0.6, colorbar label) for a grid or particle snapshot."""
        label, name, _ = QUANTITIES[self.quantity]
        if self.quantity == "phase":
            self.limits = (0.0, 1.0)
            cmap = PHASE_CMAP if grid else PARTICLE_PHASE_CMAP
            return cmap.with_extremes(bad="0.6"), "phase: 1 = fluid, 0 = second fluid"
        return matplotlib.colormaps[name].with_extremes(bad="0.6"), label

    def frame_limits(self, values: np.ndarray) -> tuple[float, float]:
        """The fixed limits, or set them from ``values`` when they are not constant."""
        if self.limits is not None:
            return self.limits
        finite = values[np.isfinite(values)]
        if finite.size == 0:
            return (0.0, 1.0)
        if self.quantity == "vorticity":
            m = float(np.abs(finite).max())
            lo, hi = -m, m
        elif self.quantity == "speed":
            lo, hi = 0.0, float(finite.max())
        else:
            lo, hi = float(finite.min()), float(finite.max())
        if hi - lo <= 1e-12 * max(1.0, abs(hi)):  # constant (e.g. fluid at rest): wait
            pad = 1e-3 * abs(hi) or 0.5
            return (lo - pad, hi + pad)
        self.limits = (lo, hi)
        return self.limits


class FrameWriter:
    """Writes ``frame_<index:05d>.png`` (index = number of frames written before) per snapshot.

    ``limits`` fixes the colour scale (see :class:`ColourScale`).
    """

    def __init__(self, directory: Path | str, quantity: str = "speed", streamlines: bool = True,
                 limits: tuple[float, float] | None = None, title: str = "", dpi: int = 120):
        self.scale = ColourScale(quantity, limits)
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.quantity = quantity
        self.streamlines = streamlines
        self.title = title
        self.dpi = dpi
        self.size_px: tuple[int, int] | None = None
        self.frames: list[Path] = []
        self.axes_px: tuple[int, int, int, int] | None = None  # plot area (x0, y0, x1, y1)

    def close(self) -> None:
        """Nothing to release (figures are cleared per frame); the GGUI writer's counterpart."""

    def _figure(self, bounds) -> tuple[Figure, bool]:
        """A figure of the run's fixed pixel size; True when the colorbar goes below the axes."""
        (xmin, xmax), (ymin, ymax) = bounds
        aspect = (ymax - ymin) / (xmax - xmin)
        horizontal = aspect < 0.5
        if self.size_px is None:
            plot_w = _WIDTH_IN - (0.6 if horizontal else 1.8)
            height = plot_w * aspect + (2.0 if horizontal else 1.2)
            height = min(max(height, 2.5), 10.0)
            self.size_px = (_even_pixels(_WIDTH_IN, self.dpi), _even_pixels(height, self.dpi))
        w, h = self.size_px
        # a hair over the exact size, since Agg truncates width * dpi to an integer
        fig = Figure(figsize=((w + 1e-3) / self.dpi, (h + 1e-3) / self.dpi), dpi=self.dpi,
                     layout="constrained")
        FigureCanvasAgg(fig)
        return fig, horizontal

    def write(self, snapshot: dict) -> Path:
        """Render one grid or particle snapshot; return the PNG's path."""
        grid = snapshot["kind"] == "grid"
        cmap, label = self.scale.colormap(grid)
        bounds = grid_bounds(snapshot) if grid else snapshot["bounds"]
        fig, horizontal = self._figure(bounds)
        ax = fig.add_subplot()
        if grid:
            values = grid_values(snapshot, self.quantity)
            vmin, vmax = self.scale.frame_limits(values)
            mappable = ax.imshow(values.T, origin="lower", extent=(*bounds[0], *bounds[1]),
                                 cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
            if self.quantity == "phase":
                self._interface(ax, snapshot, values)
            if self.streamlines:
                self._streamlines(ax, snapshot)
            self._walls(ax, snapshot, bounds)
        else:
            mappable = self._scatter(ax, fig, snapshot, bounds, cmap)
        ax.set_xlim(*bounds[0])
        ax.set_ylim(*bounds[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"{self.title}  t = {float(snapshot['time']):.3g} s".strip(),
                     pad=12 if snapshot.get("walls") else 6)
        fig.colorbar(mappable, ax=ax, label=label,
                     orientation="horizontal" if horizontal else "vertical")
        path = self.directory / f"frame_{len(self.frames):05d}.png"
        fig.savefig(path, dpi=self.dpi)
        x0, y0, x1, y1 = ax.get_window_extent().extents  # after layout; origin bottom-left
        h = self.size_px[1]
        self.axes_px = (round(x0), round(h - y1), round(x1), round(h - y0))
        fig.clear()
        self.frames.append(path)
        return path

    @staticmethod
    def _interface(ax, snapshot: dict, values: np.ndarray) -> None:
        """The phase = ½ contour (the interface) as a thin dark line."""
        if not (np.nanmin(values) < 0.5 < np.nanmax(values)):
            return
        nx, ny = values.shape
        (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
        x = x0 + dx * np.arange(nx)
        y = y0 + dy * np.arange(ny)
        ax.contour(x, y, values.T, levels=[0.5], colors="k", linewidths=0.6)

    @staticmethod
    def _walls(ax, snapshot: dict, bounds) -> None:
        """Grey bands outside the domain on its wall sides (snapshot ``walls``)."""
        walls = snapshot.get("walls") or {}
        (xmin, xmax), (ymin, ymax) = bounds
        t = 0.012 * max(xmax - xmin, ymax - ymin)
        bands = {"bottom": (xmin, ymin - t, xmax - xmin, t), "top": (xmin, ymax, xmax - xmin, t),
                 "left": (xmin - t, ymin, t, ymax - ymin), "right": (xmax, ymin, t, ymax - ymin)}
        for side, (x, y, w, h) in bands.items():
            if walls.get(side):
                ax.add_patch(matplotlib.patches.Rectangle((x, y), w, h, color="0.45",
                                                          clip_on=False, lw=0))

    def _streamlines(self, ax, snapshot: dict) -> None:
        fields = snapshot["fields"]
        u = np.array(fields["u"], dtype=np.float64)
        if "solid" in fields:
            u[np.asarray(fields["solid"], dtype=bool)] = np.nan
        nx, ny = u.shape[:2]
        if nx < 2 or ny < 2 or not np.nanmax(np.abs(u), initial=0.0) > 0.0:
            return
        (x0, y0), (dx, dy) = snapshot["origin"], snapshot["spacing"]
        x = np.linspace(x0, x0 + (nx - 1) * dx, nx)
        y = np.linspace(y0, y0 + (ny - 1) * dy, ny)
        ax.streamplot(x, y, u[..., 0].T, u[..., 1].T, density=1.4,
                      color=QUANTITIES[self.quantity][2], linewidth=0.5, arrowsize=0.5)

    def _scatter(self, ax, fig: Figure, snapshot: dict, bounds, cmap):
        """Fluid particles coloured by the quantity, other particles (walls) grey."""
        pos = np.asarray(snapshot["positions"], dtype=np.float64)
        values = particle_values(snapshot, self.quantity)
        kind = snapshot["fields"].get("kind")
        fluid = np.ones(len(pos), bool) if kind is None else np.asarray(kind) == 0
        vmin, vmax = self.scale.frame_limits(values[fluid])
        (xmin, xmax), (ymin, ymax) = bounds
        # marker diameter ~ 0.9 mean particle spacing, with the axes taking ~80 % of the figure
        w_in, h_in = fig.get_size_inches()
        pt_per_m = 72 * 0.8 * min(w_in / (xmax - xmin), h_in / (ymax - ymin))
        spacing = np.sqrt((xmax - xmin) * (ymax - ymin) / max(len(pos), 1))
        size = (0.9 * spacing * pt_per_m) ** 2
        ax.scatter(*pos[~fluid].T, s=size, c="0.6", marker="o", linewidths=0)
        return ax.scatter(*pos[fluid].T, s=size, c=values[fluid], cmap=cmap, vmin=vmin,
                          vmax=vmax, marker="o", linewidths=0)

"""Taichi GGUI renderer: the same frames as :mod:`.frames` (field, colour scale, walls, interface,
title and time), drawn by GGUI into a window or offscreen (``show_window=False``).

The static parts (axes, ticks, colour bar, title) are a Pillow-drawn background; the field is the
colour-mapped image in the plot area (the colormap and limits are the matplotlib renderer's own
:class:`.frames.ColourScale`, so the colours are identical); SPH particles are GGUI discs and the
phase = ½ interface GGUI line segments. Streamlines are drawn by the matplotlib renderer only.
Without a usable Vulkan driver ``ggui_available()`` is False and callers fall back to matplotlib.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
from matplotlib.ticker import MaxNLocator
from PIL import Image, ImageDraw, ImageFont

from .. import backend
from .frames import ColourScale, grid_bounds, grid_values, particle_values

_WIDTH = 960  # px, as the matplotlib frames (8 in at 120 dpi)
_MARGIN = {"left": 78, "right": 24, "top": 40, "bottom": 52}
_BAR = 22  # colour bar thickness [px]
_BAR_SPACE = 130  # room taken by a vertical colour bar and its labels [px]
_BAR_SPACE_H = 70  # room taken by a horizontal colour bar and its labels [px]
_WALL_GREY = (115, 115, 115)
_PANEL_MIN_HEIGHT = 640  # px: the viewer panel with three sliders

_PROBE = ("import taichi as ti; ti.init(arch=ti.cpu, log_level='error'); "
          "w = ti.ui.Window('probe', (16, 16), show_window=False); w.get_canvas(); "
          "print('ok')")


@functools.cache
def ggui_available() -> bool:
    """True if GGUI can open an offscreen window here (probed once, in a subprocess, because a
    missing Vulkan driver can abort the process instead of raising)."""
    return backend.probe(_PROBE) == "ok"


def save_window(window, path: Path) -> Path:
    """The window's current image as an RGB PNG (fast zlib level: Taichi's own writer takes
    ~0.1 s for a 1290 × 820 frame here, this ~15 ms). Call before ``window.show()``."""
    rgba = window.get_image_buffer_as_numpy()  # (width, height, 4) floats, y from the bottom
    rgb = (rgba[..., :3] * 255.0 + 0.5).astype(np.uint8)  # GGUI's buffer is within [0, 1]
    Image.fromarray(np.ascontiguousarray(rgb.transpose(1, 0, 2)[::-1])).save(
        path, compress_level=1)
    return Path(path)


def _font(size: int):
    try:
        return ImageFont.load_default(size=size)
    except (TypeError, OSError):  # Pillow without FreeType: the fixed bitmap font
        return ImageFont.load_default()


class FrameLayout:
    """Pixel geometry of a frame: window size, plot rectangle and colour bar rectangle; a viewer
    adds ``panel_px`` of room at the right for its controls."""

    def __init__(self, bounds, width: int = _WIDTH, panel_px: int = 0):
        (xmin, xmax), (ymin, ymax) = bounds
        self.bounds = bounds
        aspect = (ymax - ymin) / (xmax - xmin)
        self.horizontal = aspect < 0.5
        m = _MARGIN
        plot_w = width - m["left"] - m["right"] - (0 if self.horizontal else _BAR_SPACE)
        plot_h = int(round(plot_w * aspect))
        extra = _BAR_SPACE_H if self.horizontal else 0
        height = m["top"] + plot_h + m["bottom"] + extra
        if height > 1200 or height < 240:  # keep the window sensible: fit the height instead
            height = int(np.clip(height, 240, 1200))
            plot_h = height - m["top"] - m["bottom"] - extra
            plot_w = int(round(plot_h / aspect))
        if panel_px:  # room for the viewer's whole panel below a flat frame (white space)
            height = max(height, _PANEL_MIN_HEIGHT)
        height += height % 2
        self.size = (width + panel_px, height)
        self.frame_width = width
        x0 = m["left"]
        self.plot = (x0, m["top"], x0 + plot_w, m["top"] + plot_h)  # x0, y0 (top), x1, y1
        px1, py1 = self.plot[2], self.plot[3]
        if self.horizontal:
            self.bar = (x0, py1 + 40, px1, py1 + 40 + _BAR)
        else:
            self.bar = (px1 + 18, m["top"], px1 + 18 + _BAR, py1)

    def to_pixels(self, points: np.ndarray) -> np.ndarray:
        """Physical (x, y) → pixel (column, row from the top), float."""
        (xmin, xmax), (ymin, ymax) = self.bounds
        x0, y0, x1, y1 = self.plot
        col = x0 + (points[:, 0] - xmin) / (xmax - xmin) * (x1 - x0)
        row = y0 + (ymax - points[:, 1]) / (ymax - ymin) * (y1 - y0)
        return np.stack([col, row], axis=1)

    def to_window(self, points: np.ndarray) -> np.ndarray:
        """Physical (x, y) → GGUI window coordinates in [0, 1]² (origin bottom-left)."""
        px = self.to_pixels(points)
        w, h = self.size
        return np.stack([px[:, 0] / w, 1.0 - px[:, 1] / h], axis=1).astype(np.float32)


class GGUIRenderer:
    """Draws snapshots on a GGUI canvas; ``write`` saves offscreen frames like FrameWriter."""

    def __init__(self, quantity: str = "speed", limits=None, title: str = "",
                 directory: Path | str | None = None, buffers: dict | None = None):
        """``buffers``: a dict shared by renderers of one window (the image field and vertex
        buffers are then allocated once, not once per renderer)."""
        self.scale = ColourScale(quantity, limits)
        self.quantity = quantity
        self.title = title
        self.directory = None if directory is None else Path(directory)
        if self.directory is not None:
            self.directory.mkdir(parents=True, exist_ok=True)
        self.layout: FrameLayout | None = None
        self.window = None
        self.frames: list[Path] = []
        self._fields: dict = {} if buffers is None else buffers

    # -- geometry and GGUI buffers -----------------------------------------------------------
    def prepare(self, snapshot: dict, panel_px: int = 0) -> FrameLayout:
        """Fix the frame geometry from the first snapshot (the window size cannot change)."""
        if self.layout is None:
            grid = snapshot["kind"] == "grid"
            self.layout = FrameLayout(grid_bounds(snapshot) if grid else snapshot["bounds"],
                                      panel_px=panel_px)
        return self.layout

    def open_window(self, show: bool, name: str = "taichi-flow"):
        import taichi as ti

        self.window = ti.ui.Window(name, self.layout.size, show_window=show, vsync=False)
        return self.window

    def _buffer(self, name: str, n: int, dim: int):
        """A GGUI vertex/colour field of at least n entries (grown by doubling, never shrunk)."""
        import taichi as ti

        field = self._fields.get(name)
        if field is None or field.shape[0] < n:
            capacity = max(64, 1 << max(n - 1, 1).bit_length())
            field = ti.Vector.field(dim, ti.f32, shape=capacity)
            self._fields[name] = field
        return field

    # -- drawing ---------------------------------------------------------------------------
    def background(self, snapshot: dict) -> tuple[np.ndarray, object, float, float]:
        """RGB image (rows from the top) with axes, ticks, title, colour bar and, for a grid, the
        colour-mapped field and wall bands; also the colormap and limits used."""
        layout = self.prepare(snapshot)
        grid = snapshot["kind"] == "grid"
        cmap, label = self.scale.colormap(grid)
        w, h = layout.size
        x0, y0, x1, y1 = layout.plot
        image = np.full((h, w, 3), 255, np.uint8)
        image[:, layout.frame_width:] = 236  # the viewer's panel column, if any
        if grid:
            values = grid_values(snapshot, self.quantity)
            vmin, vmax = self.scale.frame_limits(values)
            image[y0:y1, x0:x1] = self._field_pixels(values, vmin, vmax, cmap, layout)
            self._wall_bands(image, snapshot, layout)
        else:
            values = particle_values(snapshot, self.quantity)
            kind = snapshot["fields"].get("kind")
            fluid = np.ones(len(values), bool) if kind is None else np.asarray(kind) == 0
            vmin, vmax = self.scale.frame_limits(values[fluid])
        self._colour_bar(image, cmap, vmin, vmax, layout)
        pil = Image.fromarray(image)
        self._annotate(pil, snapshot, label, vmin, vmax, layout)
        return np.asarray(pil), cmap, vmin, vmax

    @staticmethod
    def _rgb(cmap, values: np.ndarray, vmin: float, vmax: float) -> np.ndarray:
        """uint8 RGB of values through the colormap (NaN → the colormap's 'bad' grey)."""
        span = vmax - vmin if vmax > vmin else 1.0
        norm = np.ma.masked_invalid((values - vmin) / span)
        return (cmap(norm)[..., :3] * 255 + 0.5).astype(np.uint8)

    def _field_pixels(self, values, vmin, vmax, cmap, layout: FrameLayout) -> np.ndarray:
        """Nearest-node resampling of the (nx, ny) field onto the plot rectangle."""
        nx, ny = values.shape
        x0, y0, x1, y1 = layout.plot
        cols = np.minimum(((np.arange(x1 - x0) + 0.5) / (x1 - x0) * nx).astype(int), nx - 1)
        rows = np.minimum(((np.arange(y1 - y0) + 0.5) / (y1 - y0) * ny).astype(int), ny - 1)
        return self._rgb(cmap, values[cols][:, rows[::-1]].T, vmin, vmax)

    @staticmethod
    def _wall_bands(image: np.ndarray, snapshot: dict, layout: FrameLayout) -> None:
        walls = snapshot.get("walls") or {}
        x0, y0, x1, y1 = layout.plot
        t = max(2, int(round(0.012 * max(x1 - x0, y1 - y0))))
        bands = {"bottom": np.s_[y1:y1 + t, x0:x1], "top": np.s_[y0 - t:y0, x0:x1],
                 "left": np.s_[y0:y1, x0 - t:x0], "right": np.s_[y0:y1, x1:x1 + t]}
        for side, where in bands.items():
            if walls.get(side):
                image[where] = _WALL_GREY

    def _colour_bar(self, image, cmap, vmin, vmax, layout: FrameLayout) -> None:
        bx0, by0, bx1, by1 = layout.bar
        if layout.horizontal:
            ramp = np.linspace(vmin, vmax, bx1 - bx0)[None, :].repeat(by1 - by0, 0)
        else:
            ramp = np.linspace(vmax, vmin, by1 - by0)[:, None].repeat(bx1 - bx0, 1)
        image[by0:by1, bx0:bx1] = self._rgb(cmap, ramp, vmin, vmax)

    def _annotate(self, pil, snapshot, label, vmin, vmax, layout: FrameLayout) -> None:
        draw = ImageDraw.Draw(pil)
        font, small = _font(17), _font(14)
        (xmin, xmax), (ymin, ymax) = layout.bounds
        x0, y0, x1, y1 = layout.plot
        draw.rectangle((x0 - 1, y0 - 1, x1, y1), outline=(0, 0, 0))
        for v in MaxNLocator(nbins=6).tick_values(xmin, xmax):
            if xmin <= v <= xmax:
                c = x0 + (v - xmin) / (xmax - xmin) * (x1 - x0)
                draw.line((c, y1, c, y1 + 4), fill=(0, 0, 0))
                draw.text((c, y1 + 6), f"{v:.3g}", fill=(0, 0, 0), font=small, anchor="mt")
        for v in MaxNLocator(nbins=6).tick_values(ymin, ymax):
            if ymin <= v <= ymax:
                r = y1 - (v - ymin) / (ymax - ymin) * (y1 - y0)
                draw.line((x0 - 4, r, x0, r), fill=(0, 0, 0))
                draw.text((x0 - 6, r), f"{v:.3g}", fill=(0, 0, 0), font=small, anchor="rm")
        draw.text(((x0 + x1) / 2, y1 + 24), "x [m]", fill=(0, 0, 0), font=small, anchor="mt")
        draw.text((8, (y0 + y1) / 2), "y [m]", fill=(0, 0, 0), font=small, anchor="lm")
        title = f"{self.title}  t = {float(snapshot['time']):.3g} s".strip()
        draw.text(((x0 + x1) / 2, 10), title, fill=(0, 0, 0), font=font, anchor="mt")
        bx0, by0, bx1, by1 = layout.bar
        draw.rectangle((bx0 - 1, by0 - 1, bx1, by1), outline=(0, 0, 0))
        for v in MaxNLocator(nbins=6).tick_values(vmin, vmax):
            if not vmin <= v <= vmax or vmax <= vmin:
                continue
            s = (v - vmin) / (vmax - vmin)
            if layout.horizontal:
                c = bx0 + s * (bx1 - bx0)
                draw.text((c, by1 + 4), f"{v:.3g}", fill=(0, 0, 0), font=small, anchor="mt")
            else:
                r = by1 - s * (by1 - by0)
                draw.text((bx1 + 5, r), f"{v:.3g}", fill=(0, 0, 0), font=small, anchor="lm")
        if layout.horizontal:
            draw.text(((bx0 + bx1) / 2, by1 + 20), label, fill=(0, 0, 0), font=small,
                      anchor="mt")
        else:  # rotated label right of the tick labels, as matplotlib's colorbar label
            box = draw.textbbox((0, 0), label, font=small)
            text = Image.new("L", (box[2] - box[0] + 4, box[3] - box[1] + 6), 0)
            ImageDraw.Draw(text).text((2 - box[0], 3 - box[1]), label, fill=255, font=small)
            text = text.rotate(90, expand=True)
            top = int((by0 + by1 - text.height) / 2)
            pil.paste((0, 0, 0), (bx1 + 52, max(top, 0)), text)

    def draw(self, canvas, snapshot: dict) -> None:
        """Everything of one snapshot onto ``canvas`` (a GGUI canvas of the layout's size)."""
        image, cmap, vmin, vmax = self.background(snapshot)
        layout = self.layout
        w, h = layout.size
        target = self._fields.get("image")
        if target is None:
            import taichi as ti

            target = self._fields["image"] = ti.Vector.field(3, ti.f32, shape=(w, h))
        target.from_numpy(np.ascontiguousarray(image[::-1].transpose(1, 0, 2))
                          .astype(np.float32) * np.float32(1.0 / 255.0))
        canvas.set_image(target)
        if snapshot["kind"] == "grid":
            if self.quantity == "phase":
                self._interface(canvas, snapshot)
        else:
            self._particles(canvas, snapshot, cmap, vmin, vmax)

    def _particles(self, canvas, snapshot: dict, cmap, vmin, vmax) -> None:
        """Discs of ~0.9 particle spacing: fluid coloured by the quantity, walls grey."""
        layout = self.layout
        pos = np.asarray(snapshot["positions"], dtype=np.float64)
        values = particle_values(snapshot, self.quantity)
        kind = snapshot["fields"].get("kind")
        fluid = np.ones(len(pos), bool) if kind is None else np.asarray(kind) == 0
        colours = np.full((len(pos), 3), 0.6, np.float32)
        colours[fluid] = self._rgb(cmap, values[fluid], vmin, vmax) / 255.0
        (xmin, xmax), (ymin, ymax) = layout.bounds
        spacing = np.sqrt((xmax - xmin) * (ymax - ymin) / max(len(pos), 1))
        x0, _, x1, _ = layout.plot
        radius = 0.45 * spacing * (x1 - x0) / (xmax - xmin) / layout.size[1]
        n = len(pos)
        centres, tint = self._buffer("centres", n, 2), self._buffer("tint", n, 3)
        padded = np.full((centres.shape[0], 2), -10.0, np.float32)  # unused slots off-screen
        padded[:n] = layout.to_window(pos)
        shades = np.zeros((centres.shape[0], 3), np.float32)
        shades[:n] = colours
        centres.from_numpy(padded)
        tint.from_numpy(shades)
        canvas.circles(centres, radius=float(radius), per_vertex_color=tint)

    def _interface(self, canvas, snapshot: dict) -> None:
        """The phase = ½ contour as thin dark segments (contourpy, as matplotlib's contour)."""
        import contourpy

        values = grid_values(snapshot, "phase")
        if not (np.nanmin(values) < 0.5 < np.nanmax(values)):
            return
        nx, ny = values.shape
        (ox, oy), (dx, dy) = snapshot["origin"], snapshot["spacing"]
        x, y = ox + dx * np.arange(nx), oy + dy * np.arange(ny)
        lines = contourpy.contour_generator(x, y, np.ma.masked_invalid(values.T)).lines(0.5)
        segments = [np.stack([line[:-1], line[1:]], axis=1).reshape(-1, 2) for line in lines
                    if len(line) > 1]
        if not segments:
            return
        points = np.concatenate(segments)
        vertices = self._buffer("interface", len(points), 2)
        padded = np.full((vertices.shape[0], 2), -10.0, np.float32)
        padded[:len(points)] = self.layout.to_window(points)
        vertices.from_numpy(padded)
        canvas.lines(vertices, width=1.2 / self.layout.size[1], color=(0.0, 0.0, 0.0))

    def close(self) -> None:
        """Destroy the offscreen window (one GGUI window at a time per process is safe)."""
        if self.window is not None:
            self.window.destroy()
            self.window = None

    def write(self, snapshot: dict) -> Path:
        """Render one snapshot offscreen and save ``frame_<index:05d>.png``; return its path."""
        self.prepare(snapshot)
        if self.window is None:
            self.open_window(show=False)
        self.draw(self.window.get_canvas(), snapshot)
        path = self.directory / f"frame_{len(self.frames):05d}.png"
        save_window(self.window, path)
        self.frames.append(path)
        return path

"""Slug-flow statistics of a pipe run (thesis §4.4; spec seed-cases §7–§8).

Works on grid snapshots with the ``phase`` field (volume fraction of the case's ``fluid``, the
liquid) and on the time series the run collects; knows nothing about the method (particle
snapshots are read through analysis.particles.particle_grid).

* holdup H(x) = cross-section mean of the liquid fraction, per column;
* light-phase regions: connected components of phase < ½ (4-connected, wrapped on periodic x);
  Taylor bubbles among them: regions at least D long or of area-equivalent diameter ≥ 0.6 D;
* slugs: runs of columns with H ≥ ``slug_threshold`` (liquid bridging the pipe);
* regime: annular (one light region spanning the pipe, liquid on both walls everywhere),
  stratified / wavy (light region spanning the pipe along one wall; wavy when the interface
  height varies by more than 5 % of D), slug (separate light regions, one a Taylor bubble —
  at least D long, or of area-equivalent diameter ≥ 0.6 D, where bubbles fill the pipe and rise
  as slug bubbles (Clift, Grace & Weber 1978) — and bridging slugs), bubbly/dispersed (separate
  smaller light regions), mist (liquid as droplets);
* bubble speed ratio: mean u_x of the light phase over the mixture velocity (area mean u_x);
* slug frequency: peak of the periodogram of the mean-removed holdup at the probe station;
* pressure drop between the ends of the pipe (thesis §4.4.2, §5.4: "the pressure is averaged
  [...] over a distance of κh inside the fluid flow [...] We then do the subtraction between the
  inlet value and the outlet value"; §4.4.2 averages over 0.1 m × D): mean pressure over the
  first ``dp_length`` × D minus that over the last ``dp_length`` × D, in Pa and over the
  absolute pressure p0 (a periodic pipe has no such drop: its flow is driven by a body force).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage


def label_regions(mask: np.ndarray, periodic_x: bool) -> tuple[np.ndarray, int]:
    """4-connected component labels (0 = background, 1..n, numbered in the raster order of each
    component's first cell) of a boolean (nx, ny) mask; with ``periodic_x`` the components that
    touch across x = 0 / x = nx − 1 are one."""
    labels, n = ndimage.label(mask)
    if not (periodic_x and n):
        return labels, n
    parent = np.arange(n + 1)

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    first, last = labels[0], labels[-1]
    seam = (first > 0) & (last > 0)
    for a, b in zip(first[seam], last[seam], strict=True):
        ra, rb = root(a), root(b)
        parent[max(ra, rb)] = min(ra, rb)  # the root keeps the smaller, earlier label
    roots = np.array([root(i) for i in range(n + 1)])
    unique = np.unique(roots[1:])
    remap = np.zeros(n + 1, dtype=labels.dtype)
    remap[unique] = np.arange(1, len(unique) + 1)
    return remap[roots][labels], len(unique)


def _runs(flags: np.ndarray, periodic: bool) -> list[int]:
    """Lengths of the runs of True in a 1D array (joined across the ends when periodic)."""
    if flags.all():
        return [len(flags)]
    if periodic and flags.any():
        start = int(np.argmin(flags))  # rotate so that the array starts on a False
        flags = np.roll(flags, -start)
    padded = np.concatenate([[False], flags, [False]]).astype(int)
    d = np.diff(padded)
    return list(np.flatnonzero(d == -1) - np.flatnonzero(d == 1))


class SlugMonitor:
    """Per-output pipe statistics (rows for series.csv) and the run's slug metrics."""

    def __init__(self, case, slug_threshold: float = 0.9, probe: float = 0.5,
                 dp_length: float = 1.0, sample_interval: float | None = None,
                 statistics_from: float = 0.0):
        self.length, self.diameter = case.domain.size
        self.sample_interval = sample_interval or self.diameter / (10 * case.reference.velocity)
        self.periodic = case.boundaries.left.type == "periodic"
        self.threshold = slug_threshold
        self.probe = probe
        self.dp_length = dp_length
        self.statistics_from = statistics_from
        self.times: list[float] = []
        self.row_times: list[float] = []
        self.holdup_xt: list[np.ndarray] = []
        self.rows: list[dict] = []

    def state(self) -> tuple[dict, dict]:
        """What a checkpoint keeps: (JSON-able lists, arrays)."""
        meta = {"times": self.times, "row_times": self.row_times, "rows": self.rows}
        arrays = {"slug_holdup_xt": np.array(self.holdup_xt)} if self.holdup_xt else {}
        return meta, arrays

    def restore(self, meta: dict, arrays: dict) -> None:
        """The monitor as :meth:`state` saved it (a resumed run)."""
        self.times, self.row_times, self.rows = meta["times"], meta["row_times"], meta["rows"]
        self.holdup_xt = list(arrays.get("slug_holdup_xt", []))

    def _grid(self, snapshot: dict) -> dict:
        if snapshot["kind"] == "particles":
            from .particles import particle_grid

            return particle_grid(snapshot, (self.length, self.diameter))
        return snapshot

    def sample(self, snapshot: dict) -> None:
        """Record the holdup along the pipe (time series, periodogram, space–time diagram)."""
        snapshot = self._grid(snapshot)
        holdup = np.asarray(snapshot["fields"]["phase"], dtype=np.float64).mean(axis=1)
        if self.times and snapshot["time"] <= self.times[-1]:
            return
        self.times.append(float(snapshot["time"]))
        self.holdup_xt.append(holdup)

    def probe_series(self) -> np.ndarray:
        i = min(len(self.holdup_xt[0]) - 1, int(self.probe * len(self.holdup_xt[0])))
        return np.array([h[i] for h in self.holdup_xt])

    def row(self, snapshot: dict) -> dict:
        """Statistics of one output snapshot (kept for the run's metrics)."""
        snapshot = self._grid(snapshot)
        f = snapshot["fields"]
        liquid = np.asarray(f["phase"], dtype=np.float64)
        ux = np.asarray(f["u"], dtype=np.float64)[..., 0]
        p = np.asarray(f["p"], dtype=np.float64)
        dx = snapshot["spacing"][0]
        nx, ny = liquid.shape
        holdup = liquid.mean(axis=1)
        gas = 1.0 - liquid
        regions = self._regions(liquid)
        slugs = [n * dx for n in _runs(holdup >= self.threshold, self.periodic)]
        i_probe = min(nx - 1, int(self.probe * nx))
        n_dp = max(1, min(nx // 2, int(round(self.dp_length * self.diameter / dx))))
        u_mix = float(ux.mean())
        u_gas = float((gas * ux).sum() / gas.sum()) if gas.sum() > 0 else float("nan")
        u_liq = float((liquid * ux).sum() / liquid.sum()) if liquid.sum() > 0 else float("nan")
        p0 = float(snapshot.get("reference_pressure", 0.0))
        dp = float(p[:n_dp].mean() - p[nx - n_dp:].mean())  # inlet area − outlet area
        row = {"holdup_mean": float(holdup.mean()), "holdup_probe": float(holdup[i_probe]),
               "n_light_regions": len(regions[0]), "n_taylor_bubbles": int(regions[1].sum()),
               "n_slugs": len(slugs),
               "slug_length_mean": float(np.mean(slugs)) if slugs else 0.0,
               "u_mixture": u_mix, "u_gas": u_gas, "u_liquid": u_liq,
               "dp": dp, "dp_over_p0": dp / p0 if p0 else None,
               "regime": self.regime(liquid, regions)}
        self.sample(snapshot)
        self.rows.append(row)
        self.row_times.append(float(snapshot["time"]))
        return row

    def regime(self, liquid: np.ndarray, regions=None) -> str:
        """Flow regime of a liquid-fraction field; ``regions`` = its ``_regions`` if known."""
        columns, taylor = self._regions(liquid) if regions is None else regions
        holdup = liquid.mean(axis=1)
        if len(columns) == 0:
            return "single-phase liquid"
        wet_bottom = (liquid[:, 0] >= 0.5).all()
        wet_top = (liquid[:, -1] >= 0.5).all()
        if (columns == liquid.shape[0]).any():  # a light region spans the pipe
            if wet_bottom and wet_top:
                return "annular"
            if not (liquid >= 0.5).any(axis=1).all():
                return "mist"
            # interface height = liquid depth per column
            depth = holdup * self.diameter
            return "wavy" if depth.std() > 0.05 * self.diameter else "stratified"
        if (holdup >= self.threshold).any() and taylor.any():  # Taylor bubbles, bridging slugs
            return "slug"
        return "bubbly/dispersed"

    def _regions(self, liquid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The light regions (phase < ½, wrapped on a periodic x): how many columns each
        covers, and which are Taylor bubbles: at least one diameter long or of area-equivalent
        diameter ≥ 0.6 D."""
        labels, n = label_regions(liquid < 0.5, self.periodic)
        nx, ny = labels.shape
        dx, dy = self.length / nx, self.diameter / ny
        column = np.broadcast_to(np.arange(nx)[:, None], labels.shape)
        inside = labels > 0
        cells = np.unique(labels[inside] * nx + column[inside])  # (region, column) pairs
        columns = np.bincount(cells // nx, minlength=n + 1)[1:]
        area = np.bincount(labels.ravel(), minlength=n + 1)[1:] * dx * dy
        taylor = (columns * dx >= self.diameter) | \
            (2.0 * np.sqrt(area / np.pi) >= 0.6 * self.diameter)
        return columns, taylor

    def metrics(self, history: list[dict], last_fraction: float = 0.25) -> dict:
        """Run metrics; averages over the outputs from ``statistics_from`` on (or, without it,
        over the last ``last_fraction`` of the outputs)."""
        if not self.rows:
            return {}
        if self.statistics_from > 0:
            tail = [r for r, t in zip(self.rows, self.row_times, strict=True)
                    if t >= self.statistics_from]
        else:
            tail = self.rows[int((1.0 - last_fraction) * len(self.rows)):]
        tail = tail or self.rows[-1:]
        final = self.rows[-1]
        ratio = [r["u_gas"] / r["u_mixture"] for r in tail if r["u_mixture"]]
        dp = [r["dp_over_p0"] for r in tail if r["dp_over_p0"] is not None]
        dp_pa = [r["dp"] for r in tail if r.get("dp") is not None]
        balance = None
        if len(history) > 1 and "mass_in" in history[-1]:
            # open pipe: change of the total mass against what crossed the inlet and outlet
            first, last = history[0], history[-1]
            crossed = (last["mass_in"] - first.get("mass_in", 0.0)) - \
                (last["mass_out"] - first.get("mass_out", 0.0))
            inflow = last["mass_in"] - first.get("mass_in", 0.0)
            balance = float(abs(last["mass"] - first["mass"] - crossed) / abs(inflow)) \
                if inflow else None
        elif len(history) > 1 and "mass_fluid" in history[-1]:
            m0 = np.array([history[0]["mass_fluid"], history[0]["mass_second_fluid"]])
            m1 = np.array([history[-1]["mass_fluid"], history[-1]["mass_second_fluid"]])
            balance = float(np.max(np.abs(m1 - m0) / m0))
        return {"regime": final["regime"], "n_light_regions": final["n_light_regions"],
                "n_taylor_bubbles": final.get("n_taylor_bubbles"),
                "n_slugs": final["n_slugs"],
                "bubble_speed_ratio": float(np.mean(ratio)) if ratio else None,
                "gas_over_liquid_speed": float(np.mean([r["u_gas"] / r["u_liquid"]
                                                        for r in tail])),
                "slug_frequency_hz": self.dominant_frequency(),
                "slug_passage_hz": self.passage_rate(),
                "slug_length_mean": float(np.mean([r["slug_length_mean"] for r in tail])),
                "dp_mean": float(np.mean(dp_pa)) if dp_pa else None,
                "dp_over_p0_mean": float(np.mean(dp)) if dp else None,
                "mass_balance_rel": balance}

    def _window(self) -> np.ndarray:
        """Samples from statistics_from on (all of them if fewer than 8 are left)."""
        keep = np.array(self.times) >= self.statistics_from
        return keep if keep.sum() >= 8 else np.ones(len(self.times), dtype=bool)

    def dominant_frequency(self) -> float | None:
        """Peak of the periodogram of the mean-removed probe holdup, resampled uniformly, over
        the samples from statistics_from on."""
        if len(self.times) < 8:
            return None
        return periodogram_peak(*self._periodogram())

    def passage_rate(self) -> float | None:
        """Slugs passing the probe per second, over the samples from statistics_from on (a
        count, next to the periodogram's peak): a slug arrives when the probe holdup reaches
        slug_threshold and has left once it falls below the midpoint between the threshold and
        the window's mean holdup (hysteresis: a slug flickering at the threshold counts once)."""
        keep = self._window()
        t, holdup = np.array(self.times)[keep], self.probe_series()[keep]
        if len(t) < 2 or t[-1] <= t[0]:
            return None
        low = 0.5 * (self.threshold + min(holdup.mean(), self.threshold))
        passages, inside = 0, bool(holdup[0] >= self.threshold)
        for h in holdup[1:]:
            if not inside and h >= self.threshold:
                passages, inside = passages + 1, True
            elif inside and h < low:
                inside = False
        return passages / float(t[-1] - t[0])

    def write_samples(self, path) -> None:
        """The holdup samples behind the periodogram: time, probe holdup, pipe-mean holdup."""
        data = np.column_stack([self.times, self.probe_series(),
                                np.array(self.holdup_xt).mean(axis=1)])
        np.savetxt(path, data, delimiter=",", header="time,holdup_probe,holdup_mean",
                   comments="", fmt="%.8g")

    def _periodogram(self):
        keep = self._window()
        return periodogram(*uniform_samples(np.array(self.times)[keep],
                                            self.probe_series()[keep]))

    def write_plots(self, path) -> None:
        """Holdup time series, periodogram and space–time diagram of the holdup."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        t = np.array(self.times)
        hx = np.array(self.holdup_xt)
        fig = Figure(figsize=(11, 7.5), layout="constrained")
        FigureCanvasAgg(fig)
        grid = fig.add_gridspec(2, 2, height_ratios=[1, 1.3])
        ax = fig.add_subplot(grid[0, 0])
        ax.plot(t, self.probe_series(), lw=1.0, label=f"x = {self.probe:.2g} L")
        ax.plot(t, hx.mean(axis=1), lw=1.0, ls="--", label="pipe mean")
        if self.statistics_from > 0:
            ax.axvline(self.statistics_from, color="k", lw=0.8, ls=":",
                       label="statistics from")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("liquid holdup [-]")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        ax = fig.add_subplot(grid[0, 1])
        if len(t) >= 8:
            freq, power = self._periodogram()
            ax.semilogy(freq[1:], power[1:] + 1e-30, lw=1.0)
            peak = self.dominant_frequency()
            if peak:
                ax.axvline(peak, color="k", lw=0.8, ls=":", label=f"peak {peak:.3g} Hz")
                ax.legend(fontsize=8)
        ax.set_xlabel("f [Hz]")
        ax.set_ylabel("periodogram of probe holdup")
        ax.grid(alpha=0.3)
        ax = fig.add_subplot(grid[1, :])
        mesh = ax.imshow(hx, origin="lower", aspect="auto", cmap="Blues", vmin=0, vmax=1,
                         extent=(0, self.length, t[0], t[-1] if len(t) > 1 else t[0] + 1))
        fig.colorbar(mesh, ax=ax, label="liquid holdup [-]")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("t [s]")
        ax.set_title("space–time diagram of the holdup (slugs are stripes; slope = speed)")
        fig.savefig(path, dpi=110)


def uniform_samples(t: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, float]:
    """``values`` sampled at times ``t`` (nearly uniform), interpolated onto as many uniformly
    spaced times over the same span; and that spacing."""
    uniform = np.linspace(t[0], t[-1], len(t))
    return np.interp(uniform, t, values), float(uniform[1] - uniform[0])


def periodogram(signal: np.ndarray, dt: float,
                window: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """One-sided periodogram |FFT|² of the mean-removed signal sampled every dt (times
    ``window``, e.g. a Hann taper, if given)."""
    x = np.asarray(signal, dtype=np.float64)
    x = x - x.mean()
    if window is not None:
        x = x * window
    spectrum = np.abs(np.fft.rfft(x)) ** 2 / len(x)
    return np.fft.rfftfreq(len(x), dt), spectrum


def periodogram_peak(freq: np.ndarray, power: np.ndarray) -> float | None:
    """The frequency of the largest power above f = 0; None for a flat (zero) spectrum."""
    return float(freq[1:][np.argmax(power[1:])]) if power[1:].max() > 0 else None

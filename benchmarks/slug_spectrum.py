"""How robust is a pipe run's slug frequency? Periodogram peaks of its probe holdup per window.

For each run directory (its slug_samples.csv: time, probe holdup), from ``--from`` seconds on:
the peak of the whole record's periodogram (what summary.json's slug_frequency_hz is), the peak
of the Welch average over ``--segment``-second Hann-windowed halves-overlapping segments (less
variance, coarser resolution), and the whole-record peak of each consecutive ``--segment``-second
window on its own, so that a record as long as the thesis' (30 s) can be set against a longer one.
Writes benchmarks/results/slug-spectrum.md (or ``--out``).

    python benchmarks/slug_spectrum.py RUN_DIR [RUN_DIR ...] [--from 5] [--segment 25]
"""

from __future__ import annotations

import argparse
import csv
from datetime import datetime
from pathlib import Path

import numpy as np

from taichi_flow.analysis.slugs import periodogram, periodogram_peak, uniform_samples

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "slug-spectrum.md"


def uniform_holdup(run: Path, start: float) -> tuple[np.ndarray, float]:
    """The probe holdup from ``start`` on, resampled on a uniform grid (analysis.slugs); and its
    step."""
    with open(run / "slug_samples.csv") as f:
        rows = [(float(r["time"]), float(r["holdup_probe"])) for r in csv.DictReader(f)]
    t, h = np.array(rows).T
    keep = t >= start
    return uniform_samples(t[keep], h[keep])  # as summary.json's slug_frequency_hz does


def hz(value: float | None, digits: int) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def welch_peak(signal: np.ndarray, dt: float, segment: int) -> float | None:
    """Peak of the mean Hann-windowed periodogram of half-overlapping segments."""
    window = np.hanning(segment)
    spectra = [periodogram(signal[s:s + segment], dt, window)
               for s in range(0, len(signal) - segment + 1, segment // 2)]
    return periodogram_peak(spectra[0][0], np.mean([p for _, p in spectra], axis=0))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+", type=Path)
    p.add_argument("--from", dest="start", type=float, default=5.0)
    p.add_argument("--segment", type=float, default=25.0, help="s per window / Welch segment")
    p.add_argument("--out", type=Path, default=RESULTS)
    args = p.parse_args()

    lines = ["# Slug frequency per window: periodogram peaks of the probe holdup", "",
             f"- date {datetime.now():%Y-%m-%d %H:%M}, command `python benchmarks/slug_spectrum.py "
             f"{' '.join(str(r) for r in args.runs)} --from {args.start:g} --segment "
             f"{args.segment:g}`",
             "- whole record: the peak summary.json reports (resolution 1/record); Welch: the mean "
             "of Hann-windowed, half-overlapping segments; windows: each consecutive segment's own "
             "peak (the spread a 30 s record like the thesis' can give)", "",
             "| run | record [s] | whole-record peak [Hz] | Welch peak [Hz] | window peaks [Hz] |",
             "|---|---|---|---|---|"]
    for run in args.runs:
        signal, dt = uniform_holdup(run, args.start)
        n = int(round(args.segment / dt))
        whole = periodogram_peak(*periodogram(signal, dt))
        welch = welch_peak(signal, dt, n) if len(signal) >= n else None
        windows = [periodogram_peak(*periodogram(signal[s:s + n], dt))
                   for s in range(0, len(signal) - n + 1, n)]
        row = (f"| {run} | {len(signal) * dt:.1f} | {hz(whole, 3)} | {hz(welch, 3)} | "
               f"{' / '.join(hz(w, 2) for w in windows)} |")
        print(row)
        lines.append(row)
    args.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

"""Time series of scalars (one CSV row per sample), flushed per row so a crashed run keeps them."""

from __future__ import annotations

import csv
from pathlib import Path


class SeriesWriter:
    """CSV with a fixed list of columns; the header is written on creation.

    Keys of a row that are not columns are ignored; missing columns are an error.
    ``resume_at_step``: continue an existing file (a resumed run) after dropping its rows past
    that step (written after the checkpoint); its header must be ``columns``.
    """

    def __init__(self, path: Path | str, columns: list[str], resume_at_step: int | None = None):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.columns = list(columns)
        kept = []
        if resume_at_step is not None:
            with self.path.open(newline="", encoding="utf-8") as handle:
                reader = csv.DictReader(handle)
                if reader.fieldnames != self.columns:
                    raise ValueError(f"{self.path}: its columns differ from this run's; cannot "
                                     "resume the series")
                kept = [row for row in reader if int(float(row["step"])) <= resume_at_step]
        self._file = self.path.open("w", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, fieldnames=self.columns, extrasaction="ignore")
        self._writer.writeheader()
        self._writer.writerows(kept)
        self._file.flush()

    def append(self, row: dict) -> None:
        """Write one row and flush it to disk."""
        missing = [c for c in self.columns if c not in row]
        if missing:
            raise ValueError(f"row lacks columns: {', '.join(missing)}")
        self._writer.writerow(row)
        self._file.flush()

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> SeriesWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

"""Reference data and solutions: Ghia et al. (1982) cavity profiles, Martin & Moyce (1952) dam
break front, plane Poiseuille flow."""

from __future__ import annotations

import csv
from importlib.resources import files

import numpy as np

GHIA_RE = (100, 400, 1000, 10000)
# Points kept as printed in Ghia et al. although other codes suggest a misprint:
# u(y = 0.5) at Re = 10000 printed 0.03111 (some use -0.03111),
# v(x = 0.9063) at Re = 400 printed -0.23827 (some use -0.3827).
_DOUBTFUL = {("u", 10000): 0.5, ("v", 400): 0.9063}


def _read_table(name: str) -> tuple[list[str], np.ndarray]:
    text = (files("taichi_flow.analysis") / "data" / name).read_text(encoding="utf-8")
    rows = list(csv.reader(line for line in text.splitlines() if not line.startswith("#")))
    return rows[0], np.array(rows[1:], dtype=np.float64)


def _ghia(component: str, re: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if re not in GHIA_RE:
        raise ValueError(f"no Ghia et al. (1982) data for Re = {re}; available: "
                         f"{', '.join(map(str, GHIA_RE))}")
    header, table = _read_table(f"ghia1982_{component}.csv")
    coord, values = table[:, 0], table[:, header.index(f"re{re}")]
    doubtful = np.zeros(coord.shape, dtype=bool)
    if (component, re) in _DOUBTFUL:
        doubtful = np.isclose(coord, _DOUBTFUL[component, re])
    return coord, values, doubtful


def ghia_u(re: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ghia et al., J. Comput. Phys. 48:387-411 (1982), Tab. I: u/U on x = 0.5.

    Returns (y/L, u/U, doubtful) with y descending from 1 to 0 as printed; ``doubtful`` flags the
    possibly misprinted point.
    """
    return _ghia("u", re)


def ghia_v(re: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ghia et al. (1982), Tab. II: v/U on y = 0.5, as (x/L, v/U, doubtful), x descending."""
    return _ghia("v", re)


def poiseuille_velocity(y, height: float, body_accel: float, nu: float):
    """Plane Poiseuille profile g/(2 nu) y (H - y), y measured from the wall at y = 0 [m/s]."""
    y = np.asarray(y, dtype=np.float64)
    return body_accel / (2.0 * nu) * y * (height - y)


def martin_moyce() -> tuple[np.ndarray, np.ndarray]:
    """Martin & Moyce (1952) Fig. 3 (n² = 2, a = 2.25 in): T = t sqrt(2g/a), Z = x_front / a."""
    header, table = _read_table("martin_moyce_1952.csv")
    return table[:, header.index("T")], table[:, header.index("Z")]


def layered_poiseuille_velocity(y, height: float, interface: float, body_accel: float,
                                lower: tuple[float, float], upper: tuple[float, float]):
    """Two-layer channel flow between no-slip walls at y = 0 and y = H driven by a uniform
    acceleration g along x (force per volume ρ_k g in each layer).

    ``lower``/``upper`` are (density, dynamic viscosity) of the layers below/above y = h. In each
    layer μ_k u'' = −ρ_k g; u and μ u' are continuous at y = h, u = 0 at both walls.
    """
    y = np.asarray(y, dtype=np.float64)
    (r1, m1), (r2, m2) = lower, upper
    h, H, g = interface, height, body_accel
    # lower: u = -r1 g y²/(2 m1) + a1 y ; upper: u = -r2 g (y² - H²)/(2 m2) + a2 (y - H)
    # continuity of u and of the shear stress m u' at y = h:
    A = np.array([[h, -(h - H)], [m1, -m2]])
    rhs = np.array([r1 * g * h**2 / (2 * m1) - r2 * g * (h**2 - H**2) / (2 * m2),
                    r1 * g * h - r2 * g * h])
    a1, a2 = np.linalg.solve(A, rhs)
    low = -r1 * g * y**2 / (2 * m1) + a1 * y
    up = -r2 * g * (y**2 - H**2) / (2 * m2) + a2 * (y - H)
    return np.where(y <= h, low, up)

"""Geography of an imported network: the UTM projection netconvert used, and CSV heightmaps.

netconvert projects OSM coordinates with UTM (``--proj.utm``) and shifts them by the net's
``netOffset``; `NetProjection` reproduces both directions without pyproj (not installed), using
the Krüger n-series of the transverse Mercator projection to third order (Karney 2011, "Transverse
Mercator with an accuracy of a few nanometers", J. Geodesy 85, eq. 35-36; the third-order form is
accurate to about a millimetre within a UTM zone).

`Heightmap` is a user's CSV grid of ``lat, lon, elevation_m`` (a rectilinear grid: every
combination of its distinct latitudes and longitudes once); `apply_heightmap` gives every node and
shape point of a built network its bilinearly interpolated elevation, adding shape points every
`HEIGHTMAP_STEP_M` along lanes so the roads follow the terrain between OSM nodes.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline.errors import InputError

# WGS84 ellipsoid (NIMA TR8350.2) and the UTM scale on the central meridian
WGS84_A_M = 6378137.0
WGS84_F = 1.0 / 298.257223563
UTM_K0 = 0.9996
UTM_FALSE_EASTING_M = 500_000.0
UTM_FALSE_NORTHING_SOUTH_M = 10_000_000.0
HEIGHTMAP_STEP_M = 10.0  # longest lane segment after densifying (SRTM-like 30 m grids: 3 samples)

_N = WGS84_F / (2.0 - WGS84_F)
_A = WGS84_A_M / (1.0 + _N) * (1.0 + _N ** 2 / 4.0 + _N ** 4 / 64.0)
_ALPHA = (_N / 2 - 2 * _N ** 2 / 3 + 5 * _N ** 3 / 16, 13 * _N ** 2 / 48 - 3 * _N ** 3 / 5, 61 * _N ** 3 / 240)
_BETA = (_N / 2 - 2 * _N ** 2 / 3 + 37 * _N ** 3 / 96, _N ** 2 / 48 + _N ** 3 / 15, 17 * _N ** 3 / 480)
_DELTA = (2 * _N - 2 * _N ** 2 / 3 - 2 * _N ** 3, 7 * _N ** 2 / 3 - 8 * _N ** 3 / 5, 56 * _N ** 3 / 15)
_E2N = 2.0 * math.sqrt(_N) / (1.0 + _N)


@dataclass(frozen=True)
class NetProjection:
    """lat/lon (degrees) <-> network x/y (m) of a net built with ``--proj.utm``."""

    zone: int
    south: bool
    offset_x_m: float
    offset_y_m: float

    @classmethod
    def from_net(cls, net_path: Path) -> "NetProjection":
        """Read the ``<location>`` element (the first few lines of a .net.xml)."""
        for _, elem in ET.iterparse(net_path, events=("start",)):
            if elem.tag == "location":
                return cls.from_location(elem.attrib, net_path)
        raise InputError(f"{net_path}: no <location> element; expected a network built from OSM")

    @classmethod
    def from_location(cls, attrs: dict, where) -> "NetProjection":
        proj = attrs.get("projParameter", "")
        zone = re.search(r"\+zone=(\d+)", proj)
        if "+proj=utm" not in proj or zone is None:
            raise InputError(f"{where}: location.projParameter = {proj!r}; expected a UTM projection")
        dx, dy = (float(v) for v in attrs["netOffset"].split(","))
        return cls(int(zone.group(1)), "+south" in proj, dx, dy)

    @property
    def central_meridian_deg(self) -> float:
        return 6.0 * self.zone - 183.0

    def to_xy(self, lat_deg, lon_deg) -> tuple[np.ndarray, np.ndarray]:
        """Network coordinates (m) of points given in degrees (arrays of one shape)."""
        phi = np.radians(np.asarray(lat_deg, dtype=float))
        dlam = np.radians(np.asarray(lon_deg, dtype=float) - self.central_meridian_deg)
        sin_phi = np.sin(phi)
        t = np.sinh(np.arctanh(sin_phi) - _E2N * np.arctanh(_E2N * sin_phi))
        xi = np.arctan2(t, np.cos(dlam))
        eta = np.arctanh(np.sin(dlam) / np.sqrt(1.0 + t * t))
        east, north = eta.copy(), xi.copy()
        for j, a in enumerate(_ALPHA, start=1):
            east += a * np.cos(2 * j * xi) * np.sinh(2 * j * eta)
            north += a * np.sin(2 * j * xi) * np.cosh(2 * j * eta)
        x = UTM_FALSE_EASTING_M + UTM_K0 * _A * east
        y = UTM_K0 * _A * north + (UTM_FALSE_NORTHING_SOUTH_M if self.south else 0.0)
        return x + self.offset_x_m, y + self.offset_y_m

    def to_latlon(self, x_m, y_m) -> tuple[np.ndarray, np.ndarray]:
        """Degrees (lat, lon) of network coordinates (arrays of one shape)."""
        north = np.asarray(y_m, dtype=float) - self.offset_y_m - (UTM_FALSE_NORTHING_SOUTH_M if self.south else 0.0)
        east = np.asarray(x_m, dtype=float) - self.offset_x_m - UTM_FALSE_EASTING_M
        xi = north / (UTM_K0 * _A)
        eta = east / (UTM_K0 * _A)
        xi_p, eta_p = xi.copy(), eta.copy()
        for j, b in enumerate(_BETA, start=1):
            xi_p -= b * np.sin(2 * j * xi) * np.cosh(2 * j * eta)
            eta_p -= b * np.cos(2 * j * xi) * np.sinh(2 * j * eta)
        chi = np.arcsin(np.sin(xi_p) / np.cosh(eta_p))
        phi = chi.copy()
        for j, d in enumerate(_DELTA, start=1):
            phi += d * np.sin(2 * j * chi)
        lam = np.arctan2(np.sinh(eta_p), np.cos(xi_p))
        return np.degrees(phi), self.central_meridian_deg + np.degrees(lam)


# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Heightmap:
    """Elevation on a rectilinear lat/lon grid: `elevation_m[i, j]` at (`lat_deg[i]`, `lon_deg[j]`)."""

    path: Path
    lat_deg: np.ndarray  # shape (n_lat,), increasing
    lon_deg: np.ndarray  # shape (n_lon,), increasing
    elevation_m: np.ndarray  # shape (n_lat, n_lon)

    def __call__(self, lat_deg, lon_deg) -> np.ndarray:
        """Bilinear elevation (m) at points inside the grid (arrays of one shape)."""
        lat = np.asarray(lat_deg, dtype=float)
        lon = np.asarray(lon_deg, dtype=float)
        outside = ((lat < self.lat_deg[0]) | (lat > self.lat_deg[-1]) | (lon < self.lon_deg[0])
                   | (lon > self.lon_deg[-1]))
        if np.any(outside):
            k = int(np.flatnonzero(outside.ravel())[0])
            raise InputError(
                f"{self.path}: the grid covers lat {self.lat_deg[0]:.6f}..{self.lat_deg[-1]:.6f}, lon "
                f"{self.lon_deg[0]:.6f}..{self.lon_deg[-1]:.6f} but the network reaches lat "
                f"{lat.ravel()[k]:.6f}, lon {lon.ravel()[k]:.6f}; expected a grid covering every road")
        i = np.clip(np.searchsorted(self.lat_deg, lat, side="right") - 1, 0, len(self.lat_deg) - 2)
        j = np.clip(np.searchsorted(self.lon_deg, lon, side="right") - 1, 0, len(self.lon_deg) - 2)
        u = (lat - self.lat_deg[i]) / (self.lat_deg[i + 1] - self.lat_deg[i])
        v = (lon - self.lon_deg[j]) / (self.lon_deg[j + 1] - self.lon_deg[j])
        z = self.elevation_m
        return ((1 - u) * (1 - v) * z[i, j] + (1 - u) * v * z[i, j + 1]
                + u * (1 - v) * z[i + 1, j] + u * v * z[i + 1, j + 1])


def load_heightmap_csv(path: str | Path) -> Heightmap:
    """Read a CSV grid with columns lat, lon (degrees) and elevation_m (or elevation, in m)."""
    import pandas as pd

    path = Path(path)
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not a readable CSV file ({str(exc).splitlines()[0]}); expected "
                         "columns lat, lon, elevation_m") from None
    df.columns = [str(c).strip().lower() for c in df.columns]
    z_col = "elevation" if "elevation" in df.columns and "elevation_m" not in df.columns else "elevation_m"
    missing = [c for c in ("lat", "lon", z_col) if c not in df.columns]
    if missing:
        raise InputError(f"{path}: column {missing[0]} missing (has {', '.join(df.columns)}); expected "
                         "columns lat, lon, elevation_m")
    values = {}
    for col, lo, hi in (("lat", -90.0, 90.0), ("lon", -180.0, 180.0), (z_col, -500.0, 9000.0)):
        arr = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(arr) | (arr < lo) | (arr > hi)
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise InputError(f"{path}: column {col}, data row {row + 1} = {df[col].iloc[row]!r}; expected "
                             f"a number in {lo:g}..{hi:g}")
        values[col] = arr
    lats, i = np.unique(values["lat"], return_inverse=True)
    lons, j = np.unique(values["lon"], return_inverse=True)
    if len(lats) < 2 or len(lons) < 2:
        raise InputError(f"{path}: {len(lats)} distinct lat and {len(lons)} distinct lon values; "
                         "expected a grid of at least 2 x 2 points")
    grid = np.full((len(lats), len(lons)), np.nan)
    count = np.zeros(grid.shape, dtype=int)
    np.add.at(count, (i, j), 1)
    grid[i, j] = values[z_col]
    if count.max() > 1 or count.min() == 0:
        a, b = np.argwhere(count != 1)[0]
        what = "appears twice" if count[a, b] > 1 else "is missing"
        raise InputError(f"{path}: grid point lat {lats[a]:.7f}, lon {lons[b]:.7f} {what}; expected every "
                         f"combination of the {len(lats)} latitudes and {len(lons)} longitudes once")
    return Heightmap(path, lats, lons, grid)


# --------------------------------------------------------------------------------------------
def _parse_shape(text: str) -> np.ndarray:
    pts = [tuple(float(v) for v in p.split(",")) for p in text.split()]
    return np.array([p[:2] for p in pts], dtype=float)


def _format_shape(xy: np.ndarray, z: np.ndarray) -> str:
    return " ".join(f"{x:.2f},{y:.2f},{h:.2f}" for (x, y), h in zip(xy, z))


def _densify(xy: np.ndarray, step_m: float) -> np.ndarray:
    out = [xy[:1]]
    for a, b in zip(xy[:-1], xy[1:]):
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / step_m)))
        t = np.arange(1, n + 1)[:, None] / n
        out.append(a + t * (b - a))
    return np.concatenate(out)


def _length_2d(xy: np.ndarray) -> float:
    return float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(xy) > 1 else 0.0


def _length_3d(xy: np.ndarray, z: np.ndarray) -> float:
    return float(np.sqrt((np.diff(xy, axis=0) ** 2).sum(axis=1) + np.diff(z) ** 2).sum()) if len(xy) > 1 else 0.0


def apply_heightmap(root: ET.Element, heightmap: Heightmap, projection: NetProjection,
                    step_m: float = HEIGHTMAP_STEP_M) -> None:
    """Set z of every junction, junction shape and lane shape of a parsed .net.xml in place.

    Lane shapes get a point at least every `step_m`; lane lengths are scaled by the ratio of the
    new 3-D to the old 2-D shape length (netconvert's lane length is the 3-D one). Raises
    InputError if the grid does not cover the network.
    """
    def z_at(xy: np.ndarray) -> np.ndarray:
        lat, lon = projection.to_latlon(xy[:, 0], xy[:, 1])
        return heightmap(lat, lon)

    for junction in root.iter("junction"):
        if junction.get("x") is not None:
            xy = np.array([[float(junction.get("x")), float(junction.get("y"))]])
            junction.set("z", f"{z_at(xy)[0]:.2f}")
        if junction.get("shape"):
            xy = _parse_shape(junction.get("shape"))
            junction.set("shape", _format_shape(xy, z_at(xy)))
    for edge in root.iter("edge"):
        if edge.get("shape"):
            xy = _parse_shape(edge.get("shape"))
            edge.set("shape", _format_shape(xy, z_at(xy)))
        ratios, lanes = [], edge.findall("lane")
        for lane in lanes:
            old = _parse_shape(lane.get("shape"))
            xy = _densify(old, step_m)
            z = z_at(xy)
            lane.set("shape", _format_shape(xy, z))
            flat = _length_2d(old)
            ratios.append(_length_3d(xy, z) / flat if flat > 0 else 1.0)
        if lanes:
            scale = float(np.mean(ratios))
            for lane in lanes:
                lane.set("length", f"{float(lane.get('length')) * scale:.2f}")


def network_z_range(root: ET.Element) -> tuple[float, float]:
    """Lowest and highest z (m) of the lane shapes of a parsed .net.xml (0, 0 for a 2-D network)."""
    lo, hi = math.inf, -math.inf
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        for lane in edge.findall("lane"):
            for point in lane.get("shape", "").split():
                parts = point.split(",")
                z = float(parts[2]) if len(parts) > 2 else 0.0
                lo, hi = min(lo, z), max(hi, z)
    return (lo, hi) if lo <= hi else (0.0, 0.0)

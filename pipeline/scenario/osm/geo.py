"""Geography of an imported network: the UTM projection netconvert used, and CSV heightmaps.

netconvert projects OSM coordinates with UTM (``--proj.utm``) and shifts them by the net's
``netOffset``; `NetProjection` reproduces both directions without pyproj (not installed), using
the Krüger n-series of the transverse Mercator projection to third order (Karney 2011, "Transverse
Mercator with an accuracy of a few nanometers", J. Geodesy 85, eq. 35-36; the third-order form is
accurate to about a millimetre within a UTM zone).

`Heightmap` is elevation on a rectilinear lat/lon grid, bilinear between its points: a user's CSV
grid of ``lat, lon, elevation_m`` (every combination of its distinct latitudes and longitudes once,
`load_heightmap_csv`) or a GeoTIFF in WGS84 lat/lon (`load_heightmap_geotiff`, read with Pillow).
The OSM import samples it along the roads (`pipeline.scenario.osm.elevation`).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from evtorque.pipeline.errors import InputError

# WGS84 ellipsoid (NIMA TR8350.2) and the UTM scale on the central meridian
WGS84_A_M = 6378137.0
WGS84_F = 1.0 / 298.257223563
UTM_K0 = 0.9996
UTM_FALSE_EASTING_M = 500_000.0
UTM_FALSE_NORTHING_SOUTH_M = 10_000_000.0
GEOTIFF_PIXELS_MAX = 150_000_000  # 0.6 GB as float64 here: crop a larger DEM to the extract
_GEOGRAPHIC_CRS = {4326, 4258, 4269, 32767}  # WGS84, ETRS89, NAD83 (within 2 m of WGS84), user-defined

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


def load_heightmap_geotiff(path: str | Path) -> Heightmap:
    """Read a single-band GeoTIFF in geographic lat/lon (WGS84): pixel scale and tie point
    (ModelPixelScale, ModelTiepoint), pixel-is-area or pixel-is-point, the GDAL no-data value as
    NaN. Pillow reads the raster (uncompressed, LZW, Deflate, PackBits; strips or tiles)."""
    import warnings

    from PIL import Image, UnidentifiedImageError

    path = Path(path)
    try:
        with warnings.catch_warnings():  # Pillow warns of large images; the size is checked below
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            img = Image.open(path)
        with img:
            if img.size[0] * img.size[1] > GEOTIFF_PIXELS_MAX:
                raise InputError(f"{path}: {img.size[0]} x {img.size[1]} pixels; expected at most "
                                 f"{GEOTIFF_PIXELS_MAX:,} (crop the DEM to the extract, e.g. gdal_translate -projwin)")
            tags = img.tag_v2
            scale, tie = tags.get(33550), tags.get(33922)
            keys = tags.get(34735)
            nodata = tags.get(42113)
            z = np.asarray(img, dtype=float)
    except InputError:
        raise
    except (UnidentifiedImageError, Image.DecompressionBombError, OSError, ValueError, SyntaxError,
            AttributeError) as exc:
        raise InputError(f"{path}: not a readable GeoTIFF ({type(exc).__name__}: {str(exc)[:80]}); expected a "
                         f"single-band GeoTIFF in WGS84 lat/lon of at most {GEOTIFF_PIXELS_MAX:,} pixels") from None
    if z.ndim != 2 or min(z.shape) < 2:
        raise InputError(f"{path}: raster of shape {z.shape}; expected one band of at least 2 x 2 pixels")
    if scale is None or tie is None or len(scale) < 2 or len(tie) < 6:
        raise InputError(f"{path}: no ModelPixelScale/ModelTiepoint tags; expected a georeferenced GeoTIFF")
    geo = {}
    if keys and len(keys) >= 4:
        for k in range(4, 4 + 4 * int(keys[3]), 4):
            if k + 3 < len(keys) and keys[k + 1] == 0:
                geo[int(keys[k])] = int(keys[k + 3])
    if geo.get(1024, 2) != 2 or geo.get(2048, 4326) not in _GEOGRAPHIC_CRS:
        raise InputError(f"{path}: model type {geo.get(1024)}, geographic CRS {geo.get(2048)}; expected a GeoTIFF "
                         "in geographic WGS84 lat/lon (EPSG:4326; reproject with gdalwarp -t_srs EPSG:4326)")
    offset = 0.0 if geo.get(1025, 1) == 2 else 0.5  # PixelIsPoint: the tie point is a pixel's centre
    sx, sy = float(scale[0]), float(scale[1])
    rows, cols = z.shape
    lons = float(tie[3]) + (np.arange(cols) - float(tie[0]) + offset) * sx
    lats = float(tie[4]) - (np.arange(rows) - float(tie[1]) + offset) * sy
    if nodata is not None:
        try:
            z[z == float(str(nodata).strip("\x00 "))] = np.nan
        except ValueError:
            pass
    z[(z < -500.0) | (z > 9000.0)] = np.nan  # outside any land elevation: no data
    order = np.argsort(lats)
    return Heightmap(path, lats[order], lons, z[order])


# --------------------------------------------------------------------------------------------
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

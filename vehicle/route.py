"""Route profile: road grade and elevation over travelled distance."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vehicle.errors import TraceError


def as_profile_array(name: str, values: object, n: int | None) -> np.ndarray:
    """A copy of one profile column as float64 array of shape (n_points,), finite.

    ``name`` is the column (reported as ``route.<name>``); ``n``, if given, the expected length.
    Raises TraceError otherwise.
    """
    arr = np.array(values, dtype=np.float64)  # a copy: the profile freezes its own arrays
    if arr.ndim != 1:
        raise TraceError(f"route.{name}: array of shape {arr.shape}; expected shape (n_points,)")
    if n is not None and arr.shape[0] != n:
        raise TraceError(f"route.{name}: {arr.shape[0]} values; expected {n}, as many as route.distance_m")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        raise TraceError(
            f"route.{name}: {bad.size} values are not finite (first at index {bad[0]}); expected finite values"
        )
    return arr


@dataclass(frozen=True, eq=False)
class RouteProfile:
    """Grade and elevation of the road over the distance travelled along it.

    Parameters
    ----------
    distance_m : array of shape (n_points,), m
        Travelled distance, strictly increasing; at least two points.
    grade_pct : array of shape (n_points,), %
        Road grade (100 x rise / run), positive uphill.
    elevation_m : array of shape (n_points,), m
        Elevation above sea level.

    Between points both are interpolated linearly; beyond the ends the end values hold.
    """

    distance_m: np.ndarray
    grade_pct: np.ndarray
    elevation_m: np.ndarray

    def __post_init__(self) -> None:
        distance = as_profile_array("distance_m", self.distance_m, None)
        if distance.size < 2:
            raise TraceError(f"route.distance_m: {distance.size} points; expected at least 2")
        steps = np.diff(distance)
        bad = np.flatnonzero(steps <= 0.0)
        if bad.size:
            i = int(bad[0]) + 1
            raise TraceError(
                f"route.distance_m: not increasing at index {i} ({distance[i]:g} m after {distance[i - 1]:g} m); "
                "expected strictly increasing distances"
            )
        grade = as_profile_array("grade_pct", self.grade_pct, distance.size)
        elevation = as_profile_array("elevation_m", self.elevation_m, distance.size)
        for name, arr in (("distance_m", distance), ("grade_pct", grade), ("elevation_m", elevation)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def flat(cls, length_m: float = 1.0e6, elevation_m: float = 0.0) -> "RouteProfile":
        """A level road of the given length at a constant elevation."""
        if not np.isfinite(length_m) or length_m <= 0.0:
            raise TraceError(f"length_m: {length_m!r}; expected a finite length > 0")
        return cls(np.array([0.0, float(length_m)]), np.zeros(2), np.full(2, float(elevation_m)))

    @classmethod
    def from_elevation(cls, distance_m: object, elevation_m: object) -> "RouteProfile":
        """Route from an elevation profile; the grade is its slope (central differences).

        Parameters
        ----------
        distance_m : array of shape (n_points,), m
            Travelled distance (along the road), strictly increasing.
        elevation_m : array of shape (n_points,), m
            Elevation; its rise over a step must be smaller than the step.
        """
        distance = as_profile_array("distance_m", distance_m, None)
        elevation = as_profile_array("elevation_m", elevation_m, distance.size)
        if distance.size < 2:
            raise TraceError(f"route.distance_m: {distance.size} points; expected at least 2")
        sin_theta = np.gradient(elevation, distance)
        if np.any(np.abs(sin_theta) >= 1.0):
            i = int(np.flatnonzero(np.abs(sin_theta) >= 1.0)[0])
            raise TraceError(f"route.elevation_m: rise steeper than the distance at index {i}; expected |dh/ds| < 1")
        grade = 100.0 * sin_theta / np.sqrt(1.0 - sin_theta**2)
        return cls(distance, grade, elevation)

    def grade_at(self, distance_m: object) -> np.ndarray:
        """Grade at the given travelled distances, % (linear interpolation)."""
        return np.interp(np.asarray(distance_m, dtype=np.float64), self.distance_m, self.grade_pct)

    def elevation_at(self, distance_m: object) -> np.ndarray:
        """Elevation at the given travelled distances, m (linear interpolation)."""
        return np.interp(np.asarray(distance_m, dtype=np.float64), self.distance_m, self.elevation_m)

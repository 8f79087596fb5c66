"""Route profile: road grade, elevation and road friction over travelled distance."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evtorque.vehicle.errors import TraceError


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


def check_friction(name: str, arr: np.ndarray) -> np.ndarray:
    """Road friction values: positive (finite is checked by `as_profile_array`)."""
    bad = np.flatnonzero(arr <= 0.0)
    if bad.size:
        raise TraceError(f"{name}: {bad.size} values are <= 0 (first at index {bad[0]}: {arr[bad[0]]:g}); "
                         "expected a peak friction coefficient > 0 (dry asphalt 1)")
    return arr


@dataclass(frozen=True, eq=False)
class RouteProfile:
    """Grade, elevation and friction of the road over the distance travelled along it.

    Parameters
    ----------
    distance_m : array of shape (n_points,), m
        Travelled distance, strictly increasing; at least two points.
    grade_pct : array of shape (n_points,), %
        Road grade (100 x rise / run), positive uphill.
    elevation_m : array of shape (n_points,), m
        Elevation above sea level.
    friction : array of shape (n_points,), or None
        Peak tyre-road friction of the road relative to dry asphalt (1; wet about 0.7, snow 0.25,
        ice 0.1): the car's tyre reaches ``tyre_friction_coef x friction``. Each value holds from
        its point to the next (a step: surfaces do not blend). None: 1 everywhere (dry).

    Between points grade and elevation are interpolated linearly; beyond the ends the end
    values hold.
    """

    distance_m: np.ndarray
    grade_pct: np.ndarray
    elevation_m: np.ndarray
    friction: np.ndarray | None = None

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
        if self.friction is None:
            friction = np.ones(distance.size)
        else:
            friction = check_friction("route.friction", as_profile_array("friction", self.friction, distance.size))
        for name, arr in (("distance_m", distance), ("grade_pct", grade), ("elevation_m", elevation),
                          ("friction", friction)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def flat(cls, length_m: float = 1.0e6, elevation_m: float = 0.0, friction: float = 1.0) -> "RouteProfile":
        """A level road of the given length at a constant elevation and friction."""
        if not np.isfinite(length_m) or length_m <= 0.0:
            raise TraceError(f"length_m: {length_m!r}; expected a finite length > 0")
        return cls(np.array([0.0, float(length_m)]), np.zeros(2), np.full(2, float(elevation_m)),
                   np.full(2, float(friction)))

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

    def friction_at(self, distance_m: object) -> np.ndarray:
        """Road friction at the given travelled distances (the step profile)."""
        k = np.searchsorted(self.distance_m, np.asarray(distance_m, dtype=np.float64), side="right") - 1
        return self.friction[np.clip(k, 0, self.distance_m.size - 1)]

    def elevation_at(self, distance_m: object) -> np.ndarray:
        """Elevation at the given travelled distances, m (linear interpolation)."""
        return np.interp(np.asarray(distance_m, dtype=np.float64), self.distance_m, self.elevation_m)

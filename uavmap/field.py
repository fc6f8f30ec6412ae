"""The crop field: its plots, their geometry and where they are on Earth.

A field is a set of square plots on a regular lattice. It need not be a rectangle: any subset of the
lattice (a mask, or the cells whose centres fall inside a polygon) is a field. Two plots are neighbours
when they share a side (4-neighbourhood), which is the graph the MRF lives on.

Coordinates are local metres: plot ``(col, row)`` has its centre at
``((col + 0.5) * plot_size, (row + 0.5) * plot_size)``. A :class:`GeoReference` maps local metres to
WGS84 so a MAVLink vehicle can be sent there.

Examples
--------
>>> f = Field.grid(25, 17, 3.0)
>>> f.n_plots, len(f.edges)
(425, 808)
>>> float(f.distance(0, 1))
3.0
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from dataclasses import field as dc_field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError

EARTH_RADIUS_M = 6_378_137.0
"""WGS84 equatorial radius, used by the local tangent-plane approximation."""

PAPER_WIDTH, PAPER_HEIGHT, PAPER_PLOT_M = 25, 17, 3.0
"""The paper's field: 25 x 17 = 425 plots of 3 m x 3 m."""


@dataclass(frozen=True)
class GeoReference:
    """Where local field metres are on Earth.

    Parameters
    ----------
    lat, lon : float
        WGS84 degrees of the local origin (the outer corner of plot ``(0, 0)``).
    heading_deg : float
        Direction of the field's +y axis, degrees clockwise from true north.
    alt_m : float
        Flight altitude above the take-off point, metres.

    Notes
    -----
    An equirectangular tangent-plane approximation: error below a centimetre over a few hundred
    metres, which is all a crop field needs.
    """

    lat: float
    lon: float
    heading_deg: float = 0.0
    alt_m: float = 10.0

    def to_wgs84(self, x: float, y: float) -> tuple[float, float]:
        """Latitude and longitude (degrees) of local point ``(x, y)`` metres."""
        h = math.radians(self.heading_deg)
        east = x * math.cos(h) + y * math.sin(h)
        north = -x * math.sin(h) + y * math.cos(h)
        lat = self.lat + math.degrees(north / EARTH_RADIUS_M)
        lon = self.lon + math.degrees(east / (EARTH_RADIUS_M * math.cos(math.radians(self.lat))))
        return lat, lon

    def from_wgs84(self, lat: float, lon: float) -> tuple[float, float]:
        """Local ``(x, y)`` metres of a WGS84 point; the inverse of :meth:`to_wgs84`."""
        north = math.radians(lat - self.lat) * EARTH_RADIUS_M
        east = math.radians(lon - self.lon) * EARTH_RADIUS_M * math.cos(math.radians(self.lat))
        h = math.radians(self.heading_deg)
        x = east * math.cos(h) - north * math.sin(h)
        y = east * math.sin(h) + north * math.cos(h)
        return x, y


@dataclass(frozen=True, eq=False)
class Field:
    """The plots of a field on a square lattice.

    Parameters
    ----------
    cols, rows : numpy.ndarray
        Lattice column and row of each plot; plot ``i`` is ``(cols[i], rows[i])``. Plots are ordered
        row by row, so the model's variable ``i`` is plot ``i``.
    plot_size : float
        Side of a plot, metres.
    name : str
        A label for reports.
    geo : GeoReference, optional
        Where the field is on Earth; required to fly a MAVLink vehicle.
    home : int
        Index of the take-off and landing plot.
    """

    cols: np.ndarray
    rows: np.ndarray
    plot_size: float = PAPER_PLOT_M
    name: str = "field"
    geo: GeoReference | None = None
    home: int = 0
    source: str | None = dc_field(default=None, compare=False)

    def __post_init__(self) -> None:
        if len(self.cols) == 0:
            raise InputError("the field has no plots", self.source)
        if len(self.cols) != len(self.rows):
            raise InputError("cols and rows differ in length", self.source)
        if not (self.plot_size > 0 and math.isfinite(self.plot_size)):
            raise InputError(f"plot_size must be a positive number, got {self.plot_size}",
                             self.source, field="field.plot_size")
        if not 0 <= self.home < len(self.cols):
            raise InputError(f"home plot {self.home} is not a plot of the field", self.source,
                             field="field.home")
        keys = set(zip(self.cols.tolist(), self.rows.tolist()))
        if len(keys) != len(self.cols):
            raise InputError("two plots share a lattice cell", self.source)

    # ------------------------------------------------------------------ construction
    @classmethod
    def grid(cls, width: int, height: int, plot_size: float = PAPER_PLOT_M, **kw: Any) -> Field:
        """A ``width x height`` rectangle of plots (``width`` columns along x)."""
        if width <= 0 or height <= 0:
            raise InputError(f"a grid needs positive width and height, got {width} x {height}",
                             kw.get("source"))
        rows, cols = np.divmod(np.arange(width * height), width)
        return cls(cols.astype(np.int64), rows.astype(np.int64), float(plot_size), **kw)

    @classmethod
    def from_mask(cls, mask: np.ndarray | Sequence[str], plot_size: float = PAPER_PLOT_M,
                  **kw: Any) -> Field:
        """The cells of a boolean mask (row 0 first), or of strings where ``#`` marks a plot.

        With strings the first string is the top row as drawn, so it becomes the highest ``row``.
        """
        if len(mask) and isinstance(mask[0], str):
            lines = list(mask)  # type: ignore[arg-type]
            arr = np.array([[c == "#" for c in line] for line in reversed(lines)], dtype=bool) \
                if len({len(s) for s in lines}) == 1 else None
            if arr is None:
                raise InputError("mask rows must all have the same length", kw.get("source"),
                                 field="field.mask")
        else:
            arr = np.asarray(mask, dtype=bool)
        rows, cols = np.nonzero(arr)
        order = np.lexsort((cols, rows))
        return cls(cols[order].astype(np.int64), rows[order].astype(np.int64), float(plot_size), **kw)

    @classmethod
    def from_polygon(cls, vertices: Sequence[Sequence[float]], plot_size: float = PAPER_PLOT_M,
                     **kw: Any) -> Field:
        """The lattice cells whose centres lie inside a polygon given in local metres."""
        poly = np.asarray(vertices, dtype=float)
        if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
            raise InputError("a polygon needs at least three [x, y] vertices", kw.get("source"),
                             field="field.polygon")
        lo = np.floor(poly.min(axis=0) / plot_size).astype(int)
        hi = np.ceil(poly.max(axis=0) / plot_size).astype(int)
        cc, rr = np.meshgrid(np.arange(lo[0], hi[0]), np.arange(lo[1], hi[1]))
        cx, cy = (cc.ravel() + 0.5) * plot_size, (rr.ravel() + 0.5) * plot_size
        inside = _points_in_polygon(cx, cy, poly)
        cols, rows = cc.ravel()[inside] - lo[0], rr.ravel()[inside] - lo[1]
        order = np.lexsort((cols, rows))
        return cls(cols[order].astype(np.int64), rows[order].astype(np.int64), float(plot_size), **kw)

    # ------------------------------------------------------------------ geometry
    @property
    def n_plots(self) -> int:
        """Number of plots N."""
        return len(self.cols)

    @cached_property
    def width(self) -> int:
        """Number of lattice columns spanned."""
        return int(self.cols.max()) + 1

    @cached_property
    def height(self) -> int:
        """Number of lattice rows spanned."""
        return int(self.rows.max()) + 1

    @cached_property
    def is_rectangle(self) -> bool:
        """Whether every cell of the bounding lattice is a plot."""
        return self.n_plots == self.width * self.height

    @cached_property
    def centers(self) -> np.ndarray:
        """``(N, 2)`` plot centres in local metres."""
        return np.column_stack([(self.cols + 0.5) * self.plot_size,
                                (self.rows + 0.5) * self.plot_size])

    @cached_property
    def _index(self) -> dict[tuple[int, int], int]:
        return {(int(c), int(r)): i for i, (c, r) in enumerate(zip(self.cols, self.rows))}

    def index(self, col: int, row: int) -> int | None:
        """The plot at lattice cell ``(col, row)``, or ``None``."""
        return self._index.get((int(col), int(row)))

    @cached_property
    def edges(self) -> np.ndarray:
        """``(E, 2)`` pairs ``i < j`` of 4-neighbour plots, horizontal pairs first."""
        pairs: list[tuple[int, int]] = []
        for dc, dr in ((1, 0), (0, 1)):
            for i, (c, r) in enumerate(zip(self.cols.tolist(), self.rows.tolist())):
                j = self._index.get((c + dc, r + dr))
                if j is not None:
                    pairs.append((i, j))
        return np.array(pairs, dtype=np.int64).reshape(-1, 2)

    @cached_property
    def edge_axis(self) -> np.ndarray:
        """``(E,)`` 0 for an edge along x (same row), 1 for an edge along y (same column)."""
        e = self.edges
        return (self.cols[e[:, 0]] == self.cols[e[:, 1]]).astype(np.int64)

    @cached_property
    def neighbours(self) -> tuple[np.ndarray, ...]:
        """Per plot, the array of its 4-neighbours."""
        adj: list[list[int]] = [[] for _ in range(self.n_plots)]
        for i, j in self.edges.tolist():
            adj[i].append(j)
            adj[j].append(i)
        return tuple(np.array(sorted(a), dtype=np.int64) for a in adj)

    def distance(self, i: int | np.ndarray, j: int | np.ndarray) -> np.ndarray:
        """Euclidean distance in metres between plot centres (broadcasts)."""
        d = self.centers[np.asarray(i)] - self.centers[np.asarray(j)]
        return np.hypot(d[..., 0], d[..., 1])

    def manhattan(self, i: int | np.ndarray, j: int | np.ndarray) -> np.ndarray:
        """Grid (4-connected) distance in metres between plot centres (broadcasts)."""
        d = np.abs(self.centers[np.asarray(i)] - self.centers[np.asarray(j)])
        return d[..., 0] + d[..., 1]

    def within(self, i: int, radius_m: float) -> np.ndarray:
        """Plots whose centre is at most ``radius_m`` metres from plot ``i``'s (``i`` included)."""
        return np.flatnonzero(self.distance(i, np.arange(self.n_plots)) <= radius_m + 1e-9)

    def distance_outside(self, x: float, y: float) -> float:
        """Metres from local point ``(x, y)`` to the nearest plot square (0 inside a plot).

        The geofence test: a vehicle is never sent further than a margin outside the field.
        """
        half = self.plot_size / 2.0
        d = np.maximum(np.abs(self.centers - np.array([x, y])) - half, 0.0)
        return float(np.hypot(d[:, 0], d[:, 1]).min())

    def plot_at(self, x: float, y: float) -> int | None:
        """The plot containing local point ``(x, y)`` metres, or ``None`` outside the field."""
        return self.index(math.floor(x / self.plot_size), math.floor(y / self.plot_size))

    def wgs84(self, i: int) -> tuple[float, float]:
        """Latitude and longitude of plot ``i``'s centre; needs a geo-reference."""
        if self.geo is None:
            raise InputError("the field has no geo-reference: add a [field.geo] table with lat "
                             "and lon (degrees) to its TOML file", self.source, field="field.geo")
        x, y = self.centers[i]
        return self.geo.to_wgs84(float(x), float(y))

    def to_grid(self, values: np.ndarray, fill: float = np.nan) -> np.ndarray:
        """Per-plot values laid on the ``(height, width)`` lattice (row 0 first); gaps hold ``fill``."""
        values = np.asarray(values)
        out = np.full((self.height, self.width) + values.shape[1:], fill,
                      dtype=np.result_type(values.dtype, np.asarray(fill).dtype))
        out[self.rows, self.cols] = values
        return out

    def describe(self) -> str:
        """One line for humans."""
        shape = f"{self.width} x {self.height}" + ("" if self.is_rectangle else " (masked)")
        geo = "" if self.geo is None else f", at {self.geo.lat:.6f}, {self.geo.lon:.6f}"
        return f"{self.name}: {self.n_plots} plots of {self.plot_size:g} m, {shape}{geo}"

    def to_dict(self) -> dict[str, Any]:
        """A TOML/JSON-able description that :func:`field_from_dict` reads back."""
        d: dict[str, Any] = {"name": self.name, "plot_size": self.plot_size}
        if self.is_rectangle:
            d.update(width=self.width, height=self.height)
        else:
            grid = self.to_grid(np.ones(self.n_plots, dtype=bool), fill=False)
            d["mask"] = ["".join("#" if v else "." for v in row) for row in grid[::-1]]
        d["home"] = [int(self.cols[self.home]), int(self.rows[self.home])]
        if self.geo is not None:
            d["geo"] = {"lat": self.geo.lat, "lon": self.geo.lon,
                        "heading": self.geo.heading_deg, "alt": self.geo.alt_m}
        return d

    def fingerprint(self) -> str:
        """A short stable identifier of the geometry, to tell journals of other fields apart."""
        import hashlib

        h = hashlib.sha256()
        h.update(np.ascontiguousarray(self.cols).tobytes())
        h.update(np.ascontiguousarray(self.rows).tobytes())
        h.update(repr((self.plot_size, self.home)).encode())
        return h.hexdigest()[:16]


def _points_in_polygon(x: np.ndarray, y: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule, vectorised over points."""
    inside = np.zeros(len(x), dtype=bool)
    xj, yj = poly[-1]
    for xi, yi in poly:
        crosses = (yi > y) != (yj > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = (xj - xi) * (y - yi) / (yj - yi) + xi
        inside ^= crosses & (x < xint)
        xj, yj = xi, yi
    return inside


def paper_field(geo: GeoReference | None = None) -> Field:
    """The paper's 25 x 17 field of 3 m plots, home at the bottom-left plot.

    Geo-referenced by default near Toulouse (INRA Auzeville) so it can be flown over MAVLink.
    """
    geo = geo or GeoReference(43.5296, 1.4990, 0.0, 10.0)
    return Field.grid(PAPER_WIDTH, PAPER_HEIGHT, PAPER_PLOT_M, name="paper", geo=geo)


def field_from_dict(d: dict[str, Any], source: str | None = None) -> Field:
    """Build a field from a ``[field]`` table (see :func:`load_field` for the keys)."""
    name = str(d.get("name", Path(source).stem if source else "field"))
    size = d.get("plot_size", PAPER_PLOT_M)
    if not isinstance(size, (int, float)) or isinstance(size, bool):
        raise InputError(f"plot_size must be a number, got {size!r}", source, field="field.plot_size")
    geo = None
    if "geo" in d:
        g = d["geo"]
        try:
            geo = GeoReference(float(g["lat"]), float(g["lon"]), float(g.get("heading", 0.0)),
                               float(g.get("alt", 10.0)))
        except (KeyError, TypeError, ValueError) as e:
            raise InputError(f"geo needs numeric lat and lon ({e})", source, field="field.geo") from None
        if not (-90 <= geo.lat <= 90 and -180 <= geo.lon <= 180):
            raise InputError("geo lat/lon out of range", source, field="field.geo")
    kw: dict[str, Any] = dict(name=name, geo=geo, source=source)
    kinds = [k for k in ("width", "mask", "polygon") if k in d]
    if len(kinds) != 1:
        raise InputError("give exactly one of width/height, mask or polygon", source, field="field")
    try:
        if "width" in d:
            if "height" not in d:
                raise InputError("width needs a height", source, field="field.height")
            w, h = d["width"], d["height"]
            if not (isinstance(w, int) and isinstance(h, int)):
                raise InputError("width and height must be integers", source, field="field.width")
            f = Field.grid(w, h, float(size), **kw)
        elif "mask" in d:
            f = Field.from_mask(d["mask"], float(size), **kw)
        else:
            f = Field.from_polygon(d["polygon"], float(size), **kw)
    except InputError as e:
        raise e.at(source) from None
    if "home" in d:
        home = d["home"]
        idx = f.index(*home) if isinstance(home, list) and len(home) == 2 else None
        if idx is None:
            raise InputError(f"home {home!r} is not a [col, row] of a plot", source, field="field.home")
        f = Field(f.cols, f.rows, f.plot_size, f.name, f.geo, idx, source)
    return f


def read_toml(path: str | Path) -> dict[str, Any]:
    """Parse a TOML file, turning syntax errors into one-line :class:`InputError` with the line."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror}", p) from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        line = None
        if "(at line " in msg:
            try:
                line = int(msg.split("(at line ")[1].split(",")[0])
                msg = msg.split(" (at line ")[0]
            except ValueError:
                pass
        raise InputError(f"malformed TOML: {msg}", p, line) from None


def load_field(path: str | Path) -> Field:
    """Read a field from the ``[field]`` table of a TOML file.

    Keys: ``name``; ``plot_size`` (m); one of ``width`` + ``height``, ``mask`` (list of strings, top
    row first, ``#`` = plot) or ``polygon`` (list of ``[x, y]`` metres); ``home = [col, row]``; and an
    optional ``[field.geo]`` table with ``lat``, ``lon``, ``heading`` (deg), ``alt`` (m).
    """
    data = read_toml(path)
    if "field" not in data or not isinstance(data["field"], dict):
        raise InputError("no [field] table", path)
    return field_from_dict(data["field"], str(path))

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
import re
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from dataclasses import field as dc_field
from functools import cached_property
from pathlib import Path
from typing import Any, overload

import numpy as np

from uavmap.errors import InputError, read_text, refuse_beyond_memory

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
        c = np.asarray(self.cols, dtype=np.int64)
        r = np.asarray(self.rows, dtype=np.int64)
        keys = (c - c.min()) * (int(r.max() - r.min()) + 1) + (r - r.min())
        keys.sort()
        if np.any(keys[1:] == keys[:-1]):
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
    def _lookup(self) -> np.ndarray:
        """``(height, width)`` plot index of each lattice cell, -1 off the field (8 bytes a cell)."""
        grid = np.full((self.height, self.width), -1, dtype=np.int64)
        grid[self.rows, self.cols] = np.arange(self.n_plots)
        return grid

    def index(self, col: int, row: int) -> int | None:
        """The plot at lattice cell ``(col, row)``, or ``None``."""
        c, r = int(col), int(row)
        if not (0 <= c < self.width and 0 <= r < self.height):
            return None
        i = int(self._lookup[r, c])
        return None if i < 0 else i

    @cached_property
    def edges(self) -> np.ndarray:
        """``(E, 2)`` pairs ``i < j`` of 4-neighbour plots, horizontal pairs first (each direction's
        pairs in plot order)."""
        parts = []
        for dc, dr in ((1, 0), (0, 1)):
            tc, tr = self.cols + dc, self.rows + dr
            inside = np.flatnonzero((tc < self.width) & (tr < self.height))
            j = self._lookup[tr[inside], tc[inside]]
            ok = j >= 0
            parts.append(np.column_stack([inside[ok], j[ok]]))
        return np.concatenate(parts).astype(np.int64).reshape(-1, 2)

    @cached_property
    def edge_axis(self) -> np.ndarray:
        """``(E,)`` 0 for an edge along x (same row), 1 for an edge along y (same column)."""
        e = self.edges
        return (self.cols[e[:, 0]] == self.cols[e[:, 1]]).astype(np.int64)

    @cached_property
    def neighbours(self) -> Neighbours:
        """Per plot, the sorted array of its 4-neighbours (``neighbours[i]``)."""
        e = self.edges
        src = np.concatenate([e[:, 0], e[:, 1]])
        dst = np.concatenate([e[:, 1], e[:, 0]])
        order = np.lexsort((dst, src))
        ptr = np.zeros(self.n_plots + 1, dtype=np.int64)
        np.cumsum(np.bincount(src, minlength=self.n_plots), out=ptr[1:])
        return Neighbours(ptr, dst[order].astype(np.int64))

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
        if self.plot_at(x, y) is not None:
            return 0.0  # inside a plot's square (a waypoint is a plot's centre): no pass over the plots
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


class Neighbours(Sequence[np.ndarray]):
    """Each plot's neighbours, stored as one index array and its row pointers (no array per plot).

    ``neighbours[i]`` is plot ``i``'s sorted neighbours (a read-only view); ``len`` and iteration as
    a tuple of arrays.
    """

    def __init__(self, ptr: np.ndarray, idx: np.ndarray) -> None:
        self.ptr = ptr
        self.idx = idx
        self.idx.flags.writeable = False

    def __len__(self) -> int:
        return len(self.ptr) - 1

    @overload
    def __getitem__(self, i: int) -> np.ndarray: ...

    @overload
    def __getitem__(self, i: slice) -> Sequence[np.ndarray]: ...

    def __getitem__(self, i: int | slice) -> np.ndarray | Sequence[np.ndarray]:
        if isinstance(i, slice):
            return tuple(self[k] for k in range(*i.indices(len(self))))
        n = len(self)
        k = int(i)
        if k < 0:
            k += n
        if not 0 <= k < n:
            raise IndexError(f"plot {i} is outside 0..{n - 1}")
        return self.idx[self.ptr[k]:self.ptr[k + 1]]


def paper_field(geo: GeoReference | None = None) -> Field:
    """The paper's 25 x 17 field of 3 m plots, home at the bottom-left plot.

    Geo-referenced by default near Toulouse (INRA Auzeville) so it can be flown over MAVLink.
    """
    geo = geo or GeoReference(43.5296, 1.4990, 0.0, 10.0)
    return Field.grid(PAPER_WIDTH, PAPER_HEIGHT, PAPER_PLOT_M, name="paper", geo=geo)


FIELD_KEYS = ("name", "plot_size", "width", "height", "mask", "polygon", "home", "geo")
"""The keys of a ``[field]`` table; any other key is refused (a typo must not pass silently)."""

GEO_KEYS = ("lat", "lon", "heading", "alt")
"""The keys of a ``[field.geo]`` table."""

PLOT_SIZE_RANGE_M = (0.01, 10_000.0)
"""Plot sides a field may have, metres: from a centimetre (finer than any GNSS fix) to 10 km."""

MAX_POLYGON_VERTICES = 10_000
"""More vertices than any hand-drawn or surveyed field boundary (the self-intersection test is quadratic)."""

BYTES_PER_PLOT = 2_000
"""A low estimate of the memory one plot costs once modelled, inferred and planned over (4 classes)."""


def field_from_dict(d: dict[str, Any], source: str | None = None, text: str | None = None) -> Field:
    """Build a field from a ``[field]`` table (see :func:`load_field` for the keys).

    Every key is checked before anything is built: its type, its range, and that it is a key at all;
    an error names the file, the key's line (when ``text``, the file's TOML text, is given) and the key.
    """

    def err(msg: str, key: str = "", table: str = "field") -> InputError:
        name = f"{table}.{key}" if key else table
        return InputError(msg, source, toml_key_line(text, table, key) if key else None, name)

    for key in d:
        if key not in FIELD_KEYS:
            raise err(f"unknown key (known: {', '.join(FIELD_KEYS)})", key)
    name = d.get("name", Path(source).stem if source else "field")
    if not isinstance(name, str):
        raise err(f"must be a string, got {name!r}", "name")
    size = d.get("plot_size", PAPER_PLOT_M)
    if not _is_number(size):
        raise err(f"must be a number of metres, got {size!r}", "plot_size")
    lo, hi = PLOT_SIZE_RANGE_M
    if not lo <= size <= hi:
        raise err(f"must be between {lo:g} and {hi:g} m, got {size!r}", "plot_size")
    geo = _geo_from_dict(d["geo"], err) if "geo" in d else None
    kw: dict[str, Any] = dict(name=name, geo=geo, source=source)
    kinds = [k for k in ("width", "mask", "polygon") if k in d]
    if len(kinds) != 1:
        found = f" (found {' and '.join(kinds)})" if kinds else ""
        raise err(f"give exactly one of width/height, mask or polygon{found}", kinds[-1] if kinds else "")
    if "height" in d and "width" not in d:
        raise err("height needs a width", "height")
    try:
        if "width" in d:
            if "height" not in d:
                raise err("width needs a height", "width")
            for key in ("width", "height"):
                v = d[key]
                if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                    raise err(f"must be a positive integer, got {v!r}", key)
            w, h = d["width"], d["height"]
            _fits(BYTES_PER_PLOT * w * h, f"a field of {w} x {h} plots", err, "width")
            f = Field.grid(w, h, float(size), **kw)
        elif "mask" in d:
            f = Field.from_mask(_mask_rows(d["mask"], err), float(size), **kw)
        else:
            f = Field.from_polygon(_polygon_vertices(d["polygon"], float(size), err),
                                   float(size), **kw)
    except InputError as e:
        raise e.at(source) from None
    if "home" in d:
        home = d["home"]
        ok = (isinstance(home, list) and len(home) == 2
              and all(isinstance(v, int) and not isinstance(v, bool) for v in home))
        idx = f.index(*home) if ok else None
        if idx is None:
            raise err(f"{home!r} is not the [col, row] of a plot of the field", "home")
        f = Field(f.cols, f.rows, f.plot_size, f.name, f.geo, idx, source)
    return f


def _fits(nbytes: float, what: str, err: Any, key: str) -> None:
    """Refuse a size beyond this machine's memory, naming the key (and its line) that asked for it."""
    try:
        refuse_beyond_memory(nbytes, what)
    except InputError as e:
        raise err(e.message, key) from None


def _is_number(v: Any) -> bool:
    """A finite int or float that is not a bool."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _geo_from_dict(g: Any, err: Any) -> GeoReference:
    """The ``[field.geo]`` table: ``lat``, ``lon`` (degrees), ``heading`` (degrees), ``alt`` (m)."""
    if not isinstance(g, dict):
        raise err(f"must be a table with lat and lon, got {g!r}", "geo")
    for key in g:
        if key not in GEO_KEYS:
            raise err(f"unknown key (known: {', '.join(GEO_KEYS)})", key, "field.geo")
    for key in ("lat", "lon"):
        if key not in g:
            raise err(f"the geo-reference needs {key} (degrees)", "", "field.geo")
    limits = {"lat": (-90.0, 90.0, "degrees"), "lon": (-180.0, 180.0, "degrees"),
              "heading": (-360.0, 360.0, "degrees"), "alt": (0.0, 10_000.0, "metres")}
    values = {"heading": 0.0, "alt": 10.0}
    for key, (lo, hi, unit) in limits.items():
        if key not in g:
            continue
        v = g[key]
        if not _is_number(v):
            raise err(f"must be a finite number of {unit}, got {v!r}", key, "field.geo")
        if not lo <= v <= hi or (key == "alt" and v <= 0):
            rng = f"above 0 and at most {hi:g}" if key == "alt" else f"between {lo:g} and {hi:g}"
            raise err(f"must be {rng} {unit}, got {v!r}", key, "field.geo")
        values[key] = float(v)
    return GeoReference(values["lat"], values["lon"], values["heading"], values["alt"])


def _mask_rows(mask: Any, err: Any) -> list[str]:
    """A mask: a non-empty list of equally long strings of ``#`` (a plot) and ``.`` (no plot)."""
    if not isinstance(mask, list) or not mask or not all(isinstance(r, str) for r in mask):
        raise err(f"must be a non-empty list of strings of '#' and '.', got {mask!r}"[:200], "mask")
    for n, row in enumerate(mask, 1):
        bad = set(row) - {"#", "."}
        if bad:
            raise err(f"row {n} has {sorted(bad)[0]!r}: use '#' for a plot and '.' for none", "mask")
    if len({len(r) for r in mask}) != 1:
        raise err("mask rows must all have the same length", "mask")
    if not any("#" in r for r in mask):
        raise err("the mask has no plots (no '#')", "mask")
    _fits(BYTES_PER_PLOT * sum(r.count("#") for r in mask), f"a mask of {len(mask)} x {len(mask[0])} cells",
          err, "mask")
    return mask


def _polygon_vertices(poly: Any, size: float, err: Any) -> list[tuple[float, float]]:
    """A polygon: at least three ``[x, y]`` finite metres, simple (no edge crosses another)."""
    if not isinstance(poly, list) or not 3 <= len(poly) <= MAX_POLYGON_VERTICES:
        raise err(f"must be a list of 3 to {MAX_POLYGON_VERTICES} [x, y] vertices", "polygon")
    pts: list[tuple[float, float]] = []
    for n, v in enumerate(poly, 1):
        if not (isinstance(v, list) and len(v) == 2 and all(_is_number(c) for c in v)):
            raise err(f"vertex {n} must be [x, y] in finite metres, got {v!r}"[:200], "polygon")
        pts.append((float(v[0]), float(v[1])))
    if len(set(pts)) != len(pts):
        raise err("two vertices are the same point", "polygon")
    crossing = _self_intersection(pts)
    if crossing is not None:
        a, b = crossing
        raise err(f"the polygon crosses itself (edge {a + 1} and edge {b + 1})", "polygon")
    xs, ys = np.array(pts).T
    area = 0.5 * abs(float(np.dot(xs, np.roll(ys, -1)) - np.dot(ys, np.roll(xs, -1))))
    cells = (xs.max() - xs.min()) / size * (ys.max() - ys.min()) / size
    _fits(BYTES_PER_PLOT * area / size**2 + 48 * cells, f"a polygon of {area:.3g} m2 in plots of {size:g} m",
          err, "polygon")
    return pts


def _self_intersection(pts: Sequence[tuple[float, float]]) -> tuple[int, int] | None:
    """The first pair of non-adjacent polygon edges that touch or cross, or ``None`` (a simple polygon).

    Edge ``i`` runs from vertex ``i`` to vertex ``i + 1`` (the last one back to the first).
    """
    p = np.asarray(pts, dtype=float)
    q = np.roll(p, -1, axis=0)
    n = len(p)

    def orient(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
        return np.sign((b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1])
                       - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0]))

    def on_segment(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
        inside = np.ones(c.shape[:-1], dtype=bool)
        for k in (0, 1):
            lo, hi = np.minimum(a[..., k], b[..., k]), np.maximum(a[..., k], b[..., k])
            inside &= (lo <= c[..., k]) & (c[..., k] <= hi)
        return inside

    for i in range(n - 2):
        j = np.arange(i + 2, n if i > 0 else n - 1)  # skip the edge itself and its two neighbours
        if len(j) == 0:
            continue
        a, b, c, d = p[i], q[i], p[j], q[j]
        o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
        hit = (o1 != o2) & (o3 != o4)
        hit |= (o1 == 0) & on_segment(a, b, c)
        hit |= (o2 == 0) & on_segment(a, b, d)
        hit |= (o3 == 0) & on_segment(c, d, np.broadcast_to(a, c.shape))
        hit |= (o4 == 0) & on_segment(c, d, np.broadcast_to(b, c.shape))
        if hit.any():
            return i, int(j[np.argmax(hit)])
    return None


def read_toml(path: str | Path) -> dict[str, Any]:
    """Parse a TOML file, turning syntax errors into one-line :class:`InputError` with the line."""
    return read_toml_text(path)[0]


def read_toml_text(path: str | Path) -> tuple[dict[str, Any], str]:
    """A TOML file's tables and its text (for :func:`toml_key_line`); bad files are one InputError."""
    p = Path(path)
    text = read_text(p, "TOML file")
    try:
        return tomllib.loads(text), text
    except RecursionError:
        raise InputError("malformed TOML: arrays or tables nested too deeply", p) from None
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


def toml_key_line(text: str | None, table: str, key: str) -> int | None:
    """Best-effort 1-based line of ``key = ...`` inside ``[table]`` of a TOML text.

    ``table`` is a dotted name (``"field.geo"``, ``""`` for the top level); a key written as a dotted
    key of an enclosing table (``geo.alt = 10`` under ``[field]``) or as a table header
    (``[field.geo]`` for key ``geo`` of ``field``) is found too.
    """
    if text is None:
        return None
    current = ""
    full = f"{table}.{key}" if table else key
    for n, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        m = re.match(r"^\[\[?\s*([^\]]+?)\s*\]\]?", s)
        if m:
            current = re.sub(r"\s*\.\s*", ".", m.group(1)).replace('"', "")
            if current == full:
                return n
            continue
        m = re.match(r"^([A-Za-z0-9_.\-\" ]+?)\s*=", s)
        if m:
            written = re.sub(r"\s*\.\s*", ".", m.group(1)).replace('"', "")
            if (f"{current}.{written}" if current else written) == full:
                return n
    return None


def load_field(path: str | Path) -> Field:
    """Read a field from the ``[field]`` table of a TOML file.

    Keys: ``name``; ``plot_size`` (m); one of ``width`` + ``height``, ``mask`` (list of strings, top
    row first, ``#`` = plot) or ``polygon`` (list of ``[x, y]`` metres); ``home = [col, row]``; and an
    optional ``[field.geo]`` table with ``lat``, ``lon``, ``heading`` (deg), ``alt`` (m).
    """
    data, text = read_toml_text(path)
    check_top_level(data, text, path)
    if "field" not in data or not isinstance(data["field"], dict):
        raise InputError("no [field] table", path, toml_key_line(text, "", "field"), "field")
    return field_from_dict(data["field"], str(path), text)


TOP_LEVEL_KEYS = ("field", "model", "pddl", "camera", "wind")
"""Tables a field or model TOML file may hold."""


def check_top_level(data: dict[str, Any], text: str, path: str | Path) -> None:
    """Refuse a top-level key or table that no reader takes (a typo such as ``[feild]``)."""
    for key in data:
        if key not in TOP_LEVEL_KEYS:
            raise InputError(f"unknown table or key (known: {', '.join(TOP_LEVEL_KEYS)})", path,
                             toml_key_line(text, "", key), key)

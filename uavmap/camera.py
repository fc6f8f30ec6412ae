"""Camera models: what a picture from an altitude covers, and how often it names the right class.

The paper's UAV sees exactly one plot per picture and classifies it perfectly. A real camera sees a
*footprint* that grows with altitude, and its classifier confuses abundance classes more as the
ground sampling distance (GSD, centimetres of ground per pixel) coarsens. A :class:`CameraModel`
is plain, frozen, validated data:

- the field of view ``fov_deg = (across x, along y)`` and the image size ``pixels`` (for the GSD);
- a tuple of :class:`Level` s, lowest first: an altitude (m), optionally a footprint given directly
  in plots (``(cols, rows)``) instead of by the field of view, and the classifier's behaviour there:
  a confusion matrix ``P(observed | true)`` (rows true class), or a correct-class probability with
  the errors going to the adjacent classes, or (by default) the correct-class probability read off
  the camera's ``accuracy`` curve at the level's GSD;
- climb and descent costs (metres of flight per metre of altitude), which the planner pays.

Footprint geometry. A picture is taken over a plot's centre with the image axes along the field's
axes (a multirotor can yaw to the rows). At altitude ``h`` it shows a ground rectangle of
``2 h tan(fov_x / 2)`` by ``2 h tan(fov_y / 2)`` metres centred there; a plot is *covered* when it
lies entirely inside that rectangle (1 mm slack), so a picture covers a block of
``(2 rx + 1) x (2 ry + 1)`` plots around the plot below, clipped by the field's edges, with
``rx = floor((half_width - plot_size / 2) / plot_size)`` (and the same along y). A level whose
rectangle cannot hold one whole plot is refused for that field.

Repeated pictures. A plot pictured again from the same level shows the same image content to the
same classifier, so it gets the same reading: classifier errors are systematic, not fresh noise at
every shot (treating them as independent would let a UAV average its errors away by hovering). Only a
picture from another level (another GSD) is new evidence. The simulated camera
(:class:`uavmap.vehicle.picture_camera.NoisyCamera`) and the mission's belief both follow this rule.

Presets (:func:`preset`): ``plot`` (the paper's camera: one plot, perfect; the default, and with it
every mission is the one of before cameras existed) and ``rgb`` (see :func:`rgb`).

Examples
--------
>>> from uavmap.field import paper_field
>>> cam = preset("rgb")
>>> [lv.altitude_m for lv in cam.levels]
[4.0, 12.0, 24.0, 40.0]
>>> [cam.block(paper_field(), i) for i in range(4)]
[(0, 0), (1, 1), (4, 3), (7, 5)]
>>> len(cam.footprint(paper_field(), 212, 2))
63
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field, read_toml
from uavmap.movement import ClimbCost

PRESETS = ("plot", "rgb")

MAX_LEVELS = 64
MAX_ALTITUDE_M = 1_000.0
"""Highest level a camera may fly, metres (the simulator's and ArduPilot's altitude fence, FENCE_ALT_MAX)."""
MAX_CLIMB_COST = 1_000.0
"""Dearest climb or descent, metres of flight per metre of height (a real copter: about 1)."""
MAX_FOOTPRINT = 1_001
"""Widest footprint of a level, plots a side (a picture of 10^6 plots: beyond, every field is one picture)."""
"""Most altitude levels a camera takes: every episode weighs each plot at each level (about 0.08 s a
level on the paper field), so 1,000 levels ran for minutes before the first picture."""
"""Names :func:`load_camera` accepts as presets."""

SLACK_M = 1e-3
"""Slack of the "plot entirely inside the picture" test, metres."""


@dataclass(frozen=True, eq=False)
class Level:
    """One altitude the camera may take pictures from.

    Parameters
    ----------
    altitude_m : float
        Height above the crop, metres.
    footprint : tuple of int, optional
        ``(cols, rows)`` of plots a picture covers, both odd, overriding the field of view.
    correct : float, optional
        Probability the classifier names the true class; errors go to the adjacent classes
        (half to each, all to the one neighbour of the first and last class).
    confusion : numpy.ndarray, optional
        ``(K, K)`` ``P(observed = o | true = t)`` at ``[t, o]``, rows summing to 1. At most one of
        ``correct`` and ``confusion``; with neither, the camera's accuracy curve decides.
    """

    altitude_m: float
    footprint: tuple[int, int] | None = None
    correct: float | None = None
    confusion: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class CameraModel:
    """A camera: field of view, image size, altitudes and the classifier's confusion per altitude.

    Parameters
    ----------
    name : str
        A label (``plot``, ``rgb`` or the file's).
    levels : tuple of Level
        Lowest first, altitudes strictly increasing.
    fov_deg : tuple of float, optional
        Field of view across x and along y, degrees in ``(0, 180)``; needed by levels without a
        ``footprint``.
    pixels : tuple of int, optional
        Image width and height in pixels; with ``fov_deg`` gives the GSD.
    accuracy : tuple of (float, float)
        Points ``(gsd_cm, P(correct))`` of the classifier's accuracy against GSD, GSD increasing;
        interpolated linearly, held constant beyond the ends. Used by levels that give neither
        ``correct`` nor ``confusion``.
    climb_cost : float
        Metres of flight one metre of climb costs.
    descend_cost : float
        Metres of flight one metre of descent costs.
    source : str, optional
        The file it was read from, for error messages.

    Raises
    ------
    InputError
        On an empty or unordered level list, a bad field of view, a footprint that is not two odd
        positive integers, a probability outside ``[0, 1]``, a confusion matrix that is not square
        or whose rows do not sum to 1, a level that needs the accuracy curve without one.
    """

    name: str
    levels: tuple[Level, ...]
    fov_deg: tuple[float, float] | None = None
    pixels: tuple[int, int] | None = None
    accuracy: tuple[tuple[float, float], ...] = ()
    climb_cost: float = 1.0
    descend_cost: float = 0.5
    source: str | None = dc_field(default=None, compare=False)

    def __post_init__(self) -> None:
        src = self.source
        if not self.levels:
            raise InputError("a camera needs at least one level", src, field="camera.level")
        if len(self.levels) > MAX_LEVELS:
            raise InputError(f"a camera has at most {MAX_LEVELS} altitude levels, got {len(self.levels)} "
                             "(each level is a picture choice every episode weighs)", src,
                             field="camera.level")
        alts = [lv.altitude_m for lv in self.levels]
        if not all(isinstance(a, (int, float)) and math.isfinite(a) and a > 0 for a in alts):
            raise InputError(f"altitudes must be positive numbers of metres, got {alts}", src,
                             field="camera.level.altitude")
        for n, a in enumerate(alts):
            if a > MAX_ALTITUDE_M:
                raise InputError(f"altitude {a:g} m is above the {MAX_ALTITUDE_M:g} m altitude fence", src,
                                 field=f"camera.level[{n}].altitude")
        for n in range(1, len(alts)):
            if alts[n] <= alts[n - 1]:
                raise InputError(f"levels must be listed lowest first, altitudes strictly increasing, got "
                                 f"{alts}", src, field=f"camera.level[{n}].altitude")
        if self.fov_deg is not None:
            if len(self.fov_deg) != 2 or not all(0 < float(f) < 180 for f in self.fov_deg):
                raise InputError(f"fov_deg must be two angles in (0, 180) degrees, got {self.fov_deg}", src,
                                 field="camera.fov_deg")
        if self.pixels is not None:
            if len(self.pixels) != 2 or not all(isinstance(p, int) and p > 0 for p in self.pixels):
                raise InputError(f"pixels must be two positive integers, got {self.pixels}", src,
                                 field="camera.pixels")
        acc = self.accuracy
        gsds = [float(g) for g, _ in acc]
        if any(b <= a for a, b in zip(gsds, gsds[1:])) or any(g <= 0 for g in gsds):
            raise InputError("accuracy points must have positive, strictly increasing GSDs", src,
                             field="camera.accuracy")
        if any(not 0 <= float(p) <= 1 for _, p in acc):
            raise InputError("accuracy probabilities must lie in [0, 1]", src, field="camera.accuracy")
        for cost, key in ((self.climb_cost, "climb_cost"), (self.descend_cost, "descend_cost")):
            if not (isinstance(cost, (int, float)) and math.isfinite(cost) and 0 <= cost <= MAX_CLIMB_COST):
                raise InputError(f"must be a number of metres per metre in 0..{MAX_CLIMB_COST:g}, got "
                                 f"{cost!r}", src, field=f"camera.{key}")
        for n, lv in enumerate(self.levels):
            self._check_level(n, lv)

    def _check_level(self, n: int, lv: Level) -> None:
        src, where = self.source, f"camera.level[{n}]"
        if lv.footprint is not None:
            fp = lv.footprint
            if len(fp) != 2 or not all(isinstance(v, int) and v > 0 and v % 2 == 1 for v in fp):
                raise InputError(f"footprint must be two odd positive integers [cols, rows], got {fp}", src,
                                 field=f"{where}.footprint")
            if max(fp) > MAX_FOOTPRINT:
                raise InputError(f"footprint must be at most {MAX_FOOTPRINT} plots a side, got {list(fp)}",
                                 src, field=f"{where}.footprint")
        elif self.fov_deg is None:
            raise InputError("a level without a footprint needs the camera's fov_deg", src,
                             field=f"{where}.footprint")
        if lv.correct is not None and lv.confusion is not None:
            raise InputError("give correct or confusion, not both", src, field=f"{where}.confusion")
        if lv.correct is not None and not 0 <= lv.correct <= 1:
            raise InputError(f"correct must lie in [0, 1], got {lv.correct}", src, field=f"{where}.correct")
        if lv.confusion is not None:
            c = lv.confusion
            if c.ndim != 2 or c.shape[0] != c.shape[1] or c.shape[0] < 2:
                raise InputError(f"confusion must be a K x K table, K >= 2, got shape {c.shape}", src,
                                 field=f"{where}.confusion")
            if not np.all(np.isfinite(c)) or np.any(c < 0):
                raise InputError("confusion entries must be non-negative numbers", src,
                                 field=f"{where}.confusion")
            bad = np.flatnonzero(np.abs(c.sum(axis=1) - 1.0) > 1e-6)
            if len(bad):
                raise InputError(f"row {int(bad[0])} of confusion sums to {c[bad[0]].sum():g}, not 1", src,
                                 field=f"{where}.confusion")
        if lv.correct is None and lv.confusion is None and not self.accuracy:
            raise InputError("a level without correct or confusion needs the camera's accuracy curve", src,
                             field=f"{where}.correct")
        if lv.correct is None and lv.confusion is None and self.gsd_cm(n) is None:
            raise InputError("the accuracy curve needs the GSD: give the camera's fov_deg and pixels", src,
                             field="camera.pixels")

    # ------------------------------------------------------------------ geometry
    @property
    def climb(self) -> ClimbCost:
        """The camera's climb and descent costs as the one altitude-cost rule (:mod:`uavmap.movement`):
        a climb is charged with the descent it owes, a descent nothing, the take-off as a climb."""
        return ClimbCost(self.climb_cost, self.descend_cost)

    def altitude_cost(self, from_level: int, to_level: int) -> float:
        """Metres of flight going from level ``from_level`` to ``to_level`` costs."""
        return self.climb.cost(self.levels[from_level].altitude_m, self.levels[to_level].altitude_m)

    @property
    def n_levels(self) -> int:
        """Number of altitudes."""
        return len(self.levels)

    @property
    def is_plot(self) -> bool:
        """Whether this is the paper's camera: one level, one plot per picture, perfect."""
        if self.n_levels != 1:
            return False
        lv = self.levels[0]
        perfect = (lv.correct == 1.0 and lv.confusion is None) or (
            lv.confusion is not None and np.array_equal(lv.confusion, np.eye(len(lv.confusion))))
        return lv.footprint == (1, 1) and perfect

    def ground_m(self, level: int) -> tuple[float, float] | None:
        """Ground rectangle ``(width, height)`` in metres of a picture from ``level``, if known."""
        if self.fov_deg is None:
            return None
        h = self.levels[level].altitude_m
        return (2 * h * math.tan(math.radians(self.fov_deg[0]) / 2),
                2 * h * math.tan(math.radians(self.fov_deg[1]) / 2))

    def gsd_cm(self, level: int) -> float | None:
        """Ground sampling distance of ``level``, cm per pixel (the coarser axis), if known."""
        ground = self.ground_m(level)
        if ground is None or self.pixels is None:
            return None
        return 100.0 * max(ground[0] / self.pixels[0], ground[1] / self.pixels[1])

    def block(self, field: Field, level: int) -> tuple[int, int]:
        """Half-sizes ``(rx, ry)`` in plots of the block a picture from ``level`` covers on ``field``."""
        lv = self.levels[level]
        if lv.footprint is not None:
            return (lv.footprint[0] - 1) // 2, (lv.footprint[1] - 1) // 2
        ground = self.ground_m(level)
        assert ground is not None  # checked in __post_init__
        s = field.plot_size
        rx = math.floor((ground[0] / 2 - s / 2 + SLACK_M) / s)
        ry = math.floor((ground[1] / 2 - s / 2 + SLACK_M) / s)
        if rx < 0 or ry < 0:
            raise InputError(f"a picture from {lv.altitude_m:g} m ({ground[0]:.2f} x {ground[1]:.2f} m) "
                             f"cannot hold one whole {s:g} m plot", self.source,
                             field=f"camera.level[{level}].altitude")
        return rx, ry

    def footprint(self, field: Field, plot: int, level: int) -> np.ndarray:
        """The plots (sorted indices) a picture over ``plot`` from ``level`` covers."""
        rx, ry = self.block(field, level)
        c, r = int(field.cols[plot]), int(field.rows[plot])
        sel = (np.abs(field.cols - c) <= rx) & (np.abs(field.rows - r) <= ry)
        return np.flatnonzero(sel)

    # ------------------------------------------------------------------ classifier
    def correct_probability(self, level: int) -> float | None:
        """P(correct class) at ``level`` (``None`` when the level gives a full confusion matrix)."""
        lv = self.levels[level]
        if lv.confusion is not None:
            return None
        if lv.correct is not None:
            return float(lv.correct)
        g = self.gsd_cm(level)
        xs = np.array([p[0] for p in self.accuracy], dtype=float)
        ys = np.array([p[1] for p in self.accuracy], dtype=float)
        assert g is not None  # checked in __post_init__
        return float(np.interp(g, xs, ys))

    def confusion(self, level: int, k: int) -> np.ndarray:
        """``(K, K)`` ``P(observed = o | true = t)`` at ``[t, o]`` for a model of ``k`` classes."""
        lv = self.levels[level]
        if lv.confusion is not None:
            if lv.confusion.shape != (k, k):
                shape = lv.confusion.shape
                raise InputError(f"confusion is {shape[0]} x {shape[1]} but the model has {k} classes",
                                 self.source, field=f"camera.level[{level}].confusion")
            return lv.confusion.copy()
        p = self.correct_probability(level)
        assert p is not None
        return adjacent_confusion(p, k)

    def describe(self) -> str:
        """One line for humans."""
        parts = []
        for n, lv in enumerate(self.levels):
            p = self.correct_probability(n)
            acc = "table" if p is None else f"{p:.2f}"
            parts.append(f"{lv.altitude_m:g} m ({acc})")
        return f"camera {self.name}: " + ", ".join(parts)


def adjacent_confusion(correct: float, k: int) -> np.ndarray:
    """``(K, K)`` confusion with ``correct`` on the diagonal and the errors on the adjacent classes.

    >>> adjacent_confusion(0.8, 3).round(2).tolist()
    [[0.8, 0.2, 0.0], [0.1, 0.8, 0.1], [0.0, 0.2, 0.8]]
    """
    c = np.zeros((k, k))
    err = 1.0 - correct
    for t in range(k):
        c[t, t] = correct
        nbrs = [o for o in (t - 1, t + 1) if 0 <= o < k]
        for o in nbrs:
            c[t, o] += err / len(nbrs)
    return c


# ---------------------------------------------------------------------- presets
def plot_camera() -> CameraModel:
    """The paper's semantic camera: one plot per picture, always right (MORSE's semantic camera)."""
    return CameraModel("plot", (Level(10.0, footprint=(1, 1), correct=1.0),), climb_cost=0.0,
                       descend_cost=0.0)


RGB_FOV_DEG = (63.4, 49.8)
RGB_PIXELS = (4032, 3024)
RGB_ALTITUDES_M = (4.0, 12.0, 24.0, 40.0)
RGB_ACCURACY = ((0.25, 0.95), (0.5, 0.90), (1.0, 0.75), (2.0, 0.50), (4.0, 0.35))


def rgb() -> CameraModel:
    """A realistic small-UAV RGB camera with a weed-abundance classifier whose accuracy falls with GSD.

    Sensor. Peña et al. (2015, *Sensors* 15:5609, "Quantifying efficacy and limits of unmanned aerial
    vehicle (UAV) technology for weed seedling detection as affected by sensor resolution") flew a
    consumer RGB camera of 4032 x 3024 pixels, a 17.3 x 13.0 mm sensor and a 14 mm lens: a field of
    view of 2 atan(17.3 / 28) = 63.4 by 2 atan(13.0 / 28) = 49.8 degrees, a GSD of 0.031 cm per pixel
    per metre of altitude (0.9 cm at their 30 m). We use that camera.

    Altitudes 4, 12, 24, 40 m: on the paper's 3 m plots a picture covers 1 x 1, 3 x 3, 9 x 7 and
    15 x 11 plots (footprints 4.9 x 3.7, 14.8 x 11.1, 29.7 x 22.3 and 49.4 x 37.1 m) at GSD 0.12, 0.37,
    0.74 and 1.24 cm/px.

    Classifier. Weed seedlings are a few centimetres across, and the weed-mapping literature puts
    the usable pixel at a quarter of the smallest object or finer (Peña et al. 2015: detection
    feasible at their finest GSD and degrading with altitude; Lottes et al. 2017, ICRA, "UAV-based
    crop and weed classification for smart farming": over 90 % pixel accuracy at about 1 cm/px from
    low flights; Popovic et al. 2017/2020, multiresolution informative path planning, model the
    weed classifier's reliability as falling with altitude). The abundance class of a plot is read
    from the cover of detected weeds, so its errors go to the adjacent classes. The curve
    ``RGB_ACCURACY`` (GSD cm/px -> P(correct)): 0.25 -> 0.95, 0.5 -> 0.90, 1 -> 0.75, 2 -> 0.50,
    4 -> 0.35 is a round-number reading of that literature, not a fit; it gives 0.95, 0.93, 0.83 and
    0.69 at the four altitudes. Edit a copy (``uavmap/data/cameras/rgb.toml``) to try others.

    Climbing costs 1 m of flight per metre climbed, descending 0.5 m per metre (a multirotor spends
    more power climbing than cruising; descent is cheaper).
    """
    return CameraModel("rgb", tuple(Level(a) for a in RGB_ALTITUDES_M), RGB_FOV_DEG, RGB_PIXELS,
                       RGB_ACCURACY, climb_cost=1.0, descend_cost=0.5)


def preset(name: str) -> CameraModel:
    """A preset camera by name (:data:`PRESETS`)."""
    key = name.lower()
    if key == "plot":
        return plot_camera()
    if key == "rgb":
        return rgb()
    raise InputError(f"unknown camera {name!r} (presets: {', '.join(PRESETS)}, or a camera TOML file)",
                     field="--camera")


# ---------------------------------------------------------------------- TOML
_CAMERA_KEYS = {"name", "fov_deg", "pixels", "accuracy", "climb_cost", "descend_cost", "level"}
_LEVEL_KEYS = {"altitude", "footprint", "correct", "confusion"}


class _Lines:
    """Best-effort 1-based lines of keys in a camera TOML text (``[camera]`` and ``[[camera.level]]``)."""

    def __init__(self, text: str) -> None:
        self.top: dict[str, int] = {}
        self.levels: list[dict[str, int]] = []
        self.level_header: list[int] = []
        where: str | None = None
        for n, line in enumerate(text.splitlines(), 1):
            s = line.strip()
            if re.match(r"^\[\[\s*camera\.level\s*\]\]", s):
                where = "level"
                self.levels.append({})
                self.level_header.append(n)
            elif re.match(r"^\[\s*camera\s*\]", s):
                where = "camera"
            elif s.startswith("["):
                where = None
            else:
                m = re.match(r"^([A-Za-z0-9_\-]+)\s*=", s)
                if m and where == "camera":
                    self.top.setdefault(m.group(1), n)
                elif m and where == "level":
                    self.levels[-1].setdefault(m.group(1), n)

    def of(self, key: str, level: int | None = None) -> int | None:
        if level is None:
            return self.top.get(key)
        if level < len(self.levels):
            return self.levels[level].get(key, self.level_header[level])
        return None


def camera_from_dict(d: dict[str, Any], source: str | None = None, text: str | None = None) -> CameraModel:
    """Build a camera from a ``[camera]`` table (see :func:`load_camera` for the keys)."""
    lines = _Lines(text or "")

    def err(msg: str, key: str, level: int | None = None) -> InputError:
        where = "camera." + key if level is None else f"camera.level[{level}].{key}"
        return InputError(msg, source, lines.of(key, level), where)

    for key in d:
        if key not in _CAMERA_KEYS:
            raise err(f"unknown key (known: {', '.join(sorted(_CAMERA_KEYS))})", key)
    name = d.get("name", Path(source).stem if source else "camera")
    if not isinstance(name, str):
        raise err(f"must be a string, got {name!r}", "name")
    fov = _numbers(d, "fov_deg", 2, err) if "fov_deg" in d else None
    pix = None
    if "pixels" in d:
        p = d["pixels"]
        if not (isinstance(p, list) and len(p) == 2 and all(isinstance(v, int) and not isinstance(v, bool)
                                                            and v > 0 for v in p)):
            raise err(f"must be two positive integers [width, height], got {p!r}", "pixels")
        pix = (int(p[0]), int(p[1]))
    acc: tuple[tuple[float, float], ...] = ()
    if "accuracy" in d:
        a = d["accuracy"]
        if not (isinstance(a, list) and a and all(isinstance(x, list) and len(x) == 2 and all(
                _is_number(v) for v in x) for x in a)):
            raise err("must be a list of [gsd_cm, probability] pairs", "accuracy")
        acc = tuple((float(g), float(q)) for g, q in a)
    costs = {}
    for key in ("climb_cost", "descend_cost"):
        if key in d:
            if not _is_number(d[key]) or not d[key] >= 0:
                raise err(f"must be a non-negative number, got {d[key]!r}", key)
            costs[key] = float(d[key])
    raw_levels = d.get("level")
    if not isinstance(raw_levels, list) or not raw_levels or not all(isinstance(x, dict) for x in raw_levels):
        raise InputError("give at least one [[camera.level]] table with an altitude", source,
                         lines.of("level"), "camera.level")
    levels = []
    for n, lv in enumerate(raw_levels):
        for key in lv:
            if key not in _LEVEL_KEYS:
                raise err(f"unknown key (known: {', '.join(sorted(_LEVEL_KEYS))})", key, n)
        if "altitude" not in lv:
            raise err("every level needs an altitude (metres)", "altitude", n)
        alt = lv["altitude"]
        if not _is_number(alt) or not alt > 0:
            raise err(f"must be a positive number of metres, got {alt!r}", "altitude", n)
        fp = None
        if "footprint" in lv:
            f = lv["footprint"]
            if not (isinstance(f, list) and len(f) == 2 and all(isinstance(v, int) and not isinstance(v, bool)
                                                                for v in f)):
                raise err(f"must be two odd integers [cols, rows], got {f!r}", "footprint", n)
            fp = (int(f[0]), int(f[1]))
        correct = None
        if "correct" in lv:
            if not _is_number(lv["correct"]):
                raise err(f"must be a probability, got {lv['correct']!r}", "correct", n)
            correct = float(lv["correct"])
        conf = None
        if "confusion" in lv:
            try:
                conf = np.array(lv["confusion"], dtype=np.float64)
            except (TypeError, ValueError):
                raise err("must be a K x K table of probabilities", "confusion", n) from None
        levels.append(Level(float(alt), fp, correct, conf))
    try:
        return CameraModel(name, tuple(levels), fov, pix, acc, source=source, **costs)
    except InputError as e:
        key = (e.field or "camera.x").split(".")[-1]
        m = re.match(r"camera\.level\[(\d+)\]\.", e.field or "")
        line = lines.of(key, int(m.group(1)) if m else None)
        raise InputError(e.message, source, line, e.field) from None


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _numbers(d: dict[str, Any], key: str, n: int, err: Any) -> tuple[float, float]:
    v = d[key]
    if not (isinstance(v, list) and len(v) == n and all(_is_number(x) for x in v)):
        raise err(f"must be a list of {n} numbers, got {v!r}", key)
    return float(v[0]), float(v[1])


def camera_from_toml(path: str | Path) -> CameraModel:
    """Read a camera from the ``[camera]`` table of a TOML file (see :func:`load_camera`)."""
    p = Path(path)
    data = read_toml(p)
    if "camera" not in data or not isinstance(data["camera"], dict):
        raise InputError("no [camera] table", p)
    for key in data:
        if key != "camera":
            raise InputError(f"unknown table [{key}] (a camera file holds [camera] and [[camera.level]])", p,
                             _Lines(p.read_text()).of(key), key)
    return camera_from_dict(data["camera"], str(p), p.read_text())


def camera_to_toml(cam: CameraModel) -> str:
    """A TOML text that :func:`camera_from_toml` reads back to an equal camera."""
    out = ["[camera]", f'name = "{cam.name}"']
    if cam.fov_deg is not None:
        out.append(f"fov_deg = [{cam.fov_deg[0]!r}, {cam.fov_deg[1]!r}]")
    if cam.pixels is not None:
        out.append(f"pixels = [{cam.pixels[0]}, {cam.pixels[1]}]")
    if cam.accuracy:
        out.append("accuracy = [" + ", ".join(f"[{g!r}, {q!r}]" for g, q in cam.accuracy) + "]")
    out += [f"climb_cost = {cam.climb_cost!r}", f"descend_cost = {cam.descend_cost!r}"]
    for lv in cam.levels:
        out += ["", "[[camera.level]]", f"altitude = {lv.altitude_m!r}"]
        if lv.footprint is not None:
            out.append(f"footprint = [{lv.footprint[0]}, {lv.footprint[1]}]")
        if lv.correct is not None:
            out.append(f"correct = {lv.correct!r}")
        if lv.confusion is not None:
            rows = ", ".join("[" + ", ".join(repr(float(v)) for v in row) + "]" for row in lv.confusion)
            out.append(f"confusion = [{rows}]")
    return "\n".join(out) + "\n"


def load_camera(spec: str | None) -> CameraModel:
    """A camera by preset name (``plot``, ``rgb``) or TOML file; ``None`` is ``plot``.

    A camera TOML holds one ``[camera]`` table: ``name``; ``fov_deg = [across_x, along_y]``;
    ``pixels = [width, height]``; ``accuracy = [[gsd_cm, p], ...]`` (P(correct) against GSD);
    ``climb_cost`` and ``descend_cost`` (metres of flight per metre of altitude); and one
    ``[[camera.level]]`` table per altitude, lowest first: ``altitude`` (m), optionally
    ``footprint = [cols, rows]`` (odd numbers of plots, instead of the field of view), and
    ``correct = p`` (errors to adjacent classes) or ``confusion = [[...], ...]`` (K x K,
    ``P(observed | true)``, rows true class, each summing to 1). Unknown keys are errors.
    """
    if spec is None:
        return plot_camera()
    if not spec.strip():
        raise InputError(f"names no camera: give a preset ({', '.join(PRESETS)}) or a camera TOML",
                         field="--camera")
    if spec.lower() in PRESETS:
        return preset(spec)
    p = Path(spec)
    if p.suffix.lower() == ".toml" or p.exists():
        return camera_from_toml(p)
    return preset(spec)


def is_plot_spec(spec: str | None) -> bool:
    """Whether a ``--camera`` value names the paper's camera (the path of missions before cameras)."""
    return spec is None or load_camera(spec).is_plot

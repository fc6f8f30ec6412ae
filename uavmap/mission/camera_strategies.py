"""Strategies for a camera with altitudes: where *and how high* to take the next picture.

A picture over a plot from level ``l`` covers the camera's footprint there and reads each covered plot
through the level's confusion matrix (:mod:`uavmap.camera`); climbing and descending cost the
camera's ``climb_cost`` / ``descend_cost`` metres of flight per metre. All strategies here fly at
equal budget with the same home reserve as the others.

- ``lawnmower``: a static boustrophedon at one level (``--level``, default the highest), its picture
  centres spaced one footprint apart so the pictures tile the field (overlapping at the far edges);
  one pass (a second one from the same level would read every plot the same again).
- ``two-stage``: a survey lawnmower at the lowest level whose one pass fits in half the budget, then
  pictures from the lowest level where the map is most uncertain (summed uncertainty of the
  footprint per metre of travel, picture and descent), nearest-first by that ratio.
- ``camera-greedy``: adaptive: each step the affordable (plot, level) picture of highest expected
  quality gain (:func:`uavmap.pictures.picture_gains`) per metre of travel, picture and climb.
- ``planning`` with a camera with altitudes (:class:`AltitudePlanningStrategy`): a few such
  pictures per episode, ordered with their climbs by a PDDL planner (``domain/uav-altitude.pddl``),
  replanned on deviation.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from uavmap.camera import CameraModel
from uavmap.field import Field
from uavmap.mission.strategies import Episode, Step, Strategy

if TYPE_CHECKING:
    from uavmap.mission.config import MissionConfig
    from uavmap.mission.state import MissionState

MAX_PASSES = 1
"""Passes of the lawnmower (a second pass from the same level reads every plot the same again)."""

SURVEY_SHARE = 0.5
"""Share of the budget the two-stage survey may take."""


def tile_centres(n: int, r: int) -> list[int]:
    """Centres along one axis of ``n`` cells so that blocks of half-size ``r`` tile it (last clipped in).

    >>> tile_centres(25, 1), tile_centres(17, 5), tile_centres(3, 4)
    ([1, 4, 7, 10, 13, 16, 19, 22, 24], [5, 11, 16], [1])
    """
    if 2 * r + 1 >= n:
        return [n // 2]
    out = list(range(r, n, 2 * r + 1))
    if out[-1] + r < n - 1:
        out.append(n - 1 - r)
    return [min(c, n - 1 - r) for c in out]


def lawnmower_tour(field: Field, camera: CameraModel, level: int, home: int | None = None) -> list[int]:
    """Picture centres of a boustrophedon at ``level`` covering the field, starting near ``home``."""
    rx, ry = camera.block(field, level)
    cols, rows = tile_centres(field.width, rx), tile_centres(field.height, ry)
    home = field.home if home is None else home
    if field.rows[home] > field.height / 2:
        rows = rows[::-1]
    flip = field.cols[home] > field.width / 2
    tour: list[int] = []
    for n, r in enumerate(rows):
        line = cols if (n % 2 == 0) != flip else cols[::-1]
        for c in line:
            p = field.index(c, r)
            if p is None:  # a masked field: the nearest plot of that row, if any
                row_plots = np.flatnonzero(field.rows == r)
                if not len(row_plots):
                    continue
                p = int(row_plots[np.argmin(np.abs(field.cols[row_plots] - c))])
            if not tour or tour[-1] != p:
                tour.append(int(p))
    return tour


def picture_steps(tour: list[int], level: int) -> list[Step]:
    """Fly to each centre and take a picture from ``level``."""
    return [s for p in tour for s in (Step("goto", p), Step("observe", p, level))]


def affordable_pictures(m: MissionState, plots: np.ndarray, level: int) -> tuple[np.ndarray, np.ndarray]:
    """Cost of a picture over each plot from ``level`` (travel + picture + climb) and whether it fits."""
    go = m.move.costs_from(m.position_xy, plots)
    back = m.move.costs_from(m.home_xy, plots)
    cost = go + m.obs_cost_m + m.level_cost(level)
    return cost, cost + back <= m.budget_left_m + 1e-6


def one_picture(m: MissionState, plot: int, level: int, source: str, **info: Any) -> Episode:
    """An episode that flies to ``plot`` and takes one picture from ``level``."""
    return Episode(picture_steps([plot], level), [plot], {plot: int(m.belief.mpm()[plot])}, None, source,
                   dict(info, level=level))


class LawnmowerStrategy(Strategy):
    """Static coverage at one altitude, repeated while the budget lasts."""

    name: ClassVar[str] = "lawnmower"

    def __init__(self, level: int | None = None) -> None:
        self.level = level
        self.passes = 0

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any | None = None) -> Strategy:
        return cls(config.level)

    def resume(self, events: Any) -> None:
        self.passes = sum(1 for e in events if e["event"] == "episode")

    def next_episode(self, m: MissionState) -> Episode | None:
        if self.passes >= MAX_PASSES:
            return None
        level = m.camera.n_levels - 1 if self.level is None else self.level
        tour = lawnmower_tour(m.field, m.camera, level)
        if self.passes % 2:
            tour = tour[::-1]
        self.passes += 1
        mpm = m.belief.mpm()
        return Episode(picture_steps(tour, level), tour, {p: int(mpm[p]) for p in tour}, None, self.name,
                       {"level": level, "pass": self.passes, "pictures": len(tour)})


def tour_energy(m: MissionState, tour: list[int], level: int) -> float:
    """Energy of flying ``tour`` from here with a picture from ``level`` at each centre, then home."""
    from uavmap.movement import plot_xy

    pts = [m.position_xy] + [plot_xy(m.field, p) for p in tour] + [m.home_xy]
    return m.move.tour_cost(pts) + m.obs_cost_m * len(tour) + m.level_cost(level)


class TwoStageStrategy(Strategy):
    """A high survey, then low pictures where the map is most uncertain."""

    name: ClassVar[str] = "two-stage"

    def __init__(self) -> None:
        self.surveyed = False

    def resume(self, events: Any) -> None:
        self.surveyed = any(e["event"] == "episode" for e in events)

    def survey_level(self, m: MissionState) -> int:
        """The lowest level whose one lawnmower pass fits in :data:`SURVEY_SHARE` of the budget."""
        for lv in range(m.camera.n_levels):
            if tour_energy(m, lawnmower_tour(m.field, m.camera, lv), lv) <= SURVEY_SHARE * m.budget_left_m:
                return lv
        return m.camera.n_levels - 1

    def next_episode(self, m: MissionState) -> Episode | None:
        if not self.surveyed:
            self.surveyed = True
            level = self.survey_level(m)
            tour = lawnmower_tour(m.field, m.camera, level)
            mpm = m.belief.mpm()
            return Episode(picture_steps(tour, level), tour, {p: int(mpm[p]) for p in tour}, None,
                           self.name, {"stage": "survey", "level": level})
        plots = np.arange(m.field.n_plots)
        cost, ok = affordable_pictures(m, plots, 0)
        if not ok.any():
            return None
        unc = m.belief.uncertainty()
        fp_unc = np.array([unc[m.camera.footprint(m.field, int(p), 0)].sum() for p in plots])
        score = np.where(ok, fp_unc / np.maximum(cost, 1e-9), -np.inf)
        best = int(np.argmax(score))
        return one_picture(m, best, 0, self.name, stage="detail")


class CameraGreedyStrategy(Strategy):
    """Each step, the affordable picture of highest expected quality gain per metre."""

    name: ClassVar[str] = "camera-greedy"

    def next_episode(self, m: MissionState) -> Episode | None:
        gains = m.picture_gains()
        plots = np.arange(m.field.n_plots)
        best: tuple[float, int, int] | None = None
        for lv in range(m.camera.n_levels):
            cost, ok = affordable_pictures(m, plots, lv)
            score = np.where(ok, gains[lv] / np.maximum(cost, 1e-9), -np.inf)
            p = int(np.argmax(score))
            if np.isfinite(score[p]) and gains[lv, p] > 1e-9 and (best is None or score[p] > best[0]):
                best = (float(score[p]), p, lv)
        if best is None:
            return None
        return one_picture(m, best[1], best[2], self.name, gain=round(float(gains[best[2], best[1]]), 4))


CAMERA_GOALS = 8
"""Pictures per planning episode (at most; fewer when their footprints would overlap or the budget ends)."""


def choose_pictures(m: MissionState, n: int) -> list[tuple[int, int]]:
    """Up to ``n`` pictures ``(plot, level)`` for an episode, chosen greedily by gain per metre.

    From where the UAV is, repeatedly the picture of highest expected quality gain per metre of
    travel (from the previous choice), picture and climb, whose footprint does not overlap one
    already chosen from the same level, and whose chain so far still leaves the way home.
    """
    gains = m.picture_gains()
    field = m.field
    plots = np.arange(field.n_plots)
    blocks = [m.camera.block(field, lv) for lv in range(m.camera.n_levels)]
    chosen: list[tuple[int, int]] = []
    pos, lvl, spent = m.position_xy, m.level, 0.0
    back_all = m.move.costs_from(m.home_xy, plots)
    for _ in range(n):
        go = m.move.costs_from(pos, plots)
        best: tuple[float, int, int, float] | None = None
        for lv in range(m.camera.n_levels):
            cost = go + m.obs_cost_m + m.level_cost(lv, lvl)
            ok = spent + cost + back_all <= m.budget_left_m + 1e-6
            rx, ry = blocks[lv]
            for c, cl in chosen:
                if cl == lv:
                    apart_x = np.abs(field.cols - field.cols[c]) > 2 * rx
                    ok &= apart_x | (np.abs(field.rows - field.rows[c]) > 2 * ry)
            score = np.where(ok & (gains[lv] > 1e-9), gains[lv] / np.maximum(cost, 1e-9), -np.inf)
            p = int(np.argmax(score))
            if np.isfinite(score[p]) and (best is None or score[p] > best[0]):
                best = (float(score[p]), p, lv, float(cost[p]))
        if best is None:
            break
        _, p, lv, cost_p = best
        chosen.append((p, lv))
        pos, lvl, spent = (float(field.centers[p][0]), float(field.centers[p][1])), lv, spent + cost_p
    return chosen


class AltitudePlanningStrategy(Strategy):
    """The paper's replanning loop with altitude: pictures by expected gain, a PDDL plan, replanning.

    Goals are :func:`choose_pictures`; the plan (``domain/uav-altitude.pddl``, our SIW by default)
    orders them and the climbs between them under the budget and home reserve; the episode is
    abandoned once the centre plots' readings deviate from the expected classes by more than
    ``threshold`` per picture in total.
    """

    name: ClassVar[str] = "planning"
    counts_replans = True
    uses_planner = True

    def __init__(self, planner: Any, n_goals: int, threshold: float) -> None:
        self.planner = planner
        self.n_goals = n_goals
        self.threshold = threshold

    @classmethod
    def build(cls, config: MissionConfig, field: Field, obs_cost_m: float, n_goals: int,
              planner: Any | None = None) -> Strategy:
        if planner is None:
            from uavmap.camera import load_camera
            from uavmap.planning.altitude import AltitudePlanner

            planner = AltitudePlanner(field, load_camera(config.camera), engine=config.planner,
                                      movement=config.movement, obs_cost_m=obs_cost_m,
                                      timeout_s=config.planner_timeout_s)
        return cls(planner, config.n_goals or CAMERA_GOALS, config.threshold)

    def next_episode(self, m: MissionState) -> Episode | None:
        from uavmap.pddl.altitude import AltitudeEpisode

        goals = choose_pictures(m, self.n_goals)
        if not goals:
            return None
        mpm = m.belief.mpm()
        state = AltitudeEpisode(m.position_plot, m.level, m.field.home, goals, m.budget_left_m)
        res = m.timed("planning", self.planner.plan, state)
        info = {"status": res.status, "engine": res.engine, "seconds": round(res.seconds, 4),
                "pictures": [[p, lv] for p, lv in goals]}
        if res.status == "solved" and res.steps:
            observe = [s.plot for s in res.steps if s.kind == "observe"]
            return Episode(res.steps, [p for p, _ in goals], {p: int(mpm[p]) for p in observe},
                           self.threshold * len(goals), res.engine, dict(info, cost_m=res.cost_m))
        m.fallback(f"altitude planner {res.engine} returned {res.status}: {res.message or 'no message'}; "
                   "flying the first picture")
        ep = one_picture(m, goals[0][0], goals[0][1], "picture-fallback", **info)
        ep.fallback = True
        return ep


CAMERA_STRATEGIES: tuple[type[Strategy], ...] = (LawnmowerStrategy, TwoStageStrategy, CameraGreedyStrategy)
"""The strategies of this module, for the one registry :data:`uavmap.mission.strategies.STRATEGIES`."""

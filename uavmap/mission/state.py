"""The executor's view of a mission in flight: belief, gains, position, budget, what is observed."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

from uavmap.belief import Belief
from uavmap.camera import load_camera
from uavmap.field import Field
from uavmap.gains import GainTracker
from uavmap.mission.config import MissionConfig
from uavmap.mission.journal import Journal
from uavmap.movement import Movement
from uavmap.mrf import PairwiseMRF
from uavmap.vehicle import Vehicle

T = TypeVar("T")

PHASES = ("belief", "gains", "planning", "flight")
"""The phases a mission's wall time is split into."""


class MissionState:
    """The executor's view of a mission in flight; what strategies read to decide.

    Strategies read ``field``, ``belief``, ``gains()``, ``observed_set``, ``covered``,
    ``position_xy``/``position_plot``, ``budget_left_m``, ``move`` and ``config``; only the executor
    writes.
    """

    def __init__(self, config: MissionConfig, field: Field, mrf: PairwiseMRF, vehicle: Vehicle,
                 obs_cost_m: float, journal: Journal | None) -> None:
        self.config = config
        self.field = field
        self.move: Movement = config.movement_model(field)
        self.vehicle = vehicle
        self.obs_cost_m = obs_cost_m
        self.journal = journal
        self.timings = dict.fromkeys(PHASES, 0.0)
        self.belief = self.timed("belief", Belief, mrf, **config.knobs.lbp.kwargs())
        self._tracker: GainTracker | None = None
        self.observed: list[int] = []
        self.classes: list[int] = []
        self.observed_set: set[int] = set()
        self.covered: set[int] = set()
        self.position_xy = self.home_xy
        self.position_plot = field.home
        self.path: list[tuple[float, float]] = [self.home_xy]
        self.replans = 0
        self.fallbacks = 0
        self.past_coverage = False
        self.home_legs_m = 0.0
        """Metres of home -> plot -> home over the plots observed (a flight model's count)."""
        self.gains_dirty = False
        self.camera = load_camera(config.camera)
        self.level = 0
        self.pictures = 0
        self.read_at = np.zeros((self.camera.n_levels, field.n_plots), dtype=bool)
        """Which plots were read from which level (a second reading from a level tells nothing new)."""
        self._picture_gains: np.ndarray | None = None

    # ------------------------------------------------------------------ views for strategies
    @property
    def home_xy(self) -> tuple[float, float]:
        """Where the way home ends: the vehicle's home (an autopilot's HOME_POSITION once known, where
        its RTL lands; the home plot's centre for the kinematic UAV and before that)."""
        return self.vehicle.home_xy

    @property
    def energy_m(self) -> float:
        """Energy spent so far, metres (a resumed vehicle takes up the journal's odometers)."""
        return self.vehicle.energy_m

    @property
    def budget_left_m(self) -> float:
        """Energy left before the budget, metres; the way home is still to be paid from it."""
        return self.config.budget_m - self.energy_m

    def way_home_m(self, xy: tuple[float, float] | None = None) -> float:
        """Energy the budget checks keep for the way home from ``xy`` (default: here), priced by the
        mission's movement in the wind it knows (the forecast, then the vehicle's estimate): in gusts
        with the along-track gust :data:`~uavmap.movement.GUST_Z` standard deviations against it
        (:meth:`~uavmap.movement.Movement.reserve_cost`); without gusts, and in still air, exactly
        its cost."""
        return self.move.reserve_cost(self.position_xy if xy is None else xy, self.home_xy)

    def gains(self) -> np.ndarray:
        """Current expected quality gains (``-inf`` on observed plots).

        Gains are brought up to date lazily, when a strategy asks: the planning strategy asks once
        per episode (the paper's "recalculateQGains" on replanning), greedy ones at every step.
        """
        if self._tracker is None:
            g = self.config.knobs.gains
            self._tracker = self.timed("gains", GainTracker, self.belief, self.config.radius_m,
                                       workers=None,  # threads on large sweeps (same gains)
                                       window_m=g.window_m, rule=g.rule, form=g.form)
        elif self.gains_dirty:
            self.timed("gains", self._tracker.update)
        self.gains_dirty = False
        return self._tracker.gains

    def picture_gains(self) -> np.ndarray:
        """``(levels, N)`` expected gains of a picture over each plot from each level (noisy cameras)."""
        if self._picture_gains is None:
            from uavmap.pictures import picture_gains

            self._picture_gains = self.timed("gains", picture_gains, self.belief, self.camera,
                                             seen=self.read_at)
        return self._picture_gains

    def level_cost(self, to_level: int, from_level: int | None = None) -> float:
        """Metres of flight a climb or descent from ``from_level`` (default: the current one) costs."""
        return self.camera.altitude_cost(self.level if from_level is None else from_level, to_level)

    @property
    def all_covered(self) -> bool:
        """Every plot observed or next to an observed one (the paper's end of sampling)."""
        return len(self.covered) >= self.field.n_plots

    # ------------------------------------------------------------------ bookkeeping
    def timed(self, phase: str, fn: Callable[..., T], *args: Any, **kw: Any) -> T:
        """Call ``fn`` and add its wall time to ``phase``."""
        t = time.perf_counter()
        try:
            return fn(*args, **kw)
        finally:
            self.timings[phase] += time.perf_counter() - t

    def log(self, event: str, **data: Any) -> None:
        """Write an event to the journal if there is one."""
        if self.journal is not None:
            self.journal.write(event, **data)

    def fallback(self, reason: str) -> None:
        """Record that a strategy fell back to something simpler."""
        self.fallbacks += 1
        self.log("fallback", reason=reason)

    def record_picture(self, level: int, readings: list[tuple[int, int]]) -> None:
        """Put a picture's readings (plot, class read) into the belief as soft evidence.

        A plot already read from this level is skipped: the camera reads it the same again
        (:mod:`uavmap.camera`, "Repeated pictures"), so it is no new evidence.
        """
        conf = self.camera.confusion(level, self.belief.mrf.n_classes)
        fresh = [(p, o) for p, o in readings if not self.read_at[level, p]]
        self.read_at[level, [p for p, _ in fresh]] = True
        self.timed("belief", self.belief.observe_likelihoods, [(p, conf[:, o]) for p, o in fresh])
        self.gains_dirty = True
        self._picture_gains = None
        self.pictures += 1
        for p, o in readings:
            if p not in self.observed_set:
                self.observed.append(p)
                self.classes.append(o)
                self.observed_set.add(p)
                self.covered.add(p)

    def record_observation(self, plot: int, cls: int) -> None:
        """Put an observation into the belief and the gains (also used to replay a journal)."""
        self.timed("belief", self.belief.observe, plot, cls)
        self.gains_dirty = True
        self._picture_gains = None
        self.read_at[0, plot] = True
        self.observed.append(plot)
        self.classes.append(cls)
        self.observed_set.add(plot)
        self.covered.add(plot)
        self.covered.update(int(q) for q in self.field.neighbours[plot])
        self.home_legs_m += 2.0 * self.move.cost(self.home_xy, (float(self.field.centers[plot][0]),
                                                                float(self.field.centers[plot][1])))

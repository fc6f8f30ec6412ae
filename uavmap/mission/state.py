"""The executor's view of a mission in flight: belief, gains, position, budget, what is observed."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

from uavmap.belief import Belief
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
        self.move = Movement(field, config.movement)
        self.vehicle = vehicle
        self.obs_cost_m = obs_cost_m
        self.journal = journal
        self.timings = dict.fromkeys(PHASES, 0.0)
        self.belief = self.timed("belief", Belief, mrf)
        self._tracker: GainTracker | None = None
        self.observed: list[int] = []
        self.classes: list[int] = []
        self.observed_set: set[int] = set()
        self.covered: set[int] = set()
        hx, hy = field.centers[field.home]
        self.home_xy = (float(hx), float(hy))
        self.position_xy = self.home_xy
        self.position_plot = field.home
        self.path: list[tuple[float, float]] = [self.home_xy]
        self.replans = 0
        self.fallbacks = 0
        self.past_coverage = False
        self.gains_dirty = False

    # ------------------------------------------------------------------ views for strategies
    @property
    def energy_m(self) -> float:
        """Energy spent so far, metres (a resumed vehicle takes up the journal's odometers)."""
        return self.vehicle.energy_m

    @property
    def budget_left_m(self) -> float:
        """Energy left before the budget, metres; the way home is still to be paid from it."""
        return self.config.budget_m - self.energy_m

    def gains(self) -> np.ndarray:
        """Current expected quality gains (``-inf`` on observed plots).

        Gains are brought up to date lazily, when a strategy asks: the planning strategy asks once
        per episode (the paper's "recalculateQGains" on replanning), greedy ones at every step.
        """
        if self._tracker is None:
            self._tracker = self.timed("gains", GainTracker, self.belief, self.config.radius_m)
        elif self.gains_dirty:
            self.timed("gains", self._tracker.update)
        self.gains_dirty = False
        return self._tracker.gains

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

    def record_observation(self, plot: int, cls: int) -> None:
        """Put an observation into the belief and the gains (also used to replay a journal)."""
        self.timed("belief", self.belief.observe, plot, cls)
        self.gains_dirty = True
        self.observed.append(plot)
        self.classes.append(cls)
        self.observed_set.add(plot)
        self.covered.add(plot)
        self.covered.update(int(q) for q in self.field.neighbours[plot])

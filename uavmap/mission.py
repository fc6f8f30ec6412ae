"""A mission, end to end: the executor that flies a strategy's episodes and keeps the belief.

The loop is the paper's Algorithm 1 (choose goals, plan, execute) with Algorithm 2 inside
(after each observation: update the belief, add |observed - expected| to the accumulated error and
replan when it exceeds the threshold). It ends when no step fits the remaining budget (after the
reserve to fly home), when every plot is observed or covered, or at ``stop_at``; then the vehicle
flies home. Every event goes to the journal as it happens, so :func:`resume_mission` can finish a
mission that was killed.

Examples
--------
>>> from uavmap.mission import MissionConfig, run_mission
>>> result = run_mission(MissionConfig(strategy="greedy", stop_at=0.02))  # doctest: +SKIP
>>> result.ces  # doctest: +SKIP
"""

from __future__ import annotations

import hashlib
import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from dataclasses import field as dc_field
from dataclasses import fields as dc_fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field, load_field
from uavmap.journal import Journal, read_journal
from uavmap.metrics import Checkpoint, CheckpointClock, score_map
from uavmap.strategies import (
    STRATEGIES,
    Episode,
    GreedyStrategy,
    PlanningStrategy,
    RandomStrategy,
    StaticStrategy,
    Step,
    Strategy,
    plot_xy,
    travel_cost,
    travel_path,
)
from uavmap.vehicle import Sensor, Vehicle

if TYPE_CHECKING:
    from uavmap.gains import GainTracker

T = TypeVar("T")

COST_MODELS = {"paper": None, "hover": 20.0}
"""Observation cost per cost model, metres: ``paper`` is 1.2 plot sides (set from the field)."""

PHASES = ("belief", "gains", "planning", "flight")

COVERAGE_RULE = ("planning", "greedy-constrained")
"""Strategies that treat an observed plot's neighbours as covered, and so end once all is covered."""


@dataclass
class MissionConfig:
    """Everything that defines a mission; journaled so a mission can be resumed or repeated.

    Parameters
    ----------
    model : str
        A preset (``M1``, ``M2``), a model TOML file or a ``.uai`` file.
    field : str, optional
        A field TOML file to put a preset model on (default: the paper's field).
    seed : int
        Seed of the ground-truth map (Gibbs-sampled from the model) and of random choices.
    strategy : str
        One of :data:`uavmap.strategies.STRATEGIES`.
    planner : str
        Engine name for the planning strategy (``siw``, ``fast-downward``, ``auto``, ...).
    movement : str
        ``direct`` (straight lines between plots) or ``grid`` (4-neighbour moves).
    budget_m : float
        Energy budget in metres of flight, home reserve included (``inf`` for none).
    cost_model : str
        ``paper`` (observe = 1.2 plot sides) or ``hover`` (observe = 20 m).
    obs_cost_m : float, optional
        Observation cost overriding the cost model.
    n_goals : int, optional
        Goals per planning episode (default 5 % of the plots).
    threshold : float
        Replanning threshold per goal (see :class:`uavmap.strategies.PlanningStrategy`).
    radius_m : float
        Radius of the expected quality gain (Eq. 4).
    stop_at : float, optional
        End once this share of the plots has been observed.
    use_budget : bool
        Keep sampling past coverage while the budget lasts.
    planner_timeout_s : float
        Time limit of one planner call.
    """

    model: str = "M1"
    field: str | None = None
    seed: int = 0
    strategy: str = "planning"
    planner: str = "siw"
    movement: str = "direct"
    budget_m: float = 4500.0
    cost_model: str = "paper"
    obs_cost_m: float | None = None
    n_goals: int | None = None
    threshold: float = 0.6
    radius_m: float = 12.0
    stop_at: float | None = None
    use_budget: bool = False
    planner_timeout_s: float = 10.0

    def validate(self) -> None:
        """Refuse values no mission can run with, naming the field at fault."""
        if self.strategy not in STRATEGIES:
            raise InputError(f"unknown strategy {self.strategy!r} (choose from {', '.join(STRATEGIES)})",
                             field="--strategy")
        if self.movement not in ("direct", "grid"):
            raise InputError(f"unknown movement {self.movement!r} (direct or grid)", field="--movement")
        if self.cost_model not in COST_MODELS:
            raise InputError(f"unknown cost model {self.cost_model!r} (paper or hover)",
                             field="--cost-model")
        if not self.budget_m >= 0:
            raise InputError(f"budget must be >= 0, got {self.budget_m}", field="--budget")
        if self.obs_cost_m is not None and not self.obs_cost_m >= 0:
            raise InputError(f"observation cost must be >= 0, got {self.obs_cost_m}", field="--obs-cost")
        if not self.threshold >= 0:
            raise InputError(f"threshold must be >= 0, got {self.threshold}", field="--threshold")
        if self.stop_at is not None and not 0 < self.stop_at <= 1:
            raise InputError(f"stop-at must be in (0, 1], got {self.stop_at}", field="--stop-at")
        if not self.radius_m >= 0:
            raise InputError(f"radius must be >= 0, got {self.radius_m}", field="--radius")

    def to_json(self) -> dict[str, Any]:
        """Plain JSON (``inf`` budget as the string ``"inf"``)."""
        d = asdict(self)
        if math.isinf(d["budget_m"]):
            d["budget_m"] = "inf"
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> MissionConfig:
        """Inverse of :meth:`to_json`; unknown keys are ignored (journals of newer versions)."""
        known = {f.name for f in dc_fields(cls)}
        kw = {k: v for k, v in d.items() if k in known}
        if kw.get("budget_m") == "inf":
            kw["budget_m"] = math.inf
        return cls(**kw)


@dataclass
class MissionResult:
    """What a mission did and how good its map is."""

    config: MissionConfig
    field: Field
    truth: np.ndarray
    estimate: np.ndarray
    marginals: np.ndarray
    observed: list[int]
    classes: list[int]
    path: list[tuple[float, float]]
    distance_m: float
    flown_m: float
    replans: int
    eps_per_plot: float
    ces: float
    prior_eps_per_plot: float
    prior_ces: float
    checkpoints: list[Checkpoint]
    trace: list[tuple[float, float, float]]
    timings: dict[str, float]
    stop_reason: str
    fallbacks: int
    obs_cost_m: float
    model_name: str
    n_goals: int
    uncertainty: np.ndarray = dc_field(repr=False, default_factory=lambda: np.zeros(0))

    @property
    def sampled(self) -> float:
        """Share of the plots observed."""
        return len(self.observed) / self.field.n_plots

    def to_json(self) -> dict[str, Any]:
        """The ``--json`` form of the issue, plus timings, stop reason and trace."""
        budget: float | str = self.config.budget_m
        return {
            "strategy": self.config.strategy,
            "model": self.model_name,
            "seed": self.config.seed,
            "planner": self.config.planner if self.config.strategy == "planning" else None,
            "movement": self.config.movement,
            "cost_model": self.config.cost_model,
            "obs_cost_m": self.obs_cost_m,
            "n_plots": self.field.n_plots,
            "observed": len(self.observed),
            "sampled": round(self.sampled, 4),
            "distance_m": round(self.distance_m, 2),
            "flown_m": round(self.flown_m, 2),
            "budget_m": "inf" if isinstance(budget, float) and math.isinf(budget) else budget,
            "replans": self.replans,
            "fallbacks": self.fallbacks,
            "eps_per_plot": round(self.eps_per_plot, 4),
            "ces": round(self.ces, 4),
            "prior": {"eps_per_plot": round(self.prior_eps_per_plot, 4), "ces": round(self.prior_ces, 4)},
            "checkpoints": [c.to_json() for c in self.checkpoints],
            "timings": {k: round(v, 4) for k, v in self.timings.items()},
            "stop_reason": self.stop_reason,
            "observed_plots": list(self.observed),
            "trace": [[round(d, 2), round(e, 4), round(c, 4)] for d, e, c in self.trace],
        }


class MissionState:
    """The executor's view of a mission in flight; what strategies read to decide.

    Strategies read ``field``, ``belief``, ``gains()``, ``observed_set``, ``covered``,
    ``position_xy``/``position_plot``, ``budget_left_m`` and ``config``; only the executor writes.
    """

    def __init__(self, config: MissionConfig, field: Field, mrf: Any, vehicle: Vehicle,
                 obs_cost_m: float, journal: Journal | None) -> None:
        from uavmap.belief import Belief

        self.config = config
        self.field = field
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
        self.energy_offset_m = 0.0
        self.distance_offset_m = 0.0
        self.path: list[tuple[float, float]] = [self.home_xy]
        self.replans = 0
        self.fallbacks = 0
        self.past_coverage = False
        self.gains_dirty = False

    # ------------------------------------------------------------------ views for strategies
    @property
    def energy_m(self) -> float:
        """Energy spent so far, metres (across a resume)."""
        return self.energy_offset_m + self.vehicle.energy_m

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
            from uavmap.gains import GainTracker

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


def obs_cost_for(config: MissionConfig, field: Field) -> float:
    """The observation cost in metres under the mission's cost model."""
    if config.obs_cost_m is not None:
        return float(config.obs_cost_m)
    fixed = COST_MODELS[config.cost_model]
    return 1.2 * field.plot_size if fixed is None else fixed


def load_mission_model(config: MissionConfig) -> tuple[Field, Any]:
    """The field and the MRF of a mission configuration."""
    from uavmap.mrf import load_model

    field = load_field(config.field) if config.field else None
    mrf = load_model(config.model, field=field)
    if mrf.field is None:
        raise InputError("this model has no field geometry; give --field FILE with a [field] table "
                         f"of {mrf.n_vars} plots", config.model)
    return mrf.field, mrf


def truth_map(mrf: Any, seed: int) -> np.ndarray:
    """The ground-truth map of a mission: one Gibbs sample of the model, reproducible by seed."""
    from uavmap.sampling import sample_maps

    return np.asarray(sample_maps(mrf, 1, seed)[0], dtype=np.int64)


def make_strategy(config: MissionConfig, field: Field, obs_cost_m: float,
                  planner: Any | None = None) -> Strategy:
    """The strategy object a configuration names."""
    if config.strategy == "planning":
        if planner is None:
            from uavmap.planning import Planner

            planner = Planner(field, engine=config.planner, movement=config.movement,
                              obs_cost_m=obs_cost_m, timeout_s=config.planner_timeout_s)
        return PlanningStrategy(planner, n_goals_for(config, field), config.threshold)
    if config.strategy in ("greedy", "greedy-constrained"):
        return GreedyStrategy(constrained=config.strategy == "greedy-constrained")
    if config.strategy == "static":
        return StaticStrategy()
    return RandomStrategy()


def n_goals_for(config: MissionConfig, field: Field) -> int:
    """Goals per episode: the configured number, or 5 % of the plots (21 of 425)."""
    n = config.n_goals if config.n_goals is not None else max(1, round(0.05 * field.n_plots))
    if not 1 <= n <= field.n_plots:
        raise InputError(f"n must be between 1 and the {field.n_plots} plots, got {n}", field="--n")
    return n


class Executor:
    """Flies episodes, observes, updates the belief, keeps the metrics; strategy-agnostic."""

    def __init__(self, state: MissionState, strategy: Strategy, sensor: Sensor, truth: np.ndarray,
                 progress: Callable[[MissionState], None] | None = None) -> None:
        self.m = state
        self.strategy = strategy
        self.sensor = sensor
        self.truth = truth
        self.progress = progress
        self.clock = CheckpointClock(state.field.n_plots)
        self.checkpoints: list[Checkpoint] = []
        self.trace: list[tuple[float, float, float]] = []
        self.stop_at_count = (None if state.config.stop_at is None
                              else int(round(state.config.stop_at * state.field.n_plots)))
        self.stop_reason = ""

    # ------------------------------------------------------------------ metrics
    def measure(self) -> None:
        """Trace point after an observation, and a checkpoint at each 5 % of plots observed."""
        score = score_map(self.m.belief.mpm(), self.truth)
        self.trace.append((self.m.energy_m, score.eps_per_plot, score.ces))
        frac = self.clock.due(len(self.m.observed))
        if frac is not None and not any(c.observed == len(self.m.observed) for c in self.checkpoints):
            cp = Checkpoint(frac, len(self.m.observed), score.eps_per_plot, score.ces,
                            self.m.energy_m, self.m.replans)
            self.checkpoints.append(cp)
            self.m.log("checkpoint", **cp.to_json())

    # ------------------------------------------------------------------ the loop
    def done(self) -> str:
        """Why the mission should stop now, or ``""``."""
        m = self.m
        if len(m.observed) >= m.field.n_plots:
            return "every plot observed"
        if self.stop_at_count is not None and len(m.observed) >= self.stop_at_count:
            return f"stop-at {m.config.stop_at:g} reached"
        if m.all_covered and not m.config.use_budget and m.config.strategy in COVERAGE_RULE:
            return "every plot observed or covered"
        return ""

    def run(self, pending: tuple[Episode, int, float] | None = None) -> None:
        """Fly until done; ``pending`` resumes an episode at a step with its accumulated error."""
        m = self.m
        if not m.observed:
            self.measure()
        while not (reason := self.done()):
            if pending is not None:
                episode, start, eps = pending
                pending = None
            else:
                chosen = self.strategy.next_episode(m)
                if chosen is None:
                    reason = "no step fits the remaining budget" if self.any_plot_left() else \
                        "nothing left worth observing"
                    break
                episode, start, eps = chosen, 0, 0.0
                if m.config.strategy == "planning" and episode.source != "greedy-fallback":
                    m.replans += 1
                m.log("episode", source=episode.source, goals=episode.goals,
                      steps=[[s.kind, s.plot] for s in episode.steps],
                      expected={str(k): v for k, v in episode.expected.items()},
                      replan_after=episode.replan_after, replans=m.replans, info=episode.info)
            outcome = self.fly(episode, start, eps)
            if outcome == "stuck":
                reason = "no step fits the remaining budget"
                break
        self.stop_reason = reason or self.done()

    def any_plot_left(self) -> bool:
        """Whether unobserved plots remain (so stopping was the budget's doing)."""
        return len(self.m.observed) < self.m.field.n_plots

    def fly(self, episode: Episode, start: int, eps: float) -> str:
        """Fly an episode from step ``start``; returns ``done``, ``replan``, ``stop`` or ``stuck``."""
        m = self.m
        flown_any = False
        for i in range(start, len(episode.steps)):
            step = episode.steps[i]
            if step.kind == "goto":
                if not self.goto(step, i):
                    return "stuck" if not flown_any else "replan"
                flown_any = True
            elif step.kind == "observe":
                if step.plot in m.observed_set:
                    continue
                if m.position_plot != step.plot:
                    if not self.goto(Step("goto", step.plot), i):
                        return "stuck" if not flown_any else "replan"
                back = travel_cost(m.field, m.config.movement, m.position_xy, m.home_xy)
                if m.obs_cost_m + back > m.budget_left_m + 1e-6:
                    return "stuck"
                flown_any = True
                m.timed("flight", m.vehicle.observe, m.obs_cost_m)
                cls = m.timed("flight", self.sensor.read, *m.vehicle.position())
                m.record_observation(step.plot, cls)
                expected = episode.expected.get(step.plot, cls)
                eps += abs(cls - expected)
                m.log("observation", step=i, plot=step.plot, cls=cls, expected=expected,
                      eps=round(eps, 4), energy_m=round(m.energy_m, 4),
                      distance_m=round(m.vehicle.distance_m, 4), x=m.position_xy[0], y=m.position_xy[1])
                self.measure()
                if self.progress is not None:
                    self.progress(m)
                if self.done():
                    return "stop"
                if episode.replan_after is not None and eps > episode.replan_after:
                    m.log("replan", reason=f"accumulated error {eps:g} > {episode.replan_after:g}",
                          eps=eps, step=i)
                    return "replan"
        return "done"

    def goto(self, step: Step, index: int) -> bool:
        """Fly to a plot if the budget still allows coming home from it; ``False`` if not."""
        m = self.m
        target = plot_xy(m.field, step.plot)
        legs = travel_path(m.field, m.config.movement, m.position_xy, step.plot)
        cost = sum(travel_cost(m.field, m.config.movement, a, b)
                   for a, b in zip([m.position_xy] + legs, legs))
        back = travel_cost(m.field, m.config.movement, target, m.home_xy)
        if cost + back > m.budget_left_m + 1e-6:
            return False
        for x, y in legs:
            m.timed("flight", m.vehicle.goto, x, y)
            m.path.append((x, y))
        m.position_xy = target
        m.position_plot = step.plot
        m.log("waypoint", step=index, plot=step.plot, x=target[0], y=target[1],
              energy_m=round(m.energy_m, 4), distance_m=round(m.vehicle.distance_m, 4))
        return True


def _sha(a: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(a, dtype=np.int64).tobytes()).hexdigest()[:16]


def run_mission(config: MissionConfig | None = None, *, vehicle: Vehicle | None = None,
                sensor: Sensor | None = None, journal: str | Path | None = None,
                progress: Callable[[MissionState], None] | None = None,
                planner: Any | None = None, truth: np.ndarray | None = None,
                _resume: list[dict[str, Any]] | None = None) -> MissionResult:
    """Fly one mission and return its result.

    Parameters
    ----------
    config : MissionConfig, optional
        The mission (default: the paper's M1 field, seed 0, planning with SIW, 4500 m).
    vehicle : Vehicle, optional
        What flies (default: a :class:`uavmap.vehicle.KinematicVehicle`).
    sensor : Sensor, optional
        What observes (default: a semantic camera on the ground-truth map).
    journal : path, optional
        JSONL journal to append every event to.
    progress : callable, optional
        Called with the mission state after every observation.
    planner : object, optional
        A planner to use instead of building one from ``config.planner`` (tests, custom engines).
    truth : numpy.ndarray, optional
        Ground-truth map (default: Gibbs-sampled from the model with ``config.seed``).
    """
    config = config or MissionConfig()
    config.validate()
    field, mrf = load_mission_model(config)
    n_goals = n_goals_for(config, field)
    obs_cost = obs_cost_for(config, field)
    truth = truth_map(mrf, config.seed) if truth is None else np.asarray(truth, dtype=np.int64)
    if vehicle is None:
        from uavmap.vehicle import KinematicVehicle

        vehicle = KinematicVehicle(field)
    if sensor is None:
        from uavmap.vehicle import SemanticCamera

        sensor = SemanticCamera(field, truth)
    strategy = make_strategy(config, field, obs_cost, planner)
    jr = Journal(journal) if journal is not None else None
    t0 = time.perf_counter()
    try:
        state = MissionState(config, field, mrf, vehicle, obs_cost, jr)
        prior = score_map(state.belief.mpm(), truth)
        ex = Executor(state, strategy, sensor, truth, progress)
        pending = None
        if _resume is None:
            state.log("start", config=config.to_json(), field=field.fingerprint(), model=mrf.name,
                      n_plots=field.n_plots, truth=_sha(truth), obs_cost_m=obs_cost, n_goals=n_goals)
            state.timed("flight", vehicle.start)
        else:
            pending = _replay(state, ex, _resume, strategy)
            state.log("resume", observed=len(state.observed), energy_m=round(state.energy_m, 4))
        cheapest = cheapest_round_trip(state)
        if cheapest > state.budget_left_m + 1e-6:
            ex.stop_reason = (f"budget too small: {state.budget_left_m:g} m left is below the cheapest "
                              f"observation and return ({cheapest:.1f} m)")
            state.log("budget", message=ex.stop_reason)
        else:
            ex.run(pending)
        state.timed("flight", vehicle.return_home)
        state.path.append(state.home_xy)
        state.timings["total"] = time.perf_counter() - t0
        final = score_map(state.belief.mpm(), truth)
        result = MissionResult(
            config=config, field=field, truth=truth, estimate=state.belief.mpm(),
            marginals=state.belief.marginals.copy(), observed=list(state.observed),
            classes=list(state.classes), path=list(state.path), distance_m=state.energy_m,
            flown_m=state.distance_offset_m + vehicle.distance_m,
            replans=state.replans, eps_per_plot=final.eps_per_plot, ces=final.ces,
            prior_eps_per_plot=prior.eps_per_plot, prior_ces=prior.ces,
            checkpoints=ex.checkpoints, trace=ex.trace, timings=dict(state.timings),
            stop_reason=ex.stop_reason, fallbacks=state.fallbacks, obs_cost_m=obs_cost,
            model_name=mrf.name, n_goals=n_goals, uncertainty=state.belief.uncertainty())
        state.log("end", **{k: v for k, v in result.to_json().items() if k not in ("trace",)})
        return result
    finally:
        if jr is not None:
            jr.close()
        vehicle.close()


def cheapest_round_trip(m: MissionState) -> float:
    """Energy of the cheapest observation still possible: fly there, observe, fly home."""
    left = np.array([i for i in range(m.field.n_plots) if i not in m.observed_set], dtype=np.int64)
    if len(left) == 0:
        return 0.0
    c = m.field.centers[left]
    if m.config.movement == "grid":
        go = np.abs(c - m.position_xy).sum(axis=1)
        back = np.abs(c - m.home_xy).sum(axis=1)
    else:
        go = np.hypot(*(c - m.position_xy).T)
        back = np.hypot(*(c - m.home_xy).T)
    return float((go + back).min() + m.obs_cost_m)


def _replay(state: MissionState, ex: Executor, events: list[dict[str, Any]],
            strategy: Strategy) -> tuple[Episode, int, float] | None:
    """Rebuild a mission's state from its journal; returns the episode to finish, if any."""
    episode: Episode | None = None
    next_step, eps, last_pos = 0, 0.0, None
    for e in events:
        kind = e["event"]
        if kind == "episode":
            state.gains()  # the original asked for gains here: same refresh points, same gains
            episode = Episode([Step(k, int(p)) for k, p in e["steps"]], list(e["goals"]),
                              {int(k): int(v) for k, v in e["expected"].items()},
                              e.get("replan_after"), e.get("source", ""), e.get("info", {}))
            state.replans = int(e.get("replans", state.replans))
            next_step, eps = 0, 0.0
        elif kind == "waypoint":
            last_pos = e
            next_step = int(e["step"]) + 1
        elif kind == "observation":
            state.record_observation(int(e["plot"]), int(e["cls"]))
            ex.measure()
            last_pos = e
            next_step, eps = int(e["step"]) + 1, float(e["eps"])
        elif kind == "replan":
            episode = None
        elif kind == "fallback":
            state.fallbacks += 1
        elif kind == "end":
            raise InputError("this mission already ended; nothing to resume")
    if isinstance(strategy, StaticStrategy) and any(e["event"] == "episode" for e in events):
        strategy.done = True
    if last_pos is not None:
        x, y = float(last_pos["x"]), float(last_pos["y"])
        state.position_xy = (x, y)
        state.position_plot = int(last_pos["plot"])
        state.path.append((x, y))
        restore = getattr(state.vehicle, "restore", None)
        if restore is not None:
            restore(x, y, float(last_pos["distance_m"]), float(last_pos["energy_m"]))
        else:
            state.energy_offset_m = float(last_pos["energy_m"])
            state.distance_offset_m = float(last_pos["distance_m"])
            state.timed("flight", state.vehicle.start)
    else:
        state.timed("flight", state.vehicle.start)
    if episode is not None and next_step < len(episode.steps):
        return episode, next_step, eps
    return None


def resume_mission(journal: str | Path, *, expect: dict[str, Any] | None = None,
                   vehicle: Vehicle | None = None, sensor: Sensor | None = None,
                   progress: Callable[[MissionState], None] | None = None,
                   planner: Any | None = None) -> MissionResult:
    """Finish a mission from its journal, appending to it.

    Parameters
    ----------
    journal : path
        A journal written by :func:`run_mission`.
    expect : dict, optional
        Configuration values the caller insists on (``model``, ``field``...): a journal of another
        field or model is refused before anything is written.
    """
    events = read_journal(journal)
    start = events[0]
    config = MissionConfig.from_json(start["config"])
    for key, want in (expect or {}).items():
        if want is not None and getattr(config, key) != want:
            raise InputError(f"journal is from a mission with {key}={getattr(config, key)!r}, "
                             f"not {want!r}", journal)
    field, mrf = load_mission_model(config)
    if field.fingerprint() != start.get("field") or mrf.name != start.get("model"):
        raise InputError("journal is from another field or model than its configuration loads now",
                         journal)
    truth = truth_map(mrf, config.seed)
    if _sha(truth) != start.get("truth"):
        raise InputError("journal's ground-truth map differs from this model's (other seed or model)",
                         journal)
    return run_mission(config, vehicle=vehicle, sensor=sensor, journal=journal, progress=progress,
                       planner=planner, truth=truth, _resume=events)

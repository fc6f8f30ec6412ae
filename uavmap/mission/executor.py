"""A mission, end to end: the executor that flies a strategy's episodes and keeps the belief.

The loop is the paper's Algorithm 1 (choose goals, plan, execute) with Algorithm 2 inside
(after each observation: update the belief, add ``|observed - expected|`` to the accumulated error and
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
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field, load_field
from uavmap.metrics import Checkpoint, CheckpointClock, score_map
from uavmap.mission.config import MissionConfig, n_goals_for, obs_cost_for
from uavmap.mission.journal import Journal, read_journal_lines
from uavmap.mission.result import MissionResult
from uavmap.mission.state import MissionState
from uavmap.mission.strategies import Episode, EpisodePlanner, Step, Strategy, strategy_class
from uavmap.movement import Wind, plot_xy
from uavmap.mrf import PRESETS, PairwiseMRF, preset
from uavmap.readwrite import load_model
from uavmap.readwrite.toml_model import model_table_line
from uavmap.sampling import GibbsSettings, sample_maps
from uavmap.vehicle import Sensor, Vehicle, VehicleSentHome


def load_mission_model(config: MissionConfig) -> tuple[Field, PairwiseMRF]:
    """The field and the MRF of a mission configuration.

    A field file with its own ``[model]`` is flown with that model (``model`` naming the same file);
    another model with it is refused rather than the file's table silently dropped.
    """
    if config.field and Path(config.field).suffix.lower() == ".toml" and \
            Path(config.model).resolve() != Path(config.field).resolve():
        line = model_table_line(config.field)
        if line is not None:
            raise InputError("the field file has its own model: fly it without MODEL (or give the "
                             f"file as MODEL), or remove [model] to put {config.model} on this field",
                             config.field, line, "model")
    field = load_field(config.field) if config.field else None
    params = config.knobs.model.for_preset(config.model) if config.model.upper() in PRESETS else {}
    mrf = preset(config.model, field, **params) if params else load_model(config.model, field=field)
    if mrf.field is None:
        raise InputError("this model has no field geometry; give --field FILE with a [field] table "
                         f"of {mrf.n_vars} plots", config.model)
    return mrf.field, mrf


def truth_map(mrf: PairwiseMRF, seed: int, gibbs: GibbsSettings | None = None) -> np.ndarray:
    """The ground-truth map of a mission: one Gibbs sample of the model, reproducible by seed."""
    g = gibbs or GibbsSettings()
    return np.asarray(sample_maps(mrf, 1, seed, sweeps=g.sweeps, start=g.start)[0], dtype=np.int64)


def make_strategy(config: MissionConfig, field: Field, obs_cost_m: float,
                  planner: EpisodePlanner | None = None) -> Strategy:
    """The strategy object a configuration names (:data:`~uavmap.mission.strategies.STRATEGIES`)."""
    return strategy_class(config.strategy).build(config, field, obs_cost_m, n_goals_for(config, field),
                                                 planner)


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
        self.episode_energy: float | None = None
        """The energy spent when the episode being flown began (its plan's predictions start there)."""
        self.windy = not (state.move.calm and state.config.met_wind() == Wind())
        """Whether wind is in play (forecast or met): then energies are journaled per episode."""
        self.planned_m = 0.0
        """Energy the movement model priced for what was flown (legs, observations, climbs)."""
        self.episodes: list[list[float]] = []
        self._mark = (0.0, 0.0)

    # ------------------------------------------------------------------ metrics
    def measure(self, energy_m: float | None = None) -> None:
        """Trace point after an observation, and a checkpoint at each 5 % of plots observed.

        ``energy_m`` is the energy spent at that point (default: the vehicle's now); a replay passes
        the journal's, so a resumed mission reports the distances it really flew.
        """
        energy = self.m.energy_m if energy_m is None else energy_m
        flight = self.m.config.knobs.flight
        if not flight.is_odometer:
            energy = flight.distance(energy, self.m.vehicle.distance_m, len(self.m.observed),
                                     self.m.home_legs_m)
        score = score_map(self.m.belief.mpm(), self.truth)
        self.trace.append((energy, score.eps_per_plot, score.ces))
        frac = self.clock.due(len(self.m.observed))
        if frac is not None and not any(c.observed == len(self.m.observed) for c in self.checkpoints):
            cp = Checkpoint(frac, len(self.m.observed), score.eps_per_plot, score.ces,
                            energy, self.m.replans)
            self.checkpoints.append(cp)
            self.m.log("checkpoint", **cp.to_json())

    # ------------------------------------------------------------------ the loop
    def done(self) -> str:
        """Why the mission should stop now, or ``""``."""
        m = self.m
        if len(m.observed) >= m.field.n_plots and m.camera.is_plot:
            return "every plot observed"  # a noisy camera may look again
        if self.stop_at_count is not None and len(m.observed) >= self.stop_at_count:
            return f"stop-at {m.config.stop_at:g} reached"
        if m.all_covered and not m.config.use_budget and self.strategy.coverage_rule:
            return "every plot observed or covered"
        return ""

    def run(self, pending: tuple[Episode, int, float] | None = None) -> None:
        """Fly until done; ``pending`` resumes an episode at a step with its accumulated error."""
        m = self.m
        if not self.trace:
            self.measure()
        self._mark = (self.planned_m, m.energy_m)  # the take-off (or a resume's flight back) is no episode's
        while not (reason := self.done()):
            if pending is not None:
                episode, start, eps = pending
                pending = None
            else:
                t_decide = time.perf_counter()
                chosen = self.strategy.next_episode(m)
                decide_s = time.perf_counter() - t_decide
                if chosen is None:
                    reason = "no step fits the remaining budget" if self.any_plot_left() else \
                        "nothing left worth observing"
                    break
                episode, start, eps = chosen, 0, 0.0
                self.record_episode_energy()
                if self.strategy.counts_replans and not episode.fallback:
                    m.replans += 1
                m.log("episode", source=episode.source, goals=episode.goals,
                      steps=[[s.kind, s.plot] + ([s.level] if s.level else []) for s in episode.steps],
                      expected={str(k): v for k, v in episode.expected.items()},
                      replan_after=episode.replan_after, replans=m.replans, info=episode.info,
                      seconds=round(decide_s, 4))
            try:
                outcome = self.fly(episode, start, eps)
            except VehicleSentHome as e:  # e.g. the battery reserve: landed at home, a normal end
                reason = f"the vehicle went home: {e}"
                break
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
        if start == 0 or self.episode_energy is None:
            self.episode_energy = m.energy_m
        for i in range(start, len(episode.steps)):
            step = episode.steps[i]
            if step.kind == "goto":
                if not self.goto(step, i):
                    return "stuck" if not flown_any else "replan"
                flown_any = True
                if self.wind_changed(i) or self.energy_departs(episode, i):
                    return "replan"
            elif step.kind == "observe" and not m.camera.is_plot:
                reading = self.take_picture(step, i, eps, episode)
                if reading is None:
                    return "stuck" if not flown_any else "replan"
                flown_any = True
                eps += reading
                verdict = self.after_reading(episode, eps, i)
                if verdict:
                    return verdict
            elif step.kind == "observe":
                if step.plot in m.observed_set:
                    continue
                if m.position_plot != step.plot:
                    if not self.goto(Step("goto", step.plot), i):
                        return "stuck" if not flown_any else "replan"
                back = m.way_home_m()
                cost = m.obs_cost_m if step.cost_m is None else step.cost_m  # what the plan's domain charges
                if cost + back > m.budget_left_m + 1e-6:
                    return "stuck"
                flown_any = True
                m.timed("flight", m.vehicle.observe, cost)
                self.planned_m += cost
                cls = m.timed("flight", self.sensor.read, *m.vehicle.position())
                m.record_observation(step.plot, cls)
                expected = episode.expected.get(step.plot, cls)
                eps += abs(cls - expected)
                m.log("observation", step=i, plot=step.plot, cls=cls, expected=expected,
                      eps=eps, energy_m=m.energy_m, distance_m=m.vehicle.distance_m,
                      x=m.position_xy[0], y=m.position_xy[1])  # full precision: a resume restores them
                self.measure()
                verdict = self.after_reading(episode, eps, i)
                if verdict:
                    return verdict
                if self.energy_departs(episode, i):
                    return "replan"
        return "done"

    def energy_departs(self, episode: Episode, step: int) -> bool:
        """Whether the energy spent since the episode began departs from its plan's prediction after
        ``step`` by more than the mission's ``energy_threshold`` (journaled as a replan)."""
        plan = episode.energy_plan
        if plan is None or step >= len(plan) or self.episode_energy is None:
            return False
        spent = self.m.energy_m - self.episode_energy
        expect = plan[step]
        if abs(spent - expect) <= self.m.config.energy_threshold * expect + 1.0:
            return False
        self.m.log("replan", reason=f"energy {spent:.1f} m spent where the plan predicts {expect:.1f} m",
                   step=step, energy_m=self.m.energy_m, predicted_m=round(expect, 3))
        return True

    def after_reading(self, episode: Episode, eps: float, step: int) -> str:
        """After an observation or picture: ``stop`` if the mission is done, ``replan`` if the
        accumulated error since the plan exceeds its threshold (journaled), else ``""``."""
        m = self.m
        if self.progress is not None:
            self.progress(m)
        if self.done():
            return "stop"
        if episode.replan_after is not None and eps > episode.replan_after:
            m.log("replan", reason=f"accumulated error {eps:g} > {episode.replan_after:g}",
                  eps=eps, step=step)
            return "replan"
        return ""

    # ------------------------------------------------------------------ wind
    def wind_changed(self, step: int) -> bool:
        """Whether the vehicle's wind estimate moved more than ``wind_replan_mps`` (vector difference)
        from the wind the costs are priced in; if so the mission's movement takes the estimate (every
        budget check from now on prices legs in it) and, for a strategy whose episodes are plans
        (:attr:`~uavmap.mission.strategies.Strategy.counts_replans`), the replan is journaled and
        ``True`` returned; the others (greedy, static, random) fly on."""
        m = self.m
        est = m.vehicle.wind_estimate()
        limit = m.config.wind_replan_mps
        if est is None or not math.isfinite(limit):
            return False
        (ax, ay), (bx, by) = m.move.wind_xy, m.move.with_wind(est).wind_xy
        change = math.hypot(ax - bx, ay - by)
        if change <= limit:
            return False
        old = m.move.wind.label()
        m.move = m.move.with_wind(Wind(est.speed_mps, est.from_deg, m.move.wind.gust_mps))  # forecast gusts
        why = f"wind estimate {m.move.wind.label()} differs from {old} by {change:.2f} m/s > {limit:g} m/s"
        if not self.strategy.counts_replans:
            m.log("wind", reason=why, wind=m.move.wind.label(), step=step)
            return False
        m.log("replan", reason=why, wind=m.move.wind.label(), step=step)
        return True

    def record_episode_energy(self, final: bool = False) -> None:
        """Close the energy record of the episode flown since the last mark (in wind only): the energy
        the movement model priced for it against the energy the vehicle spent, journaled."""
        m = self.m
        planned, flown = self.planned_m - self._mark[0], m.energy_m - self._mark[1]
        self._mark = (self.planned_m, m.energy_m)
        if not self.windy or (planned == 0 and flown == 0):
            return
        self.episodes.append([round(planned, 3), round(flown, 3)])
        m.log("energy", planned_m=round(planned, 3), flown_m=round(flown, 3), home=final,
              wind=m.move.wind.label())

    def wind_summary(self) -> dict[str, Any] | None:
        """The ``wind`` entry of the summary (``None`` in calm air)."""
        if not self.windy:
            return None
        c = self.m.config
        planned, flown = sum(p for p, _ in self.episodes), sum(f for _, f in self.episodes)
        return {"forecast": c.forecast()[0].label(), "met": c.met_wind().label(),
                "estimate": self.m.move.wind.label(), "airspeed_mps": c.forecast()[1],
                "planned_m": round(planned, 3), "flown_m": round(flown, 3),
                "episodes": self.episodes}

    def take_picture(self, step: Step, index: int, eps: float, episode: Episode) -> float | None:
        """Climb or descend to the step's level, take a picture, put its readings into the belief.

        The vehicle flies the climb and charges it by the camera's climb rule (the one the budget
        check here and the planner use). Returns the centre plot's ``|read - expected|`` class error, or
        ``None`` if it does not fit the budget (after the way home).
        """
        m = self.m
        if m.position_plot != step.plot and not self.goto(Step("goto", step.plot), index):
            return None
        cost = m.obs_cost_m + m.level_cost(step.level)
        back = m.way_home_m()
        if cost + back > m.budget_left_m + 1e-6:
            return None
        if step.level != m.level:
            m.timed("flight", m.vehicle.goto, *m.position_xy, level_alt(m, step.level))
        m.timed("flight", m.vehicle.observe, m.obs_cost_m)
        self.planned_m += cost
        m.level = step.level
        readings = m.timed("flight", self.sensor.picture, *m.vehicle.position(), step.level)  # type: ignore[attr-defined]
        m.record_picture(step.level, readings)
        read = dict(readings).get(step.plot, 0)
        expected = episode.expected.get(step.plot, read)
        m.log("observation", step=index, plot=step.plot, level=step.level, cls=read,
              expected=expected, eps=round(eps + abs(read - expected), 4),
              readings=[[p, o] for p, o in readings], energy_m=round(m.energy_m, 4),
              distance_m=round(m.vehicle.distance_m, 4), x=m.position_xy[0], y=m.position_xy[1],
              alt=round(m.vehicle.altitude_m(), 2))
        self.measure()
        return float(abs(read - expected))

    def goto(self, step: Step, index: int) -> bool:
        """Fly to a plot if the budget still allows coming home from it; ``False`` if not."""
        m = self.m
        target = plot_xy(m.field, step.plot)
        legs = m.move.path(m.position_xy, step.plot)
        cost = m.move.path_cost(m.position_xy, step.plot)
        back = m.way_home_m(target)
        if not math.isfinite(cost + back):
            m.log("refused", step=index, plot=step.plot, wind=m.move.wind.label(),
                  reason=f"the leg to plot {step.plot} or the way home cannot be flown in the wind "
                         f"({m.move.wind.label()} against {m.move.airspeed_mps:g} m/s airspeed)")
            return False
        if cost + back > m.budget_left_m + 1e-6:
            return False
        self.planned_m += cost
        for x, y in legs:
            m.timed("flight", m.vehicle.goto, x, y)
            m.path.append((x, y))
        m.position_xy = target
        m.position_plot = step.plot
        m.log("waypoint", step=index, plot=step.plot, x=target[0], y=target[1],
              energy_m=m.energy_m, distance_m=m.vehicle.distance_m)
        return True


def level_alt(m: MissionState, level: int | None = None) -> float | None:
    """Height above home of a camera level (default the present one); ``None`` for the plot camera,
    whose missions fly the vehicle's own height."""
    if m.camera.is_plot:
        return None
    return m.camera.levels[m.level if level is None else level].altitude_m


def _take_off(m: MissionState) -> None:
    """Start the vehicle at the present level's height; the mission starts from the vehicle's home."""
    m.vehicle.climb = m.camera.climb  # the vehicle charges climbs as the planner budgets them
    m.timed("flight", m.vehicle.start, level_alt(m))
    home = m.home_xy
    plot = m.field.plot_at(*home)
    m.position_xy = home
    m.position_plot = plot if plot is not None else m.position_plot
    m.path[0] = home


def _sha(a: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(a, dtype=np.int64).tobytes()).hexdigest()[:16]


def run_mission(config: MissionConfig | None = None, *, vehicle: Vehicle | None = None,
                sensor: Sensor | None = None, journal: str | Path | None = None,
                progress: Callable[[MissionState], None] | None = None,
                planner: EpisodePlanner | None = None, truth: np.ndarray | None = None,
                replace_journal: bool = False,
                problems: str | Path | None = None,
                _resume: list[tuple[int, dict[str, Any]]] | None = None) -> MissionResult:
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
    replace_journal : bool
        A finished mission's journal at ``journal`` is kept as ``NAME.N.jsonl`` and a new one begun
        (default: refused, see :class:`~uavmap.mission.journal.Journal`).
    problems : path, optional
        A folder to write every episode's planning problem into (strategies that plan in a PDDL
        domain: ``domain.pddl`` and ``NNNN.pddl``, named in the journal).
    """
    config = config or MissionConfig()
    config.validate()
    field, mrf = load_mission_model(config)
    n_goals = n_goals_for(config, field)
    obs_cost = obs_cost_for(config, field)
    truth = truth_map(mrf, config.seed, config.knobs.gibbs) if truth is None else \
        np.asarray(truth, dtype=np.int64)
    if vehicle is None:
        from uavmap.vehicle import KinematicVehicle

        vehicle = KinematicVehicle(field, **wind_kw(config))
    if sensor is None:
        sensor = default_sensor(config, field, truth, mrf.n_classes)
    strategy = make_strategy(config, field, obs_cost, planner)
    if problems is not None and hasattr(strategy, "keep_problems"):
        strategy.keep_problems(problems)
    jr = Journal(journal, fresh=_resume is None, replace=replace_journal) if journal is not None else None
    t0 = time.perf_counter()
    try:
        state = MissionState(config, field, mrf, vehicle, obs_cost, jr)
        prior = score_map(state.belief.mpm(), truth)
        ex = Executor(state, strategy, sensor, truth, progress)
        pending, sent_home = None, ""
        if _resume is None:
            state.log("start", config=config.to_json(), field=field.fingerprint(), model=mrf.name,
                      n_plots=field.n_plots, truth=_sha(truth), obs_cost_m=round(obs_cost, 6),
                      n_goals=n_goals)
            _take_off(state)
        else:
            state.journal = None  # a replay re-derives what the journal holds: it writes nothing
            try:
                pending = _replay(state, ex, _resume, strategy, journal)
            except VehicleSentHome as e:  # e.g. the battery reserve on the flight back: a normal end
                sent_home = f"the vehicle went home: {e}"
            finally:
                state.journal = jr
            state.log("resume", observed=len(state.observed), energy_m=state.energy_m)
            logged = {e.get("observed") for _, e in _resume if e["event"] == "checkpoint"}
            for cp in ex.checkpoints:  # a kill between an observation and its checkpoint event
                if cp.observed not in logged:
                    state.log("checkpoint", **cp.to_json())
        cheapest = cheapest_round_trip(state)
        # the mission's first check only: once it has flown, the loop says why it stops, as the
        # uninterrupted mission's did (a kill after the last observation must end the same way)
        flown = _resume is not None and any(e["event"] in ("waypoint", "observation") for _, e in _resume)
        if sent_home:
            ex.stop_reason = sent_home
        elif not flown and cheapest > state.budget_left_m + 1e-6:
            ex.stop_reason = (f"budget too small: {state.budget_left_m:g} m left is below the cheapest "
                              f"observation and return ({cheapest:.1f} m)")
            state.log("budget", message=ex.stop_reason)
        else:
            ex.run(pending)
        ex.record_episode_energy()
        ex.planned_m += state.move.cost(state.position_xy, state.home_xy)
        state.timed("flight", vehicle.return_home)
        ex.record_episode_energy(final=True)
        state.path.append(state.home_xy)
        state.timings["total"] = time.perf_counter() - t0
        final = score_map(state.belief.mpm(), truth)
        result = MissionResult(
            config=config, field=field, truth=truth, estimate=state.belief.mpm(),
            marginals=state.belief.marginals.copy(), observed=list(state.observed),
            classes=list(state.classes), path=list(state.path), distance_m=state.energy_m,
            flown_m=vehicle.distance_m,
            replans=state.replans, eps_per_plot=final.eps_per_plot, ces=final.ces,
            prior_eps_per_plot=prior.eps_per_plot, prior_ces=prior.ces,
            checkpoints=ex.checkpoints, trace=ex.trace, timings=dict(state.timings),
            stop_reason=ex.stop_reason, fallbacks=state.fallbacks, obs_cost_m=obs_cost,
            model_name=mrf.name, n_goals=n_goals, uncertainty=state.belief.uncertainty(),
            pictures=state.pictures, planning=strategy.provenance(), wind=ex.wind_summary())
        state.log("end", **{k: v for k, v in result.to_json().items() if k not in ("trace",)})
        return result
    finally:
        if jr is not None:
            jr.close()
        vehicle.close()


def wind_kw(config: MissionConfig) -> dict[str, Any]:
    """The wind a simulated vehicle of ``config`` meets: ``wind``, ``airspeed_mps``, ``wind_seed``
    (empty in calm air, so calm missions build the vehicle of before wind)."""
    met = config.met_wind()
    if met == Wind():
        return {}
    return {"wind": met, "airspeed_mps": config.forecast()[1],
            "wind_seed": config.seed if config.wind_seed is None else config.wind_seed}


def default_sensor(config: MissionConfig, field: Field, truth: np.ndarray, n_classes: int) -> Sensor:
    """The simulated sensor of a mission: the semantic camera, or a noisy camera of ``config.camera``."""
    from uavmap.camera import load_camera

    cam = load_camera(config.camera)
    if cam.is_plot:
        from uavmap.vehicle import SemanticCamera

        return SemanticCamera(field, truth)
    from uavmap.vehicle.picture_camera import NoisyCamera

    return NoisyCamera(field, truth, cam, config.seed, n_classes)


def cheapest_round_trip(m: MissionState) -> float:
    """Energy of the cheapest observation still possible: fly there, observe, fly home."""
    left = np.array([i for i in range(m.field.n_plots) if i not in m.observed_set], dtype=np.int64)
    if len(left) == 0:
        return 0.0
    go = m.move.costs_from(m.position_xy, left)
    back = m.move.home_costs(left, m.home_xy)
    return float((go + back).min() + m.obs_cost_m)


def _replay(state: MissionState, ex: Executor, numbered: list[tuple[int, dict[str, Any]]],
            strategy: Strategy, path: str | Path | None = None) -> tuple[Episode, int, float] | None:
    """Rebuild a mission's state from its journal; returns the episode to finish, if any.

    The metrics are rebuilt as the mission measured them (the prior's 0 % checkpoint, then a trace
    point after each observation at the energy the journal recorded), without writing anything.
    A malformed event is refused naming the journal and the event's line.
    """
    lines = [n for n, _ in numbered]
    events = [e for _, e in numbered]
    ex.measure(energy_m=0.0)
    episode: Episode | None = None
    next_step, eps, last_pos = 0, 0.0, None
    for e, line in zip(events, lines):
        try:
            step = _replay_event(state, ex, e, episode, next_step, eps, last_pos)
        except InputError as err:
            raise InputError(err.message, path, line, err.field or f"{e.get('event')} event") from None
        except (KeyError, TypeError, ValueError, IndexError, AttributeError) as err:
            raise InputError(f"malformed {e.get('event')!r} event ({type(err).__name__}: {err})", path,
                             line) from None
        episode, next_step, eps, last_pos = step
    strategy.resume(events)
    if last_pos is not None:
        x, y = float(last_pos["x"]), float(last_pos["y"])
        state.position_xy = (x, y)
        state.position_plot = int(last_pos["plot"])
        state.path.append((x, y))
        state.vehicle.climb = state.camera.climb
        state.vehicle.restore(x, y, float(last_pos["distance_m"]), float(last_pos["energy_m"]),
                              level_alt(state))
    else:
        _take_off(state)
    if episode is not None and next_step < len(episode.steps):
        return episode, next_step, eps
    return None


def _plot(state: MissionState, value: Any, what: str) -> int:
    """A plot index from a journal, checked against the field."""
    if type(value) is not int or not 0 <= value < state.field.n_plots:
        raise InputError(f"{what} {value!r} is not a plot of the field (0..{state.field.n_plots - 1})")
    return value


def _replay_event(state: MissionState, ex: Executor, e: dict[str, Any], episode: Episode | None,
                  next_step: int, eps: float, last_pos: dict[str, Any] | None
                  ) -> tuple[Episode | None, int, float, dict[str, Any] | None]:
    """Apply one journal event to the state being rebuilt; returns the replay's new position."""
    kind = e["event"]
    if kind == "episode":
        if state.camera.is_plot:
            state.gains()  # the original asked for gains here: same refresh points, same gains
        steps = []
        for k, p, *rest in e["steps"]:
            if k not in ("goto", "observe"):
                raise InputError(f"unknown step kind {k!r}")
            steps.append(Step(k, _plot(state, p, "step plot"), *(int(x) for x in rest)))
        episode = Episode(steps, [_plot(state, g, "goal") for g in e["goals"]],
                          {_plot(state, int(k), "expected plot"): int(v) for k, v in e["expected"].items()},
                          e.get("replan_after"), e.get("source", ""), e.get("info", {}))
        state.replans = int(e.get("replans", state.replans))
        return episode, 0, 0.0, last_pos
    if kind == "waypoint":
        _plot(state, e["plot"], "waypoint plot")
        return episode, int(e["step"]) + 1, eps, e
    if kind == "observation" and "readings" in e:  # a camera picture: several plots, one level
        state.level = int(e["level"])
        readings = [(_plot(state, p, "pictured plot"), int(o)) for p, o in e["readings"]]
        state.record_picture(state.level, readings)
        ex.measure(energy_m=float(e["energy_m"]))
        return episode, int(e["step"]) + 1, float(e["eps"]), e
    if kind == "observation":
        plot = _plot(state, e["plot"], "observed plot")
        cls = e["cls"]
        k = state.belief.mrf.n_classes
        if type(cls) is not int or not 0 <= cls < k:
            raise InputError(f"observed class {cls!r} is not a class of the model (0..{k - 1})")
        if plot in state.observed_set:
            raise InputError(f"plot {plot} is observed twice")
        state.record_observation(plot, cls)
        ex.measure(energy_m=float(e["energy_m"]))
        return episode, int(e["step"]) + 1, float(e["eps"]), e
    if kind == "replan":
        return None, next_step, eps, last_pos
    if kind == "fallback":
        state.fallbacks += 1
    elif kind == "end":
        raise InputError("this mission already ended; nothing to resume")
    return episode, next_step, eps, last_pos


def resume_mission(journal: str | Path, *, expect: dict[str, Any] | None = None,
                   vehicle: Vehicle | None = None, sensor: Sensor | None = None,
                   progress: Callable[[MissionState], None] | None = None,
                   planner: EpisodePlanner | None = None) -> MissionResult:
    """Finish a mission from its journal, appending to it.

    Parameters
    ----------
    journal : path
        A journal written by :func:`run_mission`.
    expect : dict, optional
        Configuration values the caller insists on (``model``, ``field``...): a journal of another
        field or model is refused before anything is written.
    """
    numbered = read_journal_lines(journal)
    ended = next((n for n, e in numbered if e["event"] == "end"), None)
    if ended is not None:
        raise InputError("this mission already ended; nothing to resume (the journal is left as it is)",
                         journal, ended)
    config, _, _, truth = _journal_mission(journal, numbered, expect)
    return run_mission(config, vehicle=vehicle, sensor=sensor, journal=journal, progress=progress,
                       planner=planner, truth=truth, _resume=numbered)


def _journal_mission(journal: str | Path, numbered: list[tuple[int, dict[str, Any]]],
                     expect: dict[str, Any] | None = None
                     ) -> tuple[MissionConfig, Field, PairwiseMRF, np.ndarray]:
    """The configuration, field, model and ground truth of a journal's mission, checked against what
    its configuration loads now (the same field, model and truth, or an :class:`InputError`)."""
    start_line, start = numbered[0]
    config = MissionConfig.from_json(start["config"], str(journal), start_line)
    for key, want in (expect or {}).items():
        if want is not None and getattr(config, key) != want:
            raise InputError(f"journal is from a mission with {key}={getattr(config, key)!r}, "
                             f"not {want!r}", journal)
    field, mrf = load_mission_model(config)
    if field.fingerprint() != start.get("field") or mrf.name != start.get("model"):
        raise InputError("journal is from another field or model than its configuration loads now",
                         journal, start_line)
    truth = truth_map(mrf, config.seed, config.knobs.gibbs)
    if _sha(truth) != start.get("truth"):
        raise InputError("journal's ground-truth map differs from this model's (other seed or model)",
                         journal, start_line)
    return config, field, mrf, truth


def ended_result(journal: str | Path) -> MissionResult:
    """The result of a mission whose journal has ended, rebuilt from the journal without flying.

    The observations are replayed into the belief as :func:`resume_mission` does (same order, same
    warm starts), so the map, marginals, trace and checkpoints are the mission's; the distances,
    time split, replans and stop reason are the ``end`` event's; the path is every waypoint's legs.
    This is how ``mission --resume`` writes again a report that a kill cut short.

    Raises
    ------
    InputError
        If the journal has not ended (resume it instead), or as :func:`resume_mission` does.
    """
    from uavmap.vehicle import KinematicVehicle

    numbered = read_journal_lines(journal)
    end_at = next((i for i, (_, e) in enumerate(numbered) if e["event"] == "end"), None)
    if end_at is None:
        raise InputError("this mission has not ended: resume it to finish it", journal)
    config, field, mrf, truth = _journal_mission(journal, numbered)
    end = numbered[end_at][1]
    obs_cost = obs_cost_for(config, field)
    state = MissionState(config, field, mrf, KinematicVehicle(field), obs_cost, None)
    ex = Executor(state, make_strategy(config, field, obs_cost), default_sensor(config, field, truth,
                                                                                mrf.n_classes), truth)
    try:
        _replay(state, ex, numbered[:end_at], ex.strategy, journal)
        # what planned the flight, as the end event says (the domain file may have changed since)
        planning = {"engine": end.get("planner"), "domain": end["domain"],
                    "domain_sha256": end.get("domain_sha256")} if end.get("domain") else \
            ex.strategy.provenance()
        path = [state.home_xy]
        for _, e in numbered[:end_at]:
            if e["event"] == "waypoint":
                path += state.move.path(path[-1], int(e["plot"]))
        return MissionResult(
            config=config, field=field, truth=truth, estimate=state.belief.mpm(),
            marginals=state.belief.marginals.copy(), observed=list(state.observed),
            classes=list(state.classes), path=[*path, state.home_xy], distance_m=float(end["distance_m"]),
            flown_m=float(end["flown_m"]), replans=int(end["replans"]),
            eps_per_plot=float(end["eps_per_plot"]), ces=float(end["ces"]),
            prior_eps_per_plot=float(end["prior"]["eps_per_plot"]), prior_ces=float(end["prior"]["ces"]),
            checkpoints=ex.checkpoints, trace=ex.trace,
            timings={k: float(v) for k, v in end["timings"].items()}, stop_reason=str(end["stop_reason"]),
            fallbacks=int(end["fallbacks"]), obs_cost_m=obs_cost, model_name=mrf.name,
            n_goals=n_goals_for(config, field), uncertainty=state.belief.uncertainty(),
            pictures=state.pictures, planning=planning)
    except (KeyError, TypeError, ValueError, AttributeError) as err:
        if isinstance(err, InputError):
            raise
        raise InputError(f"malformed 'end' event ({type(err).__name__}: {err})", journal,
                         numbered[end_at][0]) from None

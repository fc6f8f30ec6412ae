"""What defines a mission: its configuration, journaled so that a mission can be resumed or repeated."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from dataclasses import field as dc_field
from dataclasses import fields as dc_fields
from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.horizon import HORIZONS, MAX_SECONDS, goals_within_time
from uavmap.mission.knobs import Knobs
from uavmap.mission.strategies import strategy_class
from uavmap.movement import AIRSPEED_MPS, MOVEMENTS, Movement, Wind, load_wind

COST_MODELS = {"paper": None, "hover": 20.0}
"""Observation cost per cost model, metres: ``paper`` is 1.2 plot sides (set from the field)."""


NEWER_DEFAULTS: dict[str, Any] = {"camera": "plot", "level": None, "domain": None, "energy_threshold": 0.05,
                                  "replan_every": None, "wind": None, "wind_met": None, "wind_seed": None,
                                  "wind_replan_mps": 1.5}
"""Options added after journals were first written, left out of :meth:`MissionConfig.to_json` at
their default."""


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
        One of :data:`uavmap.mission.strategies.STRATEGIES`.
    planner : str, optional
        Engine of the strategy (``orienteer``, ``siw``, ``enhsp``, ...); ``None``: the strategy's own
        default (``orienteer`` for ``planning``, ``siw`` for ``planning-paper``).
    domain : str, optional
        The PDDL domain file ``planning`` plans its episodes in (default ``domain/uav-coverage.pddl``).
    movement : str
        ``direct`` (straight lines between plots) or ``grid`` (4-neighbour moves).
    budget_m : float
        Energy budget in metres of flight, home reserve included (``inf`` for none).
    cost_model : str
        ``paper`` (observe = 1.2 plot sides) or ``hover`` (observe = 20 m).
    obs_cost_m : float, optional
        Observation cost overriding the cost model.
    n_goals : int, optional
        Goals per planning episode, fixed (default: set by ``horizon``).
    horizon : str
        How many goals an episode gets when ``n_goals`` is not set: ``budget`` (what the remaining
        budget affords, capped by ``plan_time_s``; :func:`uavmap.horizon.goal_horizon`) or
        ``paper`` (5 % of the plots, 21 of 425).
    plan_time_s : float
        Planning-time target of one episode, seconds (the ``budget`` horizon's cap).
    threshold : float
        Replanning threshold per goal (see :class:`uavmap.mission.strategies.PlanningStrategy`).
    radius_m : float
        Radius of the expected quality gain (Eq. 4).
    stop_at : float, optional
        End once this share of the plots has been observed.
    use_budget : bool
        Keep sampling past coverage while the budget lasts (default). ``False`` is the paper's
        rule (``--coverage-stop``): strategies that declare it end once every plot is observed or
        next to an observed one, with budget left.
    planner_timeout_s : float
        Time limit of one planner call.
    camera : str
        A camera preset (``plot``, ``rgb``) or camera TOML file (:mod:`uavmap.camera`); ``plot``,
        the paper's perfect one-plot camera, flies exactly the missions of before cameras.
    level : int, optional
        The altitude level of the ``lawnmower`` strategy (0 = lowest).
    energy_threshold : float
        Replan once the energy measured since an episode's start departs from its plan's prediction
        by more than this share of the prediction (plus 1 m).
    replan_every : int, optional
        ``planning``: observations flown from each plan before planning again (default: the whole
        plan; ``--replan-every``).
    wind : str, optional
        The forecast the mission plans on, ``SPEED@DIRECTION[:GUST]`` (m/s, meteorological degrees
        from; :meth:`uavmap.movement.Wind.parse`; ``--wind``); default the field file's ``[wind]``
        table, else calm (the missions of before wind, bit for bit).
    wind_met : str, optional
        The wind the simulated vehicle meets (``--wind-met``, with its gusts); default the forecast.
    wind_seed : int, optional
        Seed of the met wind's gusts (default: the mission's seed).
    wind_replan_mps : float
        Replan when the vehicle's wind estimate differs from the wind the costs are priced in by more
        than this (m/s, vector difference; ``inf`` never: a wind-blind mission).
    knobs : Knobs
        Fidelity knobs (:mod:`uavmap.mission.knobs`; ``uavmap benchmark --ablation``); the default
        flies exactly the missions of before knobs.
    """

    model: str = "M1"
    field: str | None = None
    seed: int = 0
    strategy: str = "planning"
    planner: str | None = None
    movement: str = "direct"
    budget_m: float = 4500.0
    cost_model: str = "paper"
    obs_cost_m: float | None = None
    n_goals: int | None = None
    horizon: str = "budget"
    plan_time_s: float = 1.0
    threshold: float = 0.6
    radius_m: float = 12.0
    stop_at: float | None = None
    use_budget: bool = True
    planner_timeout_s: float = 10.0
    camera: str = "plot"
    level: int | None = None
    domain: str | None = None
    energy_threshold: float = 0.05
    replan_every: int | None = None
    wind: str | None = None
    wind_met: str | None = None
    wind_seed: int | None = None
    wind_replan_mps: float = 1.5
    knobs: Knobs = dc_field(default_factory=Knobs)

    def forecast(self) -> tuple[Wind, float]:
        """The wind the mission plans on and the airspeed of the wind model: ``wind``, else the field
        file's ``[wind]`` table, else calm."""
        loaded = load_wind(self.field)
        table, air = loaded if loaded is not None else (None, AIRSPEED_MPS)
        if self.wind is not None:
            return Wind.parse(self.wind, "--wind"), air
        return (table or Wind()), air

    def met_wind(self) -> Wind:
        """The wind the simulated vehicle flies in: ``wind_met``, else the forecast."""
        return Wind.parse(self.wind_met, "--wind-met") if self.wind_met is not None else self.forecast()[0]

    def movement_model(self, field: Field) -> Movement:
        """The mission's one movement model: its kind, priced in the forecast wind."""
        wind, air = self.forecast()
        return Movement(field, self.movement, wind, air)

    def validate(self) -> None:
        """Refuse values no mission can run with, naming the field at fault."""
        strategy_class(self.strategy)
        if self.movement not in MOVEMENTS:
            raise InputError(f"unknown movement {self.movement!r} (direct or grid)", field="--movement")
        if self.cost_model not in COST_MODELS:
            raise InputError(f"unknown cost model {self.cost_model!r} (paper or hover)",
                             field="--cost-model")
        if not self.budget_m >= 0:
            raise InputError(f"budget must be >= 0, got {self.budget_m}", field="--budget")
        if self.obs_cost_m is not None and not (self.obs_cost_m >= 0 and math.isfinite(self.obs_cost_m)):
            raise InputError(f"observation cost must be >= 0, got {self.obs_cost_m}", field="--obs-cost")
        if self.horizon not in HORIZONS:
            raise InputError(f"unknown horizon {self.horizon!r} ({' or '.join(HORIZONS)})",
                             field="--horizon")
        if not (0 < self.plan_time_s <= MAX_SECONDS):
            raise InputError(f"planning-time target must be > 0 s and at most {MAX_SECONDS:g} s (a day), "
                             f"got {self.plan_time_s}", field="--plan-time")
        if not (self.threshold >= 0 and math.isfinite(self.threshold)):
            raise InputError(f"threshold must be >= 0, got {self.threshold}", field="--threshold")
        if self.stop_at is not None and not 0 < self.stop_at <= 1:
            raise InputError(f"stop-at must be in (0, 1], got {self.stop_at}", field="--stop-at")
        if not (self.radius_m >= 0 and math.isfinite(self.radius_m)):
            raise InputError(f"radius must be a finite number >= 0, got {self.radius_m}", field="--radius")
        if not (0 < self.planner_timeout_s <= MAX_SECONDS):
            raise InputError(f"timeout must be a number of seconds > 0 and at most {MAX_SECONDS:g} (a "
                             f"day), got {self.planner_timeout_s}", field="--timeout")
        if not (self.energy_threshold >= 0 and math.isfinite(self.energy_threshold)):
            raise InputError(f"energy threshold must be a finite share >= 0, got {self.energy_threshold}",
                             field="--energy-threshold")
        every = self.replan_every
        if every is not None and not (isinstance(every, int) and not isinstance(every, bool) and every >= 1):
            raise InputError(f"must be a whole number of observations >= 1, got {self.replan_every}",
                             field="--replan-every")
        if self.domain is not None:
            from uavmap.files import check_regular

            check_regular(self.domain, "domain", "--domain", missing_ok=False)
        if not (self.seed >= 0):
            raise InputError(f"seed must be >= 0, got {self.seed}", field="--seed")
        if self.n_goals is not None and not self.n_goals >= 1:
            raise InputError(f"n must be a positive number of goals, got {self.n_goals}", field="--n")
        self.forecast()
        self.met_wind()
        if not self.wind_replan_mps > 0:
            raise InputError(f"must be > 0 m/s, got {self.wind_replan_mps}", field="--wind-replan")
        if self.wind_seed is not None and not (isinstance(self.wind_seed, int) and self.wind_seed >= 0):
            raise InputError(f"wind seed must be an integer >= 0, got {self.wind_seed!r}",
                             field="--wind-seed")
        from uavmap.camera import load_camera

        cam = load_camera(self.camera)
        if self.level is not None and not 0 <= self.level < cam.n_levels:
            raise InputError(f"camera {cam.name} has levels 0..{cam.n_levels - 1}, got {self.level}",
                             field="--level")

    def to_json(self) -> dict[str, Any]:
        """Plain JSON (``inf`` budget as the string ``"inf"``)."""
        d = asdict(self)
        d["knobs"] = self.knobs.to_json()
        if not d["knobs"]:
            del d["knobs"]  # journals of missions without knobs read as before
        for key, default in NEWER_DEFAULTS.items():
            if d[key] == default:
                del d[key]  # journals of missions without a camera read as before
        for key in ("budget_m", "wind_replan_mps"):
            if key in d and math.isinf(d[key]):
                d[key] = "inf"
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any], source: str | None = None,
                  line: int | None = None) -> MissionConfig:
        """Inverse of :meth:`to_json`; unknown keys are ignored (journals of newer versions).

        Every known key must hold a value of its type (``"seed": "zero"`` is refused, naming
        ``source``, ``line`` and the key ``config.seed``), and the whole must pass :meth:`validate`.
        """
        known = {f.name: f for f in dc_fields(cls)}
        kw: dict[str, Any] = {}
        for key, value in d.items():
            if key not in known:
                continue
            if key in ("budget_m", "wind_replan_mps") and value == "inf":
                value = math.inf
            if key == "knobs":
                if not isinstance(value, dict):
                    raise InputError(f"must be an object, got {value!r}", source, line, "config.knobs")
                try:
                    kw[key] = Knobs.from_json(value)
                except (InputError, TypeError) as e:
                    raise InputError(str(getattr(e, "message", e)), source, line, "config.knobs") from None
                continue
            want = _CONFIG_TYPES.get(key)
            if want is not None and not _has_type(value, want):
                names = " or ".join("null" if t is type(None) else t.__name__ for t in want)
                raise InputError(f"must be {names}, got {value!r}", source, line, f"config.{key}")
            kw[key] = float(value) if want and float in want and isinstance(value, int) else value
        config = cls(**kw)
        try:
            config.validate()
        except InputError as e:  # in the journal's line; a file it names keeps its own place
            own = e.path is not None and e.path != str(source)
            inner = f"{e.path}{f':{e.line}' if e.line else ''}: " if own else ""
            raise InputError(inner + e.message, source, line,
                             f"config ({e.field})" if e.field else "config") from None
        return config


_CONFIG_TYPES: dict[str, tuple[type, ...]] = {
    "model": (str,), "field": (str, type(None)), "seed": (int,), "strategy": (str,),
    "planner": (str, type(None)), "domain": (str, type(None)), "energy_threshold": (float,),
    "movement": (str,), "budget_m": (float,), "cost_model": (str,), "obs_cost_m": (float, type(None)),
    "n_goals": (int, type(None)), "threshold": (float,), "radius_m": (float,),
    "stop_at": (float, type(None)), "use_budget": (bool,), "planner_timeout_s": (float,),
    "camera": (str,), "level": (int, type(None)), "horizon": (str,), "plan_time_s": (float,),
    "wind": (str, type(None)), "wind_met": (str, type(None)), "wind_seed": (int, type(None)),
    "wind_replan_mps": (float,), "replan_every": (int, type(None)),
}
"""The JSON types each :class:`MissionConfig` key may hold in a journal (an int is a float too)."""


def _has_type(value: Any, want: tuple[type, ...]) -> bool:
    if isinstance(value, bool):
        return bool in want
    if isinstance(value, int) and (int in want or float in want):
        return True
    return any(isinstance(value, t) for t in want if t is not bool)


def obs_cost_for(config: MissionConfig, field: Field) -> float:
    """The observation cost in metres under the mission's cost model."""
    if config.obs_cost_m is not None:
        return float(config.obs_cost_m)
    fixed = COST_MODELS[config.cost_model]
    return 1.2 * field.plot_size if fixed is None else fixed


def n_goals_for(config: MissionConfig, field: Field) -> int:
    """Most goals per episode: the configured number, else the horizon's (``paper``: 5 % of the plots,
    21 of 425; ``budget``: the planning-time cap, which the budget left may lower per episode)."""
    if config.n_goals is not None:
        n = config.n_goals
    elif config.horizon == "paper":
        n = max(1, round(0.05 * field.n_plots))
    else:
        n = min(field.n_plots, goals_within_time(config.plan_time_s))
    if not 1 <= n <= field.n_plots:
        raise InputError(f"n must be between 1 and the {field.n_plots} plots, got {n}", field="--n")
    return n

"""What a mission did and how good its map is."""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import Any

import numpy as np

from uavmap.field import Field
from uavmap.metrics import Checkpoint
from uavmap.mission.config import MissionConfig
from uavmap.mission.strategies import strategy_class

TRACE_FIELDS = ("distance_m", "eps_per_plot", "ces")
"""What each point of a mission's quality trace holds: energy spent, mean class error, share correct."""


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
    pictures: int = 0
    planning: dict[str, Any] | None = None
    """What planned the flight (engine, domain file and sha256) when a planning problem did."""
    wind: dict[str, Any] | None = None
    """In wind: the forecast, the wind met and each episode's planned and flown energy (``None`` calm)."""

    @property
    def engine(self) -> str | None:
        """The engine that planned the flight (``None`` for strategies that use none)."""
        if self.planning is not None:
            return self.planning.get("engine")
        if not strategy_class(self.config.strategy).uses_planner:
            return None
        return self.config.planner or "siw"

    @property
    def sampled(self) -> float:
        """Share of the plots observed."""
        return len(self.observed) / self.field.n_plots

    def to_json(self, named_trace: bool = False) -> dict[str, Any]:
        """The ``--json`` form of the issue, plus timings, stop reason and trace.

        The trace is one ``[distance_m, eps_per_plot, ces]`` triple per observation (the prior
        first), or with ``named_trace`` one object with those keys (:data:`TRACE_FIELDS`), as in
        ``summary.json``.
        """
        trace = [[round(d, 2), round(e, 4), round(c, 4)] for d, e, c in self.trace]
        budget: float | str = self.config.budget_m
        return {
            "strategy": self.config.strategy,
            "model": self.model_name,
            "seed": self.config.seed,
            "planner": self.engine,
            "domain": None if self.planning is None else self.planning.get("domain"),
            "domain_sha256": None if self.planning is None else self.planning.get("domain_sha256"),
            "movement": self.config.movement,
            "cost_model": self.config.cost_model,
            "obs_cost_m": round(self.obs_cost_m, 6),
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
            "trace": [dict(zip(TRACE_FIELDS, t)) for t in trace] if named_trace else trace,
            **({"camera": self.config.camera, "pictures": self.pictures}
               if self.config.camera != "plot" else {}),
            **({"wind": self.wind} if self.wind is not None else {}),
        }

"""What planning gives the executor: steps to fly, and the result of an episode's planning."""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import Any

STATUSES = ("solved", "unsolvable", "timeout", "error")
"""Every :attr:`PlanResult.status`."""



@dataclass(frozen=True)
class Step:
    """One instruction for the executor: fly to the centre of ``plot`` (``goto``), or observe it.

    ``level`` is the camera altitude level of an ``observe`` (0, the only one of the paper's camera).
    ``cost_m`` is the energy an ``observe`` costs when the plan's domain charges it per plot (the
    executor charges exactly that); ``None``: the mission's observation cost.
    """

    kind: str
    plot: int
    level: int = 0
    cost_m: float | None = None


PlanStep = Step
"""The former name of :class:`Step`."""


@dataclass
class PlanResult:
    """What an episode's planning produced.

    Attributes
    ----------
    status : {"solved", "unsolvable", "timeout", "error"}
    steps : list of Step
        Waypoints and observations, in order (empty unless solved).
    actions : list of str
        The plan as PDDL actions, ``"(goto p1 p2)"``.
    cost_m : float
        Metres the plan flies, observations included (home return not included); for a user's PDDL,
        the plan's metric value.
    engine : str
        The engine that produced the result.
    seconds : float
        Wall time of the whole call, fallbacks and replans included.
    message : str
        Why, when not solved; notes (dropped goals, fallbacks) otherwise.
    goals : list of int
        The goals the plan covers (the episode's, minus any dropped for the budget).
    variant : str
        The domain variant the engine was given (``numeric`` or ``cost``).
    timings : dict of str to float
        Seconds per stage when known (``uavmap plan``: ``parse``, ``ground``, ``search``,
        ``validate``; ``ground`` and ``search`` only from engines that report them, such as ours).
    """

    status: str
    steps: list[Step] = dc_field(default_factory=list)
    actions: list[str] = dc_field(default_factory=list)
    cost_m: float = math.nan
    engine: str = ""
    seconds: float = 0.0
    message: str = ""
    goals: list[int] = dc_field(default_factory=list)
    variant: str = ""
    timings: dict[str, float] = dc_field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The ``uavmap plan --json`` object."""
        cost = None if math.isnan(self.cost_m) else round(self.cost_m, 6)
        out: dict[str, Any] = {"status": self.status, "plan": list(self.actions), "cost": cost,
                               "engine": self.engine, "seconds": round(self.seconds, 4)}
        if self.timings:
            out["timings"] = {k: round(v, 4) for k, v in self.timings.items()}
        if self.message:
            out["message"] = self.message
        return out

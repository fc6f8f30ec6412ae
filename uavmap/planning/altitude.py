"""Planning pictures at altitude levels: ``domain/uav-altitude.pddl`` through unified-planning.

:class:`AltitudePlanner` builds each episode's problem with :class:`uavmap.pddl.altitude.AltitudeGenerator`
(the domain parsed once, the problem assembled without text), solves it with an engine that supports
its kind (default our SIW, ``OneshotPlanner(name=...)``), checks the plan with unified-planning's
validator (on the objects the plan touches, when :func:`restriction_is_sound` proves the verdict
the same) and returns the executor's steps: ``goto`` and ``observe`` at a level (climbs and descents
are implied by the levels; the executor charges them).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

from uavmap.camera import CameraModel
from uavmap.field import Field
from uavmap.pddl.altitude import AltitudeEpisode, AltitudeGenerator
from uavmap.planning.result import Step
from uavmap.planning.runners import solve_in_process
from uavmap.planning.validation import plan_objects, restriction_is_sound, validate


@dataclass
class AltitudePlan:
    """What planning an altitude episode produced: status, steps, cost, engine, seconds, message."""

    status: str
    steps: list[Step] = field(default_factory=list)
    cost_m: float | None = None
    engine: str = ""
    seconds: float = 0.0
    message: str = ""
    actions: list[str] = field(default_factory=list)


ENGINE_PARAMS: dict[str, dict[str, Any]] = {"siw": {"fallback": False}}
"""Engine parameters of the altitude episodes. SIW without its complete best-first fallback: that
search is bounded only by the wall clock, and on an episode whose budget is nearly spent (the last
one of a mission always is: the pictures are chosen until the budget ends) it either solves in
under a second or times out after ``timeout_s``, depending on the machine's load. Without it SIW is
bounded by its work budget, so the plan does not depend on load; when its serialisation misses, the
strategy flies the pictures in the order they were chosen, which fits the budget by construction."""


class AltitudePlanner:
    """Plans the order of pictures and the climbs between them, under the budget and home reserve.

    Parameters
    ----------
    field, camera : Field, CameraModel
        The field and the camera (levels, footprints, climb and descent costs).
    engine : str
        A unified-planning engine name that supports the domain's kind (numeric fluents,
        conditional effects): ``siw`` (ours, default) or ``enhsp``.
    movement : str
        ``direct`` or ``grid``.
    obs_cost_m : float
        Metres of flight one picture costs.
    timeout_s : float
        Time limit of one engine call.
    domain : path, optional
        The domain file (default ``domain/uav-altitude.pddl``).
    """

    def __init__(self, field: Field, camera: CameraModel, engine: str = "siw", movement: Any = "direct",
                 obs_cost_m: float = 3.6, timeout_s: float = 10.0, domain: Any = None) -> None:
        self.gen = AltitudeGenerator(field, camera, movement, obs_cost_m, domain)
        self.engine_name = engine
        self.timeout_s = float(timeout_s)
        self._engine: Any = None

    def _instance(self) -> Any:
        if self._engine is None:
            from unified_planning.shortcuts import OneshotPlanner, get_environment

            import planners  # noqa: F401 - registers our SIW with unified-planning

            get_environment().credits_stream = None
            self._engine = OneshotPlanner(name=self.engine_name, params=ENGINE_PARAMS.get(self.engine_name))
        return self._engine

    def plan(self, state: AltitudeEpisode) -> AltitudePlan:
        """Plan one episode; never raises for an engine's failure (status ``error`` / ``timeout``)."""
        t0 = time.perf_counter()
        problem = self.gen.problem(state)
        out = solve_in_process(self._instance(), problem, self.timeout_s)
        if out.status != "solved" or out.plan is None:
            return AltitudePlan(out.status, engine=self.engine_name, seconds=time.perf_counter() - t0,
                                message=out.message)
        ok, cost, why = self.check(problem, state, out.plan)
        if not ok:
            return AltitudePlan("error", engine=self.engine_name, seconds=time.perf_counter() - t0,
                                message=why)
        steps: list[Step] = []
        for ai in out.plan.actions:
            args = [str(a) for a in ai.actual_parameters]
            if ai.action.name == "goto":
                steps.append(Step("goto", int(args[1][1:])))
            elif ai.action.name == "observe":
                steps.append(Step("observe", int(args[0][1:]), int(args[1][1:])))
        return AltitudePlan("solved", steps, cost, self.engine_name, time.perf_counter() - t0,
                            actions=[f"{ai.action.name}({', '.join(str(a) for a in ai.actual_parameters)})"
                                     for ai in out.plan.actions])

    def check(self, problem: Any, state: AltitudeEpisode, plan: Any) -> tuple[bool, float | None, str]:
        """unified-planning's validator on the plan, over the objects the plan and the goals touch.

        When :func:`restriction_is_sound` proves the verdict and metric the same (it does for the
        shipped domain: the only ``forall`` writes ``seen``, which nothing reads), the restricted
        problem is built directly from the generator's facts over those objects; otherwise the
        whole problem is validated.
        """
        if not restriction_is_sound(problem):
            return validate(problem, plan)
        keep = {o.name for o in plan_objects(problem, plan)}
        return validate(self.gen.problem(state, keep), plan)

    def close(self) -> None:
        """Release the engine."""
        if self._engine is not None:
            self._engine.__exit__(None, None, None)
            self._engine = None

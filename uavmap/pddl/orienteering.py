"""Orienteering (net-benefit) problems for ``domain/uav-orienteering.pddl``.

Each candidate plot carries its value as a ``(reward ?p)``; the plan chooses which to observe and in
what order, collects ``(collected)`` and maximises it, within ``(budget)`` with the way home reserved
after every action, and ends at home. The goal is only ``(at HOME)``: every observation is optional.

Rewards are written as **integers**: the value of a plot (the uncertainty its observation is expected
to remove, :mod:`uavmap.goal_choice`) times :data:`REWARD_SCALE`, rounded; candidates whose reward
rounds to 0 are not written. Integers keep every engine's arithmetic exact (ours replays plans in
exact fractions; ENHSP reads decimals as doubles) and the file says so in its header.

The movement is the mission's (:class:`uavmap.movement.Movement`): objects are the UAV's plot, home
and the candidates, every pair linked, ``(dist p q)`` the metres the movement model flies between
them (straight lines, or Manhattan under ``grid``).

Examples
--------
>>> from uavmap.field import Field
>>> gen = OrienteeringGenerator(Field.grid(3, 3, 3.0), obs_cost_m=1.0)
>>> ep = OrienteeringEpisode(position=0, home=0, rewards={8: 5, 2: 3}, budget_m=30.0)
>>> [ln.strip() for ln in gen.text(ep).splitlines() if ln.strip().startswith("(= (reward")]
['(= (reward p0) 0)', '(= (reward p8) 5)', '(= (reward p2) 3)']
>>> plan = gen.plan_of(ep, [2, 8])
>>> gen.check(ep, plan)
(True, 8, 22.485)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from dataclasses import field as dc_field
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from uavmap.errors import InputError, read_text
from uavmap.field import Field
from uavmap.movement import Movement, as_movement
from uavmap.pddl.domain import check_generator_needs, default_domain, domain_info
from uavmap.pddl.writer import num

if TYPE_CHECKING:
    from unified_planning.model import Problem
    from unified_planning.plans import SequentialPlan

__all__ = ["REWARD_SCALE", "OrienteeringEpisode", "OrienteeringGenerator", "integer_rewards"]

REWARD_SCALE = 1000
"""Rewards are written as ``round(value * REWARD_SCALE)``: integers, so every engine's sums are exact."""


@dataclass
class OrienteeringEpisode:
    """What an orienteering episode starts from.

    Parameters
    ----------
    position : int
        The plot the UAV is over.
    home : int
        The landing plot (the goal).
    rewards : dict of int to int
        Candidate plot -> integer reward (> 0), in the order they are written.
    observed : set of int
        Plots already observed (never rewarded again).
    budget_m : float
        Metres of flight left, home reserve included.
    """

    position: int
    home: int
    rewards: dict[int, int]
    observed: set[int] = dc_field(default_factory=set)
    budget_m: float = math.inf


def integer_rewards(values: np.ndarray | Mapping[int, float], plots: Sequence[int],
                    scale: int = REWARD_SCALE) -> dict[int, int]:
    """``{plot: round(values[plot] * scale)}`` for ``plots``, dropping rewards that round to 0 or less.

    Raises
    ------
    InputError
        On a non-finite value among ``plots`` or a scale below 1.
    """
    if scale < 1:
        raise InputError(f"reward scale must be at least 1, got {scale}", field="reward_scale")
    out: dict[int, int] = {}
    for p in plots:
        v = float(values[int(p)])
        if not math.isfinite(v):
            raise InputError(f"the value of plot {int(p)} is {v}, not a number", field="rewards")
        r = int(round(v * scale))
        if r > 0:
            out[int(p)] = r
    return out


class OrienteeringGenerator:
    """Orienteering problems for one field, movement model and domain, the domain parsed once.

    Parameters
    ----------
    field : Field
        The field being mapped.
    movement : {"direct", "grid"}
        How the UAV flies between two objects (metres of ``dist`` and ``home-dist``).
    obs_cost_m : float
        Metres of flight one observation costs.
    domain : str or Path, optional
        A domain in the same vocabulary; default ``domain/uav-orienteering.pddl``.

    Raises
    ------
    InputError
        On a bad observation cost, a domain with a syntax error, or one lacking what is written.
    """

    variant = "orienteering"

    def __init__(self, field: Field, movement: str | Movement = "direct", obs_cost_m: float = 3.6,
                 domain: str | Path | None = None) -> None:
        if not (obs_cost_m >= 0 and math.isfinite(obs_cost_m)):
            raise InputError(f"observe cost must be a non-negative number, got {obs_cost_m}",
                             field="obs_cost_m")
        self.field = field
        self.move = as_movement(field, movement)
        self.movement = self.move.kind
        self.obs_cost_m = float(obs_cost_m)
        self.domain_path = Path(domain) if domain is not None else default_domain(self.variant)
        self.info = domain_info(self.domain_path)
        check_generator_needs(self.info, self.variant)
        self.domain_text = read_text(self.domain_path, "PDDL domain")
        self._up: dict[str, Any] | None = None
        self._objs: dict[int, Any] = {}
        self._atoms: dict[tuple[str, tuple[int, ...]], Any] = {}
        self._consts: dict[Any, Any] = {}
        self._kind: Any = None

    @staticmethod
    def name(plot: int) -> str:
        """The PDDL object of a plot (``p<index>``)."""
        return f"p{plot}"

    def objects(self, ep: OrienteeringEpisode) -> list[int]:
        """The UAV's plot, home, then the candidates (each once)."""
        seen: dict[int, None] = {}
        for p in (ep.position, ep.home, *ep.rewards):
            seen.setdefault(int(p), None)
        return list(seen)

    def check_episode(self, ep: OrienteeringEpisode) -> None:
        """Plots of the field, positive integer rewards, a non-negative budget.

        Raises
        ------
        InputError
            Naming what is wrong.
        """
        n = self.field.n_plots
        named = [("position", ep.position), ("home", ep.home)] + [("candidate", c) for c in ep.rewards]
        for what, p in named:
            if not 0 <= int(p) < n:
                raise InputError(f"{what} plot {p} is not a plot of the field (0..{n - 1})", field="rewards")
        for c, r in ep.rewards.items():
            if not isinstance(r, (int, np.integer)) or r <= 0:
                raise InputError(f"reward of plot {c} must be a positive integer, got {r!r}", field="rewards")
        if not ep.budget_m >= 0:
            raise InputError(f"budget must be a non-negative number of metres, got {ep.budget_m}",
                             field="budget")

    def metres(self, a: int, b: int) -> float:
        """Metres flown from plot ``a`` to plot ``b``, rounded as the file writes them (3 decimals)."""
        return float(num(self.move.plot_cost(a, b)))

    # ------------------------------------------------------------------ text
    def header(self, ep: OrienteeringEpisode, objs: list[int], about: dict[str, str] | None) -> list[str]:
        """Comment lines: what produced the problem, the reward scale and how plots are numbered."""
        f = self.field
        ident = ", ".join(f"{k} {v}" for k, v in (about or {}).items())
        width = int(f.cols.max()) + 1 if f.n_plots else 0
        rect = f.n_plots == width * (int(f.rows.max()) + 1) and all(
            int(f.cols[i]) == i % width and int(f.rows[i]) == i // width for i in range(f.n_plots))
        numbering = (f";   plot i is [col i mod {width}, row i div {width}]" if rect else
                     ";   " + " ".join(f"{self.name(p)}=[{int(f.cols[p])},{int(f.rows[p])}]" for p in objs))
        return [f"; uavmap orienteering problem{': ' + ident if ident else ''}",
                f"; budget {num(ep.budget_m)} m (home reserve included), observation "
                f"{num(self.obs_cost_m)} m, {self.movement} movement, orienteering variant",
                f"; home plot {self.name(ep.home)} [col {int(f.cols[ep.home])}, row {int(f.rows[ep.home])}], "
                f"UAV at {self.name(ep.position)}, {len(ep.rewards)} candidate plots",
                f"; rewards: the expected uncertainty an observation removes (uavmap.goal_choice) x "
                f"{REWARD_SCALE}, rounded to integers",
                f"; numbering: p<i> is plot i of the field ({f.n_plots} plots), [col, row] as in the field "
                "TOML, row 0 at the bottom:", numbering]

    def text(self, ep: OrienteeringEpisode, about: dict[str, str] | None = None) -> str:
        """The episode's problem as PDDL text."""
        self.check_episode(ep)
        objs = self.objects(ep)
        n = self.name
        lines = self.header(ep, objs, about)
        lines += ["(define (problem uav-orienteering-episode)", f"  (:domain {self.info.name})",
                  "  (:requirements " + " ".join(sorted(self.info.requirements)) + ")",
                  "  (:objects " + " ".join(n(p) for p in objs) + " - plot)", "  (:init",
                  f"    (at {n(ep.position)})"]
        lines += [f"    (observed {n(p)})" for p in objs if p in ep.observed]
        lines += [f"    (link {n(p)} {n(q)})" for p in objs for q in objs if p != q]
        lines += [f"    (= (dist {n(p)} {n(q)}) {num(self.metres(p, q))})" for p in objs for q in objs]
        lines += [f"    (= (home-dist {n(p)}) {num(self.metres(p, ep.home))})" for p in objs]
        lines += [f"    (= (reward {n(p)}) {int(ep.rewards.get(p, 0))})" for p in objs]
        lines += [f"    (= (observe-cost) {num(self.obs_cost_m)})", "    (= (flown) 0)",
                  f"    (= (budget) {num(min(max(ep.budget_m, 0.0), 1e9))})", "    (= (collected) 0)", "  )",
                  f"  (:goal (at {n(ep.home)}))", "  (:metric maximize (collected))", ")"]
        return "\n".join(lines) + "\n"

    def write(self, ep: OrienteeringEpisode, out_dir: str | Path,
              about: dict[str, str] | None = None) -> tuple[Path, Path]:
        """Write ``domain.pddl`` (the domain file as is) and ``problem.pddl`` into ``out_dir``."""
        from uavmap.pddl.writer import write_pair

        return write_pair(out_dir, self.domain_text, self.text(ep, about))

    # ------------------------------------------------------------------ unified-planning
    def _domain(self) -> dict[str, Any]:
        """The domain parsed once by unified-planning's reader (with a one-plot template problem)."""
        if self._up is not None:
            return self._up
        import tempfile

        from unified_planning.io import PDDLReader

        tmpl = OrienteeringEpisode(position=0, home=0, rewards={0: 1}, budget_m=1.0)
        with tempfile.TemporaryDirectory() as tmp:
            pp = Path(tmp) / "template.pddl"
            pp.write_text(self.text(tmpl))
            try:
                prob = PDDLReader().parse_problem(str(self.domain_path), str(pp))
            except Exception as e:  # noqa: BLE001 - any reader failure is the user's domain
                msg = " ".join(str(e).split())[:300]
                raise InputError(f"unified-planning cannot read the domain: {msg}",
                                 self.domain_path) from None
        self._up = {"env": prob.environment, "fluents": {f.name: f for f in prob.fluents},
                    "actions": list(prob.actions), "metrics": list(prob.quality_metrics),
                    "plot": prob.user_type("plot")}
        return self._up

    def problem(self, ep: OrienteeringEpisode) -> Problem:
        """The episode as a unified-planning ``Problem``: the same as the reader makes of :meth:`text`.

        Objects, atoms and the constant values of ``dist`` and ``home-dist`` are made once per
        generator and re-used by every episode (the candidates of consecutive episodes overlap), and
        the problem's ``kind``, the same for every episode, is computed once
        (:func:`uavmap.pddl.builder.episode_problem_class`).
        """
        from uavmap.pddl.builder import episode_problem_class

        self.check_episode(ep)
        d = self._domain()
        fl = d["fluents"]
        pb = episode_problem_class()("uav-orienteering-episode", d["env"])
        for f in fl.values():
            pb.add_fluent(f, default_initial_value=False if f.type.is_bool_type() else 0)
        for a in d["actions"]:
            pb.add_action(a)
        for m in d["metrics"]:
            pb.add_quality_metric(m)
        objs = self.objects(ep)
        pb.add_objects([self._object(p) for p in objs])
        atom, const = self._atom, self._const
        yes = const(True)
        pb.set_initial_value(atom("at", ep.position), yes)
        for p in objs:
            if p in ep.observed:
                pb.set_initial_value(atom("observed", p), yes)
            pb.set_initial_value(atom("home-dist", p), self._metres_node(p, ep.home))
            pb.set_initial_value(atom("reward", p), const(int(ep.rewards.get(p, 0))))
            for q in objs:
                pb.set_initial_value(atom("dist", p, q), self._metres_node(p, q))
                if p != q:
                    pb.set_initial_value(atom("link", p, q), yes)
        pb.set_initial_value(atom("observe-cost"), const(Fraction(num(self.obs_cost_m))))
        pb.set_initial_value(atom("budget"), const(Fraction(num(min(max(ep.budget_m, 0.0), 1e9)))))
        pb.set_initial_value(atom("flown"), const(0))
        pb.set_initial_value(atom("collected"), const(0))
        pb.add_goal(atom("at", ep.home))
        if self._kind is None:
            self._kind = pb.kind
        pb.memo_kind(self._kind)
        return pb

    def _object(self, plot: int) -> Any:
        """The unified-planning object of a plot (made once)."""
        if plot not in self._objs:
            from unified_planning.model import Object

            d = self._domain()
            self._objs[plot] = Object(self.name(plot), d["plot"], d["env"])
        return self._objs[plot]

    def _atom(self, name: str, *plots: int) -> Any:
        """The FNode ``(name p ...)`` (made once)."""
        key = (name, plots)
        if key not in self._atoms:
            d = self._domain()
            em = d["env"].expression_manager
            args = [em.ObjectExp(self._object(p)) for p in plots]
            self._atoms[key] = em.FluentExp(d["fluents"][name], args)
        return self._atoms[key]

    def _const(self, value: bool | int | Fraction) -> Any:
        """The constant FNode of a value (made once)."""
        key = (type(value), value)
        if key not in self._consts:
            (self._consts[key],) = self._domain()["env"].expression_manager.auto_promote(value)
        return self._consts[key]

    def _metres_node(self, a: int, b: int) -> Any:
        """The constant FNode of the metres from ``a`` to ``b`` as the file writes them (made once)."""
        key = ("m", a, b)
        if key not in self._consts:
            self._consts[key] = self._const(Fraction(num(self.metres(a, b))))
        return self._consts[key]

    def plan_of(self, ep: OrienteeringEpisode, plots: Sequence[int], problem: Problem | None = None
                ) -> SequentialPlan:
        """A tour as a plan of this problem: ``goto``/``observe`` each plot in order, then ``goto`` home.

        Moves to the plot the UAV is already over are left out (``link`` is irreflexive).
        """
        from unified_planning.plans import ActionInstance, SequentialPlan

        pb = problem if problem is not None else self.problem(ep)
        goto, observe = pb.action("goto"), pb.action("observe")
        obj = {int(o.name[1:]): o for o in pb.all_objects}
        acts: list[ActionInstance] = []
        here = int(ep.position)
        for p in [int(x) for x in plots]:
            if p not in obj:
                raise InputError(f"plot {p} is not an object of the episode", field="plan")
            if p != here:
                acts.append(ActionInstance(goto, (obj[here], obj[p])))
                here = p
            acts.append(ActionInstance(observe, (obj[p],)))
        if here != ep.home:
            acts.append(ActionInstance(goto, (obj[here], obj[ep.home])))
        return SequentialPlan(acts, pb.environment)

    def check(self, ep: OrienteeringEpisode, plan: SequentialPlan, problem: Problem | None = None
              ) -> tuple[bool, int, float]:
        """Validate ``plan`` with unified-planning's sequential plan validator.

        Returns
        -------
        (bool, int, float)
            Valid or not, the reward collected (the validator's value of the metric, in the file's
            integer units) and the metres flown (summed over the plan's actions, observations
            included, at the distances the file writes).
        """
        from unified_planning.engines.plan_validator import SequentialPlanValidator

        pb = problem if problem is not None else self.problem(ep)
        res = SequentialPlanValidator(environment=pb.environment).validate(pb, plan)
        ok = res.status.name == "VALID"
        value = next(iter(res.metric_evaluations.values()), 0) if ok and res.metric_evaluations else 0
        flown = 0.0
        for a in plan.actions:
            args = [int(x.object().name[1:]) for x in a.actual_parameters]
            flown += self.metres(args[0], args[1]) if a.action.name == "goto" else self.obs_cost_m
        return ok, int(value), round(flown, 6)

"""Episode problems as unified-planning ``Problem`` objects, built from per-mission pieces.

The domain is parsed by unified-planning **once** per generator (with a one-plot template problem so
that it reads the metric); every episode's problem is then assembled from objects, atoms, constants
and static facts made once per mission and re-used, never written or parsed (unified-planning's writer
takes ~9 s and its reader 2.5-3.9 s on the paper's field). :meth:`ProblemBuilder.reference_problem`
builds the same problem the plain way; the tests check the two are equal.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavmap.errors import InputError
from uavmap.pddl.episode import EpisodeState
from uavmap.pddl.writer import DM_PER_M, num, problem_text

if TYPE_CHECKING:
    from unified_planning.model import FNode, Object, Problem, ProblemKind, Type

    from uavmap.pddl.generator import ProblemGenerator


class ProblemBuilder:
    """The unified-planning side of a :class:`~uavmap.pddl.generator.ProblemGenerator`, with its caches.

    Parameters
    ----------
    gen : ProblemGenerator
        The generator whose field, movement model, domain and observation cost the problems use.
    """

    def __init__(self, gen: ProblemGenerator) -> None:
        self.gen = gen
        self._up: dict[str, Any] | None = None
        self._bases: dict[tuple[int, ...], Any] = {}
        self._objs: dict[int, Any] = {}
        self._oexps: dict[int, Any] = {}
        self._atoms: dict[tuple[str, tuple[int, ...]], Any] = {}
        self._consts: dict[tuple[type, Any], Any] = {}
        self._facts: dict[tuple[str, tuple[int, ...]], tuple[Any, Any]] = {}
        self._kind: ProblemKind | None = None

    @property
    def plot_type(self) -> Type:
        """The unified-planning type ``plot`` of the parsed domain."""
        return self.domain()["plot"]

    def domain(self) -> dict[str, Any]:
        """Parse the domain once, with a one-plot template problem so UP reads the metric."""
        if self._up is not None:
            return self._up
        import tempfile

        from unified_planning.io import PDDLReader

        tmpl = EpisodeState(position=0, home=0, goals=[0], observed=set(), budget_m=1.0)
        text = problem_text(self.gen, tmpl, objects=[0])
        with tempfile.TemporaryDirectory() as tmp:
            pp = Path(tmp) / "template.pddl"
            pp.write_text(text)
            try:
                prob = PDDLReader().parse_problem(str(self.gen.domain_path), str(pp))
            except Exception as e:  # noqa: BLE001 - any reader failure is the user's domain
                raise InputError(f"unified-planning cannot read the domain: {_one_line(e)}",
                                 self.gen.domain_path) from None
        fluents = {f.name: f for f in prob.fluents}
        self._up = {
            "env": prob.environment, "fluents": fluents, "actions": list(prob.actions),
            "metrics": list(prob.quality_metrics), "plot": prob.user_type("plot"),
            "defaults": {f.name: (False if f.type.is_bool_type() else 0) for f in prob.fluents},
        }
        return self._up

    def _unit(self, metres: float) -> int | Fraction:
        """A metre value in the variant's unit: integer decimetres (cost) or exact metres (numeric)."""
        return int(round(metres * DM_PER_M)) if self.gen.variant == "cost" else Fraction(num(metres))

    def empty(self, cls: type[Problem] | None = None) -> Problem:
        """A Problem with the domain's fluents (with defaults), actions and metric, and no objects."""
        from unified_planning.model import Problem

        d = self.domain()
        pb = (cls or Problem)("uav-episode", d["env"])
        for f in d["fluents"].values():
            pb.add_fluent(f, default_initial_value=d["defaults"][f.name])
        for a in d["actions"]:
            pb.add_action(a)
        for m in d["metrics"]:
            pb.add_quality_metric(m)
        return pb

    def reference_problem(self, state: EpisodeState) -> Problem:
        """The episode's Problem built the plain way: every expression made anew, nothing cached.

        :meth:`problem` must return a problem equal to this one (same objects, initial values,
        goals, actions, metric and kind); it is here for tests and ``uavmap bench planners``.
        """
        from unified_planning.model import Object

        self.gen.check_state(state)
        d = self.domain()
        em, fl = d["env"].expression_manager, d["fluents"]
        objs = self.gen.objects(state)
        pb = self.empty()
        obj = {p: Object(self.gen.name(p), d["plot"], d["env"]) for p in objs}
        pb.add_objects(list(obj.values()))

        def atom(name: str, *plots: int) -> FNode:
            return em.FluentExp(fl[name], [em.ObjectExp(obj[p]) for p in plots])

        for name, facts in self.gen.static(objs).items():
            for args, v in facts:
                pb.set_initial_value(atom(name, *args), v if v is True else self._unit(v))
        pb.set_initial_value(atom("observe-cost"), self._unit(self.gen.obs_cost_m))
        self._set_state(pb, state, objs, atom, lambda v: v)
        return pb

    def _set_state(self, pb: Problem, state: EpisodeState, objs: list[int],
                   atom: Callable[..., FNode], const: Callable[[Any], Any]) -> None:
        """Set the episode's part of the initial state, and its goals.

        Parameters
        ----------
        pb : unified_planning.model.Problem
            The problem, with its objects and static facts.
        state : EpisodeState
            The episode.
        objs : list of int
            The plots that are objects.
        atom : callable
            ``atom(name, *plots) -> FNode``.
        const : callable
            A Python value (bool, int, Fraction) to what ``set_initial_value`` takes.
        """
        inside = set(objs)
        pb.set_initial_value(atom("at", state.position), const(True))
        for p in sorted(set(state.observed) & inside):
            pb.set_initial_value(atom("observed", p), const(True))
        for p in sorted(self.gen.covered(state) & inside):
            pb.set_initial_value(atom("covered", p), const(True))
        if self.gen.variant == "numeric":
            for p in objs:
                pb.set_initial_value(atom("home-dist", p),
                                     const(self._unit(self.gen.flight_m(p, state.home))))
            pb.set_initial_value(atom("flown"), const(0))
            pb.set_initial_value(atom("budget"), const(self._unit(min(max(state.budget_m, 0.0), 1e9))))
        for g in state.goals:
            pb.add_goal(atom("covered", g))

    # ------------------------------------------------------------------ the fast path
    def _object(self, plot: int) -> Object:
        """The UP object of a plot, made once per mission (so that its expressions can be cached)."""
        o = self._objs.get(plot)
        if o is None:
            from unified_planning.model import Object

            d = self.domain()
            o = self._objs[plot] = Object(self.gen.name(plot), d["plot"], d["env"])
        return o

    def _object_exp(self, plot: int) -> FNode:
        """The FNode of a plot's object (cached: every new pair fact needs two)."""
        node = self._oexps.get(plot)
        if node is None:
            node = self._oexps[plot] = self.domain()["env"].expression_manager.ObjectExp(
                self._object(plot))
        return node

    def _atom(self, name: str, *plots: int) -> FNode:
        """The FNode ``(name p ...)``, made once per mission and re-used by every episode."""
        key = (name, plots)
        node = self._atoms.get(key)
        if node is None:
            d = self.domain()
            em = d["env"].expression_manager
            node = em.FluentExp(d["fluents"][name], [self._object_exp(p) for p in plots])
            self._atoms[key] = node
        return node

    def _const(self, value: bool | int | Fraction) -> FNode:
        """The constant FNode of a value (cached: episodes repeat distances and flags)."""
        key = (type(value), value)
        node = self._consts.get(key)
        if node is None:
            (node,) = self.domain()["env"].expression_manager.auto_promote(value)
            self._consts[key] = node
        return node

    def _statics(self, objs: list[int]) -> list[tuple[FNode, FNode]]:
        """``(fluent FNode, value FNode)`` of the static facts over ``objs``, from cached pairs.

        A fact depends only on its plots (and the field), so it is built once per mission and
        re-used by every episode whose objects include those plots.
        """
        out: list[tuple[Any, Any]] = []
        for name, facts in self.gen.static(objs).items():
            for args, v in facts:
                key = (name, args)
                fact = self._facts.get(key)
                if fact is None:
                    fact = (self._atom(name, *args),
                            self._const(True if v is True else self._unit(v)))
                    self._facts[key] = fact
                out.append(fact)
        return out

    def _memo_kind(self, pb: Problem) -> Problem:
        """Give ``pb`` the kind every episode problem of this generator has (computed once)."""
        if self._kind is None:
            self._kind = pb.kind
        pb.memo_kind(self._kind)
        return pb

    def problem(self, state: EpisodeState) -> Problem:
        """The episode as a unified-planning ``Problem``, built from per-mission pieces.

        Objects, atoms, constants and static facts are made once per mission and re-used (grid: one
        base problem with every static fact, cloned per episode; direct: the cached facts of the
        episode's plot pairs on an object-less skeleton), then the episode's initial state and goals
        are set. The result equals :meth:`reference_problem` (tests check it) but costs a fraction.
        Its ``kind`` is memoised (see :class:`EpisodeProblem`): every episode problem of one
        generator has the same kind, which unified-planning would otherwise recompute several times
        per episode (engine and validator checks).

        Returns
        -------
        EpisodeProblem
            A ``unified_planning.model.Problem``.
        """
        self.gen.check_state(state)
        objs = self.gen.objects(state)
        key = tuple(objs) if self.gen.movement == "grid" else ()
        base = self._bases.get(key)
        if base is None:
            base = self.empty(episode_problem_class())
            if self.gen.movement == "grid":
                base.add_objects([self._object(p) for p in objs])
                for fexp, val in self._statics(objs):
                    base.set_initial_value(fexp, val)
            base.set_initial_value(self._atom("observe-cost"), self._const(self._unit(self.gen.obs_cost_m)))
            if len(self._bases) > 4:
                self._bases.clear()
            self._bases[key] = base
        pb = base.clone()
        if self.gen.movement != "grid":
            pb.add_objects([self._object(p) for p in objs])
            for fexp, val in self._statics(objs):
                pb.set_initial_value(fexp, val)
        self._set_state(pb, state, objs, self._atom, self._const)
        return self._memo_kind(pb)


_EPISODE_CLASS: list[type] = []


def episode_problem_class() -> type[Problem]:
    """:class:`EpisodeProblem`, defined on first use (unified-planning is imported lazily)."""
    if not _EPISODE_CLASS:
        from unified_planning.model import Problem

        class EpisodeProblem(Problem):
            """A unified-planning ``Problem`` whose ``kind`` can be memoised once it is complete.

            ``Problem.kind`` walks every action, goal and initial value each time it is read, and
            unified-planning reads it unconditionally in ``OneshotPlanner.solve`` and three times per
            ``SequentialPlanValidator.validate``. The generator's episode problems all share one kind
            (same actions, metric and goal shape; every fluent has a default, so no undefined
            values), so :meth:`ProblemBuilder.problem` sets it once the problem is complete.
            Anything that modifies the problem afterwards must call ``memo_kind(None)``; ``clone()``
            returns a copy without the memo.
            """

            _memo: Any = None

            def memo_kind(self, kind: Any) -> None:
                """Memoise ``kind`` (a ProblemKind) as this problem's kind; ``None`` forgets it."""
                self._memo = kind

            @property
            def kind(self) -> Any:
                """The memoised kind (a copy: callers modify it), else unified-planning's."""
                return self._memo.clone() if self._memo is not None else super().kind

            def clone(self) -> Any:
                """A copy, of this class, without the memo (the copy is about to change)."""
                new = super().clone()
                new.__class__ = type(self)
                return new

        EpisodeProblem.__name__ = EpisodeProblem.__qualname__ = "EpisodeProblem"
        _EPISODE_CLASS.append(EpisodeProblem)
    return _EPISODE_CLASS[0]


def _one_line(e: BaseException) -> str:
    """An exception's message on one line."""
    s = " ".join(str(e).split())
    return s or type(e).__name__

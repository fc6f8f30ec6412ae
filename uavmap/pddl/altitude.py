"""Episode problems for ``domain/uav-altitude.pddl``: pictures to take from altitude levels.

The domain (read from ``domain/``, never copied) has plots and levels; the generator writes the
objects and facts of one episode: the flyable plots (the UAV's, home, the goal pictures' centres,
all linked at straight-line or grid metres, :class:`uavmap.movement.Movement`), the plots their
footprints cover (objects of the ``sees`` facts only), the levels ``l0`` (lowest) to ``lN`` with
``up`` between consecutive ones, the climb and descent costs from the camera model, and the goals
``(pictured p l)``.

Examples
--------
>>> from uavmap.camera import rgb
>>> from uavmap.field import paper_field
>>> gen = AltitudeGenerator(paper_field(), rgb(), obs_cost_m=20.0)
>>> text = gen.text(AltitudeEpisode(position=0, level=0, home=0, goals=[(212, 2)], budget_m=4500.0))
>>> "(pictured p212 l2)" in text and "(sees p212 l2 p212)" in text
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from uavmap.camera import CameraModel
from uavmap.errors import InputError, read_text
from uavmap.field import Field
from uavmap.movement import Movement, as_movement, plot_xy
from uavmap.pddl.domain import DOMAIN_DIR, check_generator_needs, domain_info
from uavmap.pddl.writer import num

Fact = tuple[str, tuple[str, ...], bool | float]
"""An initial fact: fluent name, object names, value (``True`` for an atom)."""

ALTITUDE_DOMAIN = DOMAIN_DIR / "uav-altitude.pddl"
"""The altitude domain users edit."""


@dataclass
class AltitudeEpisode:
    """One episode: where the UAV is (plot and level), home, the pictures to take, the budget left."""

    position: int
    level: int
    home: int
    goals: list[tuple[int, int]]
    budget_m: float


_PARSED: dict[str, dict[str, Any]] = {}
"""The parsed pieces of each domain text read in this process (one or two texts: never evicted)."""


def plot_name(plot: int) -> str:
    """The PDDL object of a plot."""
    return f"p{plot}"


def level_name(level: int) -> str:
    """The PDDL object of an altitude level."""
    return f"l{level}"


class AltitudeGenerator:
    """Writes the episode problems of the altitude domain for one field and camera.

    Parameters
    ----------
    field : Field
        The field.
    camera : CameraModel
        Levels, footprints and climb/descent costs.
    movement : {"direct", "grid"}
        How the UAV flies between plots.
    obs_cost_m : float
        Metres of flight one picture costs.
    domain : path, optional
        The domain file (default ``domain/uav-altitude.pddl``); an edited one must declare the types,
        predicates, functions and actions the problems use (:data:`uavmap.pddl.domain.NEEDS`
        ``["altitude"]``), and the problems name its domain.

    Raises
    ------
    InputError
        A domain that lacks what the problems need, naming each missing piece.
    """

    def __init__(self, field: Field, camera: CameraModel, movement: str | Movement = "direct",
                 obs_cost_m: float = 3.6, domain: str | Path | None = None) -> None:
        self.field = field
        self.camera = camera
        self.move = as_movement(field, movement)
        self.obs_cost_m = float(obs_cost_m)
        self.domain_path = Path(domain) if domain is not None else ALTITUDE_DOMAIN
        self.domain_text = read_text(self.domain_path, "PDDL domain")
        # an edited domain must declare what the problems use (a one-plot domain given with a
        # camera would otherwise get a problem of another domain's vocabulary beside it)
        self.info = domain_info(self.domain_path)
        check_generator_needs(self.info, "altitude")
        self._up: dict[str, Any] | None = None
        self._kind: Any = None

    def check(self, state: AltitudeEpisode) -> None:
        """Refuse an episode that names plots or levels the field and camera do not have."""
        n, nl = self.field.n_plots, self.camera.n_levels
        for p in [state.position, state.home] + [g for g, _ in state.goals]:
            if not 0 <= p < n:
                raise InputError(f"plot {p} is not a plot of the field (0..{n - 1})", field="episode")
        for lv in [state.level] + [lv for _, lv in state.goals]:
            if not 0 <= lv < nl:
                raise InputError(f"level {lv} is not a level of camera {self.camera.name} (0..{nl - 1})",
                                 field="episode")

    def waypoints(self, state: AltitudeEpisode) -> list[int]:
        """The flyable plots: the UAV's, home and the goal centres, sorted."""
        return sorted({state.position, state.home} | {g for g, _ in state.goals})

    def climb_m(self, lo: int, hi: int) -> float:
        """Metres of flight climbing from level ``lo`` to ``hi`` costs."""
        return self.camera.altitude_cost(lo, hi)

    def descend_m(self, hi: int, lo: int) -> float:
        """Metres of flight descending from level ``hi`` to ``lo`` costs."""
        return self.camera.altitude_cost(hi, lo)

    def facts(self, state: AltitudeEpisode) -> tuple[list[int], list[Fact]]:
        """The plot objects and the initial facts ``(name, args, value)`` of an episode."""
        self.check(state)
        way = self.waypoints(state)
        covered: set[int] = set(way)
        facts: list[Fact] = [
            ("at", (plot_name(state.position), level_name(state.level)), True)]
        for lv in range(self.camera.n_levels - 1):
            lo, hi = level_name(lv), level_name(lv + 1)
            facts += [("up", (lo, hi), True), ("climb-cost", (lo, hi), self.climb_m(lv, lv + 1)),
                      ("descend-cost", (hi, lo), self.descend_m(lv + 1, lv))]
        for p in way:
            for q in way:
                d = self.move.cost(plot_xy(self.field, p), plot_xy(self.field, q)) if p != q else math.inf
                if math.isfinite(d):  # a leg the wind forbids has no link
                    facts += [("link", (plot_name(p), plot_name(q)), True),
                              ("dist", (plot_name(p), plot_name(q)), d)]
        for p, lv in sorted(set(state.goals)):
            fp = self.camera.footprint(self.field, p, lv).tolist()
            covered.update(fp)
            facts += [("sees", (plot_name(p), level_name(lv), plot_name(q)), True) for q in fp]
        objs = sorted(covered)
        home_xy = plot_xy(self.field, state.home)
        facts += [("home-dist", (plot_name(p),), self.move.reserve_cost(plot_xy(self.field, p), home_xy))
                  for p in way]
        facts += [("observe-cost", (), self.obs_cost_m), ("flown", (), 0.0),
                  ("budget", (), min(max(0.0, state.budget_m), 1e9))]
        return objs, facts

    def text(self, state: AltitudeEpisode) -> str:
        """The episode's problem as PDDL text."""
        objs, facts = self.facts(state)
        levels = [level_name(lv) for lv in range(self.camera.n_levels)]
        way = set(self.waypoints(state))
        rest = [p for p in objs if p not in way]
        lines = ["(define (problem uav-altitude-episode)", f"  (:domain {self.info.name})",
                 "  (:objects " + " ".join(plot_name(p) for p in sorted(way)) + " - spot",
                 *(["            " + " ".join(plot_name(p) for p in rest) + " - plot"] if rest else []),
                 "            " + " ".join(levels) + " - level)", "  (:init"]
        for name, args, v in facts:
            atom = "(" + " ".join((name,) + args) + ")"
            lines.append(f"    {atom}" if v is True else f"    (= {atom} {num(float(v))})")
        lines += ["  )", "  (:goal (and " + " ".join(f"(pictured {plot_name(p)} {level_name(lv)})"
                                                  for p, lv in state.goals) + "))",
                  "  (:metric minimize (flown))", ")"]
        return "\n".join(lines) + "\n"

    def _domain(self) -> dict[str, Any]:
        """The domain parsed by unified-planning once per domain text in a process (a template problem).

        What is kept (fluents, actions, metrics, types) depends on the domain text only, not on the
        field or camera of the template, so generators of later missions reuse it (:data:`_PARSED`).
        """
        if self._up is None:
            self._up = _PARSED.get(self.domain_text)
        if self._up is None:
            from unified_planning.io import PDDLReader

            home = self.field.home
            tmpl = self.text(AltitudeEpisode(home, 0, home, [(home, 0)], 1.0))
            try:
                prob = PDDLReader().parse_problem_string(self.domain_text, tmpl)
            except Exception as e:  # noqa: BLE001 - any reader failure is the user's domain
                msg = " ".join(str(e).split()) or type(e).__name__
                raise InputError(f"unified-planning cannot read the domain: {msg}",
                                 self.domain_path) from None
            self._up = {"env": prob.environment, "fluents": {f.name: f for f in prob.fluents},
                        "actions": list(prob.actions), "metrics": list(prob.quality_metrics),
                        "plot": prob.user_type("plot"), "spot": prob.user_type("spot"),
                        "level": prob.user_type("level")}
            _PARSED[self.domain_text] = self._up
        return self._up

    def problem(self, state: AltitudeEpisode, keep: set[str] | None = None) -> Any:
        """The episode as a unified-planning ``Problem``, built from :meth:`facts` (no text parsed).

        ``keep`` (object names) builds the problem restricted to those objects (every level is kept):
        the facts over them only, what :func:`uavmap.planning.validation.restricted_problem` makes,
        without building the whole problem first.
        """
        from fractions import Fraction

        from unified_planning.model import Object

        from uavmap.pddl.builder import episode_problem_class

        d = self._domain()
        objs, facts = self.facts(state)
        if keep is not None:
            levels = {level_name(lv) for lv in range(self.camera.n_levels)}
            objs = [p for p in objs if plot_name(p) in keep]
            facts = [f for f in facts if all(a in keep or a in levels for a in f[1])]
        env = d["env"]
        em = env.expression_manager
        pb = episode_problem_class()("uav-altitude-episode", env)
        for f in d["fluents"].values():
            pb.add_fluent(f, default_initial_value=False if f.type.is_bool_type() else 0)
        for a in d["actions"]:
            pb.add_action(a)
        for m in d["metrics"]:
            pb.add_quality_metric(m)
        way = set(self.waypoints(state))
        names = {plot_name(p): Object(plot_name(p), d["spot" if p in way else "plot"], env) for p in objs}
        names.update({level_name(lv): Object(level_name(lv), d["level"], env)
                      for lv in range(self.camera.n_levels)})
        pb.add_objects(list(names.values()))
        fl = d["fluents"]
        for name, args, v in facts:
            atom = em.FluentExp(fl[name], [em.ObjectExp(names[a]) for a in args])
            pb.set_initial_value(atom, True if v is True else Fraction(num(float(v))))
        for p, lv in state.goals:
            pb.add_goal(em.FluentExp(fl["pictured"], [em.ObjectExp(names[plot_name(p)]),
                                                      em.ObjectExp(names[level_name(lv)])]))
        # every episode problem of this generator has one kind (same actions, metric, goal shape,
        # defaults for every fluent): computed once, memoised (see EpisodeProblem)
        if self._kind is None:
            self._kind = pb.kind
        pb.memo_kind(self._kind)
        return pb

    def write(self, state: AltitudeEpisode, out_dir: str | Path,
              about: dict[str, str] | None = None) -> tuple[Path, Path]:
        """Write ``domain.pddl`` (the domain file as is) and ``problem.pddl`` into ``out_dir``.

        ``about`` becomes the problem's header, one ``; key: value`` comment line each.
        """
        from uavmap.pddl.writer import write_pair

        head = "".join(f"; {k}: {v}\n" for k, v in (about or {}).items())
        return write_pair(out_dir, self.domain_text, head + self.text(state))

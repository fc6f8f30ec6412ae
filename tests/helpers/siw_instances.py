"""UAV-like test instances for the SIW engine tests (grid and direct movement models)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[1] / "data" / "siw"
SIDE = 3.0


def _coords(cols: int, i: int) -> tuple[float, float]:
    return (i % cols) * SIDE, (i // cols) * SIDE


def _neighbours(cols: int, rows: int, i: int) -> list[int]:
    x, y = i % cols, i // cols
    out = []
    for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        if 0 <= x + dx < cols and 0 <= y + dy < rows:
            out.append((y + dy) * cols + x + dx)
    return out


def instance(cols: int, rows: int, goals: list[int], start: int, home: int, budget: float,
             movement: str = "grid") -> dict:
    """Describe an instance: plots, links, distances, near pairs (numbers in metres)."""
    if movement == "grid":
        plots = list(range(cols * rows))
        links = [(i, j) for i in plots for j in _neighbours(cols, rows, i)]
        dist = {(i, j): SIDE for i, j in links}
    else:
        plots = sorted({start, home, *goals})
        links = [(i, j) for i in plots for j in plots if i != j]
        dist = {(i, j): math.dist(_coords(cols, i), _coords(cols, j)) for i, j in links}
    pset = set(plots)
    near = [(i, i) for i in plots] + [(i, j) for i in plots for j in _neighbours(cols, rows, i) if j in pset]
    home_dist = {}
    for i in plots:
        if movement == "grid":
            hx, hy = _coords(cols, home)
            x, y = _coords(cols, i)
            home_dist[i] = abs(hx - x) + abs(hy - y)
        else:
            home_dist[i] = math.dist(_coords(cols, i), _coords(cols, home))
    return dict(plots=plots, links=links, dist=dist, near=near, home_dist=home_dist, goals=goals,
                start=start, home=home, budget=budget)


def problem_text(inst: dict, variant: str = "numeric", observe_cost: float = 3.6, name: str = "uav") -> str:
    """PDDL problem text for ``inst`` (numeric domain or classical cost domain, decimetres)."""
    p = lambda i: f"p{i}"
    lines = [f"(define (problem {name})", f"  (:domain uav-{variant})",
             "  (:objects " + " ".join(p(i) for i in inst["plots"]) + " - plot)", "  (:init",
             f"    (at {p(inst['start'])})"]
    lines += [f"    (link {p(i)} {p(j)})" for i, j in inst["links"]]
    lines += [f"    (near {p(i)} {p(j)})" for i, j in inst["near"]]
    if variant == "numeric":
        lines += [f"    (= (dist {p(i)} {p(j)}) {d:.3f})" for (i, j), d in inst["dist"].items()]
        lines += [f"    (= (home-dist {p(i)}) {d:.3f})" for i, d in inst["home_dist"].items()]
        lines += [f"    (= (observe-cost) {observe_cost})", "    (= (flown) 0)",
                  f"    (= (budget) {inst['budget']})"]
        metric = "(:metric minimize (flown))"
    else:
        lines += [f"    (= (dist {p(i)} {p(j)}) {round(d * 10)})" for (i, j), d in inst["dist"].items()]
        lines += [f"    (= (observe-cost) {round(observe_cost * 10)})", "    (= (total-cost) 0)"]
        metric = "(:metric minimize (total-cost))"
    lines.append("  )")
    lines.append("  (:goal (and " + " ".join(f"(covered {p(g)})" for g in inst["goals"]) + "))")
    lines.append("  " + metric + ")")
    return "\n".join(lines) + "\n"


def random_instance(seed: int, cols: int = 5, rows: int = 5, n_goals: int = 4, movement: str = "grid",
                    slack: float = 1.0) -> dict:
    """Random small instance; ``slack`` scales a budget around a rough tour length."""
    rng = np.random.default_rng(seed)
    n = cols * rows
    picks = rng.choice(n, size=n_goals + 1, replace=False)
    start = int(picks[0])
    goals = [int(g) for g in picks[1:]]
    rough = sum(abs(_coords(cols, a)[0] - _coords(cols, b)[0])
                + abs(_coords(cols, a)[1] - _coords(cols, b)[1]) for a, b in zip([start, *goals], goals))
    rough += 3.6 * n_goals
    return instance(cols, rows, goals, start, start, round(rough * slack, 1), movement)


def up_problem(domain_file: str | Path, inst: dict, observe_cost: float = 3.6):
    """Build a UP Problem through the UP API on a parsed domain (no problem-file parsing)."""
    from unified_planning.io import PDDLReader
    from unified_planning.model import Object

    base = PDDLReader().parse_problem(str(domain_file))
    problem = base.clone()
    plot = problem.user_type("plot")
    objs = {i: Object(f"p{i}", plot) for i in inst["plots"]}
    problem.add_objects(objs.values())
    f = {fl.name: fl for fl in problem.fluents}
    problem.set_initial_value(f["at"](objs[inst["start"]]), True)
    for i, j in inst["links"]:
        problem.set_initial_value(f["link"](objs[i], objs[j]), True)
    for i, j in inst["near"]:
        problem.set_initial_value(f["near"](objs[i], objs[j]), True)
    for (i, j), d in inst["dist"].items():
        problem.set_initial_value(f["dist"](objs[i], objs[j]), round(d, 3))
    for i, d in inst["home_dist"].items():
        problem.set_initial_value(f["home-dist"](objs[i]), round(d, 3))
    problem.set_initial_value(f["observe-cost"](), observe_cost)
    problem.set_initial_value(f["flown"](), 0)
    problem.set_initial_value(f["budget"](), inst["budget"])
    for g in inst["goals"]:
        problem.add_goal(f["covered"](objs[g]))
    from unified_planning.shortcuts import MinimizeExpressionOnFinalState
    problem.add_quality_metric(MinimizeExpressionOnFinalState(f["flown"]()))
    return problem

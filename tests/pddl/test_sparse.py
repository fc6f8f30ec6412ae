"""Sparse direct-movement problems (#10): few links, valid PDDL, plans valid on the full model."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from uavmap.field import Field
from uavmap.pddl import EpisodeState, ProblemGenerator
from uavmap.pddl.generator import sparse_links


@pytest.fixture(scope="module")
def sparse_case() -> tuple[Field, EpisodeState]:
    f = Field.grid(40, 40, 3.0)
    rng = np.random.default_rng(3)
    goals = [int(g) for g in rng.choice(f.n_plots, 40, replace=False) if g != f.home][:28]
    return f, EpisodeState(position=f.home, home=f.home, goals=goals, observed=set(), budget_m=5000.0)


def test_sparse_links_are_few_and_connected(sparse_case: tuple[Field, EpisodeState]) -> None:
    f, st = sparse_case
    gen = ProblemGenerator(f, obs_cost_m=20.0)
    objs = gen.objects(st)
    links = gen.static(objs)["link"]
    n = len(objs)
    assert n > gen.sparse_above and len(links) < n * (n - 1) / 2
    assert len(links) <= 2 * (n - 1 + n * gen.k_nearest + n - 1)
    pairs = {pq for pq, _ in links}
    assert all((q, p) in pairs for p, q in pairs)  # both directions
    seen, todo = {objs[0]}, [objs[0]]  # every object reachable from the UAV's plot
    while todo:
        p = todo.pop()
        for a, b in pairs:
            if a == p and b not in seen:
                seen.add(b)
                todo.append(b)
    assert seen == set(objs)
    assert sparse_links(f, objs, 3) != sparse_links(f, objs, 8)


@pytest.mark.slow
def test_sparse_problem_is_valid_pddl_and_its_plan_valid_on_the_full_model(
        sparse_case: tuple[Field, EpisodeState], tmp_path: Path) -> None:
    from unified_planning.io import PDDLReader
    from unified_planning.plans import ActionInstance, SequentialPlan
    from unified_planning.shortcuts import OneshotPlanner

    import planners  # noqa: F401 - registers siw
    from uavmap.planning.validation import validate

    f, st = sparse_case
    sparse = ProblemGenerator(f, obs_cost_m=20.0)
    full = ProblemGenerator(f, obs_cost_m=20.0, sparse_above=10**9)
    d, p = sparse.write(st, tmp_path / "sparse")
    text = p.read_text()
    assert text.count("(link ") < full.text(st).count("(link ")
    problem = PDDLReader().parse_problem(str(d), str(p))  # an independent reader accepts the file
    with OneshotPlanner(name="siw") as engine:
        res = engine.solve(problem)
    assert res.plan is not None and len(res.plan.actions) > 0
    # unified-planning's validator (the undefined dist of unlinked pairs is never read)
    assert validate(problem, res.plan)[0]
    # the same plan, action by action, on the full (every pair linked) problem
    fd, fp = full.write(st, tmp_path / "full")
    fproblem = PDDLReader().parse_problem(str(fd), str(fp))
    objs = {o.name: o for o in fproblem.all_objects}
    acts = {a.name: a for a in fproblem.actions}
    plan = SequentialPlan([ActionInstance(acts[a.action.name], [objs[str(x)] for x in a.actual_parameters])
                           for a in res.plan.actions])
    ok, flown, why = validate(fproblem, plan)
    assert ok, why
    assert flown == pytest.approx(validate(problem, res.plan)[1])  # same cost on both models
    covered = {str(a.actual_parameters[0]) for a in res.plan.actions if a.action.name == "observe"}
    assert covered  # it observes, and the goals it leaves uncovered are covered by neighbours

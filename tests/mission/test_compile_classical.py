"""Engines without numeric fluents fly the default mission through the soft-goal compilation
(uavmap/planning/soft_goals.py): the compiled PDDL is standard, what flies is Fast Downward's plan, and
the Lagrangian search never returns a plan over the budget."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.helpers.cli import run
from tests.helpers.domains import events, plain_field

pytest.importorskip("up_fast_downward")


@pytest.fixture(scope="module")
def fd_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A short mission with --planner fast-downward (hover cost, 150 m: a few episodes)."""
    tmp = tmp_path_factory.mktemp("classical")
    out = tmp / "run"
    code, _, err = run(["mission", "--field", str(plain_field(tmp)), "--cost-model", "hover",
                        "--budget", "150",
                        "--planner", "fast-downward", "--quiet", "--out", str(out),
                        "--problems", str(tmp / "problems")])
    assert code == 0, err
    return out


@pytest.mark.slow
def test_fast_downward_flies_its_own_plans_within_the_budget(fd_run: Path) -> None:
    eps = events(fd_run / "journal.jsonl", "episode")
    flown = [e for e in eps if not e["info"].get("fallback")]
    assert flown, "no episode flew Fast Downward's plan"
    for e in eps:
        assert e["info"]["engine"] == "fast-downward"
    for e in flown:
        info = e["info"]
        assert e["source"] == "fast-downward" and info["replay"] == "ok" and info["plan"]
        assert info["compiled"].startswith("soft goals to action costs")
        assert any(w["fits"] for w in info["weights"] if "fits" in w)
        assert info["metres"] <= 150.0
    summary = json.loads((fd_run / "summary.json").read_text())
    assert summary["planner"] == "fast-downward" and summary["distance_m"] <= 150.0 + 1e-6
    assert summary["observed"] >= len(flown)


@pytest.mark.slow
def test_the_compiled_pddl_is_read_by_unified_planning_and_the_pddl_parser(fd_run: Path) -> None:
    from pddl import parse_domain, parse_problem
    from unified_planning.io import PDDLReader

    folder = fd_run.parent / "problems"
    dom, prob = folder / "0001-classical-domain.pddl", folder / "0001-classical.pddl"
    pb = PDDLReader().parse_problem(str(dom), str(prob))
    assert {a.name for a in pb.actions} == {"goto", "observe", "end", "collect", "forgo"}
    # numbers only as static action costs (UP reads PDDL's untyped functions as reals)
    assert "ACTIONS_COST" in pb.kind.features
    assert not {"NUMERIC_FLUENTS", "INT_FLUENTS", "REAL_FLUENTS"} & pb.kind.features
    assert {a.name for a in parse_domain(dom).actions} == {"goto", "observe", "end", "collect", "forgo"}
    assert len(parse_problem(prob).goal.operands) >= 2  # (done p) for the candidates, home
    code, out, err = run(["plan", str(dom), str(prob), "--planner", "fast-downward", "--json"])
    assert code == 0, err
    plan = json.loads(out)["plan"]
    assert any(a.startswith("(end") for a in plan)


def _episode(budget: float) -> tuple[object, object, object]:
    """A 6 x 6 field of 3 m plots, hover cost, neighbours sharing a third of their uncertainty."""
    from scipy.sparse import csr_matrix

    from uavmap.field import Field
    from uavmap.movement import Movement
    from uavmap.pddl.coverage import CoverageEpisode, CoverageGenerator

    field = Field.grid(6, 6, 3.0)
    n = field.n_plots
    d = np.linalg.norm(field.centers[:, None] - field.centers[None], axis=2)
    share = csr_matrix(np.where(d < 1e-9, 1.0, np.where(d < 3.5, 1 / 3, 0.0)))
    gen = CoverageGenerator(field, Movement(field), 20.0, share)
    ep = CoverageEpisode(position=0, home=0, observed=set(), uncertainty=np.full(n, 0.5), budget_m=budget)
    return gen, ep, gen.problem(ep)


def test_the_candidates_rewards_are_the_greedy_marginal_gains() -> None:
    """Neighbours of a chosen plot get the gain left (a modular lower bound of the overlap metric)."""
    from uavmap.planning.soft_goals import SoftGoalCompiler

    gen, _, pb = _episode(400.0)
    ep = SoftGoalCompiler(pb, gen.up()).episode(pb)
    r = list(ep.rewards.values())
    assert r == sorted(r, reverse=True) and r[0] > r[-1] > 0
    assert r[0] == pytest.approx(0.5 * (1 + 4 / 3), abs=1e-3)  # an inner plot: itself and 4 neighbours


def test_the_lagrangian_search_never_returns_an_over_budget_plan() -> None:
    """The first weight is made almost free (every leg costs ~0): that plan observes every candidate
    and overspends; the search raises the weight, and only a plan that replays within the budget (and
    the way home) is returned."""
    from uavmap.pddl.coverage import ActionCosts, replay
    from uavmap.planning.soft_goals import SoftGoalPlanner

    gen, ep, pb = _episode(120.0)
    planner = SoftGoalPlanner("fast-downward", pb, gen.up(), first_weight=0.25)
    res = planner.solve(pb, timeout=20.0)
    tries = planner.journal["weights"]
    assert tries[0]["fits"] is False, tries[0]
    assert res.plan is not None, planner.journal
    chosen = [t for t in tries if t["weight"] == planner.journal["weight"]]
    assert chosen and all(t["fits"] for t in chosen)
    steps = gen.steps_of(res.plan)
    costs = ActionCosts(pb, memo=gen.up())(res.plan)
    ok, why, energy = replay(gen, ep, steps, costs)
    assert ok, why
    assert energy[-1] + float(gen.home_m(steps[-1][1])) <= 120.0 + 1e-6
    assert sum(1 for k, _ in steps if k == "observe") >= 1

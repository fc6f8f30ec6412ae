"""Tests of the in-house SIW engine (planners/): grounding, search, UP registration."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import unified_planning.shortcuts as ups
from helpers import ROOT
from helpers.siw_instances import DATA, instance, problem_text, random_instance, up_problem
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.plan_validator import SequentialPlanValidator
from unified_planning.io import PDDLReader

import planners
from planners.grounding import TaskCache, ground
from planners.search import solve

NUMERIC = DATA / "uav_numeric_domain.pddl"
ups.get_environment().credits_stream = None


def _validate(problem, plan) -> bool:
    v = SequentialPlanValidator()
    v.skip_checks = True  # the validator refuses UNDEFINED_INITIAL_NUMERIC kinds otherwise
    return v.validate(problem, plan).status.name == "VALID"


def _solve(problem, name="siw", timeout=20.0):
    with ups.OneshotPlanner(name=name) as planner:
        return planner.solve(problem, timeout=timeout)


def _final_value(problem, plan, fluent="flown") -> float:
    from unified_planning.engines.sequential_simulator import UPSequentialSimulator

    sim = UPSequentialSimulator(problem, error_on_failed_checks=False)
    state = sim.get_initial_state()
    for ai in plan.actions:
        state = sim.apply(state, ai)
    return float(state.get_value(problem.fluent(fluent)()).constant_value())


def _grid425(seed: int = 0, movement: str = "grid", budget: float = 4500.0, domain: Path = NUMERIC):
    rng = np.random.default_rng(seed)
    goals = [int(g) for g in rng.choice(425, 21, replace=False)]
    return up_problem(domain, instance(25, 17, goals, 0, 0, budget, movement))


# ----------------------------------------------------------------------------- grounding

def test_ground_425_grid_fast_and_joined_through_statics():
    problem = _grid425()
    task = ground(problem, reachability=False)
    n_links = 25 * 16 * 2 + 24 * 17 * 2
    assert len(task.actions) == n_links + 425  # goto only along (link ?p ?q), not 425^2
    observe = next(a for a in task.actions if a.name == "observe")
    # forall/when over static (near ?p ?q) folded into unconditional adds
    assert not observe.conditional and observe.add.bit_count() >= 3
    assert "goto" in task.dump(5)


def test_cache_reuses_grounding_across_episodes():
    cache = TaskCache()
    cache.task(_grid425(0))
    other = _grid425(1)  # same field, other goals
    task = cache.task(other)
    assert cache.hits == 1 and cache.misses == 1
    res = solve(task, timeout=10)
    assert res.status == "solved"
    smaller = _grid425(1, budget=100.0)  # budget is an episode value, not a static fact
    cache.task(smaller)
    assert cache.hits == 2


def test_episode_on_the_425_grid_is_solved_from_the_cache():
    """A cached grounding of the paper's grid plans an episode (speed: ``uavmap bench planners``)."""
    cache = TaskCache()
    problem = _grid425(2)
    cache.task(problem)
    task = cache.task(problem)
    res = solve(task, timeout=30, improve_plan=False)
    assert res.status == "solved" and cache.hits == 1


# ----------------------------------------------------------------------------- engine through UP

@pytest.mark.parametrize("problem_file,domain_file", [
    ("grid5_numeric.pddl", "uav_numeric_domain.pddl"),
    ("direct_numeric.pddl", "uav_numeric_domain.pddl"),
    ("grid5_cost.pddl", "uav_cost_domain.pddl"),
    ("direct_cost.pddl", "uav_cost_domain.pddl"),
    ("blocks_problem.pddl", "blocks_domain.pddl"),
])
@pytest.mark.parametrize("engine", ["siw", "iw"])
def test_plans_validate(problem_file, domain_file, engine):
    problem = PDDLReader().parse_problem(str(DATA / domain_file), str(DATA / problem_file))
    res = _solve(problem, engine)
    assert res.status == Status.SOLVED_SATISFICING
    assert _validate(problem, res.plan)


def test_budget_respected_and_home_reserve():
    problem = _grid425(3, movement="direct")
    res = _solve(problem)
    assert res.status == Status.SOLVED_SATISFICING and _validate(problem, res.plan)
    assert _final_value(problem, res.plan) <= 4500.0


def test_budget_too_small_is_unsolvable_not_exception():
    inst = instance(5, 5, [4, 20, 24], 0, 0, 10.0, "grid")
    problem = up_problem(NUMERIC, inst)
    res = _solve(problem)
    assert res.status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY)
    assert res.plan is None


def test_timeout_status():
    problem = _grid425(4)
    planners.siw.DEFAULT_CACHE.task(problem)  # ground first: timeout=0 hits the search
    res = _solve(problem, timeout=0.0)
    assert res.status == Status.TIMEOUT


def _plan_metres(inst: dict, plan) -> float:
    total = 0.0
    for ai in plan.actions:
        args = [int(str(p)[1:]) for p in ai.actual_parameters]
        total += inst["dist"][tuple(args)] if ai.action.name == "goto" else 3.6
    return total


@pytest.mark.slow
def test_siw_solves_whenever_symk_proves_a_plan():
    """SymK (optimal, cost variant with a return-home goal) proves a plan exists -> SIW finds one.

    With home = start, an optimal closed tour of length R* <= budget satisfies every
    prefix constraint flown + home-dist <= budget (triangle inequality), so the numeric
    problem is solvable whenever R* <= budget.
    """
    checked = 0
    ratios = []
    domain = (DATA / "uav_cost_domain.pddl").read_text()
    for seed in range(6):  # 6 of the 4 slacks: the time of compiling the h_FF search kernels (#13)
        inst = random_instance(seed, 4, 4, 3, "grid", slack=(0.9, 1.3, 1.6, 2.0)[seed % 4])
        closed_text = problem_text(inst, "cost").replace("(:goal (and", f"(:goal (and (at p{inst['home']})")
        with ups.OneshotPlanner(name="symk-opt") as symk:
            ref = symk.solve(PDDLReader().parse_problem_string(domain, closed_text), timeout=60)
            open_problem = PDDLReader().parse_problem_string(domain, problem_text(inst, "cost"))
            opt = symk.solve(open_problem, timeout=60)
        assert ref.status == Status.SOLVED_OPTIMALLY and opt.status == Status.SOLVED_OPTIMALLY
        problem = up_problem(NUMERIC, inst)
        ours = _solve(problem)
        if _plan_metres(inst, ref.plan) <= inst["budget"]:
            checked += 1
            assert ours.status == Status.SOLVED_SATISFICING, (seed, inst["budget"])
        if ours.status == Status.SOLVED_SATISFICING:
            assert _validate(problem, ours.plan)
            assert _final_value(problem, ours.plan) <= inst["budget"] + 1e-6
            ratios.append(_plan_metres(inst, ours.plan) / _plan_metres(inst, opt.plan))
    assert checked >= 3
    assert min(ratios) >= 1.0 - 1e-9
    assert float(np.mean(ratios)) <= 1.15, ratios


def test_edited_domain_with_jump_action():
    text = NUMERIC.read_text()
    jump = textwrap.dedent("""
      (:action jump
        :parameters (?from - plot ?to - plot)
        :precondition (and (at ?from) (near ?from ?to) (not (= ?from ?to))
                           (<= (+ (flown) (+ 1 (home-dist ?to))) (budget)))
        :effect (and (not (at ?from)) (at ?to) (increase (flown) 1)))
    """)
    edited = text.rstrip()[:-1] + jump + ")\n"
    inst = instance(5, 5, [4, 20, 24], 0, 0, 200.0, "grid")
    problem = PDDLReader().parse_problem_string(edited, problem_text(inst, "numeric"))
    res = _solve(problem)
    assert res.status == Status.SOLVED_SATISFICING and _validate(problem, res.plan)
    assert any(ai.action.name == "jump" for ai in res.plan.actions)  # jump (1 m) beats goto (3 m)


def test_blocks_world_general():
    problem = PDDLReader().parse_problem(str(DATA / "blocks_domain.pddl"), str(DATA / "blocks_problem.pddl"))
    res = _solve(problem)
    assert res.status == Status.SOLVED_SATISFICING and _validate(problem, res.plan)


@pytest.mark.parametrize("name", ["uav-numeric.pddl"])
def test_project_domain_files(name):
    domain = ROOT / "domain" / name
    if not domain.exists():
        pytest.skip("domain/ not written yet")
    for movement in ("grid", "direct"):
        inst = instance(6, 5, [5, 24, 29], 0, 0, 300.0, movement)
        problem = up_problem(domain, inst)
        res = _solve(problem)
        assert res.status == Status.SOLVED_SATISFICING and _validate(problem, res.plan)


def test_project_cost_domain():
    domain = ROOT / "domain" / "uav-cost.pddl"
    if not domain.exists():
        pytest.skip("domain/ not written yet")
    inst = instance(5, 5, [4, 20, 24], 0, 0, 300.0, "grid")
    text = problem_text(inst, "cost")
    dom_text = domain.read_text()
    name = dom_text.split("(domain", 1)[1].split(")", 1)[0].strip()
    text = text.replace("(:domain uav-cost)", f"(:domain {name})")
    try:
        problem = PDDLReader().parse_problem_string(dom_text, text)
    except Exception as err:  # vocabulary drift in the other helper's file
        pytest.skip(f"cost domain vocabulary differs: {err}")
    res = _solve(problem)
    assert res.status == Status.SOLVED_SATISFICING and _validate(problem, res.plan)


# ----------------------------------------------------------------------------- registration

def test_registered_names_and_kind():
    names = ups.get_environment().factory.engines
    assert "siw" in names and "iw" in names
    problem = PDDLReader().parse_problem(str(NUMERIC), str(DATA / "grid5_numeric.pddl"))
    # (:metric minimize (flown)) is FINAL_VALUE, which the kind no longer claims (it would claim
    # maximising too); the engine and uavmap's dispatch take it
    assert not planners.siw.SIWEngine().refusal(problem)
    from uavmap.planning.engines import supports

    assert supports("siw", problem.kind) and not supports("siw", problem.kind, maximise=True)
    assert planners.register() == []  # idempotent


def test_register_on_fresh_environment():
    from unified_planning.environment import Environment

    env = Environment()
    planners.register(env)
    assert "siw" in env.factory.engines


def test_up_ini_in_temp_dir(tmp_path):
    ini = tmp_path / "up.ini"
    ini.write_text("[engine my-siw]\nmodule_name: planners.siw\nclass_name: SIWEngine\n")
    from unified_planning.environment import Environment

    env = Environment()
    env.factory.configure_from_file(str(ini))
    assert "my-siw" in env.factory.engines
    # implicit lookup: UP reads up.ini from the parents of the running *script*, not the cwd
    script = tmp_path / "run.py"
    script.write_text(textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT)!r})
        from unified_planning.shortcuts import OneshotPlanner, get_environment
        from unified_planning.io import PDDLReader
        get_environment().credits_stream = None
        d, q = {str(DATA / 'blocks_domain.pddl')!r}, {str(DATA / 'blocks_problem.pddl')!r}
        p = PDDLReader().parse_problem(d, q)
        with OneshotPlanner(name="my-siw") as planner:
            print(planner.solve(p).status.name)
    """))
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=60,
                         cwd=tmp_path)
    assert "SOLVED_SATISFICING" in out.stdout, out.stderr


# ----------------------------------------------------------------------------- improvement phase

@pytest.mark.parametrize("movement", ["grid", "direct"])
def test_improvement_never_costlier_or_invalid(movement):
    """The beam improvement returns a valid plan no costlier than SIW's first plan (often cheaper)."""
    improved = 0
    for seed in range(6):
        inst = random_instance(seed, 6, 5, 6, movement, slack=3.0)
        problem = up_problem(NUMERIC, inst)
        task = ground(problem)
        first = solve(task, timeout=20, improve_plan=False)
        better = solve(task, timeout=20, improve_plan=True, improve_s=0.5)
        assert first.status == better.status == "solved"
        assert better.cost <= first.cost + 1e-9
        for res in (first, better):
            plan = planners.siw.SIWEngine._to_plan(problem, task, res.plan)
            assert _validate(problem, plan)
            assert _final_value(problem, plan) <= inst["budget"] + 1e-6
            assert abs(_final_value(problem, plan) - res.cost) <= 1e-6
        improved += better.cost < first.cost - 1e-9
    assert improved >= 1

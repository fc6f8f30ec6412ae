"""The bridge: every engine's plans validate and fit the budget; failures are results; fallbacks work."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from uavmap.field import Field
from uavmap.pddl import DOMAIN_DIR, EpisodeState, ProblemGenerator
from uavmap.planning import Planner, available_engines, solve_pddl, validate

FIELD = Field.grid(5, 4, 3.0)
ENGINES = [e for e in ("siw", "fast-downward", "symk", "enhsp", "lapkt-bfws") if e in available_engines()]


def _fits(planner: Planner, state: EpisodeState, steps) -> bool:
    """Independent budget + home-reserve check of the executor's steps."""
    pos, flown = state.position, 0.0
    for s in steps:
        gen = planner.generator("cost")
        flown += planner.obs_cost_m if s.kind == "observe" else gen.flight_m(pos, s.plot)
        pos = s.plot if s.kind == "goto" else pos
        if flown + planner.generator("cost").flight_m(pos, state.home) > state.budget_m + 1e-6:
            return False
    return True


@pytest.mark.parametrize("movement", ["direct", "grid"])
@pytest.mark.parametrize("engine", ENGINES)
def test_each_engine_plan_validates_and_fits(engine, movement):
    pl = Planner(FIELD, engine=engine, movement=movement, fallbacks=(), timeout_s=60)
    st = EpisodeState(position=6, home=0, goals=[19, 3, 15], observed={0}, budget_m=80.0)
    r = pl.plan(st)
    assert r.status == "solved", r.message
    assert r.engine == engine and r.goals == [19, 3, 15]
    gen = pl.generator(r.variant)
    plan = __import__("uavmap.planning", fromlist=["parse_plan_text"]).parse_plan_text(
        gen.problem(st), "\n".join(r.actions))
    assert validate(gen.problem(st), plan)[0]
    assert _fits(pl, st, r.steps)
    covered = set()
    for s in r.steps:
        if s.kind == "observe":
            covered |= {s.plot, *map(int, FIELD.neighbours[s.plot])}
    assert {19, 3, 15} <= covered


def test_budget_too_small_is_unsolvable_not_an_exception():
    pl = Planner(FIELD, engine="fast-downward", fallbacks=())
    r = pl.plan(EpisodeState(position=0, home=0, goals=[19], observed=set(), budget_m=5.0))
    assert r.status == "unsolvable" and r.steps == []


def test_over_budget_drops_the_lowest_gain_goal():
    pl = Planner(FIELD, engine="fast-downward", movement="direct", fallbacks=())
    # 19 (far corner) alone fits; 19 then 4 (the other far corner) does not
    st = EpisodeState(position=0, home=0, goals=[19, 4], observed=set(), budget_m=36.0)
    r = pl.plan(st)
    assert r.status == "solved" and r.goals == [19]
    assert _fits(pl, st, r.steps)


# ------------------------------------------------------------------ failing engines
@pytest.fixture(scope="module")
def fake_engines():
    from helpers.fake_engines import register_fake_engines

    register_fake_engines()


@pytest.mark.parametrize("name,status", [("test-crash", "error"), ("test-slow", "timeout"),
                                         ("test-dying", "error")])
def test_failing_engine_is_a_result_and_falls_back(fake_engines, name, status):
    st = EpisodeState(position=0, home=0, goals=[19], observed=set(), budget_m=100.0)
    alone = Planner(FIELD, engine=name, fallbacks=()).plan(st)
    assert alone.status == status and alone.engine == name and alone.message
    saved = Planner(FIELD, engine=name, fallbacks=("fast-downward",)).plan(st)
    assert saved.status == "solved" and saved.engine == "fast-downward"
    assert "fell back" in saved.message


def test_unknown_planner_is_an_input_error():
    from uavmap.errors import InputError

    with pytest.raises(InputError, match="unknown or uninstalled planner 'nope'"):
        Planner(FIELD, engine="nope")


# ------------------------------------------------------------------ edited domains
@pytest.mark.parametrize("variant,engine,old,new,per_obs", [
    ("cost", "fast-downward", "(increase (total-cost) (observe-cost))", "(increase (total-cost) 100)",
     100 - 36),
    ("numeric", "enhsp", "(increase (flown) (observe-cost))", "(increase (flown) 10)", 10 - 3.6),
])
def test_editing_the_observe_cost_changes_plan_cost(tmp_path, variant, engine, old, new, per_obs):
    if engine not in available_engines():
        pytest.skip(f"{engine} not installed")
    edited = tmp_path / "edited.pddl"
    text = (DOMAIN_DIR / f"uav-{variant}.pddl").read_text()
    assert old in text
    edited.write_text(text.replace(old, new))
    st = EpisodeState(position=0, home=0, goals=[14], observed=set(), budget_m=100.0)
    costs = []
    for dom in (DOMAIN_DIR / f"uav-{variant}.pddl", edited):
        gen = ProblemGenerator(FIELD, "direct", domain=dom)
        d, p = gen.write(st, tmp_path / dom.stem)
        r = solve_pddl(d, p, engine, 60)
        assert r.status == "solved", r.message
        costs.append((r.cost_m, sum(a.startswith("(observe") for a in r.actions)))
    (c0, n0), (c1, n1) = costs
    assert n0 == n1 == 1
    assert c1 - c0 == pytest.approx(per_obs * n1, abs=1e-6)


def test_planner_uses_an_edited_domain(tmp_path):
    edited = tmp_path / "cost.pddl"
    shutil.copy(DOMAIN_DIR / "uav-cost.pddl", edited)
    pl = Planner(FIELD, engine="fast-downward", domains={"cost": edited}, fallbacks=())
    assert pl.generator("cost").domain_path == edited
    assert pl.plan(EpisodeState(0, 0, [19], set(), 100.0)).status == "solved"


# ------------------------------------------------------------------ SIW against SymK
@pytest.mark.slow
@pytest.mark.skipif("siw" not in ENGINES or "symk" not in ENGINES, reason="needs siw and symk")
def test_siw_finds_a_plan_whenever_symk_proves_one_exists():
    rng = np.random.default_rng(3)
    field = Field.grid(4, 3, 3.0)
    checked = 0
    for _ in range(8):
        goals = [int(g) for g in rng.choice(np.arange(1, 12), size=3, replace=False)]
        st = EpisodeState(0, 0, goals, set(), float(rng.uniform(15, 45)))
        opt = Planner(field, engine="symk", movement="grid", fallbacks=(), timeout_s=60)
        ref = opt.plan(st)
        if ref.status != "solved" or ref.goals != goals:
            continue  # SymK's optimum (cost only) does not fit: no claim about existence
        checked += 1
        r = Planner(field, engine="siw", movement="grid", fallbacks=(), timeout_s=30).plan(st)
        assert r.status == "solved" and r.goals == goals, (st, r.message)
    assert checked >= 2


# ------------------------------------------------------------------ validation on the plan's objects
def _siw_plan(movement: str, st: EpisodeState):
    from uavmap.planning import solve_in_process

    pl = Planner(FIELD, engine="siw", movement=movement, fallbacks=())
    pb = pl.generator("numeric").problem(st)
    return pb, solve_in_process(pl._instance("siw"), pb, 30).plan


@pytest.mark.skipif("siw" not in ENGINES, reason="needs siw")
def test_validation_on_the_plans_objects_agrees_with_the_whole_problem():
    from unified_planning.plans import SequentialPlan

    from uavmap.planning import plan_objects, restricted_problem, restriction_is_sound

    st = EpisodeState(position=6, home=0, goals=[19, 3, 15], observed={0}, budget_m=80.0)
    pb, plan = _siw_plan("grid", st)
    assert restriction_is_sound(pb)
    keep = plan_objects(pb, plan)
    small = restricted_problem(pb, keep)
    assert len(small.all_objects) < len(pb.all_objects) == FIELD.n_plots
    assert {o.name for o in small.all_objects} == {o.name for o in keep}
    bad_plans = [SequentialPlan(plan.actions[:-1]),  # the last goal never covered
                 SequentialPlan(plan.actions[1:]),  # first action skipped: inapplicable
                 SequentialPlan(list(plan.actions) + [plan.actions[-1]])]  # observes twice
    for p in [plan, *bad_plans]:
        full = validate(pb, p)
        assert validate(pb, p, restrict_to_plan=True)[:2] == full[:2]
        assert validate(small, p)[:2] == full[:2]
    assert validate(pb, plan)[0] and not any(validate(pb, p, True)[0] for p in bad_plans)


def test_restriction_is_refused_where_it_could_change_the_verdict(tmp_path):
    from uavmap.planning import restriction_is_sound

    text = (DOMAIN_DIR / "uav-numeric.pddl").read_text()
    quantified = text.replace("(at ?p) (not (observed ?p))",
                              "(at ?p) (not (observed ?p)) (exists (?r - plot) (near ?p ?r))")
    numeric_forall = text.replace("(forall (?q - plot) (when (near ?p ?q) (covered ?q)))",
                                  "(forall (?q - plot) (when (near ?p ?q) (increase (flown) 1)))")
    st = EpisodeState(position=6, home=0, goals=[19], observed=set(), budget_m=80.0)
    assert restriction_is_sound(ProblemGenerator(FIELD, "grid").problem(st))
    for i, edited in enumerate((quantified, numeric_forall)):
        assert edited != text
        path = tmp_path / f"edited{i}.pddl"
        path.write_text(edited)
        assert not restriction_is_sound(ProblemGenerator(FIELD, "grid", domain=path).problem(st))

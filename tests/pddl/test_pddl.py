"""The domains and the problem generator: both movement models, both variants, parsed by two parsers."""

from __future__ import annotations

import pytest
from helpers import DATA

from uavmap.errors import InputError
from uavmap.field import Field, paper_field
from uavmap.pddl import EpisodeState, ProblemGenerator, domain_info

CASES = [(m, v) for m in ("grid", "direct") for v in ("numeric", "cost")]


def _state() -> EpisodeState:
    return EpisodeState(position=5, home=0, goals=[19, 3, 12], observed={1}, budget_m=150.0)


@pytest.mark.parametrize("movement,variant", CASES)
def test_generated_problem_parses_with_up_and_pddl(tmp_path, movement, variant):
    import pddl
    from unified_planning.io import PDDLReader

    gen = ProblemGenerator(Field.grid(5, 4, 3.0), movement, variant)
    d, p = gen.write(_state(), tmp_path)
    copies = []
    for src in (d, p):
        text = src.read_text()
        if variant == "cost":
            # the pddl package reads :action-costs strictly (only total-cost may be a function
            # without :numeric-fluents); Fast Downward rejects :numeric-fluents: only these copies get it
            text = text.replace("(:requirements", "(:requirements :numeric-fluents", 1)
        copies.append(tmp_path / f"for-pddl-{src.name}")
        copies[-1].write_text(text)
    dom = pddl.parse_domain(copies[0])
    prob = pddl.parse_problem(copies[1])
    assert {a.name for a in dom.actions} == {"goto", "observe"}
    assert len(prob.objects) == (20 if movement == "grid" else 5)
    read = PDDLReader().parse_problem(str(d), str(p))
    built = gen.problem(_state())
    assert len(read.all_objects) == len(built.all_objects)
    assert len(read.goals[0].args if read.goals[0].is_and() else read.goals) == 3
    assert len(built.goals) == 3
    # UP's reader leaves unlisted numeric facts undefined; the built problem defaults them to 0
    assert set(read.kind.features) - {"UNDEFINED_INITIAL_NUMERIC"} == set(built.kind.features)
    nums = {str(k): v for k, v in read.initial_values.items() if not v.is_bool_constant()}
    for k, v in built.initial_values.items():
        if not v.is_bool_constant() and str(k) in nums:
            assert nums[str(k)].constant_value() == v.constant_value(), k


def test_domain_is_parsed_once_per_generator_not_per_episode(monkeypatch):
    """Episodes reuse the parsed domain: unified-planning's reader runs once, however many episodes."""
    from unified_planning.io import PDDLReader

    calls = []
    real = PDDLReader.parse_problem

    def counting(self, *args, **kw):
        calls.append(args)
        return real(self, *args, **kw)

    monkeypatch.setattr(PDDLReader, "parse_problem", counting)
    gen = ProblemGenerator(paper_field(), "grid", "numeric")
    for goals in (range(30, 51), range(60, 81), range(100, 121)):
        st = EpisodeState(0, 0, list(goals), set(), 4500.0)
        pb = gen.problem(st)
        text = gen.text(st)
        assert all(f"(covered p{g})" in text for g in goals) and len(pb.goals) >= 1
    assert len(calls) <= 1


def test_direct_model_keeps_only_the_plots_that_matter():
    gen = ProblemGenerator(paper_field(), "direct", "cost")
    st = EpisodeState(7, 0, [100, 200, 300], set(), 4500.0)
    assert gen.objects(st) == [7, 0, 100, 200, 300]
    text = gen.text(st)
    assert "(= (dist p7 p100) " in text and "." not in text.split("(:init")[1]  # integer decimetres


def test_generator_names_what_an_edited_domain_lacks():
    with pytest.raises(InputError, match=r"home-dist"):
        ProblemGenerator(Field.grid(3, 3), domain=DATA / "missing-home-dist.pddl")


@pytest.mark.parametrize("name,line,what", [
    ("syntax-error.pddl", 33, "missing"),  # the precondition whose ")" is missing, not line 38
    ("undeclared-predicate.pddl", 42, "photographed"),
])
def test_bad_domains_give_file_and_line(name, line, what):
    with pytest.raises(InputError) as e:
        domain_info(DATA / name)
    assert e.value.line == line and what in e.value.message and e.value.path.endswith(name)


def test_bad_state_is_an_input_error():
    gen = ProblemGenerator(Field.grid(3, 3))
    with pytest.raises(InputError, match="not a plot"):
        gen.text(EpisodeState(0, 0, [99], set(), 10.0))


@pytest.mark.parametrize("movement,variant", CASES)
def test_fast_episode_problem_equals_the_plain_build(movement, variant):
    gen = ProblemGenerator(Field.grid(5, 4, 3.0), movement, variant)
    states = [_state(), EpisodeState(7, 0, [19, 3, 14], {1, 2}, 99.5),
              EpisodeState(3, 0, [8], set(), 40.0)]
    for st in states * 2:  # the second round re-uses every cached object, atom and fact
        fast, plain = gen.problem(st), gen.reference_problem(st)
        assert fast == plain  # UP's equality: kind, objects, fluents, initial values, goals, actions
        assert {str(k): str(v) for k, v in fast.explicit_initial_values.items()} == \
            {str(k): str(v) for k, v in plain.explicit_initial_values.items()}
        assert [str(g) for g in fast.goals] == [str(g) for g in plain.goals]
        assert [o.name for o in fast.all_objects] == [o.name for o in plain.all_objects]


def test_memoised_kind_is_the_computed_kind_and_survives_callers():
    from unified_planning.model import Problem

    gen = ProblemGenerator(Field.grid(5, 4, 3.0), "direct", "numeric")
    pb = gen.problem(_state())
    computed = Problem.kind.fget(pb)
    assert pb.kind == computed
    pb.kind.unset_problem_type("SIMPLE_NUMERIC_PLANNING")  # callers modify what they get
    assert pb.kind == computed
    copy = pb.clone()
    assert copy == pb and copy._memo is None

"""Regressions of issue 24, part two: what corpus J (``tests/helpers/hostile_corpus_j.py``) found.

One fast test each, through :func:`uavmap.cli.main` in this process.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from helpers import ROOT
from helpers.cli import assert_refused, run
from helpers.fields import SMALL_FIELD, write_field

pytestmark = pytest.mark.timeout(120)
NUMERIC = str(ROOT / "domain" / "uav-numeric.pddl")


@pytest.fixture
def field(tmp_path: Path) -> Path:
    """A 6 x 5 geo-referenced field."""
    return write_field(tmp_path, 6, 5, "land.toml")


def _mission(field: Path, tmp_path: Path, *extra: str) -> list[str]:
    return ["mission", "--field", str(field), "--budget", "35", "--quiet", "--out", str(tmp_path / "run"),
            *extra]


@pytest.mark.parametrize(("table", "key"), [
    ("[pddl.values]\nobserve-cost = true\n", "pddl.values.observe-cost"),
    ("[pddl.values]\nobserve-cost = nan\n", "pddl.values.observe-cost"),
    ("[pddl.facts]\nno-fly = [[1.0, 0]]\n", "pddl.facts.no-fly"),
    ("[pddl]\nvalues = [1]\n", "pddl.values"),
    ("[pddl.facts]\nnosuch-predicate = [[1, 1]]\n", "pddl.facts.nosuch-predicate"),
])
def test_a_bad_pddl_table_is_refused_before_the_journal_is_made(field: Path, tmp_path: Path, table: str,
                                                                key: str) -> None:
    field.write_text(field.read_text() + "\n" + table)
    assert_refused(_mission(field, tmp_path), tmp_path, ("land.toml", key))
    assert not (tmp_path / "run").exists()


def test_an_unknown_pddl_table_is_refused_by_mission_as_by_pddl(field: Path, tmp_path: Path) -> None:
    field.write_text(field.read_text() + "\n[pddl.bogus]\nx = 1\n")
    assert_refused(_mission(field, tmp_path), tmp_path, ("land.toml", "pddl.bogus"))
    assert_refused(["pddl", str(field), "--out", str(tmp_path / "o")], tmp_path, ("land.toml", "pddl.bogus"))


@pytest.mark.parametrize(("name", "flag", "text"), [
    ("ob.evid", "--evidence", "1 0 \u0661\n"),  # an Arabic-Indic one: int() takes it
    ("ob.sevid", "--soft-evidence", "0 1 1 1 1_0\n"),  # float() takes '1_0' as 10
    ("ob.sevid", "--soft-evidence", "\u0660 1 1 1 1\n"),
])
def test_numbers_in_evidence_are_ascii_digits(tmp_path: Path, name: str, flag: str, text: str) -> None:
    (tmp_path / name).write_text(text, encoding="utf-8")
    assert_refused(["infer", "M1", flag, str(tmp_path / name)], tmp_path, (name,))


def test_uai_numbers_are_ascii_digits(tmp_path: Path) -> None:
    (tmp_path / "net.uai").write_text("MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 2 1_0\n")
    assert_refused(["infer", str(tmp_path / "net.uai")], tmp_path, ("net.uai:7",))
    (tmp_path / "net.uai").write_text("MARKOV\n\u0662\n2 2\n0\n", encoding="utf-8")
    assert_refused(["infer", str(tmp_path / "net.uai")], tmp_path, ("net.uai:2",))


def test_a_values_entry_off_the_field_is_named_under_values(field: Path, tmp_path: Path) -> None:
    field.write_text(field.read_text() + "\n[pddl.values]\nobserve-cost = [[[0, 0], 2.0], [[5, 5], 1.0]]\n")
    assert_refused(_mission(field, tmp_path), tmp_path, ("land.toml", "pddl.values.observe-cost", "[5, 5]"))


def test_a_windowed_mission_refused_at_its_first_episode_leaves_nothing(tmp_path: Path) -> None:
    """lapkt-siw takes no numeric problem and a windowed field cannot be compiled to soft goals: the
    refusal comes once the first window's problem is made, after the journal was opened."""
    wide = tmp_path / "wide.toml"
    wide.write_text(SMALL_FIELD.format(w=40, h=40))
    argv = ["mission", "--field", str(wide), "--budget", "40", "--quiet", "--out", str(tmp_path / "run"),
            "--problems", str(tmp_path / "eps"), "--planner", "lapkt-siw"]
    assert_refused(argv, tmp_path, ("--planner", "windows"))
    assert not (tmp_path / "run").exists()


def test_problems_where_no_folder_can_be_made_leaves_nothing(field: Path, tmp_path: Path) -> None:
    assert_refused(_mission(field, tmp_path, "--problems", "/proc/self/eps"), tmp_path, ("/proc/self/eps",))
    assert not (tmp_path / "run").exists()


def test_an_action_parameter_declared_twice_is_refused_with_its_line(tmp_path: Path) -> None:
    dom = Path(NUMERIC).read_text()
    assert ":parameters (?p - plot)" in dom
    twice = dom.replace(":parameters (?p - plot)", ":parameters (?p - plot ?p - plot)", 1)
    (tmp_path / "dom.pddl").write_text(twice)
    (tmp_path / "prob.pddl").write_text((ROOT / "tests" / "data" / "hand-problem.pddl").read_text())
    line = dom[:dom.index(":parameters (?p - plot)")].count("\n") + 1
    assert_refused(["plan", str(tmp_path / "dom.pddl"), str(tmp_path / "prob.pddl")], tmp_path,
                   (f"dom.pddl:{line}", "'?p'", "twice"))


def test_a_function_given_two_initial_values_is_refused_with_its_line(tmp_path: Path) -> None:
    hand = (ROOT / "tests" / "data" / "hand-problem.pddl").read_text()
    prob = tmp_path / "prob.pddl"
    prob.write_text(hand.replace("(= (budget) 100)", "(= (budget) 100)\n(= (budget) 200)", 1))
    line = hand[:hand.index("(= (budget) 100)")].count("\n") + 2
    assert_refused(["plan", NUMERIC, str(tmp_path / "prob.pddl")], tmp_path,
                   (f"prob.pddl:{line}", "(budget)", "two values"))
    prob.write_text(hand.replace("(= (budget) 100)", "(= (budget) 100) (= (budget) 100)", 1))
    code, _, err = run(["plan", NUMERIC, str(tmp_path / "prob.pddl"), "--timeout", "20"])
    assert code == 0, err  # the same value twice is the same initial state


def test_a_boolean_is_no_plot_coordinate(tmp_path: Path) -> None:
    from uavmap.errors import InputError
    from uavmap.field import Field
    from uavmap.pddl.extra import facts_from_table

    with pytest.raises(InputError, match=r"\[True, 0\] is not a \[col, row\] plot"):
        facts_from_table({"no-fly": [[True, 0]]}, Field.grid(3, 3, 3.0))

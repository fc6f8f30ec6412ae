"""``uavmap planners``, ``uavmap plan`` and ``uavmap pddl``, including every bad-input case."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from helpers import DATA, ROOT

from uavmap.cli import main

NUMERIC = str(ROOT / "domain" / "uav-numeric.pddl")


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_planners_lists_installed_engines(capsys):
    code, out, _ = _run(capsys, "planners", "--json")
    rows = {r["name"]: r for r in json.loads(out)}
    assert code == 0 and rows["fast-downward"]["variant"] == "cost"
    assert rows["enhsp"]["variant"] == "numeric"


def test_plan_json_on_a_user_written_problem(capsys):
    code, out, _ = _run(capsys, "plan", NUMERIC, str(DATA / "hand-problem.pddl"), "--planner", "enhsp",
                        "--json")
    res = json.loads(out)
    assert code == 0 and set(res) == {"status", "plan", "cost", "engine", "seconds", "timings"}
    assert set(res["timings"]) >= {"parse", "engine", "validate"}  # enhsp reports no ground/search split
    assert res["status"] == "solved" and res["engine"] == "enhsp"
    assert res["plan"][-1] in ("(observe c)", "(observe d)")
    assert res["cost"] == pytest.approx(6 + 4) or res["cost"] == pytest.approx(9 + 4)


def test_plan_auto_and_budget_too_small(capsys):
    code, out, _ = _run(capsys, "plan", NUMERIC, str(DATA / "hand-problem-tiny-budget.pddl"), "--json")
    res = json.loads(out)
    assert code == 1 and res["status"] == "unsolvable" and res["plan"] == []


@pytest.mark.parametrize("args,expect", [
    ((str(DATA / "syntax-error.pddl"), str(DATA / "hand-problem.pddl")), "syntax-error.pddl:33:"),
    ((str(DATA / "undeclared-predicate.pddl"), str(DATA / "hand-problem.pddl")),
     "undeclared-predicate.pddl:42: undeclared predicate or function 'photographed'"),
    ((NUMERIC, str(DATA / "unknown-object.pddl")), "unknown-object.pddl:9: unknown object 'e'"),
    ((NUMERIC, str(DATA / "hand-problem.pddl"), "--planner", "nope"), "unknown or uninstalled planner"),
])
def test_plan_bad_input_is_one_line_exit_2(capsys, args, expect):
    code, out, err = _run(capsys, "plan", *args)
    assert code == 2 and expect in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err + out


def test_pddl_bad_domain_names_what_is_missing(capsys, tmp_path):
    pytest.importorskip("uavmap.gains")
    code, _, err = _run(capsys, "pddl", "M1", "--domain", str(DATA / "missing-home-dist.pddl"),
                        "--out", str(tmp_path))
    assert code == 2 and "function (home-dist ?p)" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("movement", ["grid", "direct"])
def test_pddl_writes_the_first_episode(capsys, tmp_path, movement):
    pytest.importorskip("uavmap.gains")
    code, out, _ = _run(capsys, "pddl", "M1", "--movement", movement, "--out", str(tmp_path))
    assert code == 0
    text = (tmp_path / "problem.pddl").read_text()
    assert text.count("(covered p") >= 21 and (tmp_path / "domain.pddl").exists()


def test_exit_code_2_from_the_console():
    r = subprocess.run([sys.executable, "-m", "uavmap", "plan", NUMERIC, str(DATA / "unknown-object.pddl")],
                       capture_output=True, text=True, cwd=ROOT, timeout=120,
                       env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert r.returncode == 2 and "Traceback" not in r.stderr and r.stderr.count("\n") == 1

"""The default mission is one road through PDDL: every episode an engine's plan of a problem in the
user's domain, replayed against the budget before it flies (issue "One road through PDDL")."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers.cli import assert_refused, run
from tests.helpers.domains import assert_episode_replans, events, plain_field

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "domains"
UAVMAP = [sys.executable, "-m", "uavmap"]


def fly(tmp_path: Path, name: str, *args: str) -> Path:
    out = tmp_path / name
    code, _, err = run(["mission", "--cost-model", "hover", "--quiet", "--out", str(out), *args])
    assert code == 0, err
    return out


@pytest.fixture(scope="module")
def default_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    tmp = tmp_path_factory.mktemp("road")
    # re-planning every 5 observations: several episodes, the UAV away from home in all but the first
    return fly(tmp, "plain", "--field", str(EXAMPLES / "must-observe" / "field.toml"), "--budget", "300",
               "--problems", str(tmp / "problems"), "--replan-every", "5")


def test_the_default_flies_each_plan_whole(tmp_path: Path) -> None:
    """Without --replan-every, still air: one plan, flown whole, for the whole battery."""
    out = fly(tmp_path, "whole", "--field", str(plain_field(tmp_path)), "--budget", "300")
    eps = events(out / "journal.jsonl", "episode")
    obs = events(out / "journal.jsonl", "observation")
    assert len(eps) == 1 and len(eps[0]["goals"]) == len(obs) > 5
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stop_reason"] == "no step fits the remaining budget" or summary["distance_m"] > 250


def test_every_episode_names_its_engine_domain_plan_and_replay(default_run: Path) -> None:
    eps = events(default_run / "journal.jsonl", "episode")
    assert len(eps) >= 2
    shipped = (ROOT / "domain" / "uav-coverage.pddl").read_bytes()
    import hashlib

    for e in eps:
        info = e["info"]
        assert info["engine"] == "orienteer" and info["domain"] == "uav-coverage.pddl"
        assert info["domain_sha256"] == hashlib.sha256(shipped).hexdigest()
        assert info["replay"] == "ok" and info["plan"] and len(info["problem_sha256"]) == 64
        assert e["source"] == "orienteer"
    summary = json.loads((default_run / "summary.json").read_text())
    assert summary["planner"] == "orienteer" and summary["domain"] == "uav-coverage.pddl"
    assert summary["fallbacks"] == 0
    assert "orienteer on uav-coverage.pddl" in (default_run / "report.html").read_text()


def test_an_episode_problem_file_replans_to_the_journaled_plan(default_run: Path) -> None:
    """`uavmap plan` on an episode's files (written with --problems) gives that episode's plan, and
    the file is the problem the journal's sha256 names; unified-planning's reader and validator and
    the `pddl` package accept it."""
    assert_episode_replans(default_run, default_run.parent / "problems")
    from pddl import parse_domain

    assert parse_domain(default_run.parent / "problems" / "domain.pddl").name == "uav-coverage"


def test_a_hard_goal_from_the_field_toml_is_observed(default_run: Path) -> None:
    trap = 7 * 12 + 11  # [11, 7], the far corner
    assert trap in [e["plot"] for e in events(default_run / "journal.jsonl", "observation")]


@pytest.mark.parametrize("movement", ["direct", "grid"])
def test_no_fly_plots_are_never_a_waypoint_and_grid_legs_never_cross_them(tmp_path: Path,
                                                                           movement: str) -> None:
    d = EXAMPLES / "no-fly"
    out = fly(tmp_path, movement, "--field", str(d / "field.toml"), "--domain", str(d / "domain.pddl"),
              "--budget", "500", "--movement", movement)
    banned = {r * 12 + c for c in (5, 6) for r in range(2, 8)}
    j = out / "journal.jsonl"
    visited = [e["plot"] for e in events(j, "waypoint")] + [e["plot"] for e in events(j, "observation")]
    assert visited and not banned & set(visited)
    assert any(p % 12 > 6 for p in visited)  # the far side of the strip is flown to, around it
    if movement == "grid":
        steps = [e["plot"] for e in events(j, "waypoint")]
        for a, b in zip([0, *steps], steps):
            assert abs(a % 12 - b % 12) + abs(a // 12 - b // 12) <= 1, (a, b)  # one plot side: no crossing
    plain = fly(tmp_path, movement + "-plain", "--field", str(plain_field(tmp_path)), "--budget", "500",
                "--movement", movement)
    seen = {e["plot"] for e in events(plain / "journal.jsonl", "observation")}
    assert banned & seen  # the shipped domain does observe there: the edit changed the flight


def test_canopy_plots_cost_what_the_edited_domain_charges(tmp_path: Path) -> None:
    d = EXAMPLES / "canopy"
    out = fly(tmp_path, "canopy", "--field", str(d / "field.toml"), "--domain", str(d / "domain.pddl"),
              "--budget", "1500")
    prev, charged = 0.0, {}
    for e in map(json.loads, (out / "journal.jsonl").read_text().splitlines()):
        if e["event"] == "observation":
            charged[e["plot"]] = round(e["energy_m"] - prev, 6)
        if "energy_m" in e:
            prev = e["energy_m"]
    canopy = {p: c for p, c in charged.items() if p % 12 >= 8}
    assert canopy and set(canopy.values()) == {60.0}  # 20 m hover + the 40 m canopy pass
    assert {c for p, c in charged.items() if p % 12 < 8} == {20.0}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["distance_m"] <= 1500.0


def test_an_over_budget_plan_is_refused_before_it_flies(tmp_path: Path) -> None:
    """An engine (a real unified-planning plug-in, here one that appends an observation beyond the
    budget to every plan) never gets its plan flown: the replay refuses it and a fallback is journaled."""
    code = f"""
import sys, json
sys.path.insert(0, {str(ROOT)!r})
import unified_planning.environment as upenv
from planners.orienteer import OrienteerEngine
from unified_planning.plans import ActionInstance, SequentialPlan

class Greedy(OrienteerEngine):
    @property
    def name(self):
        return "over-budget"
    def _resolve(self, timeout=None, output_stream=None):
        res = super()._resolve(timeout, output_stream)
        if res.plan is None:
            return res
        pb = self._problem
        far = pb.object("p95")
        acts = list(res.plan.actions) + [ActionInstance(pb.action("observe"), (far,))] * 3
        return type(res)(res.status, SequentialPlan(acts, pb.environment), res.engine_name)

upenv.get_environment().factory.add_engine("over-budget", __name__, "Greedy")
from uavmap.cli import main
sys.exit(main(sys.argv[1:]))
"""
    out = tmp_path / "over"
    p = subprocess.run([sys.executable, "-c", code, "mission", "--field", str(plain_field(tmp_path)),
                        "--budget", "200", "--cost-model", "hover", "--planner", "over-budget", "--quiet",
                        "--out", str(out)], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    fallbacks = events(out / "journal.jsonl", "fallback")
    assert fallbacks and all("fails the replay" in f["reason"] for f in fallbacks)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["fallbacks"] == len(fallbacks) and summary["distance_m"] <= 200.0


@pytest.mark.parametrize("argv, flag, needle", [
    (["--n", "4"], "--n", "planning-paper"),
    (["--threshold", "1"], "--threshold", "planning-paper"),
    (["--horizon", "paper"], "--horizon", "planning-paper"),
    (["--radius", "9"], "--radius", "greedy"),
    (["--strategy", "greedy", "--planner", "siw"], "--planner", "planning"),
    (["--strategy", "static", "--domain", "domain/uav-coverage.pddl"], "--domain", "planning"),
    (["--planner", "no-such-engine"], "--planner", "no-such-engine"),
    (["--strategy", "static", "--replan-every", "3"], "--replan-every", "planning"),
    (["--planner", "net-benefit"], "--planner", "does not support"),
    (["--planner", "lapkt-bfws"], "--planner", "shortest plan"),
    (["--planner", "siw", "--timeout", "60"], "--planner", "maximise"),
])
def test_options_the_strategy_does_not_use_are_refused(tmp_path: Path, argv: list[str], flag: str,
                                                       needle: str) -> None:
    assert_refused(["mission", "--field", str(plain_field(tmp_path)), "--budget", "100",
                    "--out", str(tmp_path / "x"), *argv], None, (flag, needle))


@pytest.mark.parametrize("domain", ["domain/uav-coverage.pddl", "examples/domains/no-fly/domain.pddl",
                                    "examples/domains/canopy/domain.pddl"])
def test_shipped_and_example_domains_are_read_by_the_independent_parser(domain: str) -> None:
    from pddl import parse_domain

    d = parse_domain(ROOT / domain)
    assert {a.name for a in d.actions} == {"goto", "observe"}


def test_benchmark_replan_every_reaches_the_planning_runs(tmp_path: Path) -> None:
    """`benchmark --replan-every N` flies N observations a plan (more episodes than the whole plan's one);
    a benchmark whose strategies do not read it refuses it."""
    import csv

    field = str(plain_field(tmp_path))
    base = ["benchmark", "--models", "M1", "--field", field, "--fields", "1", "--budgets", "200",
            "--cost-model", "hover", "--strategies", "planning", "--workers", "1", "--quiet", "--no-figures"]
    replans = {}
    for name, extra in (("whole", []), ("every2", ["--replan-every", "2"])):
        code, _, err = run([*base, *extra, "--out", str(tmp_path / name)])
        assert code == 0, err
        rows = list(csv.DictReader(open(tmp_path / name / "runs.csv")))
        replans[name] = int(float(rows[0]["replans"]))
    assert replans["whole"] == 1 and replans["every2"] > 2, replans
    assert '"replan_every": 2' in (tmp_path / "every2" / "campaign.json").read_text()
    static = [("static" if a == "planning" else a) for a in base]
    assert_refused([*static, "--replan-every", "3", "--out", str(tmp_path / "x")], None,
                   ("--replan-every", "planning"))

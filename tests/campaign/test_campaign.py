"""Campaigns: planning the runs, storage and resume, workers vs Dask, reports, bad input, paper check."""

from __future__ import annotations

import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from helpers import ROOT
from helpers.campaign_fake import failing_runner, fake_runner
from helpers.fields import write_field

from uavmap.campaign import (
    CampaignSpec,
    Progress,
    RunStore,
    comparable,
    connect_scheduler,
    load_campaign,
    run_campaign,
)
from uavmap.campaign.paper_results import paper_tables, paper_value
from uavmap.campaign.tables import checkpoint_means, group_records, write_campaign_report
from uavmap.cli import main
from uavmap.errors import InputError

PAPER = Path("/work/shared/paper/albore2015-online-replanning-uav-crop-mapping.txt")
ALL = ["planning", "greedy", "greedy-constrained", "static", "random"]
PAPER_PROTOCOL = dict(protocol="paper", cost_models=("paper",), budgets=(4500.0,))
"""The paper's replication campaign: its protocol, cost model and budget."""


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _uavmap(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "uavmap", *args], capture_output=True, text=True,
                          cwd=ROOT, env=_env(), timeout=timeout)


def _lines(path: Path) -> list[str]:
    return path.read_text().splitlines() if path.exists() else []


# ------------------------------------------------------------------------------------------ planning


def test_plan_seeds_protocol_and_sweep():
    spec = CampaignSpec(models=("M1", "M2"), fields=3, seed=10,
                        strategies=("planning-paper", "greedy", "static"), thresholds=(0.3, 0.6),
                        **PAPER_PROTOCOL)
    runs = spec.runs()
    assert len(runs) == 2 * 3 * (2 + 1 + 1)
    assert [r.seed for r in runs if r.key.startswith("M2/paper/inf/greedy/")] == [10, 11, 12]
    by = {r.key: r for r in runs}
    greedy = by["M1/paper/inf/greedy/0000"]
    assert greedy.budget_m == math.inf and greedy.stop_at == 0.5
    assert by["M1/paper/4500/planning-paper@0.3/0001"].budget_m == 4500.0
    assert by["M1/paper/4500/static/0002"].threshold is None
    assert spec.labels() == ["planning-paper@0.3", "planning-paper@0.6", "greedy", "static"]


def test_equal_budget_flies_every_strategy_once_per_budget_whole():
    spec = CampaignSpec(models=("M1",), fields=2, strategies=("planning", "greedy", "static"))
    runs = spec.runs()
    assert spec.protocol == "equal-budget" and spec.cost_models == ("paper", "hover")
    assert len(runs) == 2 * 4 * 3 * 2  # cost models x budgets x strategies x fields
    assert {r.budget_m for r in runs} == {1000.0, 2000.0, 3000.0, 4500.0}
    assert all(r.stop_at is None and r.mission_config().use_budget for r in runs)  # never cut short
    keys = {r.key for r in runs if r.field_index == 0 and r.budget_m == 2000.0 and r.cost_model == "hover"}
    assert keys == {"M1/hover/2000/planning/0000", "M1/hover/2000/greedy/0000", "M1/hover/2000/static/0000"}


@pytest.mark.parametrize("kw, option", [
    (dict(models=("M9",)), "--models"), (dict(strategies=("greedy", "astar")), "--strategies"),
    (dict(fields=0), "--fields"), (dict(cost_models=("battery",)), "--cost-model"),
    (dict(thresholds=(-1.0,)), "--thresholds"), (dict(budgets=(0.0,)), "--budgets"),
    (dict(budgets=(1000.0, 1000.0)), "--budgets"),
    (dict(protocol="mine"), "--protocol"), (dict(stop_at=1.5), "--stop-at"),
])
def test_bad_specs_are_input_errors(kw, option):
    with pytest.raises(InputError) as e:
        CampaignSpec(**kw).validate()
    assert e.value.field == option and "\n" not in e.value.render()


def test_paper_tables_are_the_papers_text():
    """Every number of data/paper_tables.json is the number printed in the paper (and vice versa)."""
    if not PAPER.exists():
        pytest.skip("paper text not available")
    rows = [line.split("\t") for line in PAPER.read_text().splitlines() if re.match(r"^\d+%\t", line)]
    assert len(rows) == 22
    cols = [("planning", "eps_per_plot"), ("planning", "ces"), ("planning", "distance_m"),
            ("planning", "replans"), ("greedy", "eps_per_plot"), ("greedy", "ces"), ("greedy", "distance_m"),
            ("greedy-constrained", "eps_per_plot"), ("greedy-constrained", "ces"),
            ("greedy-constrained", "distance_m")]
    for model, chunk in (("M1", rows[:11]), ("M2", rows[11:])):
        for row in chunk:
            pct = int(row[0].rstrip("%"))
            for (strategy, metric), text in zip(cols, row[1:]):
                want = None if text.strip() == "-" else float(text)
                assert paper_value(model, strategy, pct, metric) == want, (model, strategy, pct, metric)
    assert "ICAPS 2015" in paper_tables()["source"]["citation"]


# ----------------------------------------------------------------------------- storage (fake runner)


def test_resume_flies_only_missing_runs_and_cuts_a_torn_line(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=4, strategies=("planning", "greedy"), **PAPER_PROTOCOL)
    first = run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    assert (first.flown, first.skipped) == (8, 0)
    lines = _lines(tmp_path / "runs.jsonl")
    (tmp_path / "runs.jsonl").write_text("\n".join(lines[:3]) + "\n" + lines[3][:40])  # killed mid-write
    again = run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    assert (again.flown, again.skipped) == (5, 3)
    assert _lines(tmp_path / "runs.jsonl")[:3] == lines[:3]
    assert [comparable(r) for r in again.records] == [comparable(r) for r in first.records]
    assert run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None).flown == 0


def test_worker_count_does_not_change_results(tmp_path):
    spec = CampaignSpec(models=("M1", "M2"), fields=3, strategies=("planning", "random"), **PAPER_PROTOCOL)
    one = run_campaign(spec, tmp_path / "a", workers=1, runner=fake_runner, progress=None)
    two = run_campaign(spec, tmp_path / "b", workers=2, runner=fake_runner, progress=None)
    assert [r["key"] for r in two.records] == [r.key for r in spec.runs()]
    assert [comparable(r) for r in one.records] == [comparable(r) for r in two.records]


def test_other_arguments_are_refused_unless_forced(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=2, strategies=("greedy",), **PAPER_PROTOCOL)
    run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    before = (tmp_path / "runs.jsonl").read_text()
    bigger = CampaignSpec(models=("M1",), fields=3, strategies=("greedy",), **PAPER_PROTOCOL)
    with pytest.raises(InputError, match="other arguments.*--force"):
        run_campaign(bigger, tmp_path, workers=1, runner=fake_runner, progress=None)
    assert (tmp_path / "runs.jsonl").read_text() == before
    forced = run_campaign(bigger, tmp_path, workers=1, runner=fake_runner, progress=None, force=True)
    assert (forced.flown, forced.skipped) == (1, 2)  # the two fields already flown still count
    assert load_campaign(tmp_path)[0] == bigger


def test_failed_runs_are_reported_and_retried(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=2, strategies=("greedy", "static"), **PAPER_PROTOCOL)
    out = run_campaign(spec, tmp_path, workers=1, runner=failing_runner, progress=None)
    assert out.failed == 2 and len(out.records) == 2 and "boom" in out.errors[0]
    again = run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    assert (again.flown, again.skipped, again.failed) == (2, 2, 0)


def test_progress_line_shows_done_rate_and_time_left():
    bar = Progress(10, skipped=4, stream=None)
    bar.done = 5
    bar.t0 -= 10.0
    line = bar.line()
    assert "5/10 runs" in line and "0.50 runs/s" in line and "left 0:10" in line and "4 already done" in line


def test_report_from_fake_runs_matches_records(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=3, strategies=("planning-paper", "greedy"), field=None,
                        **PAPER_PROTOCOL)
    out = run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    rep = write_campaign_report(spec, out.records, tmp_path, figures=False)
    text = (tmp_path / "table_M1.md").read_text()
    g = [g for g in group_records(spec, out.records) if g.label == "greedy"][0]
    m = checkpoint_means(g, 10)
    assert "| 10% | " in text and f"{m['ces']:.2f} (0.45)" in text  # ours (paper's greedy M1 10%)
    assert {r["strategy"] for r in rep["summary"]} == {"planning-paper", "greedy"}


def test_paired_statistics_equal_a_direct_computation(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=5, strategies=("planning", "static", "greedy"),
                        cost_models=("hover",), budgets=(1000.0, 2000.0))
    out = run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    rep = write_campaign_report(spec, out.records, tmp_path, figures=False)
    ces = {r["key"]: r["result"]["ces"] for r in out.records}
    assert len(rep["paired"]) == 2 * 2  # per budget: planning - static, planning - greedy
    for row in rep["paired"]:
        b, other = f"{row['budget_m']:g}", row["versus"]
        d = np.array([ces[f"M1/hover/{b}/planning/{i:04d}"] - ces[f"M1/hover/{b}/{other}/{i:04d}"]
                      for i in range(5)])
        assert row["fields"] == 5 and row["wins"] == int((d > 0).sum())
        assert row["ces_diff"] == pytest.approx(d.mean(), abs=1e-12)
        assert row["se"] == pytest.approx(d.std(ddof=1) / np.sqrt(5), abs=1e-12)
    text = (tmp_path / "paired.md").read_text()
    first = rep["paired"][0]
    assert f"{first['ces_diff']:+.3f} +- {first['se']:.3f}" in text


# ------------------------------------------------------------------------------- real small campaign


@pytest.fixture(scope="module")
def small_campaign(tmp_path_factory):
    """2 fields x 5 strategies x (M1, M2) on an 8 x 6 field, through the CLI with 2 workers."""
    tmp = tmp_path_factory.mktemp("campaign")
    field = write_field(tmp, 8, 6)
    out = tmp / "out"
    args = ["benchmark", "--models", "M1", "M2", "--fields", "2", "--field", str(field), "--strategies", *ALL,
            "--budget", "400", "--cost-model", "paper", "--workers", "2", "--out", str(out), "--quiet"]
    t0 = time.perf_counter()
    assert main(args) == 0
    return {"out": out, "field": field, "args": args, "seconds": time.perf_counter() - t0}


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in _lines(out / "runs.jsonl")]


@pytest.mark.slow
def test_small_campaign_writes_tables_csv_and_figures_that_match_the_runs(small_campaign):
    out = small_campaign["out"]
    recs = _records(out)
    assert len(recs) == 2 * 2 * 5 and all("result" in r for r in recs)
    for name in ("table_M1.md", "table_M2.md", "runs.csv", "checkpoints.csv", "summary.json",
                 "quality_vs_distance_M1.png", "quality_vs_distance_M2.png"):
        assert (out / name).stat().st_size > 0, name
    for r in recs:  # every run honours its protocol
        res, run = r["result"], r["run"]
        assert res["seed"] == run["seed"] == run["field_index"]
        if run["strategy"] in ("planning", "static", "random"):
            assert res["distance_m"] <= 400 + 1e-6
    # table cell = mean of the runs' checkpoints
    greedy = [r["result"] for r in recs  # keys: MODEL/COST/BUDGET/STRATEGY/FIELD
              if (lambda k: k[0] == "M1" and k[1] == "paper" and k[3] == "greedy")(r["key"].split("/"))]
    cps = [c for res in greedy for c in res["checkpoints"] if round(c["sampled"] * 100) == 25]
    table = (out / "table_M1.md").read_text()
    row = [line for line in table.splitlines() if line.startswith("| 25% |")][0].split(" | ")
    head = [line for line in table.splitlines() if line.startswith("| sampling |")][0].split(" | ")
    col = head.index("greedy CES")
    assert row[col] == f"{np.mean([c['ces'] for c in cps]):.2f} (0.56)"
    col = head.index("greedy dist (m)")
    assert row[col].startswith(f"{np.mean([c['distance_m'] for c in cps]):.0f} (")
    # CSV = runs
    with open(out / "runs.csv") as f:
        rows = {row["key"]: row for row in csv.DictReader(f)}
    for r in recs:
        assert float(rows[r["key"]]["ces"]) == pytest.approx(r["result"]["ces"])
        assert float(rows[r["key"]]["distance_m"]) == pytest.approx(r["result"]["distance_m"])
    with open(out / "checkpoints.csv") as f:
        assert sum(1 for _ in csv.DictReader(f)) == sum(len(r["result"]["checkpoints"]) for r in recs)
    summary = json.loads((out / "summary.json").read_text())["summary"]
    assert {(s["model"], s["strategy"]) for s in summary} == {(m, s) for m in ("M1", "M2") for s in ALL}


@pytest.mark.slow
def test_dask_local_cluster_gives_the_same_results(small_campaign, tmp_path):
    distributed = pytest.importorskip("distributed")
    out = tmp_path / "dask"
    args = [a for a in small_campaign["args"]]
    i = args.index("--workers")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None, silence_logs=50) as cluster:
        args[i:i + 2] = ["--scheduler", cluster.scheduler_address]
        args[args.index("--out") + 1] = str(out)
        assert main(args) == 0
    local = [comparable(r) for r in sorted(_records(small_campaign["out"]), key=lambda r: r["key"])]
    dask = [comparable(r) for r in sorted(_records(out), key=lambda r: r["key"])]
    assert dask == local
    def table(folder: Path) -> list[str]:  # the header names the --out folder, the rest must agree
        return [line for line in (folder / "table_M1.md").read_text().splitlines()
                if not line.startswith("Command:")]

    assert table(out) == table(small_campaign["out"])


@pytest.mark.slow
def test_killed_campaign_resumes_with_only_the_missing_runs(tmp_path):
    field = write_field(tmp_path, 8, 6)
    out = tmp_path / "out"
    args = [sys.executable, "-m", "uavmap", "benchmark", "--models", "M1", "--fields", "15", "--field",
            str(field), "--strategies", "greedy", "random", "--budget", "300", "--cost-model", "paper",
            "--workers", "1",
            "--out", str(out), "--no-figures"]
    proc = subprocess.Popen(args, cwd=ROOT, env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.monotonic() + 60
    while len(_lines(out / "runs.jsonl")) < 3 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    before = _lines(out / "runs.jsonl")
    done = len([line for line in before if line.endswith("}")])
    assert 3 <= done < 30, "the campaign must be killed mid-way"
    again = _uavmap(*args[3:], "--quiet")
    assert again.returncode == 0, again.stderr
    assert f"{30 - done} flown now, {done} already done" in again.stdout
    after = _lines(out / "runs.jsonl")
    assert after[:done] == before[:done] and len(after) == 30
    assert len({json.loads(line)["key"] for line in after}) == 30


# ------------------------------------------------------------------------------------------ bad input


@pytest.mark.parametrize("extra, message", [
    (["--models", "M9"], "--models: unknown value 'M9'"),
    (["--strategies", "greedy", "astar"], "--strategies: unknown value 'astar'"),
    (["--fields", "0"], "--fields: need at least one field"),
    (["--cost-model", "battery"], "--cost-model: unknown value"),
])
def test_bad_arguments_one_line_exit_2(tmp_path, extra, message):
    res = _uavmap("benchmark", "--out", str(tmp_path / "o"), *extra)
    assert res.returncode == 2 and message in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr


@pytest.mark.slow
def test_unreachable_scheduler_is_a_quick_one_line_error(tmp_path):
    t0 = time.perf_counter()
    with pytest.raises(InputError, match="cannot reach Dask scheduler at tcp://127.0.0.1:9"):
        connect_scheduler("tcp://127.0.0.1:9", timeout_s=2.0)
    assert time.perf_counter() - t0 < 8
    res = _uavmap("benchmark", "--fields", "1", "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path))
    assert res.returncode == 2 and "--scheduler: cannot reach" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_folder_from_other_arguments_is_refused_and_kept(small_campaign):
    out = small_campaign["out"]
    before = (out / "runs.jsonl").read_text()
    args = list(small_campaign["args"])
    args[args.index("--fields") + 1] = "3"
    res = _uavmap(*args)
    assert res.returncode == 2 and "other arguments" in res.stderr and "--force" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    assert (out / "runs.jsonl").read_text() == before
    assert RunStore(out).load().keys() == {json.loads(line)["key"] for line in before.splitlines()}


# ------------------------------------------------------------------------------ against the paper


GREEDY_FIELDS = 2
GREEDY_TOLERANCE = 0.12
"""Observed |ours - paper| on CES and eps_A/N of the greedy M1 column, 2 fields: see docs/paper.md."""


@pytest.mark.slow
def test_greedy_on_m1_lands_near_the_papers_greedy_column(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=GREEDY_FIELDS, seed=0, strategies=("greedy",), stop_at=0.3,
                        **PAPER_PROTOCOL)
    out = run_campaign(spec, tmp_path, workers=2, progress=None)
    group = group_records(spec, out.records)[0]
    worst = 0.0
    for level in range(0, 31, 5):
        ours = checkpoint_means(group, level)
        assert ours is not None and ours["n"] == GREEDY_FIELDS
        for metric in ("ces", "eps_per_plot"):
            worst = max(worst, abs(ours[metric] - paper_value("M1", "greedy", level, metric)))
    print(f"greedy M1 vs paper, {GREEDY_FIELDS} fields, 0-30%: max |diff| = {worst:.3f}")
    assert worst <= GREEDY_TOLERANCE


def test_a_folder_in_use_by_another_campaign_is_refused(tmp_path):
    spec = CampaignSpec(models=("M1",), fields=1, strategies=("greedy",), **PAPER_PROTOCOL)
    held = RunStore(tmp_path).lock()
    try:
        with pytest.raises(InputError, match="another campaign is running"):
            run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None)
    finally:
        held.close()
    assert run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=None).flown == 1


def test_use_budget_applies_to_planning_runs_only() -> None:
    from uavmap.campaign import CampaignSpec

    spec = CampaignSpec(models=("M1",), fields=2, strategies=("planning-paper", "greedy"), use_budget=True,
                        **PAPER_PROTOCOL)
    runs = spec.runs()
    assert {r.label for r in runs} == {"planning-paper@0.6+budget", "greedy"}
    assert all(r.mission_config().use_budget == (r.strategy == "planning-paper") for r in runs)
    assert spec.labels() == ["planning-paper@0.6+budget", "greedy"]

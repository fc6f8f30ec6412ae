"""Nothing lost, nothing shared: a mission killed anywhere resumes into the same mission, a refused
command changes nothing, and a journal has one writer at a time."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from helpers.cli import assert_refused, run
from helpers.fields import write_field
from hypothesis import given, settings
from hypothesis import strategies as st

from uavmap.mission import MissionConfig, resume_mission, run_mission
from uavmap.mission.journal import read_journal

pytestmark = pytest.mark.slow

UAVMAP = [sys.executable, "-m", "uavmap"]


def comparable(summary: dict[str, Any]) -> dict[str, Any]:
    """A mission summary without what depends on the clock."""
    return {k: v for k, v in summary.items() if k != "timings"}


def wait_for(path: Path, needle: str, count: int = 1, timeout_s: float = 90.0) -> None:
    """Wait (bounded) until ``path`` holds ``needle`` at least ``count`` times."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.exists() and path.read_text(errors="replace").count(needle) >= count:
            return
        time.sleep(0.01)
    raise AssertionError(f"{path} never held {count} x {needle}")


@pytest.fixture(scope="module")
def field_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_field(tmp_path_factory.mktemp("robust"), 8, 6)


@pytest.fixture(scope="module")
def reference(field_file: Path,
              tmp_path_factory: pytest.TempPathFactory) -> tuple[MissionConfig, dict, list[str]]:
    """An uninterrupted planning mission: its config, summary and journal lines."""
    config = MissionConfig(field=str(field_file), budget_m=300, seed=3, n_goals=4, replan_every=4)
    journal = tmp_path_factory.mktemp("ref") / "j.jsonl"
    result = run_mission(config, journal=journal)
    lines = journal.read_text().splitlines(keepends=True)
    assert json.loads(lines[-1])["event"] == "end" and result.replans >= 3
    return config, result.to_json(), lines


# ------------------------------------------------------------------------------ kill and resume
@settings(max_examples=10)
@given(data=st.data())
def test_resume_from_any_point_is_the_same_mission(reference: tuple[MissionConfig, dict, list[str]],
                                                   tmp_path_factory: pytest.TempPathFactory,
                                                   data: st.DataObject) -> None:
    """A journal cut after any event (as a kill leaves it, torn last line included) resumes into the
    uninterrupted mission: same observations, checkpoints, distances, trace; no duplicated events."""
    _, ref, lines = reference
    keep = data.draw(st.integers(1, len(lines) - 1), label="events kept")  # 1: killed before any episode
    torn = data.draw(st.booleans(), label="torn last line")
    journal = tmp_path_factory.mktemp("cut") / "j.jsonl"
    text = "".join(lines[:keep]) + (lines[keep][: len(lines[keep]) // 2] if torn else "")
    journal.write_text(text)
    result = resume_mission(journal)
    assert comparable(result.to_json()) == comparable(ref)
    events = read_journal(journal)
    checkpoints = [e["observed"] for e in events if e["event"] == "checkpoint"]
    assert checkpoints == sorted(set(checkpoints)) == [c["observed"] for c in ref["checkpoints"]]
    assert [e["seq"] for e in events] == list(range(len(events)))
    assert sum(e["event"] == "start" for e in events) == 1 and events[-1]["event"] == "end"


def test_sigkill_before_the_first_episode_then_resume_writes_the_right_summary(field_file: Path,
                                                                              tmp_path: Path) -> None:
    common = ["mission", "--field", str(field_file), "--budget", "300", "--seed", "3", "--n", "4", "--quiet",
              "--strategy", "planning-paper"]
    whole = tmp_path / "whole"
    assert run([*common, "--out", str(whole)])[0] == 0
    out = tmp_path / "killed"
    proc = subprocess.Popen([*UAVMAP, *common, "--out", str(out)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        wait_for(out / "journal.jsonl", '"event":"start"')
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    events = read_journal(out / "journal.jsonl")
    assert not any(e["event"] == "episode" for e in events), "meant to be killed during the first planning"
    code, _, err = run(["mission", "--resume", str(out / "journal.jsonl"), "--out", str(out), "--quiet"])
    assert code == 0, err
    got = json.loads((out / "summary.json").read_text())
    want = json.loads((whole / "summary.json").read_text())
    assert comparable(got) == comparable(want)
    assert got["checkpoints"][0]["sampled"] == 0.0
    assert all(c["distance_m"] > 0 for c in got["checkpoints"][1:])


# ------------------------------------------------------------------------------ refused resumes
def test_resume_of_a_finished_journal_changes_nothing(field_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "o"
    args = ["mission", "--field", str(field_file), "--strategy", "greedy", "--budget", "80", "--out",
            str(out), "--quiet"]
    assert run(args)[0] == 0
    assert_refused(["mission", "--resume", str(out / "journal.jsonl"), "--quiet"], out, ("already ended",))
    assert run([*args, "--force"])[0] == 0, "the folder must not be stuck after a refused resume"
    assert (out / "journal.1.jsonl").exists() and read_journal(out / "journal.jsonl")[-1]["event"] == "end"


@pytest.mark.parametrize("extra, flag", [(["--budget", "100"], "--budget"), (["--seed", "9"], "--seed"),
                                         (["--strategy", "random"], "--strategy"), (["M2"], "MODEL")])
def test_resume_that_would_change_the_mission_is_refused(reference: tuple[MissionConfig, dict, list[str]],
                                                         tmp_path: Path, extra: list[str], flag: str) -> None:
    _, _, lines = reference
    journal = tmp_path / "j.jsonl"
    journal.write_text("".join(lines[:12]))
    assert_refused(["mission", *extra, "--resume", str(journal), "--quiet"], tmp_path, (flag, "refused"))


def test_resume_with_the_journals_own_values_is_accepted(reference: tuple[MissionConfig, dict, list[str]],
                                                         tmp_path: Path) -> None:
    config, ref, lines = reference
    journal = tmp_path / "j.jsonl"
    journal.write_text("".join(lines[:12]))
    code, out, err = run(["mission", "--resume", str(journal), "--budget", "300", "--seed", "3", "--field",
                          config.field or "", "--json", "--quiet"])
    assert code == 0, err
    assert json.loads(out)["observed_plots"] == ref["observed_plots"]


# ------------------------------------------------------------------------------ one writer per journal
def test_a_second_mission_or_resume_on_a_busy_journal_is_refused(field_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "busy"
    common = ["mission", "--field", str(field_file), "--budget", "300", "--seed", "3", "--n", "4", "--quiet",
              "--strategy", "planning-paper"]
    first = subprocess.Popen([*UAVMAP, *common, "--out", str(out), "--realtime", "20"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_for(out / "journal.jsonl", '"event":"observation"')
        assert_refused([*common, "--out", str(out)], None, ("in use",))
        assert_refused(["mission", "--resume", str(out / "journal.jsonl"), "--quiet"], None, ("in use",))
    finally:
        os.kill(first.pid, signal.SIGKILL)
        first.wait(timeout=10)
    events = read_journal(out / "journal.jsonl")
    assert sum(e["event"] == "start" for e in events) == 1 and not any(e["event"] == "end" for e in events)
    second = subprocess.Popen([*UAVMAP, "mission", "--resume", str(out / "journal.jsonl"), "--realtime", "20",
                               "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_for(out / "journal.jsonl", '"event":"resume"')
        assert_refused(["mission", "--resume", str(out / "journal.jsonl"), "--quiet"], None, ("in use",))
    finally:
        os.kill(second.pid, signal.SIGKILL)
        second.wait(timeout=10)
    events = read_journal(out / "journal.jsonl")
    assert sum(e["event"] == "resume" for e in events) == 1
    observed = [e["plot"] for e in events if e["event"] == "observation"]
    assert len(observed) == len(set(observed))


def test_out_naming_a_file_is_refused_before_flying(field_file: Path, tmp_path: Path) -> None:
    target = tmp_path / "report.txt"
    target.write_text("keep me")
    assert_refused(["mission", "--field", str(field_file), "--out", str(target), "--quiet"], tmp_path,
                   ("--out", str(target)))
    assert_refused(["mission", "--field", str(field_file), "--journal", str(tmp_path), "--quiet"], tmp_path,
                   ("--journal", "directory"))


def test_a_journal_written_before_event_numbers_still_resumes(
        reference: tuple[MissionConfig, dict, list[str]], tmp_path: Path) -> None:
    _, ref, lines = reference
    old = []
    for line in lines[:20]:
        e = json.loads(line)
        e.pop("seq")
        old.append(json.dumps(e) + "\n")
    journal = tmp_path / "old.jsonl"
    journal.write_text("".join(old))
    assert comparable(resume_mission(journal).to_json()) == comparable(ref)
    events = read_journal(journal)  # the appended events are numbered from where the old ones end
    assert [e["seq"] for e in events[20:]] == list(range(20, len(events)))

"""``uavmap mission`` through a real process: defaults, report files, kill and resume, bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from uavmap.mission.journal import read_journal

UAVMAP = [sys.executable, "-m", "uavmap"]


def run_cli(*args: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*UAVMAP, *args], capture_output=True, text=True, timeout=timeout)


@pytest.mark.slow
def test_report_files_and_json(small_field: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    p = run_cli("mission", "--field", str(small_field), "--budget", "200", "--out", str(out), "--json")
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    for key in ("strategy", "observed", "distance_m", "budget_m", "replans", "eps_per_plot", "ces",
                "checkpoints", "timings"):
        assert key in data
    assert data["distance_m"] <= 200
    summary = json.loads((out / "summary.json").read_text())
    assert summary["observed"] == data["observed"]
    gj = json.loads((out / "estimate.geojson").read_text())
    assert len(gj["features"]) == 48
    for name in ("maps.png", "flight.png", "quality.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert read_journal(out / "journal.jsonl")[-1]["event"] == "end"


@pytest.mark.slow
def test_kill_and_resume_gives_same_observations(small_field: Path, tmp_path: Path) -> None:
    common = ["mission", "--field", str(small_field), "--budget", "300", "--seed", "3", "--json",
              "--quiet"]
    whole = run_cli(*common)
    assert whole.returncode == 0, whole.stderr
    expected = json.loads(whole.stdout)["observed_plots"]

    journal = tmp_path / "killed.jsonl"
    proc = subprocess.Popen([*UAVMAP, *common, "--journal", str(journal), "--realtime", "40"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if journal.exists() and journal.read_text().count('"observation"') >= 4:
            break
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    events = read_journal(journal)
    assert events[-1]["event"] != "end", "the mission was meant to be killed mid-flight"
    done = [e["plot"] for e in events if e["event"] == "observation"]
    assert 4 <= len(done) < len(expected)

    resumed = run_cli("mission", "--resume", str(journal), "--json", "--quiet")
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads(resumed.stdout)["observed_plots"] == expected


@pytest.mark.parametrize("args, needle", [
    (["--strategy", "zigzag"], "unknown strategy"),
    (["--n", "0"], "--n"),
    (["--n", "1000"], "--n"),
    (["--threshold", "-1"], "--threshold"),
    (["--strategy", "planning-paper", "--planner", "no-such-engine"], "no-such-engine"),
])
def test_bad_arguments_one_line_exit_2(small_field: Path, args: list[str], needle: str) -> None:
    p = run_cli("mission", "--field", str(small_field), *args)
    assert p.returncode == 2
    assert "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and needle in p.stderr


def test_budget_too_small_is_refused_at_once_and_leaves_nothing(small_field: Path, tmp_path: Path) -> None:
    out = tmp_path / "tiny"  # issue 24: a refusal changes no file (it used to write a report of nothing)
    p = run_cli("mission", "--field", str(small_field), "--budget", "1", "--out", str(out))
    assert p.returncode == 2 and "budget too small" in p.stderr and "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and "observed" not in p.stdout  # no summary first
    assert not out.exists()


def test_journal_of_other_model_refused_untouched(small_field: Path, tmp_path: Path) -> None:
    journal = tmp_path / "j.jsonl"
    p = run_cli("mission", "--field", str(small_field), "--budget", "80", "--journal", str(journal))
    assert p.returncode == 0, p.stderr
    before = journal.read_bytes()
    p = run_cli("mission", "M2", "--resume", str(journal))
    assert p.returncode == 2 and "model" in p.stderr and "Traceback" not in p.stderr
    assert journal.read_bytes() == before


@pytest.mark.slow
def test_truncated_journal_line_is_tolerated(small_field: Path, tmp_path: Path) -> None:
    journal = tmp_path / "j.jsonl"
    p = run_cli("mission", "--field", str(small_field), "--budget", "300", "--journal", str(journal))
    assert p.returncode == 0
    lines = journal.read_text().splitlines(keepends=True)
    cut = [line for line in lines if '"event":"end"' not in line]
    journal.write_text("".join(cut[:8]) + cut[8][: len(cut[8]) // 2])
    p = run_cli("mission", "--resume", str(journal), "--json", "--quiet")
    assert p.returncode == 0, p.stderr


@pytest.mark.slow
def test_rerun_needs_force_to_keep_a_finished_journal_and_refuses_an_unfinished_one(
        small_field: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    args = ("mission", "--field", str(small_field), "--budget", "80", "--out", str(out), "--quiet")
    assert run_cli(*args).returncode == 0
    first = (out / "journal.jsonl").read_bytes()
    report = (out / "summary.json").read_bytes()
    p = run_cli(*args)  # a second mission into the folder of a finished one: refused, nothing moved
    assert p.returncode == 2 and "--force" in p.stderr and "Traceback" not in p.stderr
    assert (out / "journal.jsonl").read_bytes() == first and (out / "summary.json").read_bytes() == report
    assert not (out / "journal.1.jsonl").exists()
    assert run_cli(*args, "--force").returncode == 0
    assert (out / "journal.1.jsonl").read_bytes() == first
    lines = (out / "journal.jsonl").read_text().splitlines(keepends=True)
    (out / "journal.jsonl").write_text("".join(lines[:-1]))  # as if killed before its end
    cut = (out / "journal.jsonl").read_bytes()
    p = run_cli(*args)
    assert p.returncode == 2 and "--resume" in p.stderr and "Traceback" not in p.stderr
    assert (out / "journal.jsonl").read_bytes() == cut

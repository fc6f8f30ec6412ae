"""A campaign is reproducible (no run depends on the machine's load) and dies whole."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from helpers.fields import write_field

pytestmark = pytest.mark.slow

UAVMAP = [sys.executable, "-m", "uavmap"]


@pytest.fixture
def field_file(tmp_path: Path) -> Path:
    return write_field(tmp_path, 8, 6)


def _children(pid: int) -> list[int]:
    kids = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                stat = Path(f"/proc/{d}/stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(d))
    return kids


def _alive(pid: int) -> bool:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    return "zombie" not in status


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_a_killed_campaign_ends_its_workers(field_file: Path, tmp_path: Path) -> None:
    proc = subprocess.Popen([*UAVMAP, "benchmark", "--models", "M1", "--fields", "30", "--field",
                             str(field_file), "--strategies", "greedy", "--budget", "300", "--workers", "2",
                             "--out", str(tmp_path / "c"), "--no-figures", "--quiet"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 90
        while len(_children(proc.pid)) < 3 and time.monotonic() < deadline:  # 2 workers, resource tracker
            time.sleep(0.05)
        kids = _children(proc.pid)
        assert len(kids) >= 2
    finally:
        os.kill(proc.pid, signal.SIGKILL)  # the parent only: its children must notice by themselves
        proc.wait(timeout=10)
    deadline = time.monotonic() + 30
    while any(_alive(k) for k in kids) and time.monotonic() < deadline:
        time.sleep(0.1)
    left = [k for k in kids if _alive(k)]
    for k in left:
        os.kill(k, signal.SIGKILL)
    assert not left, "workers outlived their campaign"


def test_two_identical_campaigns_give_identical_runs(field_file: Path, tmp_path: Path) -> None:
    """Planning runs (the paper's and the PDDL road) on two workers, twice: the same plots in the same
    order, the same distances."""
    args = ["benchmark", "--models", "M1", "--fields", "3", "--field", str(field_file), "--strategies",
            "planning-paper", "planning", "--cost-model", "paper", "--budget", "300", "--n", "4",
            "--workers", "2",
            "--no-figures", "--quiet"]
    runs = []
    for name in ("a", "b"):
        p = subprocess.run([*UAVMAP, *args, "--out", str(tmp_path / name)], capture_output=True, text=True,
                           timeout=600)
        assert p.returncode == 0, p.stderr
        records = [json.loads(line) for line in (tmp_path / name / "runs.jsonl").read_text().splitlines()]
        runs.append({r["key"]: [r["result"][k] for k in ("observed_plots", "distance_m", "replans")]
                     for r in records})
    assert len(runs[0]) == 6 and runs[0] == runs[1]

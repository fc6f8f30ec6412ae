"""Nothing lost, nothing shared: kill and resume anywhere, refused commands change nothing, one writer
per journal, campaigns that are reproducible and die whole, a simulator a flood cannot lock out."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from cli_harness import assert_refused, run
from conftest import write_field
from hypothesis import given, settings
from hypothesis import strategies as st

from uavmap.mission import MissionConfig, resume_mission, run_mission
from uavmap.mission.journal import read_journal

UAVMAP = [sys.executable, "-m", "uavmap"]
ROOT = Path(__file__).resolve().parents[1]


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
    config = MissionConfig(field=str(field_file), budget_m=300, seed=3, n_goals=4)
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
    common = ["mission", "--field", str(field_file), "--budget", "300", "--seed", "3", "--n", "4", "--quiet"]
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
    assert run(args)[0] == 0, "the folder must not be stuck after a refused resume"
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
    common = ["mission", "--field", str(field_file), "--budget", "300", "--seed", "3", "--n", "4", "--quiet"]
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


# ------------------------------------------------------------------------------ campaigns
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
    """Planning runs on two workers, twice: the same plots in the same order, the same distances."""
    args = ["benchmark", "--models", "M1", "--fields", "3", "--field", str(field_file), "--strategies",
            "planning", "--budget", "300", "--n", "4", "--workers", "2", "--no-figures", "--quiet"]
    runs = []
    for name in ("a", "b"):
        p = subprocess.run([*UAVMAP, *args, "--out", str(tmp_path / name)], capture_output=True, text=True,
                           timeout=600)
        assert p.returncode == 0, p.stderr
        records = [json.loads(line) for line in (tmp_path / name / "runs.jsonl").read_text().splitlines()]
        runs.append({r["key"]: [r["result"][k] for k in ("observed_plots", "distance_m", "replans")]
                     for r in records})
    assert len(runs[0]) == 3 and runs[0] == runs[1]


# ------------------------------------------------------------------------------ the simulator's links
def test_a_flood_of_silent_connections_cannot_lock_out_a_gcs() -> None:
    from pymavlink.dialects.v20 import ardupilotmega as mavlink

    from sims.mavlink_links import LinkHub

    hub = LinkHub(["tcpin:127.0.0.1:0"], max_clients=4, idle_s=0.5)
    port = int(hub.bound[0].rsplit(":", 1)[1])
    flood: list[socket.socket] = []
    try:
        gcs = socket.create_connection(("127.0.0.1", port))
        codec = mavlink.MAVLink(None, srcSystem=255)
        beat = codec.heartbeat_encode(6, 8, 0, 0, 0).pack(codec)
        heard = 0
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline:
            for _ in range(5):
                flood.append(socket.create_connection(("127.0.0.1", port)))
            gcs.sendall(beat)
            heard += sum(1 for _, m in hub.poll(0.02) if m.get_type() == "HEARTBEAT")
            assert sum(p.kind == "tcp" for p in hub.peers) <= 4
        assert heard > 10, "the GCS was locked out"
        assert hub.stats.tcp_dropped >= len(flood) - 4
        flood_left = list(flood)  # still open, never a word: idle
        heard = 0
        deadline = time.monotonic() + 1.5  # silent ones are dropped after 0.5 s; the GCS beats at 10 Hz
        while time.monotonic() < deadline:
            gcs.sendall(beat)
            heard += sum(1 for _, m in hub.poll(0.1) if m.get_type() == "HEARTBEAT")
        assert heard >= 5 and len(flood_left) > 4
        assert sum(p.kind == "tcp" for p in hub.peers) == 1, "silent clients must be dropped"
        gcs.close()
    finally:
        for s in flood:
            s.close()
        hub.close()


# ------------------------------------------------------------------------------ silently accepted nonsense
def test_a_huge_gain_radius_is_the_field_and_does_not_hang(field_file: Path) -> None:
    from uavmap.belief import Belief
    from uavmap.gains import expected_gains, span_m
    from uavmap.readwrite import load_model

    mrf = load_model("M1", field=__import__("uavmap.field", fromlist=["load_field"]).load_field(field_file))
    b = Belief(mrf, {0: 2, 10: 1})
    t0 = time.perf_counter()
    huge = expected_gains(b, 1e9)
    assert time.perf_counter() - t0 < 60
    np.testing.assert_allclose(huge, expected_gains(b, span_m(mrf)))


def test_fields_out_is_the_file_written(tmp_path: Path) -> None:
    target = tmp_path / "maps"  # no .npz suffix: numpy would add one, we must not
    code, out, err = run(["fields", "--count", "2", "--out", str(target)])
    assert code == 0, err
    assert target.exists() and not (tmp_path / "maps.npz").exists() and str(target) in out
    assert np.load(target)["maps"].shape[0] == 2


def test_sitl_at_its_fastest_clock_still_ends_on_sigterm() -> None:
    from uavmap.cli.args import MAX_SPEEDUP

    argv = [*UAVMAP, "sitl", "--port", "0", "--udpout", "none", "--speedup", f"{MAX_SPEEDUP:g}"]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().startswith("READY ")
        time.sleep(1.0)
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=15)
        assert proc.returncode == 0 and "STATS" in out
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)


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

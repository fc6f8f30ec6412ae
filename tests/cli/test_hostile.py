"""Hostile input beyond the fuzz suite's mutations: special files, depth, encodings, the environment,
outputs that cannot be written, limits, and missions killed or doubled (issue 24).

Every command runs in this process through :func:`uavmap.cli.main` (:func:`helpers.cli.run`); only
what needs a real process does one: a mission killed with SIGKILL during its report, a second
writer beside a running mission, stdout on ``/dev/full``. A special file that regressed to being
opened would block: the timeout ends such a test instead of the suite.
"""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from helpers import DATA, ROOT
from helpers.cli import assert_refused, run, snapshot
from hypothesis import given
from hypothesis import strategies as st

from uavmap.mission.journal import read_journal

pytestmark = pytest.mark.timeout(120)
UAVMAP = [sys.executable, "-m", "uavmap"]
NUMERIC = str(ROOT / "domain" / "uav-numeric.pddl")
HAND = DATA / "hand-problem.pddl"
TINY = ["--budget", "150", "--quiet"]


def _special(kind: str, path: Path) -> Path:
    """A non-regular file of ``kind`` at ``path`` (or the device itself)."""
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "directory":
        path.mkdir()
    elif kind == "symlink to /dev/full":
        os.symlink("/dev/full", path)
    else:
        return Path("/dev/null")
    return path


SPECIAL = ("fifo", "directory", "symlink to /dev/full", "/dev/null")
SLOTS = {  # where a file goes in a command line, and the file's name there
    "field": (["mission", "--field", "{f}", "--quiet"], "f.toml"),
    "model": (["infer", "{f}"], "m.uai"),
    "evidence": (["infer", "M1", "--evidence", "{f}"], "e.evid"),
    "soft evidence": (["infer", "M1", "--soft-evidence", "{f}"], "s.sevid"),
    "domain": (["plan", "{f}", str(HAND)], "d.pddl"),
    "problem": (["plan", NUMERIC, "{f}"], "p.pddl"),
    "camera": (["mission", "--camera", "{f}", "--quiet"], "c.toml"),
    "resume": (["mission", "--resume", "{f}", "--quiet"], "j.jsonl"),
    "journal": (["mission", "--journal", "{f}", "--quiet"], "j.jsonl"),
    "fields --out": (["fields", "--count", "2", "--out", "{f}"], "o.npz"),
    "sitl --record": (["sitl", "--record", "{f}", "--port", "0"], "r.jsonl"),
}


@given(kind=st.sampled_from(SPECIAL), slot=st.sampled_from(sorted(SLOTS)))
def test_a_special_file_as_input_or_output_is_refused_at_once(kind: str, slot: str, tmp_path_factory:
                                                               pytest.TempPathFactory) -> None:
    d = tmp_path_factory.mktemp("special")
    argv, name = SLOTS[slot]
    f = _special(kind, d / name)
    if kind == "directory" and slot == "fields --out":
        return  # a folder there is the documented "is a directory" refusal of the fuzz suite
    assert_refused([a.replace("{f}", str(f)) for a in argv], d, (str(f),))


def test_report_files_that_are_special_are_refused_before_flying(small_field: Path, tmp_path: Path) -> None:
    for name, kind in (("report.html", "directory"), ("summary.json", "symlink to /dev/full"),
                       ("maps.png", "fifo")):
        out = tmp_path / name.replace(".", "_")
        out.mkdir()
        _special(kind, out / name)
        assert_refused(["mission", "--field", str(small_field), *TINY, "--out", str(out)], out,
                       (name, "--out"))


def test_names_too_long_and_empty_outputs_are_one_line(small_field: Path, tmp_path: Path) -> None:
    long = tmp_path / ("y" * 300)
    assert_refused(["mission", "--field", str(small_field), *TINY, "--out", str(long)], tmp_path,
                   ("too long",))
    assert_refused(["mission", "--field", str(tmp_path / ("x" * 300 + ".toml")), "--quiet"], tmp_path)
    assert_refused(["mission", "--field", str(small_field), *TINY, "--out", ""], tmp_path, ("--out",))
    assert_refused(["mission", "--field", str(small_field), *TINY, "--camera", ""], tmp_path,
                   ("--camera",))
    assert_refused(["plan", NUMERIC, str(HAND), "--planner", ""], tmp_path, ("--planner",))


class _Full(io.StringIO):
    """A stdout on a full disk."""

    def write(self, s: str) -> int:
        raise OSError(28, "No space left on device")


@pytest.mark.parametrize("argv", [["planners"], ["infer", "M1", "--json"], ["gains", "M1", "--n", "3"]])
def test_stdout_that_cannot_be_written_is_one_line_exit_2(argv: list[str],
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    from uavmap.cli import main

    err = io.StringIO()
    monkeypatch.setattr(sys, "stdout", _Full())
    monkeypatch.setattr(sys, "stderr", err)
    assert main(argv) == 2
    assert err.getvalue() == "uavmap: error: cannot write the output: No space left on device\n"


def test_stdout_on_dev_full_in_a_real_process() -> None:
    with open("/dev/full", "w") as full:
        p = subprocess.run([*UAVMAP, "planners"], stdout=full, stderr=subprocess.PIPE, text=True,
                           timeout=120)
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "cannot write the output" in p.stderr


# ------------------------------------------------------------------------------------ depth
@given(depth=st.integers(201, 5000), op=st.sampled_from(["and", "not", "or"]),
       where=st.sampled_from(["domain", "problem"]))
def test_pddl_nested_deeper_than_any_reader_takes_is_refused(depth: int, op: str, where: str,
                                                            tmp_path_factory: pytest.TempPathFactory) -> None:
    d = tmp_path_factory.mktemp("deep")
    body = f"({op} " * depth + "(p)" + ")" * depth
    if where == "domain":
        f = d / "d.pddl"
        f.write_text("(define (domain d) (:requirements :strips) (:predicates (p))\n"
                     f"(:action a :parameters () :precondition {body} :effect (p)))\n")
        argv = ["plan", str(f), str(HAND)]
    else:
        f = d / "p.pddl"
        f.write_text(f"(define (problem p) (:domain uav-mapping)\n(:goal {body}))\n")
        argv = ["plan", NUMERIC, str(f)]
    assert_refused(argv, d, (str(f), "nested"))


@given(depth=st.integers(1000, 50_000), kind=st.sampled_from(["[", "{a = "]))
def test_toml_nested_too_deeply_is_refused(depth: int, kind: str, tmp_path_factory: pytest.TempPathFactory
                                           ) -> None:
    d = tmp_path_factory.mktemp("deep")
    f = d / "f.toml"
    close = "]" if kind == "[" else "}"
    f.write_text("[field]\nwidth = 3\nheight = 3\nextra = " + kind * depth + close * depth + "\n")
    assert_refused(["infer", str(f)], d, (str(f),))


# ------------------------------------------------------------------------------------ encodings
@given(encoding=st.sampled_from(["utf-16", "utf-16-le", "latin-1", "cp1252", "utf-32"]))
def test_soft_evidence_in_another_encoding_is_refused_like_the_other_readers(
        encoding: str, tmp_path_factory: pytest.TempPathFactory) -> None:
    d = tmp_path_factory.mktemp("enc")
    f = d / "s.sevid"
    f.write_bytes("# champ d'été\n0 0.1 0.2 0.3 0.4\n".encode(encoding))
    assert_refused(["infer", "M1", "--soft-evidence", str(f)], d, (str(f),), pattern=r"s\.sevid:\d+: ")


def test_a_utf8_bom_is_accepted_in_soft_evidence_as_elsewhere(tmp_path: Path) -> None:
    f = tmp_path / "s.sevid"
    f.write_bytes(b"\xef\xbb\xbf0 0.1 0.2 0.3 0.4\n")
    code, out, err = run(["infer", "M1", "--soft-evidence", str(f), "--json"])
    assert code == 0, err


# ------------------------------------------------------------------------------------ environment
@pytest.mark.parametrize("name, value", [("NUMBA_NUM_THREADS", "0"), ("NUMBA_NUM_THREADS", "abc"),
                                         ("NUMBA_NUM_THREADS", "-2"), ("NUMBA_OPT", "bogus")])
def test_environment_values_numba_cannot_parse_are_refused(name: str, value: str,
                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(name, value)
    assert_refused(["infer", "M1"], None, (name, repr(value)))


def test_the_environment_is_neutralised_where_it_is_harmless(monkeypatch: pytest.MonkeyPatch) -> None:
    import warnings

    from uavmap.environment import check_environment, keep_warnings_warnings

    monkeypatch.setenv("MPLBACKEND", "bogus")
    ascii_out = io.TextIOWrapper(io.BytesIO(), encoding="ascii")
    monkeypatch.setattr(sys, "stdout", ascii_out)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("error")  # PYTHONWARNINGS=error
        check_environment()
        keep_warnings_warnings()
        warnings.warn("a float overflow in huge potentials", RuntimeWarning, stacklevel=1)
    assert len(caught) == 1, "a warning stays a warning"
    if "matplotlib" not in sys.modules:
        assert os.environ["MPLBACKEND"] == "Agg"
    print("champ d'été")  # escaped, not a UnicodeEncodeError
    ascii_out.flush()


# ------------------------------------------------------------------------------------ limits
def _journal_with(tmp_path: Path, small_field: Path, **config: Any) -> Path:
    """A journal cut before its end, its start event's config edited."""
    j = tmp_path / "j.jsonl"
    assert run(["mission", "--field", str(small_field), *TINY, "--journal", str(j)])[0] == 0
    events = [json.loads(line) for line in j.read_text().splitlines()][:-1]
    events[0]["config"].update(config)
    j.write_text("".join(json.dumps(e) + "\n" for e in events))
    return j


@pytest.mark.parametrize("key, value", [("plan_time_s", "soon"), ("camera", 5), ("level", "top"),
                                        ("horizon", 1), ("knobs", {"lbp": "fast"}),
                                        ("knobs", {"gibbs": {"sweeps": "many"}})])
def test_journal_config_values_of_the_wrong_type_are_refused_on_resume(
        key: str, value: Any, small_field: Path, tmp_path: Path) -> None:
    j = _journal_with(tmp_path, small_field, **{key: value})
    assert_refused(["mission", "--resume", str(j), "--quiet"], tmp_path, (f"config.{key}",))


def test_limits_are_stated_in_one_line(small_field: Path, tmp_path: Path) -> None:
    big = tmp_path / "big.evid"
    big.write_text("1 " + "9" * 5000 + " 1\n")
    assert_refused(["infer", "M1", "--evidence", str(big)], tmp_path, ("big.evid:1", "18 digits"))
    m3 = tmp_path / "m3.toml"
    m3.write_text(small_field.read_text() + '\n[model]\npreset = "M3"\nzero_bonus = 1000\n')
    assert_refused(["infer", str(m3)], tmp_path, ("zero_bonus",))
    huge = tmp_path / "huge.toml"
    huge.write_text(small_field.read_text().replace("width = 8", "width = 3000").replace("height = 6",
                                                                                        "height = 3000"))
    assert_refused(["infer", str(huge)], tmp_path, ("memory", "field.width"))
    for argv, flag in ((["mission", "--field", str(small_field), "--plan-time", "1e308"], "--plan-time"),
                       (["mission", "--field", str(small_field), "--timeout", "1e308"], "--timeout"),
                       (["mission", "--field", str(small_field), "--realtime", "1e-9"], "--realtime"),
                       (["plan", NUMERIC, str(HAND), "--timeout", "1e308"], "--timeout"),
                       (["fields", "--count", "100000", "--out", str(tmp_path / "f.npz")], "--count"),
                       (["fields", "--count", "2", "--sweeps", "1000000000", "--out",
                         str(tmp_path / "f.npz")], "--sweeps")):
        assert_refused([*argv, "--quiet"] if argv[0] == "mission" else argv, tmp_path, (flag,))


def test_a_silent_dask_scheduler_is_given_up_on_in_bounded_time(monkeypatch: pytest.MonkeyPatch) -> None:
    import socket

    import distributed  # noqa: F401 - imported before the clock starts (seconds on a loaded machine)

    import uavmap.campaign.campaign as campaign
    from uavmap.errors import InputError

    monkeypatch.setattr(campaign, "SCHEDULER_GRACE_S", 0.3)

    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(4)
    t = time.monotonic()
    try:
        with pytest.raises(InputError, match="does not answer"):
            campaign.connect_scheduler(f"tcp://127.0.0.1:{srv.getsockname()[1]}", timeout_s=0.5)
    finally:
        srv.close()
    assert time.monotonic() - t < 0.5 + 0.3 + 2.0


# ------------------------------------------------------------------------------------ plan
def _edit(path: Path, old: str, new: str) -> Path:
    text = HAND.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("what, old, new", [
    ("duplicate object", "(:objects a b c d - plot)", "(:objects a a b c d - plot)"),
    ("nan budget", "(= (budget) 100)", "(= (budget) nan)"),
    ("untyped object", "(:objects a b c d - plot)", "(:objects a b c d - plot e)"),
    ("constraints", "(:metric minimize (flown))", "(:constraints (and)) (:metric minimize (flown))"),
])
def test_problems_unified_planning_rejects_are_one_line(what: str, old: str, new: str,
                                                        tmp_path: Path) -> None:
    p = _edit(tmp_path / "p.pddl", old, new)
    assert_refused(["plan", NUMERIC, str(p)], tmp_path)


def test_domain_and_problem_swapped_or_twice_and_a_listed_domain_name(tmp_path: Path) -> None:
    assert_refused(["plan", NUMERIC, NUMERIC], tmp_path, ("uav-numeric.pddl",))
    assert_refused(["plan", str(HAND), str(HAND)], tmp_path, ("hand-problem.pddl",))
    d = tmp_path / "d.pddl"
    d.write_text(Path(NUMERIC).read_text().replace("(domain uav-mapping)", "(domain (uav-mapping))", 1))
    assert_refused(["plan", str(d), str(HAND)], tmp_path, ("d.pddl:", "one name"))


# ------------------------------------------------------------------------------------ data loss
def _summary(folder: Path) -> dict[str, Any]:
    s = json.loads((folder / "summary.json").read_text())
    s.pop("timings")
    return s


def _as_ended(folder: Path) -> None:
    """The report in ``folder`` says what the journal's end event says (the mission as it flew)."""
    end = read_journal(folder / "journal.jsonl")[-1]
    assert end["event"] == "end"
    summary = json.loads((folder / "summary.json").read_text())
    assert {k: v for k, v in summary.items() if k != "trace"} == \
        {k: v for k, v in end.items() if k not in ("event", "seq", "t")}
    assert len(summary["trace"]) == summary["observed"] + 1
    assert (folder / "report.html").read_text().rstrip().endswith("</html>")


def test_a_kill_during_the_report_leaves_no_partial_file_and_resume_writes_it_again(
        small_field: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import uavmap.report as report

    args = ["mission", "--field", str(small_field), *TINY]
    out = tmp_path / "out"

    def killed(result: Any, path: Path, events: Any = None) -> Path:  # dies half-way through a figure
        Path(path).write_bytes(b"\x89PNG half")
        raise KeyboardInterrupt

    monkeypatch.setattr(report, "plot_flight", killed)
    assert run([*args, "--out", str(out)])[0] == 130
    monkeypatch.undo()
    assert read_journal(out / "journal.jsonl")[-1]["event"] == "end"
    assert sorted(p.name for p in out.iterdir()) == ["journal.jsonl", "maps.png", "summary.json"]
    journal = (out / "journal.jsonl").read_bytes()
    code, stdout, err = run(["mission", "--resume", str(out / "journal.jsonl"), "--quiet"])
    assert code == 0 and "written again" in stdout, err
    assert (out / "journal.jsonl").read_bytes() == journal, "the journal is left as it is"
    assert sorted(p.name for p in out.iterdir() if p.name != "estimate.tif") == [  # the GeoTIFF: rasterio
        "estimate.geojson", "flight.png", "journal.jsonl", "maps.png", "quality.png", "report.html",
        "summary.json"]
    _as_ended(out)
    assert_refused(["mission", "--resume", str(out / "journal.jsonl"), "--quiet"], out, ("already ended",))
    other = tmp_path / "other"
    assert run(["mission", "--resume", str(out / "journal.jsonl"), "--out", str(other), "--quiet"])[0] == 0
    assert _summary(other) == _summary(out)


def test_sigkill_at_the_end_event_then_resume_gives_the_whole_report(small_field: Path,
                                                                     tmp_path: Path) -> None:
    out = tmp_path / "out"
    args = ["mission", "--field", str(small_field), "--budget", "200", "--seed", "2", "--quiet"]
    proc = subprocess.Popen([*UAVMAP, *args, "--out", str(out)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    journal = out / "journal.jsonl"
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and proc.poll() is None:
        if journal.exists() and b'"event":"end"' in journal.read_bytes():
            break
        time.sleep(0.002)
    os.kill(proc.pid, signal.SIGKILL)  # as the report is being written (or just after)
    proc.wait(timeout=10)
    code, _, err = run(["mission", "--resume", str(journal), "--quiet"])
    assert code in (0, 2), err  # 2: nothing was missing ("already ended"), the report already whole
    _as_ended(out)
    if code == 0:
        assert not [p.name for p in out.iterdir() if p.name.endswith(".tmp")], "a temporary file stayed"


def test_resume_after_a_kill_between_the_last_observation_and_the_end(small_field: Path,
                                                                       tmp_path: Path) -> None:
    j = tmp_path / "j.jsonl"
    code, whole, _ = run(["mission", "--field", str(small_field), "--budget", "300", "--quiet", "--json",
                          "--journal", str(j)])
    assert code == 0
    lines = j.read_text().splitlines(keepends=True)
    last = max(i for i, line in enumerate(lines) if '"event":"observation"' in line)
    j.write_text("".join(lines[:last + 1]))
    code, resumed, err = run(["mission", "--resume", str(j), "--quiet", "--json"])
    assert code == 0, err
    a, b = json.loads(whole), json.loads(resumed)
    assert b["stop_reason"] == a["stop_reason"] and b["observed_plots"] == a["observed_plots"]


def test_two_writers_of_one_out_never_lose_a_report(small_field: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    args = ["mission", "--field", str(small_field), "--budget", "200", "--seed", "1", "--quiet"]
    first = subprocess.Popen([*UAVMAP, *args, "--out", str(out), "--realtime", "60"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    journal = out / "journal.jsonl"
    try:
        seen: set[str] = set()
        deadline = time.monotonic() + 90
        while first.poll() is None and time.monotonic() < deadline:
            text = journal.read_bytes() if journal.exists() else b""
            stage = "end" if b'"event":"end"' in text else "flying" if b'"observation"' in text else ""
            if stage and stage not in seen:  # a second writer at this offset: refused, nothing changed
                seen.add(stage)
                code, _, err = run([*args, "--out", str(out)])
                assert code == 2 and ("in use" in err or "--force" in err), err
            time.sleep(0.005)
        assert first.wait(timeout=60) == 0
    finally:
        if first.poll() is None:
            first.kill()
    assert "flying" in seen
    before = snapshot(out)
    assert_refused([*args, "--out", str(out)], out, ("--force",))  # after it ended
    assert snapshot(out) == before and read_journal(journal)[-1]["event"] == "end"
    assert (out / "report.html").exists() and not (out / "journal.1.jsonl").exists()


def test_an_infinite_plan_time_in_a_journal_is_refused_not_overflowed(small_field: Path,
                                                                     tmp_path: Path) -> None:
    j = _journal_with(tmp_path, small_field, plan_time_s=1e308)
    assert_refused(["mission", "--resume", str(j), "--quiet"], tmp_path, ("plan-time",))

# ruff: noqa: E501 - long case descriptions
"""The runner shared by the hostile corpora D and H (issue 24), on top of ``hostile_corpus.py``.

``hostile_corpus.py`` holds the one-process harness (:class:`Case`, :func:`run_case`, the
classification). This module adds what corpora D and H need beyond it:

* bounded parallelism (at most two processes at a time: the machine is shared);
* cases run by a function of their own (:class:`Scripted`): a mission killed with SIGKILL at an
  event count, a time or during its report, then resumed (possibly killed again); two writers of
  one ``--out`` at a start offset; and the simulator (``uavmap sitl`` in its own process) sent
  hostile frames by a raw pymavlink client;
* resource limits on a case's process (``RLIMIT_FSIZE``: an output that fills up);
* a stdout that is a pipe nobody reads (closed: ``EPIPE``);
* ``expect="fail"``: an output failure, exit 2 and one error line, files may have changed.

Run a corpus with ``PYTHONPATH=. python tests/helpers/hostile_corpus_d.py --json OUT``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tests.helpers import hostile_corpus as hc
from tests.helpers.hostile_corpus import FIELD, OUTCOMES, ROOT, SUMMARY_KEYS, Case, Run

UAVMAP = [sys.executable, "-m", "uavmap"]
ENV = {**os.environ, "PYTHONPATH": str(ROOT)}
WORKERS = 2


@dataclass
class Scripted:
    """A case run by its own function, returning (outcome, why)."""

    kind: str
    name: str
    run: Callable[[], tuple[str, str]]


@dataclass
class Limits:
    """Resource limits and odd standard streams for a :class:`Case` (``Case.env`` keys ``__...``)."""

    fsize: int | None = None
    closed_stdout: bool = False


AnyCase = Case | Scripted


# ----------------------------------------------------------------------------- one-process cases
def _preexec(fsize: int | None) -> Callable[[], None]:
    def go() -> None:
        os.setsid()
        if fsize is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
    return go


SOCKET = ("socket", "")
"""A file value: a Unix socket, bound then left behind."""


def materialise(d: Path, files: dict[str, object]) -> None:
    """:func:`hostile_corpus._materialise`, plus Unix sockets."""
    hc._materialise(d, {k: v for k, v in files.items() if v != SOCKET})
    for name, value in files.items():
        if value == SOCKET:
            p = d / name
            p.parent.mkdir(parents=True, exist_ok=True)
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            s.bind(str(p))
            s.close()


def run_plain(case: Case, limit_s: float = hc.LIMIT_S) -> tuple[str, Run, str]:
    """Like :func:`hostile_corpus.run_case`, with ``fail`` cases, sockets, limits, ``{d}`` in the
    environment and a stdout closed by its reader."""
    fsize = int(case.env["__FSIZE"]) if "__FSIZE" in case.env else None
    closed = case.env.get("__STDOUT") == "closed"
    d = Path(tempfile.mkdtemp(prefix="corpus-"))
    try:
        materialise(d, case.files)
        before = hc._snapshot(d)
        env = {**ENV, **{k: v.replace("{d}", str(d)) for k, v in case.env.items() if not k.startswith("__")}}
        wfd = None
        if closed:
            rfd, wfd = os.pipe()
            os.close(rfd)
        outf: Any = wfd if closed else (open(case.stdout, "w") if case.stdout else subprocess.PIPE)  # noqa: SIM115
        errf: Any = open(case.stderr, "w") if case.stderr else subprocess.PIPE  # noqa: SIM115
        t0 = time.perf_counter()
        proc = subprocess.Popen([*UAVMAP, *[a.replace("{d}", str(d)) for a in case.argv]], cwd=d, env=env,
                                stdout=outf, stderr=errf, stdin=subprocess.DEVNULL, text=True,
                                preexec_fn=_preexec(fsize))
        if wfd is not None:
            os.close(wfd)
        try:
            out, err = proc.communicate(timeout=limit_s)
            code: int | None = proc.returncode
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, err = proc.communicate()
            code = None
        r = Run(code, out or "", err or "", time.perf_counter() - t0)
        for f in (outf, errf):
            if hasattr(f, "close"):
                f.close()
        if case.expect == "fail":
            outcome, why = _classify_fail(case, r, d)
        else:
            outcome, why = hc.classify(case, r, d, before)
        return outcome, r, why
    finally:
        shutil.rmtree(d, ignore_errors=True)


def _classify_fail(case: Case, r: Run, d: Path) -> tuple[str, str]:
    """An output failure: exit 2, one error line naming the needles (files may have changed)."""
    if r.code is None:
        return "hang", "still running"
    if "Traceback (most recent call last)" in r.err + r.out:
        return "traceback", (r.err.strip().splitlines() or [""])[-1][:200]
    lines = hc._error_lines(r.err)
    if r.code == 0:
        return "accepted-bad", "exit 0 though the output could not be written"
    if r.code != 2:
        return "wrong-exit", f"exit {r.code}: {' | '.join(lines)[:200]}"
    if case.stderr is None:
        if len(lines) != 1 or not lines[0].startswith("uavmap: error: "):
            return "unclear-message", f"{len(lines)} lines: {' | '.join(lines)[:200]}"
        missing = [n for n in case.needles if n.replace("{d}", str(d)) not in lines[0]]
        if missing:
            return "unclear-message", f"does not name {missing}: {lines[0][:200]}"
    return "clean", lines[0][:200] if lines else "exit 2"


# --------------------------------------------------------------------------------------- missions
_REF_LOCK = threading.Lock()
_REFS: dict[tuple[str, ...], dict[str, Any]] = {}


def reference(argv: Sequence[str], field_text: str = FIELD) -> dict[str, Any]:
    """The ``summary.json`` of an uninterrupted ``uavmap ARGV --out o`` (cached)."""
    key = (*argv, field_text)
    with _REF_LOCK:
        if key in _REFS:
            return _REFS[key]
    d = Path(tempfile.mkdtemp(prefix="corpus-ref-"))
    try:
        (d / "f.toml").write_text(field_text)
        subprocess.run([*UAVMAP, *argv, "--out", "o"], cwd=d, check=True, env=ENV, capture_output=True,
                       timeout=180)
        got = dict(json.loads((d / "o" / "summary.json").read_text()))
    finally:
        shutil.rmtree(d, ignore_errors=True)
    with _REF_LOCK:
        _REFS[key] = got
    return got


def _journal_state(journal: Path) -> tuple[int, bool]:
    try:
        data = journal.read_bytes()
    except OSError:
        return 0, False
    return data.count(b"\n"), b'"event":"end"' in data or b'"event": "end"' in data


def _wait_kill(proc: subprocess.Popen[bytes], journal: Path, when: str, limit_s: float) -> bool:
    """Kill ``proc`` at ``when`` (``events:N``, ``seconds:S``, ``end:S`` = S s after the end event,
    ``report:NAME`` = once NAME exists in the out folder); whether it had finished first."""
    what, _, value = when.partition(":")
    t0 = time.monotonic()
    deadline = t0 + limit_s
    ended_at: float | None = None
    while time.monotonic() < deadline and proc.poll() is None:
        n, ended = _journal_state(journal)
        if ended and ended_at is None:
            ended_at = time.monotonic()
        if what == "events" and n >= int(value):
            break
        if what == "seconds" and time.monotonic() - t0 >= float(value):
            break
        if what == "end" and ended_at is not None and time.monotonic() - ended_at >= float(value):
            break
        if what == "report" and (journal.parent / value).exists():
            break
        time.sleep(0.002)
    finished = proc.poll() is not None
    if not finished:
        os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    return finished


def kill_case(mission: Sequence[str], kills: Sequence[str], field_text: str = FIELD,
              resume_out: bool = False, limit_s: float = 60.0) -> tuple[str, str]:
    """Kill a mission at ``kills[0]``, resume it (killing each resume at the next point), and check
    that the last resume ends with the uninterrupted run's summary and a whole report."""
    ref = reference(mission, field_text)
    d = Path(tempfile.mkdtemp(prefix="corpus-kill-"))
    try:
        (d / "f.toml").write_text(field_text)
        journal = d / "o" / "journal.jsonl"
        proc = subprocess.Popen([*UAVMAP, *mission, "--out", "o"], cwd=d, env=ENV, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        finished = _wait_kill(proc, journal, kills[0], limit_s)
        if not journal.exists():
            return "clean", "killed before the journal existed"
        resume = [*UAVMAP, "mission", "--resume", "o/journal.jsonl", "--quiet"] + (["--out", "o"] if resume_out else [])
        for when in kills[1:]:
            p = subprocess.Popen(resume, cwd=d, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                 start_new_session=True)
            _wait_kill(p, journal, when, limit_s)
        r = subprocess.run(resume, cwd=d, env=ENV, capture_output=True, text=True, timeout=limit_s)
        if "Traceback" in r.stderr:
            return "traceback", r.stderr.strip().splitlines()[-1][:200]
        if r.returncode not in (0, 2) or (r.returncode == 2 and "already ended" not in r.stderr):
            return "data-loss", f"resume exit {r.returncode}: {r.stderr.strip()[:200]}"
        for name in ("report.html", "summary.json"):
            if not (d / "o" / name).is_file():
                return "data-loss", f"no {name} after resume"
        got = json.loads((d / "o" / "summary.json").read_text())
        diff = [(k, got.get(k), ref.get(k)) for k in SUMMARY_KEYS if got.get(k) != ref.get(k)]
        if diff:
            return "data-loss", f"ends otherwise than uninterrupted: {diff}"[:300]
        leftovers = [p.name for p in (d / "o").iterdir() if p.name.startswith(".") and p.name.endswith(".tmp")]
        if leftovers:
            return "changed-files", f"temporary files left: {leftovers}"
        return "clean", f"{'finished before the kill; ' if finished else ''}resumed to the same end"
    finally:
        shutil.rmtree(d, ignore_errors=True)


def two_writers(first: Sequence[str], second: Sequence[str], offset: str, limit_s: float = 90.0) -> tuple[str, str]:
    """Start ``first --out o``, then ``second --out o`` at ``offset`` (``seconds:S``, ``events:N``,
    ``done``: after the first exited); no report may be lost: exactly one run's report is in ``o``,
    the other run refused in one line, or both ended and ``o`` holds the later one's whole report with
    the earlier journal kept."""
    d = Path(tempfile.mkdtemp(prefix="corpus-two-"))
    try:
        (d / "f.toml").write_text(FIELD)
        refs = [reference(first), reference(second)]
        journal = d / "o" / "journal.jsonl"
        a = subprocess.Popen([*UAVMAP, *first, "--out", "o"], cwd=d, env=ENV, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, start_new_session=True)
        what, _, value = offset.partition(":")
        t0 = time.monotonic()
        while a.poll() is None and time.monotonic() - t0 < limit_s:
            if what == "seconds" and time.monotonic() - t0 >= float(value):
                break
            if what == "events" and _journal_state(journal)[0] >= int(value):
                break
            time.sleep(0.005)
        b = subprocess.Popen([*UAVMAP, *second, "--out", "o"], cwd=d, env=ENV, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, start_new_session=True)
        ra = a.communicate(timeout=limit_s)
        rb = b.communicate(timeout=limit_s)
        runs = [(a.returncode, ra[1]), (b.returncode, rb[1])]
        for code, err in runs:
            if "Traceback" in err:
                return "traceback", err.strip().splitlines()[-1][:200]
            if code not in (0, 2):
                return "wrong-exit", f"exit {code}: {err.strip()[:200]}"
            if code == 2:
                lines = hc._error_lines(err)
                if len(lines) != 1 or not lines[0].startswith("uavmap: error: ") or "o" not in lines[0]:
                    return "unclear-message", " | ".join(lines)[:200]
        ok = [i for i, (code, _) in enumerate(runs) if code == 0]
        if not ok:
            return "data-loss", "both refused: no report"
        if not (d / "o" / "report.html").is_file() or not (d / "o" / "summary.json").is_file():
            return "data-loss", "no whole report in o"
        got = json.loads((d / "o" / "summary.json").read_text())
        match = [i for i in ok if all(got.get(k) == refs[i].get(k) for k in SUMMARY_KEYS)]
        if not match:
            return "data-loss", "o/summary.json is neither writer's summary"
        if len(ok) == 2:
            return "data-loss", "both writers exited 0 into one folder: one report was replaced"
        return "clean", f"writer {ok[0] + 1} wrote; the other refused"
    finally:
        shutil.rmtree(d, ignore_errors=True)


# -------------------------------------------------------------------------------------- simulator
def _sim_start(extra: Sequence[str]) -> tuple[subprocess.Popen[str], int]:
    p = subprocess.Popen([*UAVMAP, "sitl", "--port", "0", "--udpout", "none", *extra], env=ENV,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    assert p.stdout is not None
    line = p.stdout.readline()
    if not line.startswith("READY"):
        p.kill()
        raise RuntimeError(f"simulator did not start: {line!r} {p.stderr.read() if p.stderr else ''}")
    port = int(line.split()[1].rsplit(":", 1)[1])
    return p, port


def sim_client(port: int, timeout: float = 5.0) -> Any:
    """A raw pymavlink client that has heard a heartbeat (None if it did not within ``timeout``)."""
    from pymavlink import mavutil

    c = mavutil.mavlink_connection(f"tcp:127.0.0.1:{port}", source_system=255, retries=0)
    if c.wait_heartbeat(timeout=timeout) is None:
        c.close()
        return None
    return c


def sim_cmd(c: Any, command: int, *p: float, as_int: bool = False, frame: int = 6, timeout: float = 2.0) -> int | None:
    """Send a COMMAND_LONG (or COMMAND_INT, x/y given in degrees) and wait for its ACK's result."""
    params = [*p, *([0.0] * (7 - len(p)))]
    if as_int:
        def to_int(v: float) -> int:
            return int(max(-2**31, min(2**31 - 1, v * 1e7))) if math.isfinite(v) else 2**31 - 1
        c.mav.command_int_send(1, 1, frame, command, 0, 0, *params[:4], to_int(params[4]), to_int(params[5]),
                               params[6])
    else:
        c.mav.command_long_send(1, 1, command, 0, *params)
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        ack = c.recv_match(type="COMMAND_ACK", blocking=True, timeout=0.2)
        if ack is not None and ack.command == command:
            return int(ack.result)
    return None


def sim_airborne(c: Any, alt: float = 10.0) -> str | None:
    """Arm, GUIDED, take off to ``alt`` (prearm waited out); why not, or None."""
    from pymavlink import mavutil

    from uavmap.vehicle.ardupilot import GUIDED
    M = mavutil.mavlink
    end = time.monotonic() + 10
    if sim_cmd(c, M.MAV_CMD_DO_SET_MODE, 1, GUIDED) != M.MAV_RESULT_ACCEPTED:
        return "GUIDED refused"
    while sim_cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, 1) != M.MAV_RESULT_ACCEPTED:
        if time.monotonic() > end:
            return "arming refused for 10 s"
        time.sleep(0.1)
    if sim_cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt) != M.MAV_RESULT_ACCEPTED:
        return "takeoff refused"
    return None


def sim_position(c: Any, timeout: float = 3.0) -> tuple[float, float, float] | None:
    """The latest GLOBAL_POSITION_INT (lat, lon degrees, relative alt m), asking for the stream."""
    from pymavlink import mavutil
    M = mavutil.mavlink
    c.mav.command_long_send(1, 1, M.MAV_CMD_SET_MESSAGE_INTERVAL, 0, M.MAVLINK_MSG_ID_GLOBAL_POSITION_INT,
                            100_000, 0, 0, 0, 0, 0)
    end = time.monotonic() + timeout
    last = None
    while time.monotonic() < end:
        m = c.recv_match(type="GLOBAL_POSITION_INT", blocking=True, timeout=0.2)
        if m is not None:
            last = (m.lat / 1e7, m.lon / 1e7, m.relative_alt / 1e3)
            if time.monotonic() > end - timeout + 0.5:
                break
    return last


SimScript = Callable[[Any, int], str | None]
"""A simulator scenario: given a client that heard a heartbeat and the port, why it failed or None."""


def sim_case(script: SimScript, extra: Sequence[str] = ("--speedup", "20", "--prearm-seconds", "0.5"),
             limit_s: float = 30.0) -> tuple[str, str]:
    """Start ``uavmap sitl``, run ``script``, check the simulator is alive, finite and lets a new
    client in within 2 s, stop it with SIGINT and check it exits 0 without a traceback."""
    try:
        p, port = _sim_start(extra)
    except RuntimeError as e:
        return "wrong-exit", str(e)[:200]
    timer = threading.Timer(limit_s, lambda: os.killpg(p.pid, signal.SIGKILL))
    timer.start()
    c = None
    stopped = True
    try:
        c = sim_client(port)
        if c is None:
            return "hang", "no heartbeat to the first client in 5 s"
        bad = script(c, port)
        if bad:
            return "accepted-bad", bad
        if p.poll() is not None:
            return "wrong-exit", f"simulator exited {p.returncode} during the case"
        pos = sim_position(c)
        if pos is not None and not all(math.isfinite(v) for v in pos):
            return "accepted-bad", f"position not finite: {pos}"
        t0 = time.monotonic()
        late = sim_client(port, timeout=2.0)
        if late is None:
            return "hang", "a new ground station got no heartbeat within 2 s"
        late.close()
        why = f"new client in {time.monotonic() - t0:.2f} s"
    finally:
        if c is not None:
            c.close()
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
        try:
            _, err = p.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            _, err = p.communicate()
            stopped = False
        timer.cancel()
    if not stopped:
        return "hang", "the simulator did not stop on SIGINT within 10 s"
    if "Traceback" in (err or ""):
        return "traceback", [ln for ln in err.splitlines() if ln.strip()][-1][:200]
    if p.returncode != 0:
        return "wrong-exit", f"simulator exit {p.returncode} on SIGINT"
    return "clean", why


def free_closed_port() -> int:
    """A port nobody listens on."""
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = int(s.getsockname()[1])
    s.close()
    return port


# ------------------------------------------------------------------------------------------- main
def run_one(case: AnyCase) -> dict[str, Any]:
    """Run one case: its record for the JSON file."""
    t0 = time.perf_counter()
    code: int | None = None
    if isinstance(case, Scripted):
        try:
            outcome, why = case.run()
        except Exception as e:  # noqa: BLE001 - the harness itself failed: report it, do not stop
            outcome, why = "harness-error", f"{type(e).__name__}: {e}"[:300]
    else:
        try:
            outcome, r, why = run_plain(case)
            code = r.code
        except Exception as e:  # noqa: BLE001
            outcome, why = "harness-error", f"{type(e).__name__}: {e}"[:300]
    return {"kind": case.kind, "name": case.name, "outcome": outcome, "exit": code,
            "seconds": round(time.perf_counter() - t0, 2), "why": why}


def main(cases: Callable[[], list[AnyCase]], description: str, argv: list[str] | None = None) -> int:
    """Run a corpus with at most :data:`WORKERS` processes, print one line a case and the counts."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--only", default=None, help="run the cases whose kind or name holds this")
    ap.add_argument("--json", default=None, help="write every case's outcome to this file")
    ap.add_argument("--list", action="store_true", help="list the cases, run nothing")
    ap.add_argument("--workers", type=int, default=WORKERS)
    args = ap.parse_args(argv)
    chosen = [k for k in cases() if args.only is None or args.only in k.name or args.only == k.kind]
    if args.list:
        kinds = Counter(k.kind for k in chosen)
        for k in chosen:
            print(f"[{k.kind}] {k.name}")
        print(f"{len(chosen)} cases: {dict(kinds)}")
        return 0
    t0 = time.perf_counter()
    counts: Counter[str] = Counter()
    by_kind: dict[str, Counter[str]] = {}
    results: list[dict[str, Any]] = []
    lock = threading.Lock()

    def go(i_case: tuple[int, AnyCase]) -> dict[str, Any]:
        i, case = i_case
        rec = run_one(case)
        with lock:
            counts[rec["outcome"]] += 1
            by_kind.setdefault(case.kind, Counter())[rec["outcome"]] += 1
            print(f"{i:3d} {rec['outcome']:15s} {rec['seconds']:5.1f}s  [{case.kind}] {case.name}: {rec['why']}",
                  flush=True)
        return rec

    with ThreadPoolExecutor(max_workers=max(1, min(args.workers, WORKERS))) as pool:
        results = list(pool.map(go, enumerate(chosen, 1)))
    total = len(chosen)
    outcomes = [*OUTCOMES, "harness-error"]
    print(f"\n{total} cases in {time.perf_counter() - t0:.0f} s: "
          + ", ".join(f"{k} {counts[k]}" for k in outcomes if counts[k]))
    if args.json:
        doc = {"total": total, "counts": {k: counts[k] for k in outcomes},
               "by_kind": {kind: dict(c) for kind, c in sorted(by_kind.items())},
               "seconds": round(time.perf_counter() - t0), "cases": results}
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(doc, indent=1) + "\n")
    return 0 if counts["clean"] == total else 1

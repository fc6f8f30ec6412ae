"""Regressions of issue 24's third pass: what corpus D (``tests/helpers/hostile_corpus_d.py``) found.

One fast test each, through :func:`uavmap.cli.main` in this process unless a real process is needed.
"""

from __future__ import annotations

import os
import socket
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
    return write_field(tmp_path, 6, 5, "f.toml")


def test_long_or_odd_file_names_stay_one_short_line_naming_the_option(tmp_path: Path) -> None:
    deep = str(tmp_path / "/".join(["d" * 40] * 120))
    line = assert_refused(["pddl", "M1", "--out", deep], tmp_path, ("--out", "characters)"))
    assert len(line) < 400
    line = assert_refused(["infer", "M1", "--evidence", str(tmp_path / ("e" * 256))], tmp_path,
                          ("--evidence",))
    assert len(line) < 400
    line = assert_refused(["infer", "M1", "--evidence", str(tmp_path / "e\t\r.evid")], tmp_path,
                          ("--evidence",))
    assert "\r" not in line and "\\x0d" in line
    assert_refused(["infer", str(tmp_path / "bad\nname.toml")], tmp_path, ("bad name.toml", "MODEL"))


def test_benchmark_refuses_special_files_in_its_folder_before_flying(field: Path, tmp_path: Path) -> None:
    out = tmp_path / "b"
    out.mkdir()
    os.mkfifo(out / "runs.csv")  # the report would block on it for ever
    argv = ["benchmark", "--fields", "1", "--budgets", "40", "--quiet", "--workers", "1", "--strategies",
            "random", "--no-figures", "--field", str(field), "--out", str(out)]
    assert_refused(argv, tmp_path, ("runs.csv", "FIFO"))
    (out / "runs.csv").unlink()
    s = socket.socket(socket.AF_UNIX)
    s.bind(str(out / "summary.txt"))
    s.close()
    assert_refused(argv, tmp_path, ("summary.txt", "socket"))
    (out / "summary.txt").unlink()
    (out / "table_M1.md").mkdir()
    assert_refused(argv, tmp_path, ("table_M1.md", "directory"))


def test_a_domain_that_is_not_a_file_is_called_what_it_is(field: Path, tmp_path: Path) -> None:
    (tmp_path / "d.pddl").mkdir()
    assert_refused(["mission", "--field", str(field), "--domain", str(tmp_path / "d.pddl"), "--quiet",
                    "--out", str(tmp_path / "o")], tmp_path, ("d.pddl", "--domain", "is a directory"))


def test_camera_levels_above_the_fence_or_wider_than_any_field_are_refused(tmp_path: Path) -> None:
    level = '[camera]\nname = "c"\n[[camera.level]]\naltitude = {a}\nfootprint = [{f}, {f}]\ncorrect = 0.9\n'
    cam = tmp_path / "c.toml"
    cam.write_text(level.format(a="1e308", f=3))
    assert_refused(["pddl", "M1", "--camera", str(cam), "--out", str(tmp_path / "o")], tmp_path,
                   ("c.toml:4", "altitude", "fence"))
    cam.write_text(level.format(a=10, f=100_001))
    assert_refused(["pddl", "M1", "--camera", str(cam), "--out", str(tmp_path / "o")], tmp_path,
                   ("c.toml:5", "footprint"))


@pytest.mark.parametrize("table", ["unary = [true, false]", 'unary = ["1", "1"]'])
def test_potentials_that_are_not_numbers_are_refused(table: str, tmp_path: Path) -> None:
    path = tmp_path / "m.toml"
    path.write_text(SMALL_FIELD.format(w=3, h=2) + f"\n[model]\nclasses = 2\n{table}\n"
                    "pairwise = [[1, 1], [1, 1]]\n")
    assert_refused(["infer", str(path)], tmp_path, ("m.toml", "model.unary", "numbers"))


@pytest.mark.parametrize("extra, flag", [(["--seed", "4"], "--seed"), (["--wind-seed", "4"], "--wind-seed"),
                                         (["--wind", "3@0", "--wind-seed", "4"], "--wind-seed"),
                                         (["--prearm-seconds", "1e308"], "--prearm-seconds")])
def test_sitl_refuses_seeds_that_seed_nothing_and_endless_prearm(extra: list[str], flag: str) -> None:
    code, _, err = run(["sitl", "--port", "0", *extra])
    assert code == 2 and err.count("\n") == 1 and flag in err, err


def test_a_journal_that_cannot_grow_is_named_in_one_line(field: Path, tmp_path: Path) -> None:
    import subprocess
    import sys

    script = ("import resource, signal, sys\n"
              "signal.signal(signal.SIGXFSZ, signal.SIG_IGN)\n"
              "resource.setrlimit(resource.RLIMIT_FSIZE, (600, 600))\n"
              "from uavmap.cli import main\n"
              "sys.exit(main(sys.argv[1:]))\n")
    r = subprocess.run([sys.executable, "-c", script, "mission", "--field", str(field), "--budget", "40",
                        "--strategy", "random", "--quiet", "--out", str(tmp_path / "o"), "--journal",
                        str(tmp_path / "j.jsonl")], capture_output=True, text=True, timeout=90,
                       env={**os.environ, "PYTHONPATH": str(ROOT)})
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1, r.stderr
    assert "j.jsonl" in lines[0] and "--journal" in lines[0] and "Traceback" not in r.stderr


@pytest.mark.parametrize("extra, flag", [(["--wind-replan", "1"], "--wind-replan"),
                                         (["--wind-seed", "3"], "--wind-seed"),
                                         (["--wind", "3@0", "--wind-seed", "3"], "--wind-seed")])
def test_wind_options_without_a_wind_to_act_on_are_refused(extra: list[str], flag: str, field: Path,
                                                           tmp_path: Path) -> None:
    assert_refused(["mission", "--field", str(field), "--budget", "40", "--quiet", "--out",
                    str(tmp_path / "o"), *extra], tmp_path, (flag,))


@pytest.mark.parametrize("extra, flag", [(["--thresholds", "0.5", "0.7"], "--thresholds"),
                                         (["--horizon", "paper"], "--horizon")])
def test_benchmark_refuses_what_no_strategy_flown_reads(extra: list[str], flag: str, field: Path,
                                                        tmp_path: Path) -> None:
    assert_refused(["benchmark", "--fields", "1", "--budgets", "40", "--quiet", "--workers", "1",
                    "--strategies", "random", "--field", str(field), "--out", str(tmp_path / "b"), *extra],
                   tmp_path, (flag,))


@pytest.mark.parametrize("argv, flag", [(["pddl", "", "--out", "o"], "MODEL"),
                                        (["mission", "--planner", "", "--quiet"], "--planner"),
                                        (["mission", "--out", " ", "--quiet"], "--out"),
                                        (["sitl", "--port", "0", "--signing-key", ""], "--signing-key"),
                                        (["benchmark", "--strategies", "", "--out", "b"], "--strategies")])
def test_empty_values_are_refused_naming_the_option(argv: list[str], flag: str, tmp_path: Path) -> None:
    assert_refused(argv, tmp_path, (flag, "empty"))


HAND = (ROOT / "tests" / "data" / "hand-problem.pddl").read_text()


@pytest.mark.parametrize("old, new, line", [("(= (budget) 100)", "(= (budget) 1 2)", 15),
                                            ("(define (problem hand-written)", "(define (problem)", 2),
                                            ("(at a)", "(at a) )(", 6),
                                            ("(near a a)", '(near a a) "s"', 7)])
def test_problems_of_the_wrong_shape_are_refused_on_their_line(old: str, new: str, line: int,
                                                               tmp_path: Path) -> None:
    p = tmp_path / "p.pddl"
    p.write_text(HAND.replace(old, new, 1))
    assert_refused(["plan", NUMERIC, str(p)], tmp_path, (f"p.pddl:{line}:",))


def test_the_simulator_refuses_infinite_reposition_and_lets_a_client_in_after_a_burst() -> None:
    import math

    from pymavlink import mavutil
    from simulator.test_sim_autopilot import airborne, client, cmd, make_sim

    m = mavutil.mavlink
    sim = make_sim()
    c = client(sim)
    idle: list[socket.socket] = []
    try:
        airborne(sim, c)
        lat, lon = sim.geo.to_wgs84(5.0, 5.0)
        assert cmd(c, m.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, lat, lon, math.inf) == m.MAV_RESULT_DENIED
        assert cmd(c, m.MAV_CMD_DO_REPOSITION, -math.inf, 0, 0, 0, lat, lon, 10) == m.MAV_RESULT_DENIED
        idle = [socket.create_connection(("127.0.0.1", sim.port), timeout=2) for _ in range(40)]
        late = mavutil.mavlink_connection(f"tcp:127.0.0.1:{sim.port}", source_system=254, retries=0)
        assert late.wait_heartbeat(timeout=2) is not None  # right after a burst of 40 idle connections
        late.close()
    finally:
        for s in idle:
            s.close()
        c.close()
        sim.stop()


def test_an_os_error_no_check_caught_is_still_one_short_line_naming_the_option(tmp_path: Path) -> None:
    deep = str(tmp_path / "/".join(["d" * 40] * 120) / "m.npz")  # over PATH_MAX: the sampler's write fails
    line = assert_refused(["fields", "--count", "2", "--sweeps", "2", "--out", deep], tmp_path, ("--out",))
    assert len(line) < 400


# ------------------------------------------------------------ found by corpus H (after its held-out run)
def test_symlink_loops_are_refused_as_what_they_are(field: Path, tmp_path: Path) -> None:
    out = tmp_path / "o"
    out.mkdir()
    os.symlink("loop-b", out / "quality.png")
    os.symlink("quality.png", out / "loop-b")
    assert_refused(["mission", "--field", str(field), "--budget", "40", "--quiet", "--strategy", "random",
                    "--out", str(out)], tmp_path, ("quality.png", "loops"))
    os.symlink("z2", tmp_path / "z.npz")
    os.symlink("z.npz", tmp_path / "z2")
    assert_refused(["fields", "--count", "1", "--out", str(tmp_path / "z.npz")], tmp_path, ("z.npz", "loops"))
    os.symlink("p2", tmp_path / "probs")
    os.symlink("probs", tmp_path / "p2")
    assert_refused(["mission", "--field", str(field), "--budget", "40", "--quiet", "--out",
                    str(tmp_path / "o2"), "--problems", str(tmp_path / "probs")], tmp_path,
                   ("probs", "--problems", "loops"))


def test_a_fifo_journal_inside_out_is_refused_before_flying(field: Path, tmp_path: Path) -> None:
    out = tmp_path / "o"
    out.mkdir()
    os.mkfifo(tmp_path / "pipe")
    os.symlink(tmp_path / "pipe", out / "journal.jsonl")
    assert_refused(["mission", "--field", str(field), "--budget", "40", "--quiet", "--strategy", "random",
                    "--out", str(out)], tmp_path, ("journal.jsonl", "FIFO"))


def test_sitl_blames_a_record_it_cannot_write_on_record() -> None:
    code, _, err = run(["sitl", "--port", "0", "--record", "/sys/kernel/uavmap-r.jsonl"])
    assert code == 2 and err.count("\n") == 1 and "--record" in err and "--port" not in err, err


def test_a_budget_too_small_to_take_off_leaves_nothing_behind(field: Path, tmp_path: Path) -> None:
    assert_refused(["mission", "--field", str(field), "--budget", "0", "--quiet", "--strategy", "random",
                    "--out", str(tmp_path / "o" / "sub")], tmp_path, ("--budget", "too small"))
    assert not (tmp_path / "o").exists()


def test_resume_of_a_grid_mission_killed_in_its_first_episode_ends_as_uninterrupted(
        field: Path, tmp_path: Path) -> None:
    import json

    argv = ["mission", "--field", str(field), "--budget", "110", "--seed", "5", "--movement", "grid",
            "--quiet"]
    code, _, err = run([*argv, "--out", str(tmp_path / "o")])
    assert code == 0, err
    lines = (tmp_path / "o" / "journal.jsonl").read_text().splitlines(keepends=True)
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "journal.jsonl").write_text("".join(lines[:11]))  # a kill after 11 events
    code, _, err = run(["mission", "--resume", str(tmp_path / "r" / "journal.jsonl"), "--quiet"])
    assert code == 0, err
    a, b = (json.loads((tmp_path / d / "summary.json").read_text()) for d in ("o", "r"))
    assert [a[k] for k in ("observed", "distance_m", "ces", "stop_reason")] == \
        [b[k] for k in ("observed", "distance_m", "ces", "stop_reason")]


OBJECTS = "(:objects a b c d - plot)"


@pytest.mark.parametrize("old, new, line", [(OBJECTS, OBJECTS + " (:objects e - plot)", 4),
                                            (OBJECTS, "(:objects a b c d - plot - plot)", 4),
                                            ("(link c d)", "(link c d) ((link d c))", 9)])
def test_repeated_sections_and_stray_parentheses_are_refused(old: str, new: str, line: int,
                                                             tmp_path: Path) -> None:
    p = tmp_path / "p.pddl"
    p.write_text(HAND.replace(old, new, 1))
    assert_refused(["plan", NUMERIC, str(p)], tmp_path, (f"p.pddl:{line}:",))


@pytest.mark.parametrize("name, value", [("NUMBA_DISABLE_JIT", "abc"), ("NUMBA_NUM_THREADS", "9" * 20)])
def test_numba_switches_it_cannot_parse_are_refused(name: str, value: str,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(name, value)
    code, _, err = run(["gains", "M1"])
    assert code == 2 and err.count("\n") == 1 and name in err, err


@pytest.mark.parametrize("extra, flag", [(["--fields", str(10**9)], "--fields"),
                                         (["--use-budget"], "--use-budget"),
                                         (["--stop-at", "0.3"], "--stop-at")])
def test_benchmark_refuses_endless_or_unread_options(extra: list[str], flag: str, field: Path,
                                                     tmp_path: Path) -> None:
    assert_refused(["benchmark", "--budgets", "40", "--quiet", "--workers", "1", "--strategies", "random",
                    "--field", str(field), "--out", str(tmp_path / "b"), *extra], tmp_path, (flag,))


def test_a_camera_climb_cost_of_1e308_is_refused(tmp_path: Path) -> None:
    cam = tmp_path / "c.toml"
    cam.write_text('[camera]\nname = "c"\nclimb_cost = 1e308\n[[camera.level]]\naltitude = 8\n'
                   "footprint = [1, 1]\ncorrect = 0.9\n")
    assert_refused(["pddl", "M1", "--camera", str(cam), "--out", str(tmp_path / "o")], tmp_path,
                   ("c.toml:3", "climb_cost"))


def test_a_non_ascii_problem_name_plans_like_any_other(tmp_path: Path) -> None:
    p = tmp_path / "p.pddl"
    p.write_text(HAND.replace("(problem hand-written)", "(problem 田野)", 1))
    code, out, err = run(["plan", NUMERIC, str(p), "--timeout", "30"])
    assert code == 0 and "(observe" in out, err


def test_the_simulator_refuses_unknown_frames_nan_speed_types_and_landings_off_the_globe() -> None:
    import math

    from pymavlink import mavutil
    from simulator.test_sim_autopilot import airborne, client, cmd, make_sim

    m = mavutil.mavlink
    sim = make_sim()
    c = client(sim)
    try:
        airborne(sim, c)
        assert cmd(c, m.MAV_CMD_DO_CHANGE_SPEED, math.nan, 5, -1) == m.MAV_RESULT_FAILED
        assert cmd(c, m.MAV_CMD_NAV_LAND, 0, 0, 0, 0, 1e9, 1e9, 0) == m.MAV_RESULT_DENIED
        lat, lon = sim.geo.to_wgs84(5.0, 5.0)
        c.mav.command_int_send(1, 1, 99, m.MAV_CMD_DO_REPOSITION, 0, 0, -1, 0, 0, 0, int(lat * 1e7),
                               int(lon * 1e7), 8)
        ack = c.recv_match(type="COMMAND_ACK", blocking=True, timeout=2)
        assert ack is not None and ack.result == m.MAV_RESULT_DENIED
    finally:
        c.close()
        sim.stop()

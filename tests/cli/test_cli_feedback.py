"""What a newcomer sees: defaults in every --help, the compile notice, progress, refusals of options
that would be ignored, a field file's own model, the engine table, the gains' coverage note."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from uavmap.cli import build_parser, main
from uavmap.compile_notice import NOTICE

UAVMAP = [sys.executable, "-m", "uavmap"]


def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


@pytest.mark.parametrize("name", sorted(_commands()))
def test_help_of_every_command_states_every_default(name: str) -> None:
    parser = _commands()[name]
    text = parser.format_help()
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, argparse._StoreTrueAction)) or action.required:
            continue
        assert action.help, f"{name} {action.dest}: no help text"
        assert "default" in parser._get_formatter()._get_help_string(action).lower(), \
            f"uavmap {name} {'/'.join(action.option_strings) or action.dest}: help gives no default"
    assert "(default None)" not in text and "(default False)" not in text


def test_mission_help_defaults_are_the_library_defaults() -> None:
    from uavmap.mission import MissionConfig

    text = _commands()["mission"].format_help()
    help_text = " ".join(text[text.index("options:"):].split())
    cfg = MissionConfig()
    engines = "orienteer for planning, siw for planning-paper"
    for flag, value in (("--strategy", cfg.strategy), ("--planner", engines),
                        ("--movement", cfg.movement), ("--budget", f"{cfg.budget_m:g}"),
                        ("--cost-model", cfg.cost_model), ("--threshold", f"{cfg.threshold:g}"),
                        ("--radius", f"{cfg.radius_m:g}"), ("--timeout", f"{cfg.planner_timeout_s:g}"),
                        ("--seed", str(cfg.seed))):
        part = help_text[help_text.index(f"{flag} "):]
        assert f"(default {value})" in part[:400], flag


@pytest.mark.slow
def test_cold_numba_cache_prints_the_notice_first(tmp_path: Path) -> None:
    """numba honours NUMBA_CACHE_DIR: an empty one is a first run; the second run is silent."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"))
    env.pop("UAVMAP_ENGINE", None)
    cmd = [*UAVMAP, "infer", "M1"]
    first = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=300)
    assert first.returncode == 0, first.stdout
    assert first.stdout.splitlines()[0] == f"uavmap: {NOTICE}"
    assert first.stdout.count(NOTICE) == 1
    again = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0 and NOTICE not in again.stderr + again.stdout


@pytest.mark.slow
def test_progress_lines_when_stderr_is_not_a_terminal(small_field: Path) -> None:
    p = subprocess.run([*UAVMAP, "mission", "--field", str(small_field), "--budget", "200"],
                       capture_output=True, text=True, timeout=240)
    assert p.returncode == 0, p.stderr
    lines = [line for line in p.stderr.splitlines() if line.strip() and NOTICE not in line]
    assert len(lines) >= 3 and all("observed" in line for line in lines)
    assert lines[0].split()[:2] == ["0", "%"] and lines[-1].split()[0] == "done"
    assert "\r" not in p.stderr
    quiet = subprocess.run([*UAVMAP, "mission", "--field", str(small_field), "--budget", "60", "--quiet"],
                           capture_output=True, text=True, timeout=240)
    assert quiet.returncode == 0 and quiet.stderr == ""


@pytest.mark.parametrize("args, flag, needle", [
    (["--speedup", "5"], "--speedup", "--vehicle mavlink only"),
    (["--vehicle", "mavlink", "--speedup", "5"], "--speedup", "--start-sitl"),
    (["--realtime", "2", "--vehicle", "mavlink"], "--realtime", "--vehicle kinematic only"),
    (["--connect", "tcp:127.0.0.1:1"], "--connect", "--vehicle mavlink only"),
])
def test_options_of_the_other_vehicle_are_refused(capsys, args: list[str], flag: str, needle: str) -> None:
    assert main(["mission", *args]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and f"{flag}: " in err and needle in err


FIELD_WITH_MODEL = """\
[field]
plot_size = 3.0
width = 7
height = 5
home = [0, 0]

[model]
preset = "M2"
tillage = "x"
"""


@pytest.mark.slow
def test_field_file_model_is_flown_or_a_model_beside_it_refused(tmp_path: Path, capsys) -> None:
    f = tmp_path / "f.toml"
    f.write_text(FIELD_WITH_MODEL)
    assert main(["mission", "--field", str(f), "--budget", "80", "--json", "--quiet"]) == 0
    assert json.loads(capsys.readouterr().out)["model"] == "M2"
    assert main(["mission", "M1", "--field", str(f), "--budget", "80", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"uavmap: error: {f}:7: model: ") and "own model" in err
    assert len(err.strip().splitlines()) == 1


def test_planners_table_aligned_and_missing_engines_say_how(monkeypatch, capsys) -> None:
    import uavmap.planning.command as command

    installed = command.available_engines()
    assert main(["planners"]) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = [line for line in lines[: len(installed) + 1]]
    starts = {line.index(line.split()[1], len(line.split()[0])) for line in rows}
    assert len(starts) == 1, "second column not aligned"
    monkeypatch.setattr(command, "available_engines", lambda: [n for n in installed if n != "symk"])
    assert main(["planners"]) == 0
    out = capsys.readouterr().out
    missing = out[out.index("not installed:"):]
    assert "symk" in missing and "pip install" in missing and "[engines]" in missing
    assert main(["planners", "--json"]) == 0
    rows_json = json.loads(capsys.readouterr().out)
    assert {r["name"]: r["installed"] for r in rows_json}["symk"] is False


def test_gains_says_why_chosen_plots_may_touch(capsys) -> None:
    assert main(["gains", "M1", "--n", "21"]) == 0
    out = capsys.readouterr().out
    starred = [line for line in out.splitlines() if line.endswith("*")]
    assert starred and "not the neighbours of chosen plots" in out

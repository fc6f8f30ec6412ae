"""Every sub-command says what it does, lists what it accepts from the registries, and errors once."""

from __future__ import annotations

import argparse
import re

import pytest
from helpers.cli import run

from uavmap.cli import build_parser


def _subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    actions = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    assert len(actions) == 1
    return dict(actions[0].choices)


def test_the_subcommands_are_found() -> None:
    assert {"mission", "benchmark", "pddl", "plan", "planners", "bench", "fields", "infer", "gains",
            "sitl"} <= set(_subcommands())


@pytest.mark.parametrize("name", sorted(_subcommands()))
def test_every_subcommand_help_has_a_description(name: str) -> None:
    parser = _subcommands()[name]
    assert parser.description and len(parser.description.split()) >= 6, name
    code, out, _ = run([name, "--help"])
    assert code == 0 and " ".join(parser.description.split()[:4]) in " ".join(out.split())


@pytest.mark.parametrize("command, option", [("mission", "--strategy"), ("benchmark", "--strategies")])
def test_strategy_help_lists_every_registered_strategy(command: str, option: str) -> None:
    from uavmap.mission import STRATEGIES

    text = _subcommands()[command].format_help()
    text = " ".join(text[text.index("\n  " + option + " "):].split())
    for name in STRATEGIES:
        assert re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", text.replace("- ", "-")), name


def test_both_horizon_defaults_are_explained() -> None:
    subs = _subcommands()
    mission = " ".join(subs["mission"].format_help().split())
    campaign = " ".join(subs["benchmark"].format_help().split())
    assert "benchmark` defaults to paper" in mission
    assert "mission` defaults to budget" in campaign


@pytest.mark.parametrize("argv, start", [
    (["--bogus"], "uavmap: error: unrecognized arguments: --bogus"),
    (["mission", "--budget", "x"], "uavmap: error: mission: argument --budget:"),
])
def test_usage_errors_name_uavmap_once(argv: list[str], start: str) -> None:
    code, _, err = run(argv)
    assert code == 2 and err.startswith(start) and err.count("uavmap") == 1, err

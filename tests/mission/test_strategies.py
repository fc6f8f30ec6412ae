"""Strategies carry their own rules; the executor asks them and never names a strategy."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from uavmap.campaign import STRATEGIES as CAMPAIGN_STRATEGIES
from uavmap.errors import InputError
from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.journal import read_journal
from uavmap.mission.strategies import STRATEGIES, GreedyStrategy


class CoveringGreedy(GreedyStrategy):
    """A strategy no part of uavmap knows by name: greedy whose steps count as replans, with coverage."""

    name = "covering-greedy"
    counts_replans = True
    coverage_rule = True


def test_one_registry_feeds_the_config_and_the_campaign():
    assert tuple(STRATEGIES) == CAMPAIGN_STRATEGIES
    for name in STRATEGIES:
        MissionConfig(strategy=name).validate()
    with pytest.raises(InputError, match="--strategy: unknown strategy 'nope'"):
        MissionConfig(strategy="nope").validate()


def test_the_executor_follows_a_new_strategys_declared_rules(small_field: Path, tmp_path: Path,
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(STRATEGIES, CoveringGreedy.name, CoveringGreedy)
    journal = tmp_path / "j.jsonl"
    cfg = MissionConfig(field=str(small_field), strategy=CoveringGreedy.name, budget_m=math.inf)
    r = run_mission(cfg, journal=journal)
    episodes = [e for e in read_journal(journal) if e["event"] == "episode"]
    assert r.replans == len(episodes) == len(r.observed)  # counts_replans: every episode counted
    assert r.stop_reason == "every plot observed or covered"  # coverage_rule, before every plot
    assert len(r.observed) < r.field.n_plots
    plain = run_mission(MissionConfig(field=str(small_field), strategy="greedy", budget_m=math.inf,
                                      stop_at=len(r.observed) / r.field.n_plots))
    assert plain.replans == 0  # greedy declares neither rule
    assert plain.observed == r.observed  # same choices: only the declared rules differ

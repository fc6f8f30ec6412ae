"""Strategies carry their own rules; the executor asks them and never names a strategy."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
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
    cfg = MissionConfig(field=str(small_field), strategy=CoveringGreedy.name, budget_m=math.inf,
                        use_budget=False)
    r = run_mission(cfg, journal=journal)
    episodes = [e for e in read_journal(journal) if e["event"] == "episode"]
    assert r.replans == len(episodes) == len(r.observed)  # counts_replans: every episode counted
    assert r.stop_reason == "every plot observed or covered"  # coverage_rule, before every plot
    assert len(r.observed) < r.field.n_plots
    plain = run_mission(MissionConfig(field=str(small_field), strategy="greedy", budget_m=math.inf,
                                      stop_at=len(r.observed) / r.field.n_plots))
    assert plain.replans == 0  # greedy declares neither rule
    assert plain.observed == r.observed  # same choices: only the declared rules differ


@pytest.mark.parametrize("strategy", ["planning", "planning-sweep", "static", "greedy", "greedy-constrained"])
def test_a_default_mission_uses_its_whole_budget(small_field: Path, strategy: str) -> None:
    from uavmap.field import load_field

    budget = 500.0
    cfg = MissionConfig(field=str(small_field), strategy=strategy, budget_m=budget, cost_model="hover")
    r = run_mission(cfg)
    f = load_field(str(small_field))
    last = r.observed[-1]
    left = [p for p in range(f.n_plots) if p not in set(r.observed)]
    assert r.distance_m <= budget + 1e-6
    if strategy == "static":  # a whole lattice: ends within one lattice step of the budget
        return
    # within one observation plus the way to the nearest plot left and back of the budget
    nearest = min(float(np.hypot(*(f.centers[p] - f.centers[last]))) for p in left)
    assert budget - r.distance_m <= r.obs_cost_m + 2 * nearest + 1e-6


def test_the_coverage_stop_is_an_option(small_field: Path) -> None:
    cover = run_mission(MissionConfig(field=str(small_field), strategy="planning-paper", budget_m=2000.0,
                                      use_budget=False))
    whole = run_mission(MissionConfig(field=str(small_field), strategy="planning-paper", budget_m=2000.0))
    assert cover.stop_reason == "every plot observed or covered"
    assert len(whole.observed) > len(cover.observed)

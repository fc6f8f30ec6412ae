"""The mission loop on small fields: budgets, no repeats, map quality, replanning, fallbacks."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.journal import read_journal
from uavmap.mission.strategies import STRATEGIES

BUDGET = 260.0


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_strategy_respects_budget_and_improves_map(strategy: str, small_field: Path) -> None:
    gains = []
    for seed in range(3):
        cfg = MissionConfig(field=str(small_field), seed=seed, strategy=strategy, budget_m=BUDGET)
        r = run_mission(cfg)
        assert r.distance_m <= BUDGET + 1e-6, "budget includes the flight home"
        assert len(r.observed) == len(set(r.observed)), "a plot was observed twice"
        assert len(r.observed) > 0
        assert r.path[-1] == r.path[0], "the vehicle came home"
        gains.append(r.prior_eps_per_plot - r.eps_per_plot)
    assert np.mean(gains) >= 0.0


def test_home_reserve_holds_when_budget_runs_out(small_field: Path) -> None:
    r = run_mission(MissionConfig(field=str(small_field), strategy="greedy", budget_m=60.0))
    assert 0 < len(r.observed) < 48
    assert r.distance_m <= 60.0 + 1e-6
    assert "budget" in r.stop_reason


def test_low_threshold_replans_more(small_field: Path) -> None:
    low = run_mission(MissionConfig(field=str(small_field), seed=1, threshold=0.0, budget_m=400.0,
                                    strategy="planning-paper",
                                    n_goals=6))
    high = run_mission(MissionConfig(field=str(small_field), seed=1, threshold=50.0, budget_m=400.0,
                                     strategy="planning-paper",
                                     n_goals=6))
    assert low.replans > high.replans


def test_checkpoints_every_five_percent(small_field: Path) -> None:
    r = run_mission(MissionConfig(field=str(small_field), strategy="greedy", stop_at=0.5,
                                  budget_m=float("inf")))
    sampled = [c.sampled for c in r.checkpoints]
    assert sampled[0] == 0.0 and sampled == sorted(sampled)
    assert len(r.observed) == 24
    assert pytest.approx(sampled[-1]) == 0.5


class RaisingPlanner:
    """A planner that crashes, as a buggy engine would."""

    def plan(self, state: object) -> object:
        raise RuntimeError("engine exploded")


def test_planner_crash_falls_back_and_is_journaled(small_field: Path, tmp_path: Path) -> None:
    journal = tmp_path / "j.jsonl"
    r = run_mission(MissionConfig(field=str(small_field), budget_m=120.0, strategy="planning-paper"),
                    planner=RaisingPlanner(),
                    journal=journal)
    assert r.fallbacks > 0 and len(r.observed) > 0
    events = read_journal(journal)
    assert any(e["event"] == "fallback" and "engine exploded" in e["reason"] for e in events)
    assert events[-1]["event"] == "end"


def test_journal_lines_are_json_and_complete(small_field: Path, tmp_path: Path) -> None:
    journal = tmp_path / "j.jsonl"
    r = run_mission(MissionConfig(field=str(small_field), budget_m=150.0), journal=journal)
    lines = journal.read_text().splitlines()
    events = [json.loads(line) for line in lines]
    obs = [e["plot"] for e in events if e["event"] == "observation"]
    assert obs == r.observed
    assert {"start", "episode", "waypoint", "observation", "end"} <= {e["event"] for e in events}


@pytest.mark.parametrize("engine", ["test-crash", "test-slow"])
def test_real_bridge_with_failing_engine_falls_back_in_mission(engine: str, small_field: Path,
                                                              tmp_path: Path) -> None:
    """An engine that raises or times out inside the real bridge: the mission flies on greedily."""
    from helpers.fake_engines import register_fake_engines

    from uavmap.field import load_field
    from uavmap.planning import Planner

    register_fake_engines()
    field = load_field(small_field)
    planner = Planner(field, engine=engine, fallbacks=(), timeout_s=1.0)
    journal = tmp_path / "j.jsonl"
    r = run_mission(MissionConfig(field=str(small_field), budget_m=120.0, strategy="planning-paper"),
                    planner=planner,
                    journal=journal)
    assert r.fallbacks > 0 and len(r.observed) > 0 and r.distance_m <= 120.0 + 1e-6
    reasons = [e["reason"] for e in read_journal(journal) if e["event"] == "fallback"]
    assert reasons and all(engine in reason for reason in reasons)

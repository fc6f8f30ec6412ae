"""planning-choice, the former default: the prior-scored choice of tour or sweep, flown as chosen."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from helpers.fields import write_field

from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.journal import read_journal

FLOWN = {"tour": "planning-tour", "sweep": "planning-sweep"}


def test_planning_flies_the_strategy_whose_prior_plan_scores_higher(tmp_path: Path) -> None:
    field = write_field(tmp_path, 10, 8)
    choices = set()
    for cost, budget in (("paper", 100.0), ("hover", 300.0)):
        cfg = MissionConfig(model="M1", field=str(field), strategy="planning-choice", cost_model=cost,
                            budget_m=budget)
        journal = tmp_path / f"{cost}.jsonl"
        r = run_mission(cfg, journal=journal)
        info = next(e for e in read_journal(journal) if e["event"] == "episode")["info"]
        assert 0.0 <= info["tour_score"] <= 1.0 and 0.0 <= info["design_score"] <= 1.0
        assert info["choice"] == ("tour" if info["tour_score"] > info["design_score"] else "sweep")
        alone = run_mission(replace(cfg, strategy=FLOWN[info["choice"]]))
        assert r.observed == alone.observed, "the chosen strategy is flown unchanged"
        assert r.distance_m <= budget + 1e-6
        choices.add(info["choice"])
    assert choices == {"tour", "sweep"}, "cheap observations choose the tour, dear ones the lattice"

"""The adaptive lawnmower: within budget (way home included), no plot twice, and it really adapts."""

from __future__ import annotations

from pathlib import Path

from uavmap.design import cached_best_design
from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.journal import read_journal
from uavmap.mission.strategies import STATIC_PRIOR_MAPS


def test_sweep_stays_in_budget_never_repeats_and_departs_from_the_lattice(tmp_path: Path) -> None:
    from uavmap.mission.executor import load_mission_model

    budget = 1500.0
    cfg = MissionConfig(model="M3", seed=5, strategy="planning-sweep", cost_model="hover", budget_m=budget)
    r = run_mission(cfg, journal=tmp_path / "j.jsonl")
    assert r.distance_m <= budget + 1e-6, "budget includes the flight home"
    assert r.path[-1] == r.path[0], "the vehicle came home"
    assert len(r.observed) == len(set(r.observed)), "a plot was observed twice"
    field, mrf = load_mission_model(cfg)
    hx, hy = field.centers[field.home]
    home = (float(hx), float(hy))
    design = cached_best_design(field, budget, r.obs_cost_m, "direct", home, home, (), None, mrf,
                                STATIC_PRIOR_MAPS)
    assert design is not None
    lattice = set(design.plots)
    extra = [p for p in r.observed if p not in lattice]
    skipped = [p for p in lattice if p not in set(r.observed)]
    info = [e["info"] for e in read_journal(tmp_path / "j.jsonl") if e["event"] == "episode"
            and "skipped" in e.get("info", {})]
    assert info and info[-1]["skipped"] > 0 and info[-1]["inserted"] > 0
    assert extra and skipped, "the belief changed the design: points skipped and plots inserted"

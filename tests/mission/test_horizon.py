"""Missions on large fields (#10): the goal horizon is bounded by the budget and a planning-time target."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from uavmap.field import Field
from uavmap.horizon import goal_horizon, goals_within_time
from uavmap.mission import MissionConfig, read_journal, run_mission
from uavmap.mission.executor import load_mission_model
from uavmap.movement import Movement
from uavmap.pddl import EpisodeState
from uavmap.planning.planner import Planner


def test_horizon_is_bounded_by_budget_and_time() -> None:
    cap = goals_within_time(1.0)
    assert goal_horizon(1e9, 20.0, 10.0) == cap  # a huge budget: the time cap
    assert goal_horizon(math.inf, 20.0, 10.0) == cap
    assert goals_within_time(0.25) < cap < goals_within_time(4.0)
    # what the budget affords: 300 m at 20 m + 10 m per observation
    assert goal_horizon(300.0, 20.0, 10.0) == min(cap, 10)
    assert goal_horizon(0.0, 20.0, 10.0) == 1  # the planner says whether one goal fits
    sizes = [goal_horizon(b, 20.0, 10.0) for b in (50.0, 200.0, 1000.0, 1e4)]
    assert sizes == sorted(sizes)


def _field_toml(tmp_path: Path, w: int, h: int) -> str:
    p = tmp_path / f"f{w}x{h}.toml"
    p.write_text(f'[field]\nname = "g{w}x{h}"\nplot_size = 3.0\nwidth = {w}\nheight = {h}\n')
    return str(p)


class SizeRecorder:
    """A real Planner that also records the size of every problem it is asked to plan."""

    def __init__(self, planner: Planner) -> None:
        self.planner = planner
        self.sizes: list[tuple[int, int, int]] = []  # goals, objects, links

    def plan(self, state: EpisodeState):  # noqa: ANN201 - PlanResult
        gen = self.planner.generator("numeric")
        objs = gen.objects(state)
        self.sizes.append((len(state.goals), len(objs), len(gen.static(objs)["link"])))
        return self.planner.plan(state)


def _mission(field: str | None, budget: float, tmp_path: Path, name: str):  # noqa: ANN202
    cfg = MissionConfig(field=field, cost_model="hover", budget_m=budget, strategy="planning-paper")
    rec = SizeRecorder(Planner(load_mission_model(cfg)[0], obs_cost_m=20.0))
    journal = tmp_path / f"{name}.jsonl"
    return run_mission(cfg, planner=rec, journal=journal), rec, journal


def _load(path: str) -> Field:
    from uavmap.field import load_field

    return load_field(path)


@pytest.mark.slow
def test_mission_on_100x100_stays_in_budget_with_bounded_episodes(tmp_path: Path) -> None:
    small, rec_small, _ = _mission(None, 1500.0, tmp_path, "small")
    big, rec_big, journal = _mission(_field_toml(tmp_path, 100, 100), 1500.0, tmp_path, "big")
    cap = goals_within_time(1.0)
    assert big.distance_m <= 1500.0 + 1e-6 and len(big.observed) > 20
    assert big.stop_reason == "no step fits the remaining budget"
    for rec in (rec_small, rec_big):
        assert rec.sizes and max(g for g, _, _ in rec.sizes) <= cap
        assert max(o for _, o, _ in rec.sizes) <= cap + 2
    # the problem does not grow with the field: 23.5x the plots, no larger episodes
    assert max(s[2] for s in rec_big.sizes) <= max(s[2] for s in rec_small.sizes)
    episodes = [e for e in read_journal(journal) if e["event"] == "episode"]
    assert all(len(e["goals"]) <= cap for e in episodes)


@pytest.mark.slow
def test_budget_horizon_never_picks_unreachable_plots(tmp_path: Path) -> None:
    """Every goal of every episode could be flown to, observed and returned from when it was chosen."""
    field = _field_toml(tmp_path, 60, 60)
    res, _, journal = _mission(field, 900.0, tmp_path, "reach")
    f = _load(field)
    move = Movement(f, "direct")
    home = tuple(f.centers[f.home])
    pos, energy, checked = home, 0.0, 0
    for e in read_journal(journal):
        if e["event"] in ("waypoint", "observation"):
            pos, energy = (e["x"], e["y"]), e["energy_m"]
        elif e["event"] == "episode":
            goals = np.array(e["goals"], dtype=np.int64)
            need = move.costs_from(pos, goals) + 20.0 + move.costs_from(home, goals)
            assert np.all(need <= 900.0 - energy + 1e-6), (e["goals"], 900.0 - energy)
            checked += len(goals)
    assert checked > 0 and res.distance_m <= 900.0 + 1e-6

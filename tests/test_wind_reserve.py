"""The home reserve in gusts: derived from the gust model, it covers the way home the simulators fly."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavmap.field import paper_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.movement import GUST_TIME_S, Movement, Wind, gust_mean_sd
from uavmap.vehicle import KinematicVehicle
from uavmap.vehicle.kinematic import GUST_STEP_S

HOME = (1.5, 1.5)


@pytest.mark.parametrize("steps", [1, 5, 20, 60])
def test_gust_mean_sd_is_the_sd_of_the_simulators_gust_averaged_over_a_leg(steps):
    """The closed form against the AR(1) the simulators step (1 s steps, 5 s correlation)."""
    rng = np.random.default_rng(steps)
    rho = math.exp(-GUST_STEP_S / GUST_TIME_S)
    sd, n = 1.5, 20_000
    g, acc = sd * rng.standard_normal(n), np.zeros(n)
    for _ in range(steps):
        g = rho * g + sd * math.sqrt(1 - rho * rho) * rng.standard_normal(n)
        acc += g
    assert float(gust_mean_sd(steps * GUST_STEP_S, sd)) == pytest.approx(float((acc / steps).std()), rel=0.05)


def test_reserve_is_the_cost_without_gusts_bit_for_bit():
    f = paper_field()
    plots = np.arange(f.n_plots)
    for wind in (Wind(), Wind(8.0, 270.0)):
        for kind in ("direct", "grid"):
            mv = Movement(f, kind, wind, 12.0)
            assert mv.reserve_cost((40.5, 25.5), HOME) == mv.cost((40.5, 25.5), HOME)
            assert np.array_equal(mv.home_costs(plots, HOME), mv.costs_to(plots, HOME))


def _fly_home(start: tuple[float, float], wind: Wind, seed: int) -> float:
    """Energy of the way home from ``start`` on the kinematic vehicle, its gust warmed up first."""
    v = KinematicVehicle(paper_field(), wind=wind, airspeed_mps=12.0, wind_seed=seed)
    v.start()
    v.goto(70.5, 49.5)  # ~30 s in the air: the gust is drawn from its stationary law by then
    v.goto(*start)
    before = v.energy_m
    v.goto(*HOME)
    return v.energy_m - before


@pytest.mark.parametrize("start,wind", [((10.5, 25.5), Wind(8.0, 270.0, 1.5)),
                                        ((40.5, 4.5), Wind(8.0, 270.0, 1.5)),
                                        ((40.5, 25.5), Wind(4.0, 270.0, 1.0))])
def test_the_reserve_covers_the_way_home_in_gusts_and_the_plain_cost_does_not(start, wind):
    """GUST_Z = 2: the kinematic vehicle's way home exceeds its reserve in a few % of flights at most,
    and its plain cost (the plan's expectation) in about half of them."""
    mv = Movement(paper_field(), "direct", wind, 12.0)
    flown = np.array([_fly_home(start, wind, seed) for seed in range(300)])
    assert np.mean(flown > mv.reserve_cost(start, HOME)) <= 0.05
    assert np.mean(flown > mv.cost(start, HOME)) >= 0.3


def test_wind_aware_missions_keep_their_budget_in_gusts_where_wind_blind_ones_overspend():
    """Kinematic sim, 8 m/s with 1.5 m/s gusts: planned on the forecast the missions land within the
    budget; planned in still air (never re-priced) the same missions overspend it."""
    budget = 400.0
    for seed in (1, 2):
        aware = run_mission(MissionConfig(strategy="greedy", seed=seed, cost_model="hover", budget_m=budget,
                                          wind="8@270:1.5"))
        blind = run_mission(MissionConfig(strategy="greedy", seed=seed, cost_model="hover", budget_m=budget,
                                          wind_met="8@270:1.5", wind_replan_mps=float("inf")))
        assert aware.distance_m <= budget
        assert blind.distance_m > budget * 1.02

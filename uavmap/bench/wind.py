"""``uavmap bench wind``: energy planned against energy flown per episode, kinematic sim, 0-10 m/s.

Target (issue 23): each episode's planned energy within 3 % of the energy flown on the kinematic
simulator in a gusty wind of 0-10 m/s. The forecast is the wind met (from 270 degrees, gusts of
``GUST_MPS`` standard deviation per axis, :data:`uavmap.movement.GUST_TIME_S` correlation), so
what is left between plan and flight is the gusts. Per wind speed it prints the distribution of the
per-episode error (flown - planned) / planned, and where it comes from: each episode's legs are
flown again :data:`DRAWS` times in fresh gusts of the same model (Monte Carlo, the same stepping as
:class:`~uavmap.vehicle.KinematicVehicle`), which gives

- **bias**: the mean of the redrawn flights against the plan, a modelling error of the plan's price
  (a plan could remove it);
- **noise**: their standard deviation, the part of the error no plan made before the flight can
  predict (the gusts are zero-mean noise);
- **best 3 %**: the share of episodes a plan knowing the exact expectation would bring within 3 %
  (the ceiling of the target under this gust model).
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

import numpy as np

from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.executor import load_mission_model, wind_kw
from uavmap.movement import GUST_TIME_S, MIN_GROUND_MPS, ground_speed
from uavmap.vehicle import KinematicVehicle
from uavmap.vehicle.kinematic import GUST_STEP_S

SPEEDS = (0.0, 2.0, 4.0, 6.0, 8.0, 10.0)
"""Mean wind speeds flown, m/s."""

GUST_MPS = 1.0
"""Gust standard deviation per axis, m/s."""

DRAWS = 400
"""Fresh gust draws per episode for the bias and noise."""

BUDGET_M = 2000.0


class LegRecorder(KinematicVehicle):
    """The kinematic vehicle, recording every leg it flies: displacement and energy, and the energy
    count after each leg (to tell which episode a leg belongs to)."""

    def __init__(self, *args: Any, **kw: Any) -> None:
        super().__init__(*args, **kw)
        self.legs: list[tuple[float, float, float, float]] = []  # dx, dy, energy, count after
        self.airborne_m = 0.0
        """The energy count after the take-off (where the first episode's count starts)."""

    def start(self, alt_m: float | None = None) -> None:
        """Take off and note the count."""
        super().start(alt_m)
        self.airborne_m = self.energy_m

    def goto(self, x: float, y: float, alt_m: float | None = None) -> None:
        """Fly the leg and record it."""
        x0, y0 = self.position()
        before = self.energy_m
        super().goto(x, y, alt_m)
        self.legs.append((x - x0, y - y0, self.energy_m - before, self.energy_m))


def redraw(legs: list[tuple[float, float]], wind_xy: tuple[float, float], airspeed: float, gust: float,
           rng: np.random.Generator, draws: int = DRAWS) -> np.ndarray:
    """Energy (still-air metres) of flying ``legs`` (displacements, in order) ``draws`` times, each in
    fresh gusts (stationary start), stepped as the kinematic vehicle steps."""
    rho = math.exp(-GUST_STEP_S / GUST_TIME_S)
    kick = gust * math.sqrt(1 - rho * rho)
    g_state = gust * rng.standard_normal((draws, 2))
    total = np.zeros(draws)
    for dx, dy in legs:
        d = math.hypot(dx, dy)
        if d == 0:
            continue
        ux, uy = dx / d, dy / d
        left = np.full(draws, d)
        while (moving := left > 0).any():
            kicked = rho * g_state + kick * rng.standard_normal((draws, 2))
            g_state = np.where(moving[:, None], kicked, g_state)
            wx, wy = wind_xy[0] + g_state[:, 0], wind_xy[1] + g_state[:, 1]
            g = np.maximum(ground_speed(np.full(draws, ux), np.full(draws, uy), (wx, wy), airspeed, None),  # type: ignore[arg-type]
                           MIN_GROUND_MPS)
            dt = np.where(moving, np.minimum(GUST_STEP_S, left / g), 0.0)
            total += dt * airspeed
            left = np.where(dt == GUST_STEP_S, left - g * dt, 0.0)
    return total


def episode_rows(config: MissionConfig, rng: np.random.Generator) -> list[dict[str, float]]:
    """Fly one mission; per episode its planned and flown energy, and its redrawn flights' mean and sd."""
    field, _ = load_mission_model(config)
    v = LegRecorder(field, **wind_kw(config))
    r = run_mission(config, vehicle=v)
    info = r.wind
    if info is None:
        return []
    met = config.met_wind()
    wxy = met.vector(field.geo.heading_deg if field.geo else 0.0)
    out: list[dict[str, float]] = []
    k, count = 0, v.airborne_m
    for planned, flown in info["episodes"]:
        count += flown
        legs, leg_e = [], 0.0
        while k < len(v.legs) and v.legs[k][3] <= count + 1e-6:
            dx, dy, e, _ = v.legs[k]
            legs.append((dx, dy))
            leg_e += e
            k += 1
        if planned > 0:
            sims = redraw(legs, wxy, v.airspeed_mps, met.gust_mps, rng) + (flown - leg_e)
            out.append({"planned": planned, "flown": flown, "mean": float(sims.mean()),
                        "sd": float(sims.std()), "best3": float(np.mean(np.abs(sims - sims.mean())
                                                                       <= 0.03 * sims.mean())),
                        "legs": len(legs), "leg_m": leg_e})
    return out


def summarise(rows: list[dict[str, float]]) -> dict[str, float]:
    """The figures of one wind speed's episodes."""
    p = np.array([r["planned"] for r in rows])
    f = np.array([r["flown"] for r in rows])
    err = (f - p) / p
    bias = (np.array([r["mean"] for r in rows]) - p) / p
    noise = np.array([r["sd"] for r in rows]) / p
    return {"episodes": len(rows), "within3": float(np.mean(np.abs(err) <= 0.03)),
            "median_abs": float(np.median(np.abs(err))), "p95_abs": float(np.quantile(np.abs(err), 0.95)),
            "mean_err": float(err.mean()), "se_err": float(err.std(ddof=1) / math.sqrt(len(err)))
            if len(err) > 1 else 0.0,
            "bias": float(bias.mean()), "noise_median": float(np.median(noise)),
            "best3": float(np.mean([r["best3"] for r in rows])),
            "legs_per_episode": float(np.mean([r["legs"] for r in rows]))}


def run(args: argparse.Namespace) -> int:
    """Fly the missions and print the per-episode error distribution per wind speed."""
    seeds = range(1 if args.quick else max(1, args.seeds))
    strategies = args.strategies or ["planning"]
    table: list[dict[str, Any]] = []
    for strategy in strategies:
        for speed in SPEEDS[::2] if args.quick else SPEEDS:
            w = f"{speed:g}@270:{GUST_MPS:g}"
            rows: list[dict[str, float]] = []
            for s in seeds:
                rng = np.random.default_rng(1000 + s)
                rows += episode_rows(MissionConfig(model="M1", strategy=strategy, seed=s, cost_model="hover",
                                                   budget_m=BUDGET_M, wind=w, wind_met=w), rng)
            table.append({"strategy": strategy, "wind_mps": speed, **summarise(rows)})
    if args.json:
        print(json.dumps(table, indent=1))
        return 0
    print(f"kinematic sim, M1, hover, {BUDGET_M:g} m, wind from 270 with gusts sd {GUST_MPS:g} m/s "
          f"(forecast = wind met), seeds 0-{seeds.stop - 1}; {DRAWS} gust redraws per episode")
    head = (f"{'strategy':<16}{'wind':>5}{'episodes':>9}{'legs/ep':>8}{'<=3%':>7}{'median':>8}{'p95':>8}"
            f"{'mean err (SE)':>16}{'bias':>8}{'noise':>8}{'best 3%':>8}")
    print(head)
    print("-" * len(head))
    for t in table:
        print(f"{t['strategy']:<16}{t['wind_mps']:>5g}{t['episodes']:>9d}{t['legs_per_episode']:>8.1f}"
              f"{100 * t['within3']:>6.1f}%{100 * t['median_abs']:>7.2f}%{100 * t['p95_abs']:>7.2f}%"
              f"{100 * t['mean_err']:>+9.2f}% ({100 * t['se_err']:.2f})"
              f"{100 * t['bias']:>+7.2f}%{100 * t['noise_median']:>7.2f}%{100 * t['best3']:>7.1f}%")
    print("<=3%: episodes within 3 % (target: all); bias: mean of redrawn flights - plan (a modelling "
          "error); noise: median sd of redrawn flights / plan (gust noise no plan predicts); best 3%: "
          "share within 3 % for a plan that knew the expectation")
    return 0

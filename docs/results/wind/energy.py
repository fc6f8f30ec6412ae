"""Energy planned against energy flown per episode, kinematic sim, 0-10 m/s (docs/wind.md).

Forecast = the met wind (from 270 deg, gusts of GUST m/s: AR(1), 5 s); the plan prices their
expectation, the simulator draws them.
Run: .venv/bin/python docs/results/wind/energy.py [GUST [STRATEGY,... [N_SEEDS]]] > OUT.txt
"""

from __future__ import annotations

import sys

import numpy as np

from uavmap.mission import MissionConfig, run_mission

GUST = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
STRATEGIES = sys.argv[2].split(",") if len(sys.argv) > 2 else ["planning", "planning-choice", "planning-tour"]
SEEDS = range(int(sys.argv[3]) if len(sys.argv) > 3 else 5)
print(f"# kinematic sim, wind from 270, gust sd {GUST:g} m/s, airspeed 12 m/s, hover cost, budget 2000 m, "
      f"seeds {SEEDS.start}-{SEEDS.stop - 1}")
print("| model | strategy | wind m/s | episodes | within 3 % | median abs err | p95 abs err | "
      "mission err (mean, max) |")
print("|---|---|---|---|---|---|---|---|")
for model in ("M1", "M3"):
    for strategy in STRATEGIES:
        for speed in (0, 2, 4, 6, 8, 10):
            errs, whole = [], []
            for seed in SEEDS:
                w = f"{speed}@270:{GUST:g}"  # the forecast is the wind met, its gusts included
                r = run_mission(MissionConfig(model=model, strategy=strategy, seed=seed, cost_model="hover",
                                              budget_m=2000.0, wind=w, wind_met=w))
                info = r.to_json()["wind"]
                errs += [abs(f - p) / p for p, f in info["episodes"] if p > 0]
                whole.append(abs(info["flown_m"] - info["planned_m"]) / info["planned_m"])
            e = np.array(errs)
            print(f"| {model} | {strategy} | {speed} | {len(e)} | {100 * np.mean(e <= 0.03):.1f} % | "
                  f"{100 * np.median(e):.2f} % | {100 * np.quantile(e, 0.95):.2f} % | "
                  f"{100 * np.mean(whole):.2f} %, {100 * np.max(whole):.2f} % |", flush=True)

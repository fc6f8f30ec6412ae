"""Map quality at equal battery when the wind met is not the forecast (docs/wind.md).

Forecast 4 m/s from 270 with 1 m/s gusts; met 2, 4 or 8 m/s from 270 (0 deg off) or 315 (45 deg off), gusts
1 m/s; M1 and M3, hover cost, 2000 m; kinematic sim; the same fields (seeds) in every arm:
  aware   planning on the forecast, replanning on the vehicle's wind estimate (default 1.5 m/s);
  static  the best static design planned on the forecast (its sweep order chosen in the forecast wind);
          in flight its budget checks take the wind estimate and it flies home when its energy runs short;
  blind   planning in still air, never re-priced (--wind-replan inf): the executor still counts the energy
          the vehicle spent, but prices every leg and the way home in still air.
Run: .venv/bin/python docs/results/wind/campaign.py N_FIELDS [STRATEGY [MET,...]] > OUT.txt
"""

from __future__ import annotations

import sys

import numpy as np

from uavmap.mission import MissionConfig, run_mission

N = int(sys.argv[1]) if len(sys.argv) > 1 else 5
PLANNING = sys.argv[2] if len(sys.argv) > 2 else "planning"
ALL_METS = ["2@270:1", "4@270:1", "8@270:1", "2@315:1", "4@315:1", "8@315:1"]
METS = sys.argv[3].split(",") if len(sys.argv) > 3 else ALL_METS
FORECAST = "4@270:1"
ARMS = {"aware": dict(strategy=PLANNING, wind=FORECAST),
        "static": dict(strategy="static", wind=FORECAST),
        "blind": dict(strategy=PLANNING, wind=None, wind_replan_mps=float("inf"))}


def se(x: np.ndarray) -> float:
    return float(x.std(ddof=1) / np.sqrt(len(x))) if len(x) > 1 else float("nan")


print(f"# {PLANNING} against static and wind-blind {PLANNING}; kinematic sim, forecast {FORECAST}, hover, "
      f"budget 2000 m, airspeed 12 m/s, fields (seeds) 0-{N - 1}")
print("| model | met | aware CES | static CES | blind CES | aware - static (SE) | aware - blind (SE) | "
      "energy/budget max: aware, static, blind |")
print("|---|---|---|---|---|---|---|---|")
for model in ("M1", "M3"):
    for met in METS:
        ces: dict[str, list[float]] = {a: [] for a in ARMS}
        over: dict[str, list[float]] = {a: [] for a in ARMS}
        for seed in range(N):
            for arm, kw in ARMS.items():
                r = run_mission(MissionConfig(model=model, seed=seed, cost_model="hover", budget_m=2000.0,
                                              wind_met=met, **kw))  # type: ignore[arg-type]
                ces[arm].append(r.ces)
                over[arm].append(r.distance_m / 2000.0)
        c = {a: np.array(v) for a, v in ces.items()}
        d1, d2 = c["aware"] - c["static"], c["aware"] - c["blind"]
        print(f"| {model} | {met} | {c['aware'].mean():.4f} | {c['static'].mean():.4f} | "
              f"{c['blind'].mean():.4f} | "
              f"{d1.mean():+.4f} ({se(d1):.4f}) | {d2.mean():+.4f} ({se(d2):.4f}) | "
              f"{max(over['aware']):.3f}, {max(over['static']):.3f}, {max(over['blind']):.3f} |", flush=True)

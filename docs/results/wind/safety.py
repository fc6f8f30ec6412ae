"""Budget safety in wind over uavmap's MAVLink simulator: 8 m/s with turbulence, 10 missions (docs/wind.md).

Each seed flies twice on the same simulator settings (wind 8 m/s from 270, gusts sd 1.5 m/s, gust seed =
mission seed): wind-aware (forecast 8@270, replanning on the WIND estimate) and wind-blind (planned in
still air, never replanning on wind). The battery holds the budget plus RESERVE_SHARE of it; SIM_HOVER_MPS
is 0 so the battery pays the flight alone (air metres at the airspeed, the movement model with the gusts
met). The energy flown is the simulator's battery use plus the observations' charge. A mission keeps its
reserve when it lands with energy flown <= budget and no reserve RTL fired. "counted" is the vehicle's own
count (the executor's energy: flight measured by the battery in wind, climbs, observations).
Run: .venv/bin/python docs/results/wind/safety.py > docs/results/wind/safety.txt
"""

from __future__ import annotations

import sys
import time

from sims import MavlinkSim, SimConfig
from uavmap.field import paper_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.vehicle.mavlink import MavlinkVehicle

BUDGET, RESERVE_SHARE, AIRSPEED, SPEEDUP = 1500.0, 0.10, 12.0, 10.0
SEEDS = range(int(sys.argv[1]) if len(sys.argv) > 1 else 10)
field = paper_field()
lat, lon = field.wgs84(field.home)
print(f"# uavmap sitl (in-process MavlinkSim over TCP 127.0.0.1, speedup {SPEEDUP:g}), paper field, M1, "
      f"hover, budget {BUDGET:g} m, battery {BUDGET * (1 + RESERVE_SHARE):g} m, wind 8@270 gust 1.5, "
      f"airspeed {AIRSPEED:g}")
print("| seed | planning | observed | energy flown (m) | flown / budget | battery left (m) | reserve RTL | "
      "kept reserve | counted (m) | wall s |")
print("|---|---|---|---|---|---|---|---|---|---|")
for seed in SEEDS:
    for arm, forecast, replan in (("wind-aware", "8@270:1.5", 1.5), ("wind-blind", None, float("inf"))):
        sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], home_lat=lat, home_lon=lon, prearm_s=1.0,
                                   speedup=SPEEDUP, speed_mps=AIRSPEED,
                                   battery_m=BUDGET * (1 + RESERVE_SHARE), hover_mps=0.0, wind_mps=8.0,
                                   wind_from_deg=270.0, wind_turb_mps=1.5, wind_seed=seed))
        sim.start_thread()
        t0 = time.monotonic()
        try:
            v = MavlinkVehicle(field, f"tcp:127.0.0.1:{sim.port}", hover_s=0.01)
            r = run_mission(MissionConfig(seed=seed, cost_model="hover", budget_m=BUDGET, wind=forecast,
                                          wind_met="8@270:1.5", wind_replan_mps=replan), vehicle=v)
            used = sim.copter.battery_used_m
        finally:
            sim.stop()
        flown = used + r.obs_cost_m * len(r.observed)
        rtl = "went home" in r.stop_reason
        kept = flown <= BUDGET + 1e-6 and not rtl
        print(f"| {seed} | {arm} | {len(r.observed)} | {flown:.1f} | {flown / BUDGET:.3f} | "
              f"{BUDGET * (1 + RESERVE_SHARE) - used:.1f} | {'yes' if rtl else 'no'} | "
              f"{'yes' if kept else 'NO'} | {r.distance_m:.1f} | "
              f"{time.monotonic() - t0:.0f} |", flush=True)

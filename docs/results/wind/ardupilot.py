"""Budget safety in wind over ArduPilot's real ArduCopter SITL: 8 m/s with turbulence (docs/wind.md).

ArduPilot SITL (../shared/ardupilot-sitl) flies with SITL_PARAMS: SIM_WIND_SPD 8, SIM_WIND_DIR 270,
SIM_WIND_TURB 1.5, SIM_WIND_T 0 with SIM_WIND_T_ALT 10 (ArduPilot's square-law profile, full speed
at 10 m, the flight height, and less below: with no profile, SIM_WIND_T 1, the turbulence on the
ground kept RTL from ever detecting its landing in our runs), and EKF3 drag fusion (EK3_DRAG_BCOEF_X/Y 9.5,
EK3_DRAG_MCOEF 0.082: the values of ArduPilot's own autotest DeadReckoningInWind), without which its
EKF estimates no wind and WIND says 0. Each seed flies wind-aware (forecast 8@270:1.5, replanning on
WIND) and wind-blind (planned in still air, never re-priced) at a cruise of 12 m/s (DO_CHANGE_SPEED),
with planning-tour (episodes planned in milliseconds: the copter hovers while a slower strategy plans,
which costs ArduPilot's battery mAh that a budget in metres does not count).
"counted" is the vehicle's energy (the movement model in ArduPilot's wind estimate: ArduPilot's
battery is in mAh, with no calibration to metres of still-air flight); a mission keeps its reserve
when it lands at home with counted <= budget and no reserve RTL fired. mAh is ArduPilot's battery use.
Run: .venv/bin/python docs/results/wind/ardupilot.py [N_SEEDS] > docs/results/wind/ardupilot.txt
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time
from pathlib import Path

from uavmap.field import paper_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.vehicle.launch import free_instance, start_ardupilot
from uavmap.vehicle.mavlink import MavlinkVehicle

BUDGET, AIRSPEED, SPEEDUP, STRATEGY = 800.0, 12.0, 5.0, "planning-tour"
PARAMS = ("SIM_WIND_SPD 8\nSIM_WIND_DIR 270\nSIM_WIND_TURB 1.5\nSIM_WIND_T 0\nSIM_WIND_T_ALT 10\n"
          "EK3_DRAG_BCOEF_X 9.5\nEK3_DRAG_BCOEF_Y 9.5\nEK3_DRAG_MCOEF 0.082\n")
SEEDS = range(int(sys.argv[1]) if len(sys.argv) > 1 else 3)
field = paper_field()
with tempfile.TemporaryDirectory() as tmp:
    parm = Path(tmp) / "wind.parm"
    parm.write_text(PARAMS)
    os.environ["SITL_PARAMS"] = str(parm)
    print(f"# ArduPilot ArduCopter SITL (speedup {SPEEDUP:g}), paper field, M1, hover, budget {BUDGET:g} m, "
          f"cruise {AIRSPEED:g} m/s, SITL_PARAMS: {PARAMS.strip().replace(chr(10), ', ')}")
    print("| seed | planning | observed | counted (m) | counted / budget | mAh | wind estimate | "
          "wind replans | reserve RTL | landed at home (m) | kept reserve | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for seed in SEEDS:
        for arm, forecast, replan in (("wind-aware", "8@270:1.5", 1.5), ("wind-blind", None, float("inf"))):
            sitl = start_ardupilot(field, instance=free_instance(), speedup=SPEEDUP)
            t0 = time.monotonic()
            end: dict[str, float] = {}
            try:
                v = MavlinkVehicle(field, sitl.connect, speed_mps=AIRSPEED, hover_s=0.05,
                                   log=lambda p, m: print(p, m, file=sys.stderr, flush=True))
                close = v.close

                def closing(v: MavlinkVehicle = v, close=close, end=end) -> None:  # type: ignore[no-untyped-def]
                    s = v._link.state if v._link else None
                    if s is not None:
                        end["mah"] = s.consumed_mah or float("nan")
                        x, y = v.position()
                        end["home_m"] = math.dist((x, y), v.home_xy)
                    close()
                v.close = closing  # type: ignore[method-assign]
                jr = Path(tmp) / f"{seed}{arm}.jsonl"
                cfg = MissionConfig(seed=seed, strategy=STRATEGY, cost_model="hover", budget_m=BUDGET,
                                    wind=forecast, wind_met="8@270:1.5", wind_replan_mps=replan)
                r = run_mission(cfg, vehicle=v, journal=jr)
                replans = sum(1 for line in jr.read_text().splitlines()
                              if '"replan"' in line and "wind estimate" in line)
            finally:
                sitl.stop()
            rtl = "went home" in r.stop_reason
            kept = r.distance_m <= BUDGET + 1e-6 and not rtl and end.get("home_m", 99) < 3.0
            est = r.wind["estimate"] if r.wind else "-"
            print(f"| {seed} | {arm} | {len(r.observed)} | {r.distance_m:.1f} | "
                  f"{r.distance_m / BUDGET:.3f} | "
                  f"{end.get('mah', float('nan')):.0f} | {est} | {replans} | {'yes' if rtl else 'no'} | "
                  f"{end.get('home_m', float('nan')):.1f} | {'yes' if kept else 'NO'} | "
                  f"{time.monotonic() - t0:.0f} |", flush=True)

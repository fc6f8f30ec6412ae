"""``uavmap bench mavlink``: uavmap's simulator and ArduPilot's real SITL, side by side.

Figures measured in one run, on 127.0.0.1 over TCP:

- command round trip: COMMAND_LONG (DO_CHANGE_SPEED) -> COMMAND_ACK, median and 99th percentile,
  against each autopilot (target below 5 ms);
- a 10-observation mission (greedy, 8 x 6 field of 3 m plots, ``--stop-at 0.2``) at speed-up 5,
  connected right after the autopilot starts: wall time from connection to airborne (boot, GPS/EKF,
  PreArm), of the flight (take-off height to landed and disarmed), and in all;
- climbs and descents between the ``rgb`` camera's levels (4 -> 12 -> 40 -> 4 -> 24 m above home,
  over the home plot) as a camera mission flies them: wall seconds at speed-up 5 until the vehicle
  reports the height (within 0.5 m), the height it reported then, and the energy charged;
- the simulator's achieved speed-up while a MavlinkVehicle flies.

ArduPilot's row is measured when ``../shared/ardupilot-sitl`` (or ``$UAVMAP_ARDUPILOT_SITL``) holds
it, and says why not otherwise.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import statistics
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

SMALL_FIELD = """[field]
name = "bench"
plot_size = 3.0
width = 8
height = 6
home = [0, 0]

[field.geo]
lat = 43.5296
lon = 1.4990
alt = 10.0
"""


@contextlib.contextmanager
def _autopilot(kind: str, field: Any, speedup: float) -> Iterator[str]:
    """A fresh autopilot at the field's home plot; yields its connection string, stops it after."""
    from uavmap.vehicle.launch import free_instance, start_ardupilot, start_sitl

    if kind == "ardupilot":
        sitl = start_ardupilot(field, instance=free_instance(), speedup=speedup)
    else:
        sitl = start_sitl(field, speedup=speedup)
    try:
        yield sitl.connect
    finally:
        sitl.stop()


def round_trip(connect: str, n: int) -> dict[str, float]:
    """Median, p99 and max milliseconds of ``n`` DO_CHANGE_SPEED commands answered by COMMAND_ACK."""
    from pymavlink import mavutil

    deadline = time.monotonic() + 15.0
    while True:
        try:
            conn = mavutil.mavlink_connection(connect, source_system=255, retries=0)
            break
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)
    try:
        conn.wait_heartbeat(timeout=15)
        m = mavutil.mavlink
        times = []
        for _ in range(n):
            t = time.perf_counter()
            conn.mav.command_long_send(1, 1, m.MAV_CMD_DO_CHANGE_SPEED, 0, 1, 5.0, -1, 0, 0, 0, 0)
            end = t + 1.0
            while time.perf_counter() < end:
                left = max(0.0, end - time.perf_counter())
                ack = conn.recv_match(type="COMMAND_ACK", blocking=True, timeout=left)
                if ack is not None and ack.command == m.MAV_CMD_DO_CHANGE_SPEED:
                    times.append((time.perf_counter() - t) * 1000.0)
                    break
    finally:
        conn.close()
    times.sort()
    if not times:
        return {"n": 0}
    return {"n": len(times), "median_ms": statistics.median(times),
            "p99_ms": times[min(len(times) - 1, int(0.99 * len(times)))], "max_ms": times[-1]}


def mission_wall(connect: str, field_path: str) -> dict[str, Any]:
    """Fly the 10-observation mission on ``connect``; wall seconds by phase."""
    from uavmap.field import load_field
    from uavmap.mission import MissionConfig, run_mission
    from uavmap.vehicle.mavlink import MavlinkVehicle

    marks: dict[str, float] = {}
    t0 = time.monotonic()

    def log(phase: str, _message: str) -> None:
        marks.setdefault(phase, time.monotonic() - t0)

    v = MavlinkVehicle(load_field(field_path), connect, hover_s=0.1, log=log)
    cfg = MissionConfig(field=field_path, seed=0, strategy="greedy", budget_m=600.0, stop_at=0.2)
    r = run_mission(cfg, vehicle=v)
    total = time.monotonic() - t0
    airborne = marks.get("home", float("nan"))  # logged once take-off is complete
    return {"observed": len(r.observed), "to_airborne_s": airborne, "flight_s": total - airborne,
            "total_s": total}


CLIMB_LEVELS_M = (4.0, 12.0, 40.0, 4.0, 24.0)
"""Heights the climb figures fly through, metres above home (the ``rgb`` camera's levels)."""


def climbs(connect: str, field_path: str) -> list[dict[str, float]]:
    """Fly :data:`CLIMB_LEVELS_M` over the home plot; per change: wall s, reported height, energy."""
    from uavmap.camera import preset
    from uavmap.field import load_field
    from uavmap.vehicle.mavlink import MavlinkVehicle

    field = load_field(field_path)
    v = MavlinkVehicle(field, connect, hover_s=0.0)
    v.climb = preset("rgb").climb
    x, y = map(float, field.centers[field.home])
    out = []
    try:
        v.start(CLIMB_LEVELS_M[0])
        for alt in CLIMB_LEVELS_M[1:]:
            h0, e0, t0 = v.altitude_m(), v.energy_m, time.monotonic()
            v.goto(x, y, alt)
            out.append({"from_m": h0, "to_m": alt, "wall_s": time.monotonic() - t0,
                        "reached_m": v.altitude_m(), "energy_m": v.energy_m - e0})
        v.return_home()
    finally:
        v.close()
    return out


def compare(kind: str, field_path: str, n: int, speedup: float) -> dict[str, Any]:
    """Round trip, mission and climbs on fresh autopilots of ``kind`` (``sim`` or ``ardupilot``)."""
    from uavmap.field import load_field

    field = load_field(field_path)
    with _autopilot(kind, field, speedup) as connect:
        mission = mission_wall(connect, field_path)
    with _autopilot(kind, field, speedup) as connect:
        rt = round_trip(connect, n)
    with _autopilot(kind, field, speedup) as connect:
        legs = climbs(connect, field_path)
    return {"autopilot": kind, "speedup": speedup, "round_trip": rt, "mission": mission, "climbs": legs}


def speedup_achieved(speedup: float, wall_s: float = 2.0) -> dict[str, float]:
    """Simulated seconds per wall second while a MavlinkVehicle flies back and forth."""
    from sims import MavlinkSim, SimConfig
    from uavmap.field import paper_field
    from uavmap.vehicle.mavlink import MavlinkVehicle

    f = paper_field()
    lat, lon = f.wgs84(f.home)
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], speedup=speedup, home_lat=lat, home_lon=lon,
                               prearm_s=1.0))
    sim.start_thread()
    v = MavlinkVehicle(f, f"tcp:127.0.0.1:{sim.port}", hover_s=0.0)
    try:
        v.start()
        t0, s0 = time.monotonic(), sim.t_sim
        i = 0
        while time.monotonic() - t0 < wall_s:
            x, y = f.centers[(i * 37) % f.n_plots]
            v.goto(float(x), float(y))
            i += 1
        wall, sim_s = time.monotonic() - t0, sim.t_sim - s0
    finally:
        v.close()
        sim.stop()
    return {"requested": speedup, "achieved": sim_s / wall, "legs": i, "flown_m": v.distance_m}


def run(args: argparse.Namespace) -> int:
    """Print the figures (``--json`` for machine-readable)."""
    from uavmap.vehicle.launch import find_ardupilot

    n = 100 if args.quick else 500
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        field_path = str(Path(tmp) / "bench.toml")
        Path(field_path).write_text(SMALL_FIELD)
        rows.append(compare("sim", field_path, n, 5.0))
        where = find_ardupilot()
        if where is not None:
            rows.append(compare("ardupilot", field_path, n, 5.0))
        else:
            rows.append({"autopilot": "ardupilot", "skipped": "ArduPilot SITL not found in "
                                                             "../shared/ardupilot-sitl"})
    wanted = (20.0,) if args.quick else (1.0, 20.0, 50.0)
    speeds = [speedup_achieved(x, 1.0 if args.quick else 3.0) for x in wanted]
    out: dict[str, Any] = {"autopilots": rows, "speedup": speeds}
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print("| autopilot | command -> ack median / p99 (ms) | 10-observation mission at 5x: connect -> "
          "airborne / flight / total (s) |")
    print("|---|---|---|")
    names = {"sim": "uavmap sim", "ardupilot": "ArduPilot SITL"}
    for row in rows:
        if "skipped" in row:
            print(f"| {names[row['autopilot']]} | skipped: {row['skipped']} | |")
            continue
        rt, ms = row["round_trip"], row["mission"]
        print(f"| {names[row['autopilot']]} | {rt['median_ms']:.2f} / {rt['p99_ms']:.2f} "
              f"({rt['n']} commands) | {ms['to_airborne_s']:.1f} / {ms['flight_s']:.1f} / "
              f"{ms['total_s']:.1f} ({ms['observed']} observed) |")
    print("\n| autopilot | " + " | ".join(f"{a:g} -> {b:g} m" for a, b in
                                          zip(CLIMB_LEVELS_M, CLIMB_LEVELS_M[1:])) + " |")
    print("|---|" + "---|" * (len(CLIMB_LEVELS_M) - 1))
    for row in rows:
        if "climbs" in row:
            cells = [f"{c['wall_s']:.1f} s, at {c['reached_m']:.2f} m, {c['energy_m']:.0f} m"
                     for c in row["climbs"]]
            print(f"| {names[row['autopilot']]} | " + " | ".join(cells) + " |")
    print("(wall seconds at speed-up 5 until the reported height is within 0.5 m; the height reported then; "
          "energy charged by the rgb camera's climb rule)")
    for s in speeds:
        print(f"simulator speedup {s['requested']:g}x requested: {s['achieved']:.2f}x achieved "
              f"({s['legs']} legs, {s['flown_m']:.0f} m flown)")
    return 0

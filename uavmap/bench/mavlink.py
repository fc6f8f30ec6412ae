"""``uavmap bench mavlink``: command -> ack round trip on 127.0.0.1, and the simulator's speed-up.

Figures measured side by side in one run: the median and 99th percentile of COMMAND_LONG ->
COMMAND_ACK over TCP (target below 5 ms), and how many simulated seconds pass per wall second
at each requested ``--speedup`` while a short flight is flown.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from typing import Any


def round_trip(n: int = 500, speedup: float = 1.0) -> dict[str, float]:
    """Median, p99 and max milliseconds of ``n`` REQUEST_MESSAGE commands answered by COMMAND_ACK."""
    from pymavlink import mavutil

    from sims import MavlinkSim, SimConfig

    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], speedup=speedup))
    sim.start_thread()
    conn = mavutil.mavlink_connection(f"tcp:127.0.0.1:{sim.port}", source_system=255, retries=0)
    try:
        conn.wait_heartbeat(timeout=5)
        times = []
        m = mavutil.mavlink
        for _ in range(n):
            t = time.perf_counter()
            conn.mav.command_long_send(1, 1, m.MAV_CMD_DO_CHANGE_SPEED, 0, 1, 5.0, -1, 0, 0, 0, 0)
            ack = conn.recv_match(type="COMMAND_ACK", blocking=True, timeout=1.0)
            if ack is not None:
                times.append((time.perf_counter() - t) * 1000.0)
    finally:
        conn.close()
        sim.stop()
    times.sort()
    return {"n": len(times), "median_ms": statistics.median(times),
            "p99_ms": times[min(len(times) - 1, int(0.99 * len(times)))], "max_ms": times[-1]}


def speedup_achieved(speedup: float, wall_s: float = 2.0) -> dict[str, float]:
    """Simulated seconds per wall second while a MavlinkVehicle flies back and forth."""
    from sims import MavlinkSim, SimConfig
    from uavmap.field import paper_field
    from uavmap.vehicle.mavlink import MavlinkVehicle

    f = paper_field()
    lat, lon = f.wgs84(f.home)
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], speedup=speedup, home_lat=lat, home_lon=lon))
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
    n = 100 if args.quick else 1000
    rt = round_trip(n)
    wanted = (20.0,) if args.quick else (1.0, 20.0, 50.0)
    speeds = [speedup_achieved(x, 1.0 if args.quick else 3.0) for x in wanted]
    out: dict[str, Any] = {"round_trip": rt, "speedup": speeds}
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print(f"command -> ack on 127.0.0.1 (TCP, {rt['n']} commands): median {rt['median_ms']:.3f} ms, "
          f"p99 {rt['p99_ms']:.3f} ms, max {rt['max_ms']:.3f} ms (target < 5 ms)")
    for s in speeds:
        print(f"speedup {s['requested']:g}x requested: {s['achieved']:.2f}x achieved "
              f"({s['legs']} legs, {s['flown_m']:.0f} m flown)")
    return 0

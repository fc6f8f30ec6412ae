"""The simulator refuses what ArduPilot refuses, and a new ground station always gets in.

Real sockets on 127.0.0.1 only, bounded in count (117 connections at most) and time (each test a
few seconds). The vehicle side is held to the same rule: it never sends a non-finite or out-of-fence
target.
"""

from __future__ import annotations

import math
import socket
import threading
import time
from typing import Any

import pytest
from pymavlink import mavutil
from simulator.test_sim_autopilot import airborne, client, cmd, make_sim, wait_for

from sims import MavlinkSim
from sims.links import LinkHub

M = mavutil.mavlink
pytestmark = [pytest.mark.sitl, pytest.mark.timeout(60)]
REFUSED = (M.MAV_RESULT_FAILED, M.MAV_RESULT_DENIED)


def _global_target(c: Any, lat: float, lon: float, alt: float) -> None:
    c.mav.set_position_target_global_int_send(0, 1, 1, 6, 0x0FF8, int(lat * 1e7), int(lon * 1e7), alt,
                                              0, 0, 0, 0, 0, 0, 0, 0)


def test_absurd_targets_and_parameters_are_refused_with_an_ack() -> None:
    sim = make_sim()
    c = client(sim)
    try:
        airborne(sim, c)
        lat, lon = sim.geo.to_wgs84(20.0, 30.0)
        n = len(sim.targets)
        _global_target(c, lat, lon, math.nan)  # a NaN height: refused, not a climb
        _global_target(c, 214.7, lon, 10.0)  # latitude off the globe
        _global_target(c, lat, lon, 1e6)  # above the altitude fence
        assert wait_for(lambda: len(sim.targets) >= n + 3)
        assert not any(t.accepted for t in sim.targets[n:])
        assert cmd(c, M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, 1e9, 1e9, 10) in REFUSED
        assert cmd(c, M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, lat, 200.0, 10) in REFUSED
        assert cmd(c, M.MAV_CMD_DO_REPOSITION, math.inf, 0, 0, 0, lat, lon, 10) in REFUSED
        speed = sim.copter.speed
        assert cmd(c, M.MAV_CMD_DO_CHANGE_SPEED, 1, math.inf, -1) in REFUSED
        assert cmd(c, M.MAV_CMD_DO_CHANGE_SPEED, 1, math.nan, -1) in REFUSED
        assert sim.copter.speed == speed
        assert cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, math.nan) in REFUSED
        assert cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, 0, math.nan) in REFUSED
        assert cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, math.nan) in REFUSED
        time.sleep(0.3)  # six simulated seconds: the copter held its place
        assert all(math.isfinite(v) for v in sim.pos) and abs(sim.pos[2] - 10.0) < 0.5
        assert sim.copter.armed
        late = client(sim)  # and a new client still hears it
        late.close()
        # a sane target after all that is still flown
        assert cmd(c, M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, lat, lon, 12) == M.MAV_RESULT_ACCEPTED
        assert wait_for(lambda: abs(sim.pos[0] - 20) < 0.1 and abs(sim.pos[1] - 30) < 0.1)
    finally:
        c.close()
        sim.stop()


def test_a_new_gcs_hears_a_heartbeat_within_2_s_under_16_active_and_100_idle_clients() -> None:
    sim: MavlinkSim = make_sim(speedup=1.0)
    stop = threading.Event()
    active: list[socket.socket] = []
    idle: list[socket.socket] = []
    codec = M.MAVLink(None, srcSystem=200)
    beat = codec.heartbeat_encode(6, 8, 0, 0, 0).pack(codec)

    def chatter() -> None:  # 16 clients heartbeating at 5 Hz, reading nothing
        while not stop.is_set():
            for s in list(active):
                try:
                    s.sendall(beat)
                except OSError:
                    active.remove(s)
            stop.wait(0.2)

    try:
        active.extend(socket.create_connection(("127.0.0.1", sim.port), timeout=2) for _ in range(16))
        talker = threading.Thread(target=chatter, daemon=True)
        talker.start()
        idle.extend(socket.create_connection(("127.0.0.1", sim.port), timeout=2) for _ in range(100))
        time.sleep(0.5)
        t0 = time.monotonic()
        gcs = mavutil.mavlink_connection(f"tcp:127.0.0.1:{sim.port}", source_system=255, retries=0)
        gcs.mav.heartbeat_send(6, 8, 0, 0, 0)
        assert gcs.wait_heartbeat(timeout=2.0) is not None, "the new ground station was locked out"
        assert time.monotonic() - t0 < 2.0
        gcs.close()
    finally:
        stop.set()
        for s in active + idle:
            s.close()
        sim.stop()


def test_the_stalest_talker_makes_room_and_idle_ones_churn_their_own_slots() -> None:
    hub = LinkHub(["tcpin:127.0.0.1:0"], max_clients=2, silent_slots=2)
    port = int(hub.bound[0].rsplit(":", 1)[1])
    codec = M.MAVLink(None, srcSystem=201)
    beat = codec.heartbeat_encode(6, 8, 0, 0, 0).pack(codec)
    socks: list[socket.socket] = []
    try:
        for _ in range(3):  # three talkers, one after the other: the first (stalest) goes
            s = socket.create_connection(("127.0.0.1", port), timeout=2)
            socks.append(s)
            s.sendall(beat)
            hub.poll(0.05)
            hub.poll(0.05)
        talkers = [p for p in hub.peers if p.kind == "tcp" and p.talked]
        assert len(talkers) == 2
        for _ in range(6):  # idle connections push out only idle ones
            socks.append(socket.create_connection(("127.0.0.1", port), timeout=2))
            hub.poll(0.05)
        assert sum(p.kind == "tcp" and p.talked for p in hub.peers) == 2
        assert sum(p.kind == "tcp" and not p.talked for p in hub.peers) <= 2
    finally:
        for s in socks:
            s.close()
        hub.close()


def test_the_vehicle_never_sends_a_non_finite_or_out_of_fence_target(tmp_path: Any) -> None:
    from helpers.fields import write_field

    from uavmap.field import load_field
    from uavmap.vehicle import VehicleError
    from uavmap.vehicle.mavlink import MavlinkVehicle

    field = load_field(write_field(tmp_path))
    with pytest.raises(Exception, match="cruise speed"):
        MavlinkVehicle(field, "tcp:127.0.0.1:1", speed_mps=math.inf)
    v = MavlinkVehicle(field, "tcp:127.0.0.1:1")
    v._started = True  # no link: any target that got past the checks would fail on sending
    for x, y in ((math.nan, 0.0), (0.0, math.inf), (1e7, 0.0)):
        with pytest.raises(VehicleError, match="geofence|not sent"):
            v.goto(x, y)
    for alt in (math.nan, math.inf, -5.0, 1e6):
        with pytest.raises(VehicleError, match="fence"):
            v.goto(3.0, 3.0, alt)
    assert v.targets_sent == 0

"""The MAVLink simulator speaks ArduCopter's GUIDED dialect to a raw pymavlink client."""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

import pytest
from pymavlink import mavutil

from sims import MavlinkSim, SimConfig
from uavmap.vehicle.ardupilot import GUIDED, LAND, RTL

M = mavutil.mavlink
pytestmark = [pytest.mark.sitl, pytest.mark.timeout(60)]


def make_sim(**kw: Any) -> MavlinkSim:
    kw.setdefault("speedup", 20.0)
    kw.setdefault("prearm_s", 2.0)
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], **kw))
    sim.start_thread()
    return sim


def client(sim: MavlinkSim, key: bytes | None = None) -> Any:
    c = mavutil.mavlink_connection(f"tcp:127.0.0.1:{sim.port}", source_system=255, retries=0)
    if key is not None:
        c.setup_signing(key, sign_outgoing=True)
    assert c.wait_heartbeat(timeout=5) is not None
    return c


@pytest.fixture
def link() -> Iterator[tuple[MavlinkSim, Any]]:
    sim = make_sim()
    c = client(sim)
    yield sim, c
    c.close()
    sim.stop()


def cmd(c: Any, command: int, *p: float, timeout: float = 2.0) -> int | None:
    params = list(p) + [0.0] * (7 - len(p))
    c.mav.command_long_send(1, 1, command, 0, *params)
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        ack = c.recv_match(type="COMMAND_ACK", blocking=True, timeout=0.2)
        if ack is not None and ack.command == command:
            return ack.result
    return None


def wait_for(cond: Any, timeout: float = 5.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.01)
    return False


def airborne(sim: MavlinkSim, c: Any, alt: float = 10.0) -> None:
    assert wait_for(lambda: sim.t_sim > sim.cfg.prearm_s)
    assert cmd(c, M.MAV_CMD_DO_SET_MODE, 1, GUIDED) == M.MAV_RESULT_ACCEPTED
    assert cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, 1) == M.MAV_RESULT_ACCEPTED
    assert cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt) == M.MAV_RESULT_ACCEPTED
    assert wait_for(lambda: sim.pos[2] >= alt - 1e-6)


def test_heartbeat_and_streams(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    hb = c.recv_match(type="HEARTBEAT", blocking=True, timeout=3)
    assert (hb.type, hb.autopilot, hb.custom_mode) == (M.MAV_TYPE_QUADROTOR, M.MAV_AUTOPILOT_ARDUPILOTMEGA, 0)
    assert hb.base_mode & M.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
    assert not hb.base_mode & M.MAV_MODE_FLAG_SAFETY_ARMED
    c.mav.request_data_stream_send(1, 1, M.MAV_DATA_STREAM_ALL, 10, 1)
    c.mav.command_long_send(1, 1, M.MAV_CMD_REQUEST_MESSAGE, 0, M.MAVLINK_MSG_ID_AUTOPILOT_VERSION,
                            0, 0, 0, 0, 0, 0)
    seen: dict[str, Any] = {}
    end = time.monotonic() + 8
    want = {"SYS_STATUS", "GPS_RAW_INT", "GLOBAL_POSITION_INT", "LOCAL_POSITION_NED", "ATTITUDE", "VFR_HUD",
            "EXTENDED_SYS_STATE", "HOME_POSITION", "AUTOPILOT_VERSION", "COMMAND_ACK"}
    while time.monotonic() < end and not want <= set(seen):
        m = c.recv_match(blocking=True, timeout=0.2)
        if m is not None:
            seen[m.get_type()] = m
    assert want <= set(seen), want - set(seen)
    assert seen["AUTOPILOT_VERSION"].capabilities & M.MAV_PROTOCOL_CAPABILITY_MISSION_INT
    assert seen["SYS_STATUS"].battery_remaining == 100
    assert abs(seen["GLOBAL_POSITION_INT"].lat / 1e7 - sim.cfg.home_lat) < 1e-6
    assert cmd(c, M.MAV_CMD_SET_MESSAGE_INTERVAL, M.MAVLINK_MSG_ID_ATTITUDE, -1) == M.MAV_RESULT_ACCEPTED
    assert sim.rates_hz["ATTITUDE"] == 0.0


def test_prearm_then_arm_and_takeoff_rules(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    assert cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, 1) == M.MAV_RESULT_FAILED
    assert any(t.startswith("PreArm:") for t in sim.statustexts)
    assert not sim.armed
    assert wait_for(lambda: sim.t_sim > sim.cfg.prearm_s)
    assert cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10) == M.MAV_RESULT_FAILED  # disarmed
    assert cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, 1) == M.MAV_RESULT_ACCEPTED
    assert cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10) == M.MAV_RESULT_FAILED  # not GUIDED
    c.mav.set_mode_send(1, M.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, GUIDED)  # SET_MODE works too
    assert wait_for(lambda: sim.mode == GUIDED)
    assert cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10) == M.MAV_RESULT_ACCEPTED
    assert wait_for(lambda: sim.pos[2] >= 10.0 - 1e-6)
    assert cmd(c, M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10) == M.MAV_RESULT_FAILED  # not on the ground
    assert cmd(c, M.MAV_CMD_COMPONENT_ARM_DISARM, 0) == M.MAV_RESULT_FAILED  # flying


def test_position_targets_masks_frames_and_modes(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    lat, lon = sim.geo.to_wgs84(20.0, 30.0)
    c.mav.set_position_target_global_int_send(0, 1, 1, 6, 0x0FF8, int(lat * 1e7), int(lon * 1e7), 10,
                                              0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: sim.targets)
    assert not sim.targets[-1].accepted  # not flying in GUIDED: ignored, but recorded
    airborne(sim, c)
    c.mav.set_position_target_global_int_send(0, 1, 1, 6, 0x0FF8, int(lat * 1e7), int(lon * 1e7), 12,
                                              0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: abs(sim.pos[0] - 20) < 0.05 and abs(sim.pos[1] - 30) < 0.05 and sim.pos[2] > 11.9)
    # LOCAL_NED: x north, y east, z down
    c.mav.set_position_target_local_ned_send(0, 1, 1, M.MAV_FRAME_LOCAL_NED, 0x0FF8, 5.0, -4.0, -10.0,
                                             0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: abs(sim.pos[0] + 4) < 0.05 and abs(sim.pos[1] - 5) < 0.05)
    # all position bits ignored, velocity given: a velocity target
    c.mav.set_position_target_local_ned_send(0, 1, 1, M.MAV_FRAME_LOCAL_NED, 0x0FC7, 0, 0, 0,
                                             1.0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: sim.pos[1] > 6.0)
    # DO_REPOSITION over COMMAND_INT and DO_CHANGE_SPEED
    assert cmd(c, M.MAV_CMD_DO_CHANGE_SPEED, 1, 8.0, -1) == M.MAV_RESULT_ACCEPTED
    assert sim.copter.speed == 8.0
    c.mav.command_int_send(1, 1, 6, M.MAV_CMD_DO_REPOSITION, 0, 0, -1, 0, 0, 0,
                           int(lat * 1e7), int(lon * 1e7), 10.0)
    assert wait_for(lambda: abs(sim.pos[0] - 20) < 0.05 and abs(sim.pos[1] - 30) < 0.05)
    assert sim.targets[-1].kind == "DO_REPOSITION"
    # outside GUIDED, targets are ignored
    assert cmd(c, M.MAV_CMD_DO_SET_MODE, 1, 5) == M.MAV_RESULT_ACCEPTED
    n = sum(t.accepted for t in sim.targets)
    c.mav.set_position_target_global_int_send(0, 1, 1, 6, 0x0FF8, int(lat * 1e7), int(lon * 1e7) + 100, 10,
                                              0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: not sim.targets[-1].accepted and sim.targets[-1].lon > lon)
    assert sum(t.accepted for t in sim.targets) == n


def test_rtl_and_land_disarm_on_the_ground(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    airborne(sim, c)
    lat, lon = sim.geo.to_wgs84(15.0, 0.0)
    c.mav.set_position_target_global_int_send(0, 1, 1, 6, 0x0FF8, int(lat * 1e7), int(lon * 1e7), 10,
                                              0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: sim.pos[0] > 14.9)
    assert cmd(c, M.MAV_CMD_NAV_RETURN_TO_LAUNCH) == M.MAV_RESULT_ACCEPTED
    assert sim.mode == RTL
    assert wait_for(lambda: not sim.armed, 10)
    assert abs(sim.pos[0]) < 1e-6 and sim.pos[2] == 0.0 and sim.landed
    airborne(sim, c)
    assert cmd(c, M.MAV_CMD_NAV_LAND) == M.MAV_RESULT_ACCEPTED and sim.mode == LAND
    assert wait_for(lambda: not sim.armed, 10)


def test_mission_upload_and_download(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    lat, lon = sim.geo.to_wgs84(10.0, 10.0)
    c.mav.mission_count_send(1, 1, 3, 0)
    for _ in range(3):
        req = c.recv_match(type=["MISSION_REQUEST", "MISSION_REQUEST_INT"], blocking=True, timeout=3)
        # MISSION_REQUEST like ArduPilot, MISSION_REQUEST_INT once the peer has sent an ITEM_INT
        want = "MISSION_REQUEST_INT" if req.seq == 2 else "MISSION_REQUEST"
        assert req is not None and req.get_type() == want
        if req.seq == 1:
            c.mav.mission_item_int_send(1, 1, req.seq, 6, 16, 0, 1, 0, 0, 0, 0, int(lat * 1e7),
                                        int(lon * 1e7), 10, 0)
        else:
            c.mav.mission_item_send(1, 1, req.seq, 6, 16, 0, 1, 0, 0, 0, 0, lat, lon, 10, 0)
    ack = c.recv_match(type="MISSION_ACK", blocking=True, timeout=3)
    assert ack.type == M.MAV_MISSION_ACCEPTED and len(sim.mission[0]) == 3
    c.mav.mission_request_list_send(1, 1, 0)
    assert c.recv_match(type="MISSION_COUNT", blocking=True, timeout=3).count == 3
    c.mav.mission_request_int_send(1, 1, 2, 0)
    item = c.recv_match(type="MISSION_ITEM_INT", blocking=True, timeout=3)
    assert item.seq == 2 and abs(item.x - lat * 1e7) <= 1
    c.mav.mission_request_send(1, 1, 1, 0)
    item = c.recv_match(type="MISSION_ITEM", blocking=True, timeout=3)
    assert item.seq == 1 and abs(item.x - lat) < 1e-6


def test_params_and_timesync(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    c.mav.param_request_list_send(1, 1)
    names = set()
    end = time.monotonic() + 3
    while time.monotonic() < end and len(names) < len(sim.params):
        m = c.recv_match(type="PARAM_VALUE", blocking=True, timeout=0.2)
        if m is not None:
            names.add(m.param_id)
    assert names == set(sim.params)
    c.mav.param_set_send(1, 1, b"WPNAV_SPEED", 700.0, M.MAV_PARAM_TYPE_REAL32)
    v = c.recv_match(type="PARAM_VALUE", condition="PARAM_VALUE.param_id=='WPNAV_SPEED'", blocking=True,
                     timeout=3)
    assert v.param_value == 700.0 and sim.copter.speed == 7.0
    c.mav.param_request_read_send(1, 1, b"RTL_ALT", -1)
    assert c.recv_match(type="PARAM_VALUE", condition="PARAM_VALUE.param_id=='RTL_ALT'", blocking=True,
                        timeout=3).param_value == 1500.0
    c.mav.timesync_send(0, 12345)
    ts = c.recv_match(type="TIMESYNC", blocking=True, timeout=3)
    assert ts.ts1 == 12345 and ts.tc1 > 0


def test_gcs_failsafe_rtl_when_heartbeats_stop() -> None:
    sim = make_sim(gcs_timeout_s=0.6)
    c = client(sim)
    try:
        c.mav.heartbeat_send(M.MAV_TYPE_GCS, M.MAV_AUTOPILOT_INVALID, 0, 0, 0)
        airborne(sim, c)
        c.mav.heartbeat_send(M.MAV_TYPE_GCS, M.MAV_AUTOPILOT_INVALID, 0, 0, 0)
        assert sim.mode == GUIDED
        assert wait_for(lambda: sim.mode == RTL, 3)
        assert sim.copter.failsafe == "gcs" and any("GCS Failsafe" in t for t in sim.statustexts)
    finally:
        c.close()
        sim.stop()


def test_malformed_and_unknown_are_counted_not_fatal(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    c.write(b"\xfd\x09\x00\x00\x00\xff\x00\x77\x77\x00" + bytes(range(40)))  # unknown id 0x777700
    c.write(b"garbage that is not mavlink at all \xfe\x05\x00" * 20)
    bad = bytearray(c.mav.command_long_encode(1, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0).pack(c.mav))
    bad[-1] ^= 0xFF  # CRC broken
    c.write(bytes(bad))
    assert wait_for(lambda: sim.hub.stats.bad_data + sim.hub.stats.unknown >= 2)
    assert not sim.armed
    assert cmd(c, M.MAV_CMD_DO_CHANGE_SPEED, 1, 5.0, -1) == M.MAV_RESULT_ACCEPTED  # still alive


def test_signing_refuses_unsigned_commands() -> None:
    from uavmap.vehicle.signing import signing_key_bytes

    sim = make_sim(signing_key="s3cret", prearm_s=0.0)
    key = signing_key_bytes("s3cret")
    unsigned, signed = client(sim), client(sim, key)
    try:
        assert cmd(unsigned, M.MAV_CMD_COMPONENT_ARM_DISARM, 1) == M.MAV_RESULT_DENIED
        assert not sim.armed and sim.hub.stats.unsigned_refused >= 1
        assert cmd(signed, M.MAV_CMD_COMPONENT_ARM_DISARM, 1) == M.MAV_RESULT_ACCEPTED
        assert sim.armed
    finally:
        unsigned.close()
        signed.close()
        sim.stop()


def test_loss_is_injected_both_ways() -> None:
    sim = make_sim(loss=0.3, seed=1)
    c = client(sim)
    try:
        results = [cmd(c, M.MAV_CMD_DO_CHANGE_SPEED, 1, 5.0, -1, timeout=0.3) for _ in range(40)]
        ok = sum(r == M.MAV_RESULT_ACCEPTED for r in results)
        assert 8 <= ok <= 36  # about 0.7 x 0.7 of them
        st = sim.hub.stats
        assert st.rx_lost > 0 and st.tx_lost > 0
    finally:
        c.close()
        sim.stop()


def test_commands_are_acknowledged_in_order(link: tuple[MavlinkSim, Any]) -> None:
    """Every command gets its ACK (the round-trip time is measured by ``uavmap bench mavlink``)."""
    _sim, c = link
    for _ in range(100):
        assert cmd(c, M.MAV_CMD_DO_CHANGE_SPEED, 1, 5.0, -1) == M.MAV_RESULT_ACCEPTED


def test_speedup_runs_faster_than_real_time(link: tuple[MavlinkSim, Any]) -> None:
    sim, _c = link
    t0, s0 = time.monotonic(), sim.t_sim
    time.sleep(0.5)
    assert (sim.t_sim - s0) / (time.monotonic() - t0) == pytest.approx(20.0, rel=0.15)


def test_like_ardupilot_silent_until_asked_and_no_position_before_the_origin() -> None:
    sim = make_sim(speedup=2.0, prearm_s=4.0)  # EKF origin at 2 s simulated = 1 s of wall time
    c = client(sim)
    try:
        kinds = set()
        end = time.monotonic() + 0.4
        while time.monotonic() < end:
            msg = c.recv_match(blocking=True, timeout=0.05)
            if msg is not None:
                kinds.add(msg.get_type())
        assert kinds <= {"HEARTBEAT", "STATUSTEXT"}  # nothing streams before a client asks
        assert cmd(c, M.MAV_CMD_REQUEST_MESSAGE, M.MAVLINK_MSG_ID_HOME_POSITION) == M.MAV_RESULT_FAILED
        c.mav.request_data_stream_send(1, 1, M.MAV_DATA_STREAM_ALL, 10, 1)
        early = c.recv_match(type="GLOBAL_POSITION_INT", blocking=True, timeout=2.0)
        assert early is not None and early.lat == 0 and early.lon == 0 and sim.t_sim < 2.0
        origin = c.recv_match(type="GPS_GLOBAL_ORIGIN", blocking=True, timeout=5.0)
        assert origin is not None and origin.latitude == round(sim.cfg.home_lat * 1e7)
        home = c.recv_match(type="HOME_POSITION", blocking=True, timeout=2.0)
        assert home is not None and abs(home.latitude / 1e7 - sim.cfg.home_lat) < 1e-6
        late = c.recv_match(type="GLOBAL_POSITION_INT", blocking=True, timeout=2.0)
        assert late is not None and late.lat != 0 and sim.t_sim >= 2.0
    finally:
        c.close()
        sim.stop()


def test_home_is_where_it_armed_and_rtl_returns_there(link: tuple[MavlinkSim, Any]) -> None:
    sim, c = link
    airborne(sim, c, alt=5.0)
    lat, lon = sim.geo.to_wgs84(20.0, 0.0)  # 20 m east of where it booted
    c.mav.set_position_target_global_int_send(0, 1, 1, M.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, 0x0FF8,
                                              int(lat * 1e7), int(lon * 1e7), 5.0, 0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: abs(sim.pos[0] - 20.0) < 0.1)
    assert cmd(c, M.MAV_CMD_NAV_LAND) == M.MAV_RESULT_ACCEPTED
    assert wait_for(lambda: sim.landed and not sim.armed, 15.0)
    airborne(sim, c, alt=5.0)  # armed again over there: that is home now
    assert sim.copter.home is not None and abs(sim.copter.home[0] - 20.0) < 0.1
    lat, lon = sim.geo.to_wgs84(20.0, 12.0)
    c.mav.set_position_target_global_int_send(0, 1, 1, M.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, 0x0FF8,
                                              int(lat * 1e7), int(lon * 1e7), 5.0, 0, 0, 0, 0, 0, 0, 0, 0)
    assert wait_for(lambda: abs(sim.pos[1] - 12.0) < 0.1)
    assert cmd(c, M.MAV_CMD_NAV_RETURN_TO_LAUNCH) == M.MAV_RESULT_ACCEPTED
    assert wait_for(lambda: sim.landed and not sim.armed, 20.0)
    assert abs(sim.pos[0] - 20.0) < 0.1 and abs(sim.pos[1]) < 0.1

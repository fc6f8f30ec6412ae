"""Telemetry: what the autopilot sends, at the rates clients ask for.

HEARTBEAT goes out at 1 Hz (at once to a new client); nothing else is streamed until a client
asks (REQUEST_DATA_STREAM, SET_MESSAGE_INTERVAL), as in ArduPilot; AUTOPILOT_VERSION and the rest
on MAV_CMD_REQUEST_MESSAGE. HOME_POSITION and GPS_GLOBAL_ORIGIN go to everyone when they are set or
change. Messages are built from the :class:`~sims.copter.Copter`'s state: before the EKF has an
origin, GLOBAL_POSITION_INT reports 0, 0 and there is no HOME_POSITION.
"""

from __future__ import annotations

import math
from typing import Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.config import SimConfig
from sims.copter import Copter
from sims.links import LinkHub, Peer
from uavmap.field import GeoReference
from uavmap.vehicle.ardupilot import GUIDED, LAND, RTL

ON_GROUND, IN_AIR, TAKEOFF, LANDING = (mavlink.MAV_LANDED_STATE_ON_GROUND, mavlink.MAV_LANDED_STATE_IN_AIR,
                                       mavlink.MAV_LANDED_STATE_TAKEOFF, mavlink.MAV_LANDED_STATE_LANDING)
STREAMED = ("SYS_STATUS", "GPS_RAW_INT", "GLOBAL_POSITION_INT", "LOCAL_POSITION_NED", "ATTITUDE",
            "VFR_HUD", "EXTENDED_SYS_STATE", "HOME_POSITION", "WIND", "BATTERY_STATUS")
DATA_STREAMS = {
    mavlink.MAV_DATA_STREAM_EXTENDED_STATUS: ("SYS_STATUS", "GPS_RAW_INT", "EXTENDED_SYS_STATE"),
    mavlink.MAV_DATA_STREAM_POSITION: ("GLOBAL_POSITION_INT", "LOCAL_POSITION_NED"),
    mavlink.MAV_DATA_STREAM_EXTRA1: ("ATTITUDE",),
    mavlink.MAV_DATA_STREAM_EXTRA2: ("VFR_HUD",),
    mavlink.MAV_DATA_STREAM_EXTRA3: ("HOME_POSITION", "WIND", "BATTERY_STATUS"),
}
DEFAULT_RATES_HZ = {"SYS_STATUS": 2.0, "GPS_RAW_INT": 2.0, "GLOBAL_POSITION_INT": 10.0,
                    "LOCAL_POSITION_NED": 4.0, "ATTITUDE": 4.0, "VFR_HUD": 4.0,
                    "EXTENDED_SYS_STATE": 1.0, "HOME_POSITION": 0.2, "WIND": 1.0,
                    "BATTERY_STATUS": 1.0}
"""The rates SET_MESSAGE_INTERVAL with interval 0 restores (nothing streams before a request)."""
MSG_IDS = {getattr(mavlink, f"MAVLINK_MSG_ID_{n}"): n for n in STREAMED}


class Telemetry:
    """Stream rates, their schedule, and the message builder."""

    def __init__(self, cfg: SimConfig, copter: Copter, geo: GeoReference, hub: LinkHub) -> None:
        self.cfg = cfg
        self.copter = copter
        self.geo = geo
        self.hub = hub
        self.rates_hz = dict.fromkeys(DEFAULT_RATES_HZ, 0.0)
        self._next_send: dict[str, float] = {}
        self._n_peers = 0
        self._home_changes = 0

    def send_due(self, now: float) -> None:
        """Send whatever is due at wall time ``now``."""
        due = self._next_send
        if len(self.hub.peers) != self._n_peers:  # greet a new client at once
            self._n_peers = len(self.hub.peers)
            due["HEARTBEAT"] = 0.0
        if now >= due.get("HEARTBEAT", 0.0):
            due["HEARTBEAT"] = now + 1.0
            self.hub.broadcast(self.message("HEARTBEAT"))
        if self.copter.home_changes != self._home_changes:
            if self._home_changes == 0:
                self.hub.broadcast(self.message("GPS_GLOBAL_ORIGIN"))
            self._home_changes = self.copter.home_changes
            self.hub.broadcast(self.message("HOME_POSITION"))
        for name, hz in self.rates_hz.items():
            if hz <= 0 or now < due.get(name, 0.0):
                continue
            if name == "HOME_POSITION" and self.copter.home is None:
                continue
            due[name] = max(due.get(name, 0.0) + 1.0 / hz, now)
            self.hub.broadcast(self.message(name))

    def message(self, name: str) -> Any:  # noqa: C901 - one branch per message
        """The message ``name`` describing the copter now."""
        C = mavlink
        k = self.copter
        lat, lon = self.geo.to_wgs84(k.pos[0], k.pos[1])
        lat_i, lon_i = int(round(lat * 1e7)), int(round(lon * 1e7))
        amsl = self.cfg.home_amsl_m + k.pos[2]
        ve, vn, vu = k.vel
        gs = math.hypot(ve, vn)
        hdg = (math.degrees(k.yaw) + 360.0) % 360.0
        if name == "HEARTBEAT":
            base = C.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | C.MAV_MODE_FLAG_STABILIZE_ENABLED
            if k.mode == GUIDED:
                base |= C.MAV_MODE_FLAG_GUIDED_ENABLED
            if k.armed:
                base |= C.MAV_MODE_FLAG_SAFETY_ARMED
            state = C.MAV_STATE_CRITICAL if k.failsafe else (
                C.MAV_STATE_ACTIVE if k.armed else C.MAV_STATE_STANDBY)
            return C.MAVLink_heartbeat_message(C.MAV_TYPE_QUADROTOR, C.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                               base, k.mode, state, 3)
        if name == "SYS_STATUS":
            sensors = 0x3FFFFF
            volt = int((10.5 + 2.1 * k.battery_pct / 100.0) * 1000)
            st = self.hub.stats
            drop = int(10000 * st.rx_lost / max(1, st.rx_lost + st.rx_packets))
            return C.MAVLink_sys_status_message(sensors, sensors, sensors, 200, volt,
                                                1500 if k.armed else 50, int(k.battery_pct),
                                                drop, st.bad_data % 65536, 0, 0, 0, 0)
        if name == "GPS_RAW_INT":
            fix = k.gps_fix
            glat, glon = (lat_i, lon_i) if fix >= 3 else (0, 0)
            return C.MAVLink_gps_raw_int_message(int(k.t_sim * 1e6), fix, glat, glon, int(amsl * 1000),
                                                 121, 200, int(gs * 100), int(hdg * 100) % 36000, 10)
        if name == "GLOBAL_POSITION_INT":
            if not k.origin_set:  # ArduPilot: 0, 0 until the EKF has an origin
                lat_i = lon_i = 0
            return C.MAVLink_global_position_int_message(k.boot_ms, lat_i, lon_i, int(amsl * 1000),
                                                         int(k.pos[2] * 1000), int(vn * 100),
                                                         int(ve * 100), int(-vu * 100), int(hdg * 100))
        if name == "LOCAL_POSITION_NED":
            return C.MAVLink_local_position_ned_message(k.boot_ms, k.pos[1], k.pos[0], -k.pos[2],
                                                        vn, ve, -vu)
        if name == "ATTITUDE":
            yaw = math.atan2(math.sin(k.yaw), math.cos(k.yaw))
            return C.MAVLink_attitude_message(k.boot_ms, 0.0, 0.0, yaw, 0.0, 0.0, 0.0)
        if name == "VFR_HUD":
            return C.MAVLink_vfr_hud_message(gs, gs, int(hdg), 50 if k.armed else 0, amsl, vu)
        if name == "EXTENDED_SYS_STATE":
            if k.landed:
                ls = ON_GROUND
            elif k.mode == LAND or (k.mode == RTL and k.rtl_phase == "land"):
                ls = LANDING
            elif k.target is not None and k.pos[2] < k.target[2] - 0.5 and k.flown_m < 0.1:
                ls = TAKEOFF
            else:
                ls = IN_AIR
            return C.MAVLink_extended_sys_state_message(C.MAV_VTOL_STATE_UNDEFINED, ls)
        if name == "HOME_POSITION":
            hx, hy, hz = k.home if k.home is not None else (0.0, 0.0, 0.0)
            hlat, hlon = self.geo.to_wgs84(hx, hy)
            return C.MAVLink_home_position_message(int(round(hlat * 1e7)), int(round(hlon * 1e7)),
                                                   int((self.cfg.home_amsl_m + hz) * 1000), hy, hx, -hz,
                                                   [1.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0)
        if name == "WIND":  # ArduPilot's: the direction it blows from, atan2(-east, -north), -180..180
            we, wn = k.wind_estimate
            return C.MAVLink_wind_message(math.degrees(math.atan2(-we, -wn)), math.hypot(we, wn), 0.0)
        if name == "BATTERY_STATUS":  # the battery of SIM_BATT_M metres holds BATT_CAPACITY mAh
            cap = self.copter.params.get("BATT_CAPACITY", 0.0)
            used = int(k.battery_used_m / self.cfg.battery_m * cap) if cap > 0 else -1
            volt = int((10.5 + 2.1 * k.battery_pct / 100.0) * 1000)
            return C.MAVLink_battery_status_message(0, C.MAV_BATTERY_FUNCTION_ALL, C.MAV_BATTERY_TYPE_LIPO,
                                                    32767, [volt] + [65535] * 9, 1500 if k.armed else 50,
                                                    used, -1, int(k.battery_pct))
        if name == "GPS_GLOBAL_ORIGIN":
            return C.MAVLink_gps_global_origin_message(int(round(self.cfg.home_lat * 1e7)),
                                                       int(round(self.cfg.home_lon * 1e7)),
                                                       int(self.cfg.home_amsl_m * 1000))
        if name == "AUTOPILOT_VERSION":
            caps = (C.MAV_PROTOCOL_CAPABILITY_MISSION_FLOAT | C.MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT
                    | C.MAV_PROTOCOL_CAPABILITY_MISSION_INT | C.MAV_PROTOCOL_CAPABILITY_COMMAND_INT
                    | C.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_GLOBAL_INT
                    | C.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_LOCAL_NED
                    | C.MAV_PROTOCOL_CAPABILITY_MAVLINK2 | C.MAV_PROTOCOL_CAPABILITY_MISSION_FENCE
                    | C.MAV_PROTOCOL_CAPABILITY_MISSION_RALLY)
            version = (4 << 24) | (5 << 16) | (0 << 8) | 255
            return C.MAVLink_autopilot_version_message(caps, version, 0, 0, 0, [0] * 8, [0] * 8, [0] * 8,
                                                       0x1209, 0x5740, 0x5541564D4150)
        raise KeyError(name)

    def send_once(self, peer: Peer, msg_id: int) -> int:
        """MAV_CMD_REQUEST_MESSAGE: send one message now; a MAV_RESULT."""
        names = {mavlink.MAVLINK_MSG_ID_HEARTBEAT: "HEARTBEAT",
                 mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION: "AUTOPILOT_VERSION",
                 mavlink.MAVLINK_MSG_ID_GPS_GLOBAL_ORIGIN: "GPS_GLOBAL_ORIGIN", **MSG_IDS}
        if msg_id not in names:
            return mavlink.MAV_RESULT_UNSUPPORTED
        if names[msg_id] in ("HOME_POSITION", "GPS_GLOBAL_ORIGIN") and self.copter.home is None:
            return mavlink.MAV_RESULT_FAILED  # not set yet
        peer.send(self.message(names[msg_id]))
        return mavlink.MAV_RESULT_ACCEPTED

    def set_interval(self, msg_id: int, interval_us: float) -> int:
        """MAV_CMD_SET_MESSAGE_INTERVAL: -1 stops, 0 restores the default; a MAV_RESULT."""
        if msg_id not in MSG_IDS:
            return mavlink.MAV_RESULT_UNSUPPORTED
        name = MSG_IDS[msg_id]
        if interval_us < 0:
            self.rates_hz[name] = 0.0
        elif interval_us == 0:
            self.rates_hz[name] = DEFAULT_RATES_HZ[name]
        else:
            self.rates_hz[name] = min(1e6 / interval_us, 200.0)
        self._next_send.pop(name, None)
        return mavlink.MAV_RESULT_ACCEPTED

    def on_request_data_stream(self, peer: Peer, m: Any) -> None:
        """REQUEST_DATA_STREAM: set (or stop) the rate of a stream group, or of all of them."""
        ids = list(DATA_STREAMS) if m.req_stream_id == mavlink.MAV_DATA_STREAM_ALL else [m.req_stream_id]
        for sid in ids:
            for name in DATA_STREAMS.get(sid, ()):
                rate = float(m.req_message_rate) if m.start_stop else 0.0
                self.rates_hz[name] = min(rate, 200.0) if name != "HOME_POSITION" else min(rate, 1.0)
                self._next_send.pop(name, None)

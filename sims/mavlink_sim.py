"""A MAVLink autopilot simulator with ArduCopter GUIDED semantics.

No ArduPilot or PX4 SITL binary can be installed here, so this module plays one: a quadrotor that
speaks MAVLink 2 (pymavlink), flies a simple kinematic model and follows ArduPilot's conventions
closely enough that the executor's :class:`uavmap.mavlink_vehicle.MavlinkVehicle`, mavsdk and
MAVProxy all fly it, and a user can point the same executor at a real SITL instead.

What it does, as ArduCopter does it
-----------------------------------
- HEARTBEAT (quadrotor, ArduPilot autopilot, armed flag, custom mode) at 1 Hz; SYS_STATUS,
  GPS_RAW_INT, GLOBAL_POSITION_INT, LOCAL_POSITION_NED, ATTITUDE, VFR_HUD, EXTENDED_SYS_STATE,
  HOME_POSITION streamed at rates REQUEST_DATA_STREAM and SET_MESSAGE_INTERVAL set;
  AUTOPILOT_VERSION (MISSION_INT capability) on request.
- Modes by SET_MODE or MAV_CMD_DO_SET_MODE: STABILIZE 0, GUIDED 4, LOITER 5, RTL 6, LAND 9.
- Arming is refused with a ``PreArm:`` STATUSTEXT for ``prearm_s`` seconds after boot (the EKF
  settling), unless forced (param2 = 21196). NAV_TAKEOFF only when armed, in GUIDED, on the ground.
- SET_POSITION_TARGET_GLOBAL_INT / _LOCAL_NED (type_mask bits are *ignore* bits), DO_REPOSITION,
  MISSION_ITEM(_INT) with ``current = 2`` (a guided waypoint), all ignored outside GUIDED;
  NAV_RETURN_TO_LAUNCH, NAV_LAND, DO_CHANGE_SPEED.
- The mission protocol both ways (answering MISSION_COUNT with MISSION_REQUEST like ArduPilot, or
  MISSION_REQUEST_INT once a peer has sent MISSION_ITEM_INT), PARAM_REQUEST_LIST/READ/SET, TIMESYNC.
- GCS failsafe: armed in GUIDED and no GCS heartbeat for ``FS_GCS_TIMEOUT`` seconds -> RTL.
- A battery that drains with distance flown and time in the air; empty -> LAND.
- Injected packet loss both ways, a link cut, MAVLink2 signing (unsigned commands refused),
  malformed and unknown packets counted and ignored.

Time
----
Flight physics, battery and the boot-time PreArm run on a *simulated* clock that runs ``speedup``
times faster than the wall clock. Link timers (our heartbeat and stream rates, the GCS failsafe
timeout) run on the wall clock, so a real GCS heartbeating at 1 Hz keeps the link alive at any
speedup.

The simulator knows where home is and nothing of fields, beliefs or plans.

Examples
--------
>>> sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], speedup=10.0))
>>> sim.start_thread()
>>> sim.bound[0].startswith("tcpin:127.0.0.1:")
True
>>> sim.stop()
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.mavlink_args import add_sim_arguments
from sims.mavlink_links import LinkHub, Peer
from uavmap.field import GeoReference
from uavmap.mavlink_signing import signing_key_bytes

STABILIZE, AUTO, GUIDED, LOITER, RTL, LAND = 0, 3, 4, 5, 6, 9
MODE_NAMES = {STABILIZE: "STABILIZE", GUIDED: "GUIDED", LOITER: "LOITER", RTL: "RTL", LAND: "LAND"}
FORCE_MAGIC = 21196
"""param2 of MAV_CMD_COMPONENT_ARM_DISARM that skips the pre-arm checks (ArduPilot)."""

ARMABLE_MODES = (STABILIZE, GUIDED, LOITER)
ON_GROUND, IN_AIR, TAKEOFF, LANDING = (mavlink.MAV_LANDED_STATE_ON_GROUND, mavlink.MAV_LANDED_STATE_IN_AIR,
                                       mavlink.MAV_LANDED_STATE_TAKEOFF, mavlink.MAV_LANDED_STATE_LANDING)
STREAMED = ("SYS_STATUS", "GPS_RAW_INT", "GLOBAL_POSITION_INT", "LOCAL_POSITION_NED", "ATTITUDE",
            "VFR_HUD", "EXTENDED_SYS_STATE", "HOME_POSITION")
DATA_STREAMS = {
    mavlink.MAV_DATA_STREAM_EXTENDED_STATUS: ("SYS_STATUS", "GPS_RAW_INT", "EXTENDED_SYS_STATE"),
    mavlink.MAV_DATA_STREAM_POSITION: ("GLOBAL_POSITION_INT", "LOCAL_POSITION_NED"),
    mavlink.MAV_DATA_STREAM_EXTRA1: ("ATTITUDE",),
    mavlink.MAV_DATA_STREAM_EXTRA2: ("VFR_HUD",),
    mavlink.MAV_DATA_STREAM_EXTRA3: ("HOME_POSITION",),
}
DEFAULT_RATES_HZ = {"SYS_STATUS": 2.0, "GPS_RAW_INT": 2.0, "GLOBAL_POSITION_INT": 10.0,
                    "LOCAL_POSITION_NED": 4.0, "ATTITUDE": 4.0, "VFR_HUD": 4.0,
                    "EXTENDED_SYS_STATE": 1.0, "HOME_POSITION": 0.2}
UNSIGNED_ALLOWED = ("RADIO_STATUS", "RADIO")
"""What ArduPilot still takes unsigned once signing is on."""

POS_IGNORE = 0b111
VEL_IGNORE = 0b111 << 3


@dataclass
class SimConfig:
    """Everything the simulator is told at start.

    Parameters
    ----------
    home_lat, home_lon : float
        Take-off point, WGS84 degrees.
    home_amsl_m : float
        Ground altitude above mean sea level at home.
    speed_mps, climb_mps, descent_mps, land_mps : float
        Cruise speed (WPNAV_SPEED), climb and descent rates, final landing speed.
    rtl_alt_m : float
        RTL climbs to this height above home first if lower (RTL_ALT).
    speedup : float
        Simulated seconds per wall second.
    prearm_s : float
        Simulated seconds after boot during which arming is refused with ``PreArm:``.
    gcs_timeout_s : float
        Wall seconds without a GCS heartbeat before the GCS failsafe (FS_GCS_TIMEOUT).
    battery_m : float
        Battery capacity in metres of flight.
    hover_mps : float
        Metres-equivalent of battery per simulated second in the air (hover cost).
    loss : float
        Packet loss probability, each direction.
    signing_key : str or bytes, optional
        Passphrase or 32-byte key: the simulator signs and refuses unsigned commands.
    endpoints : list of str
        Where to listen and send (see :class:`sims.mavlink_links.LinkHub`).
    record_path : str, optional
        JSON-lines file where every received position target is appended.
    """

    home_lat: float = 43.5296
    home_lon: float = 1.4990
    home_amsl_m: float = 150.0
    speed_mps: float = 5.0
    climb_mps: float = 2.5
    descent_mps: float = 1.5
    land_mps: float = 0.5
    rtl_alt_m: float = 15.0
    speedup: float = 1.0
    prearm_s: float = 3.0
    gcs_timeout_s: float = 5.0
    battery_m: float = 20_000.0
    hover_mps: float = 0.5
    loss: float = 0.0
    seed: int = 0
    signing_key: str | bytes | None = None
    endpoints: list[str] = field(default_factory=lambda: ["tcpin:127.0.0.1:5760", "udpout:127.0.0.1:14550"])
    record_path: str | None = None
    sysid: int = 1
    compid: int = 1


@dataclass
class TargetRecord:
    """One position target as received: where it pointed, and whether it was obeyed."""

    t_sim: float
    kind: str
    lat: float
    lon: float
    alt_rel: float
    accepted: bool


@dataclass
class _Upload:
    """A mission upload in progress on one peer."""

    peer: Peer
    count: int
    mission_type: int
    items: list[Any]
    next_seq: int = 0
    last_request: float = 0.0
    tries: int = 0


class MavlinkSim:
    """The simulated autopilot: state, message handlers and the loop that runs them.

    Parameters
    ----------
    config : SimConfig
        See :class:`SimConfig`.

    Attributes
    ----------
    targets : list of TargetRecord
        Every position target received (also the ignored ones), for geofence checks.
    counters : dict
        Handled, ignored and refused message counts, by reason.
    """

    def __init__(self, config: SimConfig) -> None:
        self.cfg = config
        key = None if config.signing_key in (None, "") else signing_key_bytes(config.signing_key)
        self.hub = LinkHub(config.endpoints, loss=config.loss, seed=config.seed, secret_key=key,
                           sysid=config.sysid, compid=config.compid)
        self.geo = GeoReference(config.home_lat, config.home_lon, 0.0, 0.0)
        self.lock = threading.RLock()
        self.targets: list[TargetRecord] = []
        self.counters: dict[str, int] = {}
        self.statustexts: list[str] = []
        self._record = open(config.record_path, "a") if config.record_path else None
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        # vehicle state, local metres: east (x), north (y), up (z) from home
        self.t_sim = 0.0
        self.mode = STABILIZE
        self.armed = False
        self.pos = [0.0, 0.0, 0.0]
        self.vel = [0.0, 0.0, 0.0]
        self.yaw = 0.0
        self.target: tuple[float, float, float] | None = None
        self.vel_target: tuple[float, float, float, float] | None = None  # vx, vy, vz, until t_sim
        self.landed = True
        self.rtl_phase = ""
        self.speed = config.speed_mps
        self.flown_m = 0.0
        self.battery_used_m = 0.0
        self.failsafe = ""
        self.last_gcs_heartbeat: float | None = None
        self.params = self._default_params()
        self.rates_hz = dict(DEFAULT_RATES_HZ)
        self._next_send: dict[str, float] = {}
        self.mission: dict[int, list[Any]] = {0: [], 1: [], 2: []}
        self._upload: _Upload | None = None
        self._prearm_told = False
        self._n_peers = 0
        self._wall0 = time.monotonic()
        self._wall_last = self._wall0
        self._handlers: dict[str, Callable[[Peer, Any], None]] = {
            "HEARTBEAT": self._on_heartbeat,
            "COMMAND_LONG": self._on_command_long,
            "COMMAND_INT": self._on_command_int,
            "SET_MODE": self._on_set_mode,
            "SET_POSITION_TARGET_GLOBAL_INT": self._on_target_global,
            "SET_POSITION_TARGET_LOCAL_NED": self._on_target_local,
            "REQUEST_DATA_STREAM": self._on_request_data_stream,
            "PARAM_REQUEST_LIST": self._on_param_list,
            "PARAM_REQUEST_READ": self._on_param_read,
            "PARAM_SET": self._on_param_set,
            "TIMESYNC": self._on_timesync,
            "MISSION_COUNT": self._on_mission_count,
            "MISSION_ITEM": self._on_mission_item,
            "MISSION_ITEM_INT": self._on_mission_item,
            "MISSION_REQUEST_LIST": self._on_mission_request_list,
            "MISSION_REQUEST": self._on_mission_request,
            "MISSION_REQUEST_INT": self._on_mission_request,
            "MISSION_CLEAR_ALL": self._on_mission_clear,
            "MISSION_ACK": self._on_ignore,
            "MISSION_SET_CURRENT": self._on_ignore,
            "SYSTEM_TIME": self._on_ignore,
        }

    # ------------------------------------------------------------------ properties
    @property
    def bound(self) -> list[str]:
        """The endpoints actually bound (port 0 resolved)."""
        return self.hub.bound

    @property
    def port(self) -> int:
        """The TCP port of the first ``tcpin`` endpoint."""
        for b in self.bound:
            if b.startswith("tcpin:"):
                return int(b.rsplit(":", 1)[1])
        raise ValueError("no tcpin endpoint")

    @property
    def battery_pct(self) -> float:
        """Battery remaining, percent."""
        return max(0.0, 100.0 * (1.0 - self.battery_used_m / self.cfg.battery_m))

    @property
    def boot_ms(self) -> int:
        """Simulated milliseconds since boot."""
        return int(self.t_sim * 1000) & 0xFFFFFFFF

    def count(self, key: str) -> None:
        """Add one to a counter."""
        self.counters[key] = self.counters.get(key, 0) + 1

    def stats(self) -> dict[str, Any]:
        """Counters of links and handlers, with the achieved speedup."""
        wall = max(time.monotonic() - self._wall0, 1e-9)
        return {**self.hub.stats.as_dict(), **self.counters, "t_sim": self.t_sim, "t_wall": wall,
                "speedup_achieved": self.t_sim / wall, "targets": len(self.targets)}

    def _default_params(self) -> dict[str, float]:
        c = self.cfg
        return {"SYSID_THISMAV": float(c.sysid), "SYSID_MYGCS": 255.0, "FRAME_CLASS": 1.0,
                "WPNAV_SPEED": c.speed_mps * 100, "WPNAV_SPEED_UP": c.climb_mps * 100,
                "WPNAV_SPEED_DN": c.descent_mps * 100, "LAND_SPEED": c.land_mps * 100,
                "RTL_ALT": c.rtl_alt_m * 100, "FS_GCS_ENABLE": 1.0, "FS_GCS_TIMEOUT": c.gcs_timeout_s,
                "BATT_CAPACITY": 5200.0, "PILOT_TKOFF_ALT": 0.0, "ARMING_CHECK": 1.0,
                "SIM_SPEEDUP": c.speedup, "SIM_BATT_M": c.battery_m, "SIM_HOVER_MPS": c.hover_mps}

    # ------------------------------------------------------------------ running
    def start_thread(self) -> None:
        """Run the loop in a daemon thread (in-process tests and benchmarks)."""
        self._thread = threading.Thread(target=self.run, name="mavlink-sim", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Stop the loop and close every socket."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        self.hub.close()
        if self._record is not None:
            self._record.close()
            self._record = None

    def run(self, until: Callable[[], bool] | None = None) -> None:
        """The loop: read links, step the model, send what is due; until stopped."""
        self._statustext(mavlink.MAV_SEVERITY_INFO, "ArduCopter V4.5.0 (uavmap sim)")
        while not self._stop.is_set() and not (until and until()):
            for peer, msg in self.hub.poll(0.002):
                with self.lock:
                    self._dispatch(peer, msg)
            with self.lock:
                self.tick()

    def tick(self) -> None:
        """Advance simulated time to now and do everything that is due."""
        now = time.monotonic()
        dt = (now - self._wall_last) * self.cfg.speedup
        self._wall_last = now
        while dt > 1e-9:
            step = min(dt, 0.05)
            self._step(step)
            dt -= step
        self._failsafes(now)
        self._upload_timeouts(now)
        self._send_due(now)

    # ------------------------------------------------------------------ dispatch
    def _dispatch(self, peer: Peer, msg: Any) -> None:
        kind = msg.get_type()
        if self.hub.secret_key is not None and not getattr(msg, "_signed", False) \
                and kind not in UNSIGNED_ALLOWED:
            self.hub.stats.unsigned_refused += 1
            if kind in ("COMMAND_LONG", "COMMAND_INT"):
                peer.send(mavlink.MAVLink_command_ack_message(msg.command, mavlink.MAV_RESULT_DENIED))
                self._statustext(mavlink.MAV_SEVERITY_WARNING, "Unsigned command refused: signing on")
            return
        target_sys = getattr(msg, "target_system", None)
        if target_sys not in (None, 0, self.cfg.sysid):
            self.count("other_target")
            return
        peer.extra["src"] = (msg.get_srcSystem(), msg.get_srcComponent())
        handler = self._handlers.get(kind)
        if handler is None:
            self.count("unhandled")
            return
        try:
            handler(peer, msg)
        except Exception:  # a malformed field value must never take the simulator down
            self.count("handler_errors")

    def _on_ignore(self, peer: Peer, msg: Any) -> None:
        pass

    def _on_heartbeat(self, peer: Peer, msg: Any) -> None:
        if msg.get_srcSystem() != self.cfg.sysid:
            self.last_gcs_heartbeat = time.monotonic()

    def _ack(self, peer: Peer, command: int, result: int) -> None:
        src = peer.extra.get("src", (0, 0))
        peer.send(mavlink.MAVLink_command_ack_message(command, result, 0, 0, src[0], src[1]))

    # ------------------------------------------------------------------ commands
    def _on_command_long(self, peer: Peer, m: Any) -> None:
        p = (m.param1, m.param2, m.param3, m.param4, m.param5, m.param6, m.param7)
        self._command(peer, m.command, p, mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT, False)

    def _on_command_int(self, peer: Peer, m: Any) -> None:
        p = (m.param1, m.param2, m.param3, m.param4, m.x / 1e7, m.y / 1e7, m.z)
        self._command(peer, m.command, p, m.frame, True)

    def _command(self, peer: Peer, cmd: int, p: tuple[float, ...], frame: int, is_int: bool) -> None:
        C = mavlink
        self.count(f"cmd_{cmd}")
        if cmd == C.MAV_CMD_COMPONENT_ARM_DISARM:
            self._ack(peer, cmd, self._arm(p[0] > 0.5, int(round(p[1])) == FORCE_MAGIC))
        elif cmd == C.MAV_CMD_DO_SET_MODE:
            self._ack(peer, cmd, self._set_mode(int(p[1])) if int(p[0]) & 1 else C.MAV_RESULT_DENIED)
        elif cmd == C.MAV_CMD_NAV_TAKEOFF:
            self._ack(peer, cmd, self._takeoff(p[6]))
        elif cmd == C.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            self._ack(peer, cmd, self._set_mode(RTL))
        elif cmd == C.MAV_CMD_NAV_LAND:
            self._ack(peer, cmd, self._set_mode(LAND))
        elif cmd == C.MAV_CMD_DO_CHANGE_SPEED:
            ok = p[1] > 0
            if ok:
                self.speed = float(p[1])
            self._ack(peer, cmd, C.MAV_RESULT_ACCEPTED if ok else C.MAV_RESULT_FAILED)
        elif cmd == C.MAV_CMD_DO_REPOSITION:
            self._ack(peer, cmd, self._reposition(p, frame, is_int))
        elif cmd == C.MAV_CMD_SET_MESSAGE_INTERVAL:
            self._ack(peer, cmd, self._set_interval(int(p[0]), p[1]))
        elif cmd == C.MAV_CMD_REQUEST_MESSAGE:
            self._ack(peer, cmd, self._send_once(peer, int(p[0])))
        elif cmd == C.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
            self._ack(peer, cmd, self._send_once(peer, C.MAVLINK_MSG_ID_AUTOPILOT_VERSION))
        elif cmd == C.MAV_CMD_GET_HOME_POSITION:
            self._ack(peer, cmd, self._send_once(peer, C.MAVLINK_MSG_ID_HOME_POSITION))
        elif cmd == C.MAV_CMD_REQUEST_PROTOCOL_VERSION:
            self._ack(peer, cmd, C.MAV_RESULT_UNSUPPORTED)
        else:
            self.count("unsupported_command")
            self._ack(peer, cmd, C.MAV_RESULT_UNSUPPORTED)

    def _arm(self, arm: bool, force: bool) -> int:
        if not arm:
            if not self.landed and not force:
                self._statustext(mavlink.MAV_SEVERITY_CRITICAL, "Disarm: vehicle is flying")
                return mavlink.MAV_RESULT_FAILED
            self._disarm()
            return mavlink.MAV_RESULT_ACCEPTED
        if self.armed:
            return mavlink.MAV_RESULT_ACCEPTED
        reason = self._prearm_failure()
        if reason and not force:
            self._statustext(mavlink.MAV_SEVERITY_CRITICAL, f"PreArm: {reason}")
            return mavlink.MAV_RESULT_FAILED
        if self.mode not in ARMABLE_MODES:
            self._statustext(mavlink.MAV_SEVERITY_CRITICAL, "Arm: Mode not armable")
            return mavlink.MAV_RESULT_FAILED
        self.armed = True
        self.failsafe = ""
        self._statustext(mavlink.MAV_SEVERITY_INFO, "Arming motors")
        return mavlink.MAV_RESULT_ACCEPTED

    def _prearm_failure(self) -> str:
        if self.params.get("ARMING_CHECK", 1.0) == 0:
            return ""
        if self.t_sim < self.cfg.prearm_s:
            return "EKF3 waiting for GPS config data" if self.t_sim < self.cfg.prearm_s / 2 \
                else "AHRS: EKF3 not started"
        if self.battery_pct < 10:
            return "Battery below minimum arming capacity"
        return ""

    def _disarm(self) -> None:
        if self.armed:
            self._statustext(mavlink.MAV_SEVERITY_INFO, "Disarming motors")
        self.armed = False
        self.target = None
        self.vel_target = None
        self.rtl_phase = ""

    def _set_mode(self, mode: int) -> int:
        if mode not in MODE_NAMES:
            self._statustext(mavlink.MAV_SEVERITY_WARNING, f"Mode change to {mode} failed: unsupported")
            return mavlink.MAV_RESULT_FAILED
        if mode != self.mode:
            self.mode = mode
            self.target = None if mode != GUIDED else self._hold_point()
            self.vel_target = None
            self.rtl_phase = "climb" if mode == RTL else ""
            if mode in (LOITER, STABILIZE) and not self.landed:
                self.target = self._hold_point()
        return mavlink.MAV_RESULT_ACCEPTED

    def _hold_point(self) -> tuple[float, float, float] | None:
        return None if self.landed else (self.pos[0], self.pos[1], self.pos[2])

    def _takeoff(self, alt: float) -> int:
        if not (self.armed and self.mode == GUIDED and self.landed) or not alt > 0:
            return mavlink.MAV_RESULT_FAILED
        self.landed = False
        self.target = (self.pos[0], self.pos[1], float(alt))
        self._statustext(mavlink.MAV_SEVERITY_INFO, f"Takeoff to {alt:.1f} m")
        return mavlink.MAV_RESULT_ACCEPTED

    def _reposition(self, p: tuple[float, ...], frame: int, is_int: bool) -> int:
        lat, lon, alt = p[4], p[5], p[6]
        if not (math.isfinite(lat) and math.isfinite(lon)):
            return mavlink.MAV_RESULT_DENIED
        if self.mode != GUIDED and self.armed and not self.landed:
            self._set_mode(GUIDED)  # ArduCopter switches to GUIDED for DO_REPOSITION when flying
        rel = self._relative_alt(frame, alt)
        ok = self._accept_global("DO_REPOSITION", lat, lon, rel)
        if ok and p[0] > 0:
            self.speed = float(p[0])
        return mavlink.MAV_RESULT_ACCEPTED if ok else mavlink.MAV_RESULT_FAILED

    def _relative_alt(self, frame: int, alt: float) -> float:
        if frame in (mavlink.MAV_FRAME_GLOBAL, mavlink.MAV_FRAME_GLOBAL_INT):
            return float(alt) - self.cfg.home_amsl_m
        return float(alt)

    # ------------------------------------------------------------------ position targets
    def _accept_global(self, kind: str, lat: float, lon: float, rel_alt: float | None) -> bool:
        ok = self.mode == GUIDED and self.armed and not self.landed
        alt = self.pos[2] if rel_alt is None else rel_alt
        self._record_target(kind, lat, lon, alt, ok)
        if ok:
            x, y = self.geo.from_wgs84(lat, lon)
            self.target = (x, y, alt)
            self.vel_target = None
        else:
            self.count("targets_ignored")
        return ok

    def _record_target(self, kind: str, lat: float, lon: float, alt: float, ok: bool) -> None:
        rec = TargetRecord(self.t_sim, kind, float(lat), float(lon), float(alt), ok)
        self.targets.append(rec)
        if self._record is not None:
            self._record.write(json.dumps(rec.__dict__) + "\n")
            self._record.flush()

    def _on_target_global(self, peer: Peer, m: Any) -> None:
        mask = m.type_mask
        if mask & POS_IGNORE != POS_IGNORE:
            rel = None if mask & 0b100 else self._relative_alt(m.coordinate_frame, m.alt)
            self._accept_global("SET_POSITION_TARGET_GLOBAL_INT", m.lat_int / 1e7, m.lon_int / 1e7, rel)
        elif mask & VEL_IGNORE != VEL_IGNORE:
            self._velocity(m.vx, m.vy, m.vz)
        else:
            self.count("targets_empty")

    def _on_target_local(self, peer: Peer, m: Any) -> None:
        mask = m.type_mask
        frame = m.coordinate_frame
        if mask & POS_IGNORE != POS_IGNORE:
            north, east, up = m.x, m.y, -m.z
            if frame in (mavlink.MAV_FRAME_BODY_NED, mavlink.MAV_FRAME_BODY_OFFSET_NED):
                c, s = math.cos(self.yaw), math.sin(self.yaw)
                north, east = north * c - east * s, north * s + east * c
            if frame in (mavlink.MAV_FRAME_LOCAL_OFFSET_NED, mavlink.MAV_FRAME_BODY_NED,
                         mavlink.MAV_FRAME_BODY_OFFSET_NED):
                east, north, up = self.pos[0] + east, self.pos[1] + north, self.pos[2] + up
            alt = None if mask & 0b100 else up
            lat, lon = self.geo.to_wgs84(east, north)
            self._accept_global("SET_POSITION_TARGET_LOCAL_NED", lat, lon, alt)
        elif mask & VEL_IGNORE != VEL_IGNORE:
            self._velocity(m.vx, m.vy, m.vz)
        else:
            self.count("targets_empty")

    def _velocity(self, vn: float, ve: float, vd: float) -> None:
        if self.mode == GUIDED and self.armed and not self.landed:
            self.vel_target = (float(ve), float(vn), -float(vd), self.t_sim + 3.0)  # 3 s timeout
        else:
            self.count("targets_ignored")

    # ------------------------------------------------------------------ physics
    def _step(self, dt: float) -> None:
        self.t_sim += dt
        if not self._prearm_told and self.t_sim > 0.2 and self.t_sim < self.cfg.prearm_s:
            self._prearm_told = True
            self._statustext(mavlink.MAV_SEVERITY_CRITICAL, f"PreArm: {self._prearm_failure()}")
        if not self.armed or self.landed:
            self.vel = [0.0, 0.0, 0.0]
            return
        if self.mode == LAND:
            self._move_to((self.pos[0], self.pos[1], 0.0), dt, self.cfg.land_mps)
        elif self.mode == RTL:
            self._rtl_step(dt)
        elif self.vel_target is not None and self.t_sim < self.vel_target[3]:
            vx, vy, vz, _ = self.vel_target
            self._advance(vx * dt, vy * dt, vz * dt, dt)
        elif self.target is not None:
            self._move_to(self.target, dt)
        else:
            self.vel = [0.0, 0.0, 0.0]
        self.battery_used_m += self.cfg.hover_mps * dt
        if self.pos[2] <= 0.0 and self.mode in (LAND, RTL) and self.rtl_phase in ("", "land"):
            self.pos[2] = 0.0
            self.landed = True
            self._statustext(mavlink.MAV_SEVERITY_INFO, "Land complete")
            self._disarm()
        if self.battery_pct <= 0 and self.mode != LAND and not self.landed:
            self.failsafe = "battery"
            self._statustext(mavlink.MAV_SEVERITY_CRITICAL, "Battery failsafe: LAND")
            self._set_mode(LAND)

    def _rtl_step(self, dt: float) -> None:
        climb_to = max(self.pos[2], self.cfg.rtl_alt_m) if self.rtl_phase == "climb" else self.pos[2]
        if self.rtl_phase == "climb":
            if self._move_to((self.pos[0], self.pos[1], climb_to), dt):
                self.rtl_phase = "return"
        elif self.rtl_phase == "return":
            if self._move_to((0.0, 0.0, self.pos[2]), dt):
                self.rtl_phase = "land"
        else:
            self._move_to((0.0, 0.0, 0.0), dt, self.cfg.land_mps if self.pos[2] < 2 else None)

    def _move_to(self, tgt: tuple[float, float, float], dt: float, vz_max: float | None = None) -> bool:
        """Straight towards ``tgt`` at cruise speed and climb rate; True once there."""
        dx, dy, dz = tgt[0] - self.pos[0], tgt[1] - self.pos[1], tgt[2] - self.pos[2]
        dh = math.hypot(dx, dy)
        step_h = min(dh, self.speed * dt)
        vmax = vz_max if vz_max is not None else (self.cfg.climb_mps if dz > 0 else self.cfg.descent_mps)
        step_z = max(-vmax * dt, min(vmax * dt, dz))
        ux, uy = (dx / dh, dy / dh) if dh > 1e-9 else (0.0, 0.0)
        self._advance(ux * step_h, uy * step_h, step_z, dt)
        if dh > 1e-9:
            self.yaw = math.atan2(ux, uy)
        return dh - step_h < 1e-6 and abs(dz - step_z) < 1e-6

    def _advance(self, ex: float, ny: float, up: float, dt: float) -> None:
        self.pos[0] += ex
        self.pos[1] += ny
        self.pos[2] = max(0.0, self.pos[2] + up)
        self.vel = [ex / dt, ny / dt, up / dt] if dt > 0 else [0.0, 0.0, 0.0]
        d = math.hypot(ex, ny)
        self.flown_m += d
        self.battery_used_m += d

    def _failsafes(self, now: float) -> None:
        if not (self.armed and not self.landed and self.mode == GUIDED):
            return
        if self.params.get("FS_GCS_ENABLE", 1.0) == 0 or self.last_gcs_heartbeat is None:
            return
        if now - self.last_gcs_heartbeat > self.params.get("FS_GCS_TIMEOUT", self.cfg.gcs_timeout_s):
            self.failsafe = "gcs"
            self.count("gcs_failsafe")
            self._statustext(mavlink.MAV_SEVERITY_CRITICAL, "GCS Failsafe: RTL")
            self._set_mode(RTL)

    # ------------------------------------------------------------------ telemetry
    def _statustext(self, severity: int, text: str) -> None:
        self.statustexts.append(text)
        self.hub.broadcast(mavlink.MAVLink_statustext_message(severity, text.encode()[:50]))

    def _send_due(self, now: float) -> None:
        due = self._next_send
        if len(self.hub.peers) != self._n_peers:  # greet a new client at once
            self._n_peers = len(self.hub.peers)
            due["HEARTBEAT"] = 0.0
        if now >= due.get("HEARTBEAT", 0.0):
            due["HEARTBEAT"] = now + 1.0
            self.hub.broadcast(self._message("HEARTBEAT"))
        for name, hz in self.rates_hz.items():
            if hz <= 0 or now < due.get(name, 0.0):
                continue
            due[name] = max(due.get(name, 0.0) + 1.0 / hz, now)
            self.hub.broadcast(self._message(name))

    def _message(self, name: str) -> Any:  # noqa: C901 - one branch per message
        C = mavlink
        lat, lon = self.geo.to_wgs84(self.pos[0], self.pos[1])
        lat_i, lon_i = int(round(lat * 1e7)), int(round(lon * 1e7))
        amsl = self.cfg.home_amsl_m + self.pos[2]
        ve, vn, vu = self.vel
        gs = math.hypot(ve, vn)
        hdg = (math.degrees(self.yaw) + 360.0) % 360.0
        if name == "HEARTBEAT":
            base = C.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | C.MAV_MODE_FLAG_STABILIZE_ENABLED
            if self.mode == GUIDED:
                base |= C.MAV_MODE_FLAG_GUIDED_ENABLED
            if self.armed:
                base |= C.MAV_MODE_FLAG_SAFETY_ARMED
            state = C.MAV_STATE_CRITICAL if self.failsafe else (
                C.MAV_STATE_ACTIVE if self.armed else C.MAV_STATE_STANDBY)
            return C.MAVLink_heartbeat_message(C.MAV_TYPE_QUADROTOR, C.MAV_AUTOPILOT_ARDUPILOTMEGA,
                                               base, self.mode, state, 3)
        if name == "SYS_STATUS":
            sensors = 0x3FFFFF
            volt = int((10.5 + 2.1 * self.battery_pct / 100.0) * 1000)
            st = self.hub.stats
            drop = int(10000 * st.rx_lost / max(1, st.rx_lost + st.rx_packets))
            return C.MAVLink_sys_status_message(sensors, sensors, sensors, 200, volt,
                                                1500 if self.armed else 50, int(self.battery_pct),
                                                drop, st.bad_data % 65536, 0, 0, 0, 0)
        if name == "GPS_RAW_INT":
            fix = 3 if self.t_sim >= self.cfg.prearm_s / 2 else 1
            return C.MAVLink_gps_raw_int_message(int(self.t_sim * 1e6), fix, lat_i, lon_i, int(amsl * 1000),
                                                 121, 200, int(gs * 100), int(hdg * 100) % 36000, 10)
        if name == "GLOBAL_POSITION_INT":
            return C.MAVLink_global_position_int_message(self.boot_ms, lat_i, lon_i, int(amsl * 1000),
                                                         int(self.pos[2] * 1000), int(vn * 100),
                                                         int(ve * 100), int(-vu * 100), int(hdg * 100))
        if name == "LOCAL_POSITION_NED":
            return C.MAVLink_local_position_ned_message(self.boot_ms, self.pos[1], self.pos[0], -self.pos[2],
                                                        vn, ve, -vu)
        if name == "ATTITUDE":
            yaw = math.atan2(math.sin(self.yaw), math.cos(self.yaw))
            return C.MAVLink_attitude_message(self.boot_ms, 0.0, 0.0, yaw, 0.0, 0.0, 0.0)
        if name == "VFR_HUD":
            return C.MAVLink_vfr_hud_message(gs, gs, int(hdg), 50 if self.armed else 0, amsl, vu)
        if name == "EXTENDED_SYS_STATE":
            if self.landed:
                ls = ON_GROUND
            elif self.mode == LAND or (self.mode == RTL and self.rtl_phase == "land"):
                ls = LANDING
            elif self.target is not None and self.pos[2] < self.target[2] - 0.5 and self.flown_m < 0.1:
                ls = TAKEOFF
            else:
                ls = IN_AIR
            return C.MAVLink_extended_sys_state_message(C.MAV_VTOL_STATE_UNDEFINED, ls)
        if name == "HOME_POSITION":
            return C.MAVLink_home_position_message(int(self.cfg.home_lat * 1e7), int(self.cfg.home_lon * 1e7),
                                                   int(self.cfg.home_amsl_m * 1000), 0.0, 0.0, 0.0,
                                                   [1.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0)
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

    def _send_once(self, peer: Peer, msg_id: int) -> int:
        names = {mavlink.MAVLINK_MSG_ID_HEARTBEAT: "HEARTBEAT",
                 mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION: "AUTOPILOT_VERSION",
                 **{getattr(mavlink, f"MAVLINK_MSG_ID_{n}"): n for n in STREAMED}}
        if msg_id not in names:
            return mavlink.MAV_RESULT_UNSUPPORTED
        peer.send(self._message(names[msg_id]))
        return mavlink.MAV_RESULT_ACCEPTED

    def _set_interval(self, msg_id: int, interval_us: float) -> int:
        names = {getattr(mavlink, f"MAVLINK_MSG_ID_{n}"): n for n in STREAMED}
        if msg_id not in names:
            return mavlink.MAV_RESULT_UNSUPPORTED
        name = names[msg_id]
        if interval_us < 0:
            self.rates_hz[name] = 0.0
        elif interval_us == 0:
            self.rates_hz[name] = DEFAULT_RATES_HZ[name]
        else:
            self.rates_hz[name] = min(1e6 / interval_us, 200.0)
        self._next_send.pop(name, None)
        return mavlink.MAV_RESULT_ACCEPTED

    def _on_request_data_stream(self, peer: Peer, m: Any) -> None:
        ids = list(DATA_STREAMS) if m.req_stream_id == mavlink.MAV_DATA_STREAM_ALL else [m.req_stream_id]
        for sid in ids:
            for name in DATA_STREAMS.get(sid, ()):
                rate = float(m.req_message_rate) if m.start_stop else 0.0
                self.rates_hz[name] = min(rate, 200.0) if name != "HOME_POSITION" else min(rate, 1.0)
                self._next_send.pop(name, None)

    def _on_set_mode(self, peer: Peer, m: Any) -> None:
        ok = m.base_mode & mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
        result = self._set_mode(int(m.custom_mode)) if ok else mavlink.MAV_RESULT_DENIED
        self._ack(peer, mavlink.MAVLINK_MSG_ID_SET_MODE, result)

    # ------------------------------------------------------------------ params, time
    def _param_value(self, name: str) -> Any:
        names = list(self.params)
        return mavlink.MAVLink_param_value_message(name.encode(), float(self.params[name]),
                                                   mavlink.MAV_PARAM_TYPE_REAL32, len(names),
                                                   names.index(name))

    def _on_param_list(self, peer: Peer, m: Any) -> None:
        for name in self.params:
            peer.send(self._param_value(name))

    def _on_param_read(self, peer: Peer, m: Any) -> None:
        name = m.param_id if isinstance(m.param_id, str) else m.param_id.decode(errors="replace")
        names = list(self.params)
        if 0 <= m.param_index < len(names):
            name = names[m.param_index]
        if name in self.params:
            peer.send(self._param_value(name))

    def _on_param_set(self, peer: Peer, m: Any) -> None:
        name = m.param_id if isinstance(m.param_id, str) else m.param_id.decode(errors="replace")
        if name not in self.params or not math.isfinite(m.param_value):
            self.count("param_unknown")
            return
        self.params[name] = float(m.param_value)
        if name == "WPNAV_SPEED" and m.param_value > 0:
            self.speed = m.param_value / 100.0
        self.hub.broadcast(self._param_value(name))

    def _on_timesync(self, peer: Peer, m: Any) -> None:
        if m.tc1 == 0:
            peer.send(mavlink.MAVLink_timesync_message(time.monotonic_ns(), m.ts1))

    # ------------------------------------------------------------------ missions
    def _on_mission_count(self, peer: Peer, m: Any) -> None:
        mtype = getattr(m, "mission_type", 0)
        if mtype not in self.mission:
            peer.send(mavlink.MAVLink_mission_ack_message(m.get_srcSystem(), m.get_srcComponent(),
                                                          mavlink.MAV_MISSION_UNSUPPORTED, mtype))
            return
        self._upload = _Upload(peer, int(m.count), mtype, [])
        if m.count == 0:
            self._finish_upload()
        else:
            self._request_item(time.monotonic())

    def _request_item(self, now: float) -> None:
        up = self._upload
        assert up is not None
        cls = mavlink.MAVLink_mission_request_int_message if up.peer.mission_int \
            else mavlink.MAVLink_mission_request_message
        up.peer.send(cls(up.peer.extra.get("sys", 255), up.peer.extra.get("comp", 0), up.next_seq,
                         up.mission_type))
        up.last_request, up.tries = now, up.tries + 1

    def _on_mission_item(self, peer: Peer, m: Any) -> None:
        if m.get_type() == "MISSION_ITEM_INT":
            peer.mission_int = True
        peer.extra.update(sys=m.get_srcSystem(), comp=m.get_srcComponent())
        if m.current == 2:  # ArduPilot: a guided-mode waypoint
            scale = 1e7 if m.get_type() == "MISSION_ITEM_INT" else 1.0
            ok = self._accept_global("MISSION_ITEM_GUIDED", m.x / scale, m.y / scale,
                                     self._relative_alt(m.frame, m.z))
            peer.send(mavlink.MAVLink_mission_ack_message(
                m.get_srcSystem(), m.get_srcComponent(),
                mavlink.MAV_MISSION_ACCEPTED if ok else mavlink.MAV_MISSION_ERROR, 0))
            return
        up = self._upload
        if up is None or up.peer is not peer or getattr(m, "mission_type", 0) != up.mission_type:
            self.count("mission_item_unexpected")
            return
        if m.seq != up.next_seq:
            self._request_item(time.monotonic())
            return
        up.items.append(m)
        up.next_seq += 1
        up.tries = 0
        if up.next_seq >= up.count:
            self._finish_upload()
        else:
            self._request_item(time.monotonic())

    def _finish_upload(self) -> None:
        up = self._upload
        assert up is not None
        self.mission[up.mission_type] = up.items
        up.peer.send(mavlink.MAVLink_mission_ack_message(up.peer.extra.get("sys", 255),
                                                         up.peer.extra.get("comp", 0),
                                                         mavlink.MAV_MISSION_ACCEPTED, up.mission_type))
        self._upload = None

    def _upload_timeouts(self, now: float) -> None:
        up = self._upload
        if up is None or now - up.last_request < 1.0:
            return
        if up.tries >= 5 or not up.peer.alive:
            self.count("mission_upload_timeout")
            self._upload = None
            return
        self._request_item(now)

    def _on_mission_request_list(self, peer: Peer, m: Any) -> None:
        mtype = getattr(m, "mission_type", 0)
        items = self.mission.get(mtype, [])
        peer.send(mavlink.MAVLink_mission_count_message(m.get_srcSystem(), m.get_srcComponent(),
                                                        len(items), mtype))

    def _on_mission_request(self, peer: Peer, m: Any) -> None:
        mtype = getattr(m, "mission_type", 0)
        items = self.mission.get(mtype, [])
        if not 0 <= m.seq < len(items):
            peer.send(mavlink.MAVLink_mission_ack_message(m.get_srcSystem(), m.get_srcComponent(),
                                                          mavlink.MAV_MISSION_INVALID_SEQUENCE, mtype))
            return
        it = items[m.seq]
        is_int = it.get_type() == "MISSION_ITEM_INT"
        x, y = (it.x / 1e7, it.y / 1e7) if is_int else (it.x, it.y)
        args = (m.get_srcSystem(), m.get_srcComponent(), m.seq, it.frame, it.command, 0,
                it.autocontinue, it.param1, it.param2, it.param3, it.param4)
        if m.get_type() == "MISSION_REQUEST_INT":
            out = mavlink.MAVLink_mission_item_int_message(*args, int(round(x * 1e7)), int(round(y * 1e7)),
                                                           it.z, mtype)
        else:
            out = mavlink.MAVLink_mission_item_message(*args, x, y, it.z, mtype)
        peer.send(out)

    def _on_mission_clear(self, peer: Peer, m: Any) -> None:
        mtype = getattr(m, "mission_type", 0)
        self.mission[mtype if mtype in self.mission else 0] = []
        peer.send(mavlink.MAVLink_mission_ack_message(m.get_srcSystem(), m.get_srcComponent(),
                                                      mavlink.MAV_MISSION_ACCEPTED, mtype))


# ---------------------------------------------------------------------- command line
def build_parser() -> argparse.ArgumentParser:
    """Options of ``python -m sims.mavlink_sim`` (``uavmap sitl`` adds ``--field``)."""
    p = argparse.ArgumentParser(prog="mavlink_sim", description="ArduCopter-GUIDED-like MAVLink simulator")
    add_sim_arguments(p)
    return p


def config_from_args(args: argparse.Namespace, home: tuple[float, float] | None = None) -> SimConfig:
    """A :class:`SimConfig` from parsed options; ``home`` overrides ``--home``."""
    cfg = SimConfig(speed_mps=args.speed, loss=args.loss, signing_key=args.signing_key,
                    speedup=args.speedup, prearm_s=args.prearm_seconds, battery_m=args.battery_m,
                    record_path=args.record, seed=args.seed)
    if not 0.0 <= args.loss < 1.0:
        raise ValueError(f"--loss must be in [0, 1), got {args.loss}")
    if not args.speedup > 0 or not args.speed > 0:
        raise ValueError("--speedup and --speed must be positive")
    if home is not None:
        cfg.home_lat, cfg.home_lon = home
    elif args.home:
        parts = [float(v) for v in args.home.split(",")]
        if len(parts) not in (2, 3):
            raise ValueError("--home needs LAT,LON or LAT,LON,AMSL")
        cfg.home_lat, cfg.home_lon = parts[0], parts[1]
        if len(parts) == 3:
            cfg.home_amsl_m = parts[2]
    cfg.endpoints = [f"tcpin:{args.host}:{args.port}"]
    if args.udpout and args.udpout.lower() != "none":
        cfg.endpoints.append(f"udpout:{args.udpout}")
    return cfg


def serve(cfg: SimConfig, out: Any = sys.stdout) -> int:
    """Run a simulator in the foreground until SIGINT/SIGTERM; print ``READY <endpoints>`` first."""
    sim = MavlinkSim(cfg)
    stop = threading.Event()

    def _handler(_sig: int, _frame: Any) -> None:
        stop.set()

    for s in (signal.SIGINT, signal.SIGTERM):
        try:
            signal.signal(s, _handler)
        except ValueError:  # not the main thread
            pass
    out.write("READY " + " ".join(sim.bound) + "\n")
    out.flush()
    try:
        sim.run(until=stop.is_set)
    finally:
        st = sim.stats()
        sim.stop()
        out.write("STATS " + json.dumps(st) + "\n")
        out.flush()
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m sims.mavlink_sim``."""
    args = build_parser().parse_args(argv)
    try:
        cfg = config_from_args(args)
    except ValueError as e:
        sys.stderr.write(f"mavlink_sim: error: {e}\n")
        return 2
    try:
        return serve(cfg)
    except OSError as e:
        sys.stderr.write(f"mavlink_sim: error: cannot open {cfg.endpoints}: {e.strerror or e}\n")
        return 2


if __name__ == "__main__":
    raise SystemExit(main())

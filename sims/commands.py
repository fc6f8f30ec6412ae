"""Commands and position targets: COMMAND_LONG / COMMAND_INT, SET_MODE, SET_POSITION_TARGET_*.

Each command is acknowledged with COMMAND_ACK (to the sender's system and component), with
ArduCopter's results: arming refused before the pre-arm checks pass, NAV_TAKEOFF only armed in
GUIDED on the ground, targets obeyed only in GUIDED while flying (the ignored ones are recorded too,
so a test can check the geofence on what was *sent*).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from typing import IO, Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.config import SimConfig, TargetRecord
from sims.copter import Copter
from sims.links import Peer
from sims.telemetry import Telemetry
from uavmap.field import GeoReference
from uavmap.vehicle.ardupilot import FORCE_ARM_MAGIC, GUIDED, LAND, MAX_SPEED_MPS, RTL

GLOBAL_FRAMES = frozenset({mavlink.MAV_FRAME_GLOBAL, mavlink.MAV_FRAME_GLOBAL_INT,
                           mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT, mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT})
"""Frames a latitude, longitude and altitude may be given in (another frame's target is refused)."""

POS_IGNORE = 0b111
VEL_IGNORE = 0b111 << 3

FENCE_RADIUS_M = 50_000.0
"""Farthest position target from home obeyed, metres (ArduPilot's circular fence, FENCE_RADIUS)."""
ALT_MIN_M, ALT_MAX_M = -100.0, 1_000.0
"""Lowest and highest target height above home obeyed (FENCE_ALT_MIN, FENCE_ALT_MAX)."""


def _finite(*values: float) -> bool:
    """Whether every value is a finite number (a NaN or an infinity in a command is refused)."""
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)



_USED_PARAMS: dict[int, tuple[int, ...]] = {
    mavlink.MAV_CMD_COMPONENT_ARM_DISARM: (0, 1), mavlink.MAV_CMD_DO_SET_MODE: (0, 1),
    mavlink.MAV_CMD_NAV_TAKEOFF: (6,), mavlink.MAV_CMD_DO_CHANGE_SPEED: (0, 1),
    mavlink.MAV_CMD_SET_MESSAGE_INTERVAL: (0, 1),
    mavlink.MAV_CMD_REQUEST_MESSAGE: (0,),
}
"""The parameters (0-based) each command reads; NaN in the others means "unchanged", as in MAVLink."""

class Commander:
    """Turns commands and targets into calls on the copter.

    Attributes
    ----------
    targets : list of TargetRecord
        Every position target received (also the ignored ones).
    """

    def __init__(self, cfg: SimConfig, copter: Copter, geo: GeoReference, telemetry: Telemetry,
                 count: Callable[[str], None], record: IO[str] | None = None) -> None:
        self.cfg = cfg
        self.copter = copter
        self.geo = geo
        self.telemetry = telemetry
        self.count = count
        self.record = record
        self.targets: list[TargetRecord] = []

    def ack(self, peer: Peer, command: int, result: int) -> None:
        """COMMAND_ACK to whoever sent the last message on ``peer``."""
        src = peer.extra.get("src", (0, 0))
        peer.send(mavlink.MAVLink_command_ack_message(command, result, 0, 0, src[0], src[1]))

    def on_command_long(self, peer: Peer, m: Any) -> None:
        """COMMAND_LONG (a position in params 5-7 is relative to home)."""
        p = (m.param1, m.param2, m.param3, m.param4, m.param5, m.param6, m.param7)
        self._command(peer, m.command, p, mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT, False)

    def on_command_int(self, peer: Peer, m: Any) -> None:
        """COMMAND_INT (x, y in 1e-7 degrees, z in the message's frame)."""
        p = (m.param1, m.param2, m.param3, m.param4, m.x / 1e7, m.y / 1e7, m.z)
        self._command(peer, m.command, p, m.frame, True)

    def on_set_mode(self, peer: Peer, m: Any) -> None:
        """SET_MODE (custom mode)."""
        ok = m.base_mode & mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
        result = self.copter.set_mode(int(m.custom_mode)) if ok else mavlink.MAV_RESULT_DENIED
        self.ack(peer, mavlink.MAVLINK_MSG_ID_SET_MODE, result)

    def _command(self, peer: Peer, cmd: int, p: tuple[float, ...], frame: int, is_int: bool) -> None:  # noqa: C901
        C = mavlink
        k = self.copter
        self.count(f"cmd_{cmd}")
        used = _USED_PARAMS.get(cmd, ())
        if not _finite(*(p[i] for i in used)):  # ArduPilot refuses NaN and infinite parameters
            self.count("commands_refused")
            self.ack(peer, cmd, C.MAV_RESULT_FAILED)
            return
        if cmd == C.MAV_CMD_COMPONENT_ARM_DISARM:
            self.ack(peer, cmd, k.arm(p[0] > 0.5, int(round(p[1])) == FORCE_ARM_MAGIC))
        elif cmd == C.MAV_CMD_DO_SET_MODE:
            self.ack(peer, cmd, k.set_mode(int(p[1])) if int(p[0]) & 1 else C.MAV_RESULT_DENIED)
        elif cmd == C.MAV_CMD_NAV_TAKEOFF:
            ok = ALT_MIN_M <= p[6] <= ALT_MAX_M
            self.ack(peer, cmd, k.takeoff(p[6]) if ok else C.MAV_RESULT_FAILED)
        elif cmd == C.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            self.ack(peer, cmd, k.set_mode(RTL))
        elif cmd == C.MAV_CMD_NAV_LAND:
            # a landing position (params 5, 6; 0 or NaN: here) must be one a target could be
            at = [v for v in p[4:6] if not math.isnan(v) and v != 0]
            ok = not at or self.valid_target(p[4], p[5], None)
            self.ack(peer, cmd, k.set_mode(LAND) if ok else C.MAV_RESULT_DENIED)
        elif cmd == C.MAV_CMD_DO_CHANGE_SPEED:
            ok = 0 < p[1] <= MAX_SPEED_MPS
            if ok:
                k.speed = float(p[1])
            self.ack(peer, cmd, C.MAV_RESULT_ACCEPTED if ok else C.MAV_RESULT_FAILED)
        elif cmd == C.MAV_CMD_DO_REPOSITION:
            self.ack(peer, cmd, self._reposition(p, frame))
        elif cmd == C.MAV_CMD_SET_MESSAGE_INTERVAL:
            self.ack(peer, cmd, self.telemetry.set_interval(int(p[0]), p[1]))
        elif cmd == C.MAV_CMD_REQUEST_MESSAGE:
            self.ack(peer, cmd, self.telemetry.send_once(peer, int(p[0])))
        elif cmd == C.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
            self.ack(peer, cmd, self.telemetry.send_once(peer, C.MAVLINK_MSG_ID_AUTOPILOT_VERSION))
        elif cmd == C.MAV_CMD_GET_HOME_POSITION:
            self.ack(peer, cmd, self.telemetry.send_once(peer, C.MAVLINK_MSG_ID_HOME_POSITION))
        elif cmd == C.MAV_CMD_REQUEST_PROTOCOL_VERSION:
            self.ack(peer, cmd, C.MAV_RESULT_UNSUPPORTED)
        else:
            self.count("unsupported_command")
            self.ack(peer, cmd, C.MAV_RESULT_UNSUPPORTED)

    def _reposition(self, p: tuple[float, ...], frame: int) -> int:
        lat, lon, alt = p[4], p[5], p[6]
        if not (math.isfinite(lat) and math.isfinite(lon)) or frame not in GLOBAL_FRAMES:
            return mavlink.MAV_RESULT_DENIED
        if math.isinf(alt) or (not math.isnan(p[0]) and math.isinf(p[0])):
            return mavlink.MAV_RESULT_DENIED  # NaN is MAVLink's "unchanged"; an infinity is no value
        k = self.copter
        if k.mode != GUIDED and k.armed and not k.landed:
            k.set_mode(GUIDED)  # ArduCopter switches to GUIDED for DO_REPOSITION when flying
        if not self.valid_target(lat, lon, None if not math.isfinite(alt) else self._relative_alt(
                frame, alt)) or not (math.isnan(p[0]) or p[0] <= MAX_SPEED_MPS):
            self.count("targets_refused")
            return mavlink.MAV_RESULT_DENIED
        ok = self.guided_target("DO_REPOSITION", lat, lon, frame, alt if math.isfinite(alt) else None)
        if ok and math.isfinite(p[0]) and p[0] > 0:
            k.speed = float(p[0])
        return mavlink.MAV_RESULT_ACCEPTED if ok else mavlink.MAV_RESULT_FAILED

    def _relative_alt(self, frame: int, alt: float) -> float:
        if frame in (mavlink.MAV_FRAME_GLOBAL, mavlink.MAV_FRAME_GLOBAL_INT):
            return float(alt) - self.cfg.home_amsl_m
        return float(alt)

    # ------------------------------------------------------------------ position targets
    def guided_target(self, kind: str, lat: float, lon: float, frame: int, alt: float | None) -> bool:
        """A position target in ``frame`` (``alt`` None: keep the height); True if obeyed."""
        rel = None if alt is None else self._relative_alt(frame, alt)
        return self._accept(kind, lat, lon, rel)

    def valid_target(self, lat: float, lon: float, rel_alt: float | None) -> bool:
        """Whether a target is one ArduPilot would fly to: finite, on the globe, inside the fence
        (:data:`FENCE_RADIUS_M` from home, heights :data:`ALT_MIN_M`..:data:`ALT_MAX_M`)."""
        if not (_finite(lat, lon) and -90.0 <= lat <= 90.0 and -180.0 <= lon <= 180.0):
            return False
        if rel_alt is not None and not (_finite(rel_alt) and ALT_MIN_M <= rel_alt <= ALT_MAX_M):
            return False
        x, y = self.geo.from_wgs84(lat, lon)
        home = self.copter.home
        hx, hy = (home[0], home[1]) if home is not None else (0.0, 0.0)
        return _finite(x, y) and math.hypot(x - hx, y - hy) <= FENCE_RADIUS_M

    def _accept(self, kind: str, lat: float, lon: float, rel_alt: float | None) -> bool:
        k = self.copter
        valid = self.valid_target(lat, lon, rel_alt)
        ok = valid and k.accepts_targets()
        alt = k.pos[2] if rel_alt is None else rel_alt
        self._record(kind, lat, lon, alt, ok)
        if not valid:
            self.count("targets_refused")
        elif ok:
            x, y = self.geo.from_wgs84(lat, lon)
            k.target = (x, y, alt)
            k.vel_target = None
        else:
            self.count("targets_ignored")
        return ok

    def _record(self, kind: str, lat: float, lon: float, alt: float, ok: bool) -> None:
        rec = TargetRecord(self.copter.t_sim, kind, float(lat), float(lon), float(alt), ok)
        self.targets.append(rec)
        if self.record is not None:
            self.record.write(json.dumps(rec.__dict__) + "\n")
            self.record.flush()

    def on_target_global(self, peer: Peer, m: Any) -> None:
        """SET_POSITION_TARGET_GLOBAL_INT (type_mask bits are ignore bits)."""
        mask = m.type_mask
        if mask & POS_IGNORE != POS_IGNORE:
            alt = None if mask & 0b100 else m.alt
            self.guided_target("SET_POSITION_TARGET_GLOBAL_INT", m.lat_int / 1e7, m.lon_int / 1e7,
                               m.coordinate_frame, alt)
        elif mask & VEL_IGNORE != VEL_IGNORE:
            self._velocity(m.vx, m.vy, m.vz)
        else:
            self.count("targets_empty")

    def on_target_local(self, peer: Peer, m: Any) -> None:
        """SET_POSITION_TARGET_LOCAL_NED, in the local, offset or body frames."""
        mask = m.type_mask
        frame = m.coordinate_frame
        k = self.copter
        if mask & POS_IGNORE != POS_IGNORE:
            north, east, up = m.x, m.y, -m.z
            if frame in (mavlink.MAV_FRAME_BODY_NED, mavlink.MAV_FRAME_BODY_OFFSET_NED):
                c, s = math.cos(k.yaw), math.sin(k.yaw)
                north, east = north * c - east * s, north * s + east * c
            if frame in (mavlink.MAV_FRAME_LOCAL_OFFSET_NED, mavlink.MAV_FRAME_BODY_NED,
                         mavlink.MAV_FRAME_BODY_OFFSET_NED):
                east, north, up = k.pos[0] + east, k.pos[1] + north, k.pos[2] + up
            alt = None if mask & 0b100 else up
            lat, lon = self.geo.to_wgs84(east, north)
            self._accept("SET_POSITION_TARGET_LOCAL_NED", lat, lon, alt)
        elif mask & VEL_IGNORE != VEL_IGNORE:
            self._velocity(m.vx, m.vy, m.vz)
        else:
            self.count("targets_empty")

    def _velocity(self, vn: float, ve: float, vd: float) -> None:
        if not (_finite(vn, ve, vd) and math.hypot(vn, ve, vd) <= MAX_SPEED_MPS):
            self.count("targets_refused")
        elif not self.copter.velocity(vn, ve, vd):
            self.count("targets_ignored")

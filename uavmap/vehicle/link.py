"""The MAVLink transport of the vehicle: one pymavlink connection and the thread that reads it.

The reader thread keeps a :class:`LinkState` of what the autopilot last said (heartbeat, position,
GPS fix, home, battery, acks, status texts, parameters) and sends our 1 Hz GCS heartbeat. The
vehicle (:mod:`uavmap.vehicle.mavlink`) only reads that state and sends commands through
:meth:`Link.send`; it never touches the socket.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from dataclasses import field as dc_field
from typing import Any


@dataclass
class LinkState:
    """What the reader thread last heard from the vehicle.

    ``lat``/``lon`` stay ``None`` while the autopilot reports 0, 0 (ArduPilot does until its EKF has
    an origin); ``home`` is the last HOME_POSITION (lat, lon, AMSL metres).
    """

    last_heard: float = 0.0
    heartbeats: int = 0
    mode: int | None = None
    armed: bool = False
    system_status: int | None = None
    lat: float | None = None
    lon: float | None = None
    rel_alt: float = 0.0
    zero_positions: int = 0
    gps_fix: int | None = None
    origin: tuple[float, float] | None = None
    home: tuple[float, float, float] | None = None
    landed_state: int | None = None
    battery_pct: float | None = None
    current_a: float | None = None
    consumed_mah: float | None = None
    battery_readings: int = 0
    """BATTERY_STATUS reports of consumed mAh heard (a new one is a new measurement)."""
    boot_s: float = 0.0
    """The autopilot's clock at the last GLOBAL_POSITION_INT (``time_boot_ms``), seconds."""
    acks: dict[int, tuple[float, int]] = dc_field(default_factory=dict)
    texts: list[str] = dc_field(default_factory=list)
    n_texts: int = 0
    params: dict[str, float] = dc_field(default_factory=dict)
    wind: tuple[float, float] | None = None
    """The autopilot's wind estimate from WIND (ardupilotmega): speed m/s, degrees it blows from."""


def _text(value: str | bytes) -> str:
    return value if isinstance(value, str) else value.decode(errors="replace")


class Link:
    """One pymavlink connection with a reader thread that also sends our 1 Hz GCS heartbeat.

    Parameters
    ----------
    connect : str
        pymavlink connection string.
    key : bytes, optional
        MAVLink2 signing key: every packet we send is signed.
    source_system, target_system : int
        Our system id and the vehicle's.
    on_position : callable
        Called from the reader thread with ``(lat, lon, relative_alt_m)`` for every usable
        GLOBAL_POSITION_INT (0, 0 reports are not usable).
    """

    def __init__(self, connect: str, key: bytes | None, source_system: int, target_system: int,
                 on_position: Callable[[float, float, float], None]) -> None:
        from pymavlink import mavutil

        self.mavutil = mavutil
        self.conn = mavutil.mavlink_connection(connect, source_system=source_system, source_component=190,
                                               retries=0)
        # pymavlink prints and retries on EOF; the vehicle notices silence itself and reconnects
        self.conn.handle_eof = self._eof  # type: ignore[method-assign]
        self.conn.handle_disconnect = self._eof  # type: ignore[method-assign]
        if key is not None:
            self.conn.setup_signing(key, sign_outgoing=True, allow_unsigned_callback=lambda *_a: True)
        self.target_system = target_system
        self.state = LinkState()
        self.lock = threading.Lock()
        self.send_lock = threading.Lock()
        self.on_position = on_position
        self.closed = threading.Event()
        self.eof = False
        self.thread = threading.Thread(target=self._run, name="mavlink-link", daemon=True)
        self.thread.start()

    def _eof(self) -> None:
        self.eof = True

    def send(self, fn: str, *args: Any) -> None:
        """Call ``conn.mav.<fn>_send(*args)`` under the send lock; a dead socket is not an error."""
        with self.send_lock:
            try:
                getattr(self.conn.mav, fn + "_send")(*args)
            except (OSError, AttributeError, ValueError):
                self.eof = True

    def _run(self) -> None:
        next_hb = 0.0
        m = self.mavutil.mavlink
        while not self.closed.is_set():
            now = time.monotonic()
            if now >= next_hb:
                next_hb = now + 1.0
                self.send("heartbeat", m.MAV_TYPE_GCS, m.MAV_AUTOPILOT_INVALID, 0, 0, m.MAV_STATE_ACTIVE)
            try:
                msg = self.conn.recv_match(blocking=True, timeout=0.05)
            except Exception:  # a closed or broken socket: the silence tells the vehicle
                self.eof = True
                time.sleep(0.05)
                continue
            if msg is None:
                if self.eof:
                    time.sleep(0.05)
                continue
            try:
                self._handle(msg)
            except (AttributeError, TypeError, ValueError):
                pass

    def _handle(self, msg: Any) -> None:  # noqa: C901 - one branch per message
        if msg.get_srcSystem() != self.target_system:
            return
        kind = msg.get_type()
        now = time.monotonic()
        m = self.mavutil.mavlink
        pos = None
        with self.lock:
            s = self.state
            if kind == "BAD_DATA":
                return
            s.last_heard = now
            if kind == "HEARTBEAT":
                if msg.type == m.MAV_TYPE_GCS:
                    return
                s.heartbeats += 1
                s.mode = int(msg.custom_mode)
                s.armed = bool(msg.base_mode & m.MAV_MODE_FLAG_SAFETY_ARMED)
                s.system_status = int(msg.system_status)
            elif kind == "GLOBAL_POSITION_INT":
                s.rel_alt = msg.relative_alt / 1000.0
                s.boot_s = msg.time_boot_ms / 1000.0
                if msg.lat == 0 and msg.lon == 0:  # no EKF origin yet: not a position
                    s.zero_positions += 1
                else:
                    s.lat, s.lon = msg.lat / 1e7, msg.lon / 1e7
                    pos = (s.lat, s.lon, s.rel_alt)
            elif kind == "GPS_RAW_INT":
                s.gps_fix = int(msg.fix_type)
            elif kind == "GPS_GLOBAL_ORIGIN":
                s.origin = (msg.latitude / 1e7, msg.longitude / 1e7)
            elif kind == "HOME_POSITION":
                if msg.latitude != 0 or msg.longitude != 0:
                    s.home = (msg.latitude / 1e7, msg.longitude / 1e7, msg.altitude / 1000.0)
            elif kind == "EXTENDED_SYS_STATE":
                s.landed_state = int(msg.landed_state)
            elif kind == "SYS_STATUS":
                if msg.battery_remaining >= 0:
                    s.battery_pct = float(msg.battery_remaining)
                if msg.current_battery >= 0:
                    s.current_a = msg.current_battery / 100.0
            elif kind == "BATTERY_STATUS":
                if msg.id == 0 and msg.battery_remaining >= 0:
                    s.battery_pct = float(msg.battery_remaining)
                if msg.id == 0 and msg.current_consumed >= 0:
                    s.consumed_mah = float(msg.current_consumed)
                    s.battery_readings += 1
            elif kind == "COMMAND_ACK":
                s.acks[int(msg.command)] = (now, int(msg.result))
            elif kind == "STATUSTEXT":
                s.texts.append(_text(msg.text))
                s.n_texts += 1
                del s.texts[:-50]
            elif kind == "WIND":  # ArduPilot: direction the wind comes from, -180..180 degrees
                s.wind = (max(0.0, float(msg.speed)), float(msg.direction) % 360.0)
            elif kind == "PARAM_VALUE":
                s.params[_text(msg.param_id)] = float(msg.param_value)
        if pos is not None:
            self.on_position(*pos)

    def close(self) -> None:
        """Stop the reader and close the connection."""
        self.closed.set()
        self.thread.join(timeout=2.0)
        try:
            self.conn.close()
        except (OSError, AttributeError):
            pass

"""Helpers for the tests that fly ArduPilot's real SITL: where it is, a free instance, eyes on it.

ArduPilot's ArduCopter SITL is found at ``<repo>/../shared/ardupilot-sitl`` (CI copies /work/shared
beside the clone); the tests that need it are skipped, with that reason, when it is absent.
"""

from __future__ import annotations

import contextlib
import socket
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from pymavlink import mavutil

from uavmap.field import Field
from uavmap.vehicle.launch import SitlProcess, find_ardupilot, free_instance, start_ardupilot

ROOT = Path(__file__).resolve().parents[2]
ARDUPILOT = find_ardupilot(ROOT)
needs_ardupilot = pytest.mark.skipif(
    ARDUPILOT is None, reason=f"ArduPilot SITL (run-sitl, arducopter) not found in {ROOT.parent / 'shared'}"
                              "/ardupilot-sitl")


@contextlib.contextmanager
def ardupilot(f: Field, speedup: float = 10.0) -> Iterator[SitlProcess]:
    """ArduPilot SITL on ``f``'s home plot, on a free instance; stopped by its pid at the end."""
    for attempt in range(3):  # another test may take the instance between the check and the bind
        try:
            sitl = start_ardupilot(f, instance=free_instance(), speedup=speedup, folder=ARDUPILOT)
            break
        except Exception:
            if attempt == 2:
                raise
    try:
        yield sitl
    finally:
        sitl.stop()
        assert sitl.process.poll() is not None


@dataclass
class Observer:
    """A second MAVLink client on another SITL port: what the autopilot did, as it reports it.

    Records every POSITION_TARGET_GLOBAL_INT (the target the autopilot follows, and its height in
    ``target_alts``, metres above home), the armed flag, the landed state, the last position and
    height above home, and the mAh the battery has used (BATTERY_STATUS).
    """

    connect: str
    targets: list[tuple[float, float]] = field(default_factory=list)
    target_alts: list[float] = field(default_factory=list)
    rel_alt: float | None = None
    home_amsl: float | None = None
    consumed_mah: float | None = None
    positions: int = 0
    armed: bool | None = None
    landed_state: int | None = None
    lat: float | None = None
    lon: float | None = None
    params: dict[str, float] = field(default_factory=dict)
    texts: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        deadline = time.monotonic() + 15.0
        while True:
            try:
                self.conn: Any = mavutil.mavlink_connection(self.connect, source_system=250, retries=0)
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.2)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        m = mavutil.mavlink
        next_req = 0.0
        while not self._stop.is_set():
            now = time.monotonic()
            if now >= next_req:
                next_req = now + 2.0
                with contextlib.suppress(OSError):
                    self.conn.mav.heartbeat_send(m.MAV_TYPE_GCS, m.MAV_AUTOPILOT_INVALID, 0, 0, 0)
                    self.conn.mav.request_data_stream_send(1, 1, m.MAV_DATA_STREAM_ALL, 10, 1)
                    self.conn.mav.command_long_send(1, 1, m.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                                                    m.MAVLINK_MSG_ID_EXTENDED_SYS_STATE, 200_000, 0, 0, 0, 0,
                                                    0)
            try:
                msg = self.conn.recv_match(blocking=True, timeout=0.1)
            except Exception:
                time.sleep(0.05)
                continue
            if msg is None or msg.get_srcSystem() != 1:
                continue
            kind = msg.get_type()
            if kind == "POSITION_TARGET_GLOBAL_INT":
                self.targets.append((msg.lat_int / 1e7, msg.lon_int / 1e7))
                amsl = msg.coordinate_frame in (mavutil.mavlink.MAV_FRAME_GLOBAL,
                                                mavutil.mavlink.MAV_FRAME_GLOBAL_INT)
                if not amsl or self.home_amsl is not None:  # ArduPilot reports targets above sea level
                    self.target_alts.append(float(msg.alt) - (self.home_amsl or 0.0 if amsl else 0.0))
            elif kind == "GLOBAL_POSITION_INT" and (msg.lat or msg.lon):
                self.lat, self.lon = msg.lat / 1e7, msg.lon / 1e7
                self.rel_alt = msg.relative_alt / 1000.0
                self.home_amsl = (msg.alt - msg.relative_alt) / 1000.0
                self.positions += 1
            elif kind == "BATTERY_STATUS" and msg.id == 0 and msg.current_consumed >= 0:
                self.consumed_mah = float(msg.current_consumed)
            elif kind == "HEARTBEAT" and msg.type != m.MAV_TYPE_GCS:
                self.armed = bool(msg.base_mode & m.MAV_MODE_FLAG_SAFETY_ARMED)
            elif kind == "EXTENDED_SYS_STATE":
                self.landed_state = int(msg.landed_state)
            elif kind == "PARAM_VALUE":
                pid = msg.param_id if isinstance(msg.param_id, str) else msg.param_id.decode()
                self.params[pid] = float(msg.param_value)
            elif kind == "STATUSTEXT":
                self.texts.append(msg.text)

    def wait(self, cond: Callable[[], bool], timeout_s: float) -> bool:
        """Whether ``cond`` became true within ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if cond():
                return True
            time.sleep(0.05)
        return cond()

    def set_param(self, name: str, value: float, timeout_s: float = 10.0) -> None:
        """PARAM_SET, repeated until the autopilot echoes the value."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.conn.mav.param_set_send(1, 1, name.encode(), value, mavutil.mavlink.MAV_PARAM_TYPE_REAL32)
            if self.wait(lambda: self.params.get(name) == pytest.approx(value), 0.5):
                return
        raise AssertionError(f"{name} was not set to {value}")

    def on_ground_disarmed(self) -> bool:
        """Landed and disarmed, as the autopilot reports it."""
        return self.armed is False and self.landed_state == mavutil.mavlink.MAV_LANDED_STATE_ON_GROUND

    def close(self) -> None:
        """Stop reading and close the socket."""
        self._stop.set()
        self._thread.join(timeout=2.0)
        with contextlib.suppress(OSError):
            self.conn.close()


class TcpRelay:
    """A TCP relay on 127.0.0.1 between a client and a SITL port; :meth:`cut` drops the client side.

    The autopilot side stays connected (as a radio link that loses its far end); while cut, the
    relay accepts and at once closes new clients and discards what the autopilot sends.
    """

    def __init__(self, upstream_port: int) -> None:
        self.upstream_port = upstream_port
        self.server = socket.socket()
        self.server.bind(("127.0.0.1", 0))
        self.server.listen(4)
        self.port = self.server.getsockname()[1]
        self.connect = f"tcp:127.0.0.1:{self.port}"
        self.cut_until = 0.0
        self.cuts = 0
        self._client: socket.socket | None = None
        self._upstream: socket.socket | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self) -> None:
        self.server.settimeout(0.1)
        while not self._stop.is_set():
            try:
                client, _ = self.server.accept()
            except (TimeoutError, OSError):
                continue
            if time.monotonic() < self.cut_until:
                client.close()
                continue
            with self._lock:
                if self._upstream is None:
                    self._upstream = socket.create_connection(("127.0.0.1", self.upstream_port), timeout=5.0)
                    self._upstream.settimeout(None)
                    threading.Thread(target=self._down, daemon=True).start()
                if self._client is not None:
                    self._client.close()
                self._client = client
            threading.Thread(target=self._up, args=(client,), daemon=True).start()

    def _up(self, client: socket.socket) -> None:
        while not self._stop.is_set():
            try:
                data = client.recv(65536)
            except OSError:
                return
            if not data:
                return
            with self._lock:
                up = self._upstream
            if up is not None and client is self._client:
                with contextlib.suppress(OSError):
                    up.sendall(data)

    def _down(self) -> None:
        assert self._upstream is not None
        while not self._stop.is_set():
            try:
                data = self._upstream.recv(65536)
            except OSError:
                return
            if not data:
                return
            with self._lock:
                client = self._client
            if client is not None:
                try:
                    client.sendall(data)
                except OSError:
                    pass

    def cut(self, seconds: float) -> None:
        """Drop the client now and refuse new ones for ``seconds``."""
        self.cut_until = time.monotonic() + seconds
        self.cuts += 1
        with self._lock:
            if self._client is not None:
                with contextlib.suppress(OSError):
                    self._client.shutdown(socket.SHUT_RDWR)
                self._client.close()
                self._client = None

    def close(self) -> None:
        """Close every socket."""
        self._stop.set()
        for s in (self._client, self._upstream, self.server):
            if s is not None:
                with contextlib.suppress(OSError):
                    s.close()

"""The executor's vehicle over MAVLink, written against ArduCopter's GUIDED-mode conventions.

:class:`MavlinkVehicle` implements :class:`~uavmap.vehicle.Vehicle`, so the mission executor flies a
MAVLink autopilot (ArduPilot SITL, a real copter, or uavmap's own simulator :mod:`sims.mavlink_sim`)
exactly as it flies the kinematic sim. Local field metres become WGS84 through the field's
geo-reference.

How it flies
------------
- Connect with any pymavlink connection string (``tcp:127.0.0.1:5760``, ``udpin:0.0.0.0:14550``,
  a serial device), wait for a HEARTBEAT (bounded), request the data streams.
- Set GUIDED (custom mode 4), arm (retrying while the autopilot answers ``PreArm:``; gives up after
  ``prearm_timeout_s`` with the last reason), NAV_TAKEOFF to the geo-reference's altitude.
- Each :meth:`goto` sends SET_POSITION_TARGET_GLOBAL_INT (position only, type_mask 0x0FF8, frame
  GLOBAL_RELATIVE_ALT_INT), resent every ``resend_s`` (no ack exists for it), and waits until the
  reported position is within ``arrival_radius_m``: GUIDED sends no MISSION_ITEM_REACHED.
- :meth:`observe` hovers ``hover_s``; :meth:`return_home` commands RTL and waits for the landing.

Failsafes
---------
- Link: nothing heard from the vehicle for ``link_timeout_s`` -> stop sending targets, reconnect
  (for up to ``reconnect_timeout_s``), put the vehicle back in GUIDED (re-arming and taking off if it
  landed, e.g. after the autopilot's own GCS failsafe RTL) and resume the same target.
- Battery: if what is left (SYS_STATUS percent times ``battery_capacity_m``) falls below the way home
  times ``reserve_factor`` plus ``reserve_m`` -> RTL and :class:`BatteryReserveError`.
- Geofence: a target farther than ``geofence_margin_m`` from every plot is refused before sending.

Examples
--------
>>> from uavmap.field import paper_field
>>> v = MavlinkVehicle(paper_field(), "tcp:127.0.0.1:5760")   # doctest: +SKIP
>>> v.start(); v.goto(30.0, 12.0); v.observe(3.6); v.return_home(); v.close()  # doctest: +SKIP
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path
from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mavlink_signing import signing_key_bytes
from uavmap.vehicle import Vehicle, VehicleError

GUIDED, RTL, LAND = 4, 6, 9
POSITION_ONLY = 0x0FF8
"""type_mask ignoring velocity, acceleration, yaw and yaw rate: a pure position target."""
FRAME_RELATIVE_ALT_INT = 6
PREARM_PREFIXES = ("PreArm:", "Arm:")


class BatteryReserveError(VehicleError):
    """The battery fell to the reserve needed to get home; the vehicle was sent home (RTL)."""


class _LinkLost(Exception):
    """Internal: nothing heard from the vehicle for too long."""


@dataclass
class LinkState:
    """What the reader thread last heard from the vehicle."""

    last_heard: float = 0.0
    heartbeats: int = 0
    mode: int | None = None
    armed: bool = False
    lat: float | None = None
    lon: float | None = None
    rel_alt: float = 0.0
    landed_state: int | None = None
    battery_pct: float | None = None
    acks: dict[int, tuple[float, int]] = dc_field(default_factory=dict)
    texts: list[str] = dc_field(default_factory=list)
    params: dict[str, float] = dc_field(default_factory=dict)


class _Link:
    """One pymavlink connection with a reader thread that also sends our 1 Hz GCS heartbeat."""

    def __init__(self, connect: str, key: bytes | None, source_system: int, target_system: int,
                 on_position: Callable[[float, float, float], None]) -> None:
        from pymavlink import mavutil

        self.mavutil = mavutil
        self.conn = mavutil.mavlink_connection(connect, source_system=source_system, source_component=190,
                                               retries=0)
        # pymavlink prints and retries on EOF; we notice silence ourselves and reconnect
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

    def _handle(self, msg: Any) -> None:
        if msg.get_srcSystem() != self.target_system:
            return
        kind = msg.get_type()
        now = time.monotonic()
        m = self.mavutil.mavlink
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
            elif kind == "GLOBAL_POSITION_INT":
                s.lat, s.lon, s.rel_alt = msg.lat / 1e7, msg.lon / 1e7, msg.relative_alt / 1000.0
                pos = (s.lat, s.lon, s.rel_alt)
            elif kind == "EXTENDED_SYS_STATE":
                s.landed_state = int(msg.landed_state)
            elif kind == "SYS_STATUS":
                if msg.battery_remaining >= 0:
                    s.battery_pct = float(msg.battery_remaining)
            elif kind == "COMMAND_ACK":
                s.acks[int(msg.command)] = (now, int(msg.result))
            elif kind == "STATUSTEXT":
                text = msg.text if isinstance(msg.text, str) else msg.text.decode(errors="replace")
                s.texts.append(text)
                del s.texts[:-50]
            elif kind == "PARAM_VALUE":
                pid = msg.param_id if isinstance(msg.param_id, str) else msg.param_id.decode()
                s.params[pid] = float(msg.param_value)
        if kind == "GLOBAL_POSITION_INT":
            self.on_position(*pos)

    def close(self) -> None:
        """Stop the reader and close the connection."""
        self.closed.set()
        self.thread.join(timeout=2.0)
        try:
            self.conn.close()
        except (OSError, AttributeError):
            pass


class MavlinkVehicle(Vehicle):
    """A MAVLink autopilot in GUIDED mode, as the executor's vehicle.

    Parameters
    ----------
    field : Field
        The field flown over; it must have a geo-reference (``[field.geo]``).
    connect : str
        pymavlink connection string: ``tcp:127.0.0.1:5760`` (ArduPilot SITL, uavmap's sim),
        ``udpin:0.0.0.0:14550``, ``udpout:HOST:PORT``, ``/dev/ttyACM0``...
    alt_m : float, optional
        Flight height above home; default the geo-reference's ``alt_m``.
    speed_mps : float, optional
        Cruise speed sent with DO_CHANGE_SPEED at start; default the autopilot's own.
    signing_key : str, optional
        MAVLink2 signing passphrase (or 64 hex digits), as MAVProxy's ``signing setup``.
    arrival_radius_m : float
        Horizontal distance to a target that counts as arrived.
    hover_s : float
        Wall seconds to hover per observation.
    connect_timeout_s, prearm_timeout_s, link_timeout_s, reconnect_timeout_s : float
        Bounds on waiting for the first heartbeat, for PreArm to clear, on silence before the link
        counts as lost, and on getting it back.
    geofence_margin_m : float
        How far from the field's plots a target may be.
    battery_capacity_m : float, optional
        Battery capacity in metres of flight; default the autopilot's ``SIM_BATT_M`` parameter if it
        has one, else the battery reserve check is off.
    reserve_factor, reserve_m : float
        The home reserve: ``distance home x reserve_factor + reserve_m`` metres.
    log : callable, optional
        Called with one line per notable event (link lost, PreArm, failsafe).
    """

    def __init__(self, field: Field, connect: str = "tcp:127.0.0.1:5760", *, alt_m: float | None = None,
                 speed_mps: float | None = None, signing_key: str | bytes | None = None,
                 arrival_radius_m: float = 0.5, hover_s: float = 0.5, connect_timeout_s: float = 10.0,
                 prearm_timeout_s: float = 30.0, link_timeout_s: float = 2.0,
                 reconnect_timeout_s: float = 30.0, command_timeout_s: float = 0.3,
                 command_retries: int = 10, resend_s: float = 0.25, goto_timeout_s: float = 300.0,
                 geofence_margin_m: float = 10.0, battery_capacity_m: float | None = None,
                 reserve_factor: float = 1.3, reserve_m: float = 30.0, source_system: int = 255,
                 target_system: int = 1, log: Callable[[str], None] | None = None) -> None:
        if field.geo is None:
            raise InputError("the field has no geo-reference, which a MAVLink vehicle needs: add a "
                             "[field.geo] table with lat and lon (degrees) to its TOML file",
                             field.source, field="field.geo")
        if not connect or not isinstance(connect, str):
            raise InputError("an empty MAVLink connection string", field="--connect")
        self.field = field
        self.geo = field.geo
        self.connect = connect
        self.alt_m = float(alt_m if alt_m is not None else field.geo.alt_m)
        self.speed_mps = speed_mps
        self.key = None if signing_key in (None, "") else signing_key_bytes(signing_key)  # type: ignore[arg-type]
        self.arrival_radius_m = arrival_radius_m
        self.hover_s = hover_s
        self.connect_timeout_s = connect_timeout_s
        self.prearm_timeout_s = prearm_timeout_s
        self.link_timeout_s = link_timeout_s
        self.reconnect_timeout_s = reconnect_timeout_s
        self.command_timeout_s = command_timeout_s
        self.command_retries = command_retries
        self.resend_s = resend_s
        self.goto_timeout_s = goto_timeout_s
        self.margin = geofence_margin_m
        self.battery_capacity_m = battery_capacity_m
        self.reserve_factor = reserve_factor
        self.reserve_m = reserve_m
        self.source_system = source_system
        self.target_system = target_system
        self.log = log or (lambda _line: None)
        hx, hy = field.centers[field.home]
        self.home_xy = (float(hx), float(hy))
        self._link: _Link | None = None
        self._pos_lock = threading.Lock()
        self._xy: tuple[float, float] | None = None
        self._odo_on = False
        self._distance = 0.0
        self._obs_energy = 0.0
        self.reconnects = 0
        self.targets_sent = 0
        self._target: tuple[float, float] | None = None
        self._started = False

    # ------------------------------------------------------------------ geometry
    def to_wgs84(self, x: float, y: float) -> tuple[float, float]:
        """Latitude and longitude of local point ``(x, y)``."""
        return self.geo.to_wgs84(x, y)

    def inside_geofence(self, x: float, y: float) -> bool:
        """Whether ``(x, y)`` is within ``geofence_margin_m`` of some plot of the field."""
        return self.field.distance_outside(x, y) <= self.margin + 1e-9

    def _on_position(self, lat: float, lon: float, rel_alt: float) -> None:
        x, y = self.geo.from_wgs84(lat, lon)
        with self._pos_lock:
            if self._xy is not None and self._odo_on and rel_alt > 0.5:
                self._distance += math.hypot(x - self._xy[0], y - self._xy[1])
            self._xy = (x, y)

    # ------------------------------------------------------------------ link
    def _open(self, timeout_s: float) -> _Link:
        """A new link that has heard a heartbeat, or raise after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        last_error = ""
        while True:
            link: _Link | None = None
            try:
                link = _Link(self.connect, self.key, self.source_system, self.target_system,
                             self._on_position)
            except ValueError as e:
                raise InputError(f"bad MAVLink connection string {self.connect!r}: {e}",
                                 field="--connect") from None
            except OSError as e:
                last_error = getattr(e, "strerror", None) or str(e)
            if link is not None:
                attempt_end = min(deadline, time.monotonic() + 3.0)
                while time.monotonic() < attempt_end and not link.eof:
                    if link.state.heartbeats:
                        return link
                    time.sleep(0.01)
                link.close()
                last_error = "connection closed" if link.eof else "no heartbeat"
            if time.monotonic() >= deadline:
                raise _Unreachable(last_error)
            time.sleep(0.2)

    def _connect_first(self) -> None:
        try:
            self._link = self._open(self.connect_timeout_s)
        except _Unreachable as e:
            raise InputError(f"no MAVLink vehicle answered at {self.connect} within "
                             f"{self.connect_timeout_s:g} s ({e}): is the autopilot or SITL running "
                             f"(try --start-sitl)?", field="--connect") from None
        self._request_streams()

    def _request_streams(self) -> None:
        link = self._require_link()
        m = link.mavutil.mavlink
        for sid, hz in ((m.MAV_DATA_STREAM_EXTENDED_STATUS, 2), (m.MAV_DATA_STREAM_POSITION, 10),
                        (m.MAV_DATA_STREAM_EXTRA1, 4), (m.MAV_DATA_STREAM_EXTRA2, 4)):
            link.send("request_data_stream", self.target_system, 1, sid, hz, 1)
        interval = int(1e6 / 20)
        link.send("command_long", self.target_system, 1, m.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                  m.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, interval, 0, 0, 0, 0, 0)

    def _require_link(self) -> _Link:
        if self._link is None:
            raise VehicleError("the MAVLink vehicle is not connected (call start() first)")
        return self._link

    def _alive(self) -> bool:
        link = self._link
        return link is not None and time.monotonic() - link.state.last_heard <= self.link_timeout_s

    def _check_link(self) -> None:
        if not self._alive():
            raise _LinkLost()

    def _recover(self) -> None:
        """Link lost: stop sending, reconnect within ``reconnect_timeout_s``, put the vehicle back."""
        self.log(f"link lost: nothing heard for {self.link_timeout_s:g} s; holding and reconnecting")
        if self._link is not None:
            self._link.close()
            self._link = None
        try:
            self._link = self._open(self.reconnect_timeout_s)
        except _Unreachable as e:
            raise VehicleError(f"MAVLink link to {self.connect} lost and not back within "
                               f"{self.reconnect_timeout_s:g} s ({e})") from None
        self.reconnects += 1
        self.log(f"link back after reconnect #{self.reconnects}")
        self._request_streams()
        self._wait(lambda: self._xy is not None, 5.0, "no position after reconnecting")
        self._get_airborne()

    def _with_link(self, fn: Callable[[], Any]) -> Any:
        """Run ``fn``; on a lost link recover and run it again (bounded by the reconnect timeout)."""
        for _ in range(20):
            try:
                self._check_link()
                return fn()
            except _LinkLost:
                self._recover()
        raise VehicleError("MAVLink link keeps dropping; giving up")

    # ------------------------------------------------------------------ commands
    def _wait(self, cond: Callable[[], bool], timeout_s: float, what: str) -> None:
        deadline = time.monotonic() + timeout_s
        while not cond():
            self._check_link()
            if time.monotonic() > deadline:
                raise VehicleError(f"{what} (waited {timeout_s:g} s)")
            time.sleep(0.005)

    def command(self, cmd: int, *params: float, retries: int | None = None) -> int | None:
        """Send COMMAND_LONG until acknowledged; the MAV_RESULT, or None if never acknowledged."""
        link = self._require_link()
        p = list(params) + [0.0] * (7 - len(params))
        for attempt in range(retries if retries is not None else self.command_retries):
            self._check_link()
            sent = time.monotonic()
            link.send("command_long", self.target_system, 1, cmd, min(attempt, 255), *p)
            while time.monotonic() - sent < self.command_timeout_s:
                ack = link.state.acks.get(cmd)
                if ack is not None and ack[0] >= sent:
                    return ack[1]
                time.sleep(0.001)
        return None

    def _set_mode(self, mode: int) -> None:
        link = self._require_link()
        m = link.mavutil.mavlink
        for _ in range(5):
            result = self.command(m.MAV_CMD_DO_SET_MODE, m.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, mode)
            if result == m.MAV_RESULT_ACCEPTED:
                with link.lock:  # the next heartbeat confirms it
                    link.state.mode = mode
                return
            if result == m.MAV_RESULT_DENIED:
                raise VehicleError(f"mode {mode} denied by the vehicle (is MAVLink2 signing on? "
                                   f"give --signing-key)")
            try:
                self._wait(lambda: link.state.mode == mode, 1.5, "")
                return
            except VehicleError:
                continue
        raise VehicleError(f"the vehicle did not switch to mode {mode}; last mode {link.state.mode}")

    def _arm(self) -> None:
        link = self._require_link()
        m = link.mavutil.mavlink
        deadline = time.monotonic() + self.prearm_timeout_s
        reason = ""
        while True:
            result = self.command(m.MAV_CMD_COMPONENT_ARM_DISARM, 1)
            if result == m.MAV_RESULT_ACCEPTED:
                with link.lock:  # the next heartbeat confirms it
                    link.state.armed = True
                return
            texts = [t for t in link.state.texts if t.startswith(PREARM_PREFIXES)]
            if texts:
                reason = texts[-1]
            if result == m.MAV_RESULT_DENIED and not reason:
                reason = "arming denied (is MAVLink2 signing on? give --signing-key)"
            if time.monotonic() > deadline:
                raise VehicleError(f"the vehicle refused to arm for {self.prearm_timeout_s:g} s: "
                                   f"{reason or 'no reason given'}")
            self.log(f"arming refused, retrying: {reason}")
            time.sleep(0.25)

    def _taking_off(self) -> bool:
        """Whether the vehicle reports it is climbing or flying (its take-off was accepted)."""
        link = self._require_link()
        m = link.mavutil.mavlink
        s = link.state
        return s.armed and (s.rel_alt > 0.2 or s.landed_state in (m.MAV_LANDED_STATE_TAKEOFF,
                                                                   m.MAV_LANDED_STATE_IN_AIR))

    def _get_airborne(self) -> None:
        """GUIDED, armed and at flight height, from wherever the vehicle is now."""
        link = self._require_link()
        m = link.mavutil.mavlink
        s = link.state
        flying = s.armed and s.rel_alt > 0.5 and s.landed_state != m.MAV_LANDED_STATE_ON_GROUND
        if s.mode != GUIDED:
            self._set_mode(GUIDED)
        if not flying:
            if not s.armed:
                self._arm()
            for _ in range(10):
                result = self.command(m.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, self.alt_m)
                if result == m.MAV_RESULT_ACCEPTED or self._taking_off():
                    break  # an ACK lost on a lossy link: a repeat is denied once the climb began
                if not s.armed:
                    self._arm()
                time.sleep(0.1)
            else:
                raise VehicleError("the vehicle refused to take off (NAV_TAKEOFF)")
            self._wait(lambda: s.rel_alt >= self.alt_m - 0.3, self.goto_timeout_s,
                       f"take-off to {self.alt_m:g} m did not complete")
        if self.speed_mps:
            self.command(m.MAV_CMD_DO_CHANGE_SPEED, 1, self.speed_mps, -1)

    # ------------------------------------------------------------------ Vehicle interface
    def start(self) -> None:
        """Connect, GUIDED, arm (through PreArm), take off above home."""
        if self._link is None:
            self._connect_first()
        link = self._require_link()
        self._wait(lambda: self._xy is not None, self.connect_timeout_s,
                   "the vehicle sends no GLOBAL_POSITION_INT")
        x, y = self.position()
        if not self.inside_geofence(x, y):
            lat, lon = link.state.lat, link.state.lon
            hlat, hlon = self.field.wgs84(self.field.home)
            raise VehicleError(f"the vehicle is at {lat:.6f}, {lon:.6f}, "
                               f"{self.field.distance_outside(x, y):.0f} m from the field: start SITL "
                               f"at the field home (sim_vehicle.py -l {hlat:.6f},{hlon:.6f},0,0)")
        if self.battery_capacity_m is None:
            self._read_param("SIM_BATT_M")
            self.battery_capacity_m = link.state.params.get("SIM_BATT_M")
        self._with_link(self._get_airborne)
        self._odo_on = True
        self._started = True

    def restore(self, x: float, y: float, distance_m: float, energy_m: float) -> None:
        """Resume a journaled mission: take off, fly back to ``(x, y)``, then take up its odometers.

        The executor calls this instead of :meth:`start` on ``--resume``. The flight from home back
        to where the mission stopped is not charged to the mission (the battery check still sees it).
        """
        self.start()
        self.goto(x, y)
        with self._pos_lock:
            self._distance = float(distance_m)
        self._obs_energy = float(energy_m) - float(distance_m)

    def _read_param(self, name: str) -> None:
        link = self._require_link()
        for _ in range(3):
            link.send("param_request_read", self.target_system, 1, name.encode(), -1)
            t = time.monotonic()
            while time.monotonic() - t < 0.3:
                if name in link.state.params:
                    return
                time.sleep(0.005)

    def goto(self, x: float, y: float) -> None:
        """Fly to ``(x, y)`` local metres at flight height; return once within the arrival radius."""
        if not self._started:
            raise VehicleError("goto before start")
        if not self.inside_geofence(x, y):
            raise VehicleError(f"target ({x:.1f}, {y:.1f}) m is outside the geofence "
                               f"(field + {self.margin:g} m); not sent")
        self._target = (float(x), float(y))
        self._with_link(lambda: self._fly_to(float(x), float(y)))

    def _fly_to(self, x: float, y: float) -> None:
        link = self._require_link()
        lat, lon = self.to_wgs84(x, y)
        deadline = time.monotonic() + self.goto_timeout_s
        last_sent = 0.0
        while True:
            self._check_link()
            s = link.state
            if s.mode != GUIDED or not s.armed:
                self.log(f"vehicle left GUIDED (mode {s.mode}, armed {s.armed}); taking it back")
                self._get_airborne()
            self._check_battery(x, y)
            now = time.monotonic()
            if now - last_sent >= self.resend_s:
                link.send("set_position_target_global_int", 0, self.target_system, 1,
                          FRAME_RELATIVE_ALT_INT, POSITION_ONLY, int(round(lat * 1e7)),
                          int(round(lon * 1e7)), self.alt_m, 0, 0, 0, 0, 0, 0, 0, 0)
                self.targets_sent += 1
                last_sent = now
            px, py = self.position()
            if math.hypot(px - x, py - y) <= self.arrival_radius_m and abs(s.rel_alt - self.alt_m) < 1.0:
                return
            if now > deadline:
                raise VehicleError(f"did not reach ({x:.1f}, {y:.1f}) m within {self.goto_timeout_s:g} s")
            time.sleep(0.005)

    def _check_battery(self, x: float, y: float) -> None:
        link = self._require_link()
        pct, cap = link.state.battery_pct, self.battery_capacity_m
        if pct is None or not cap:
            return
        px, py = self.position()
        need = math.hypot(px - self.home_xy[0], py - self.home_xy[1]) * self.reserve_factor + self.reserve_m
        left = pct / 100.0 * cap
        if left < need:
            self.log(f"battery {pct:.0f}% ({left:.0f} m) below the home reserve ({need:.0f} m): RTL")
            self.command(link.mavutil.mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH)
            raise BatteryReserveError(f"battery {pct:.0f}% (~{left:.0f} m) is below the home reserve "
                                      f"({need:.0f} m): the vehicle was sent home (RTL)")

    def observe(self, cost_m: float) -> None:
        """Hover ``hover_s`` to take the picture; charge ``cost_m``."""
        def hover() -> None:
            t = time.monotonic()
            while time.monotonic() - t < self.hover_s:
                self._check_link()
                time.sleep(0.005)
        self._with_link(hover)
        self._obs_energy += float(cost_m)

    def position(self) -> tuple[float, float]:
        """Local ``(x, y)`` metres from the last GLOBAL_POSITION_INT."""
        with self._pos_lock:
            if self._xy is None:
                raise VehicleError("no position received from the vehicle yet")
            return self._xy

    @property
    def distance_m(self) -> float:
        """Horizontal metres flown since take-off, from the reported positions."""
        return self._distance

    @property
    def energy_m(self) -> float:
        """Distance plus observation costs."""
        return self._distance + self._obs_energy

    def return_home(self, timeout_s: float | None = None) -> None:
        """RTL and wait until the vehicle has landed (disarmed or reported on the ground)."""
        if not self._started:
            return

        def rtl() -> None:
            link = self._require_link()
            m = link.mavutil.mavlink
            if link.state.armed and link.state.mode != RTL:
                self.command(m.MAV_CMD_NAV_RETURN_TO_LAUNCH)
            self._wait(lambda: not link.state.armed, timeout_s or self.goto_timeout_s,
                       "the vehicle did not land after RTL")

        try:
            self._with_link(rtl)
        finally:
            self._started = False
            self._odo_on = False

    def close(self) -> None:
        """Close the link."""
        if self._link is not None:
            self._link.close()
            self._link = None

    def link_texts(self) -> list[str]:
        """The last STATUSTEXT lines heard (newest last)."""
        return list(self._link.state.texts) if self._link else []


class _Unreachable(Exception):
    """Internal: no heartbeat within the bound."""


# ---------------------------------------------------------------------- simulator process
@dataclass
class SitlProcess:
    """uavmap's MAVLink simulator running in a subprocess.

    Attributes
    ----------
    process : subprocess.Popen
        The process.
    connect : str
        The connection string to give :class:`MavlinkVehicle` (``tcp:127.0.0.1:PORT``).
    port : int
        Its TCP port.
    """

    process: subprocess.Popen
    connect: str
    port: int
    lines: list[str] = dc_field(default_factory=list)

    def stop(self, timeout_s: float = 5.0) -> None:
        """Terminate (SIGTERM, then SIGKILL after ``timeout_s``)."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=timeout_s)

    def kill(self) -> None:
        """SIGKILL, as a crash would."""
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=5.0)

    def __enter__(self) -> SitlProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def start_sitl(field: Field | None = None, *, port: int = 0, speedup: float = 20.0, loss: float = 0.0,
               signing_key: str | None = None, speed_mps: float = 5.0, prearm_s: float = 3.0,
               battery_m: float | None = None, record: str | Path | None = None, seed: int = 0,
               udpout: str = "none", timeout_s: float = 15.0) -> SitlProcess:
    """Start ``python -m sims.mavlink_sim`` with home at ``field``'s home plot; wait until it listens.

    Parameters
    ----------
    field : Field, optional
        Geo-referenced field whose home plot is the take-off point (default the paper field's).
    port : int
        TCP port on 127.0.0.1; 0 picks a free one.
    speedup, loss, signing_key, speed_mps, prearm_s, battery_m, record, seed, udpout
        Passed to the simulator (see ``python -m sims.mavlink_sim --help``).
    timeout_s : float
        How long to wait for it to report ``READY``.
    """
    args = [sys.executable, "-m", "sims.mavlink_sim", "--port", str(port), "--speedup", str(speedup),
            "--loss", str(loss), "--speed", str(speed_mps), "--prearm-seconds", str(prearm_s),
            "--udpout", udpout, "--seed", str(seed)]
    if field is not None:
        lat, lon = field.wgs84(field.home)
        args += ["--home", f"{lat:.9f},{lon:.9f}"]
    if signing_key:
        args += ["--signing-key", signing_key]
    if battery_m is not None:
        args += ["--battery-m", str(battery_m)]
    if record is not None:
        args += ["--record", str(record)]
    env = dict(os.environ)
    root = str(Path(__file__).resolve().parent.parent)
    env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    lines: list[str] = []
    ready = threading.Event()

    def reader() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line.rstrip("\n"))
            if line.startswith("READY"):
                ready.set()

    threading.Thread(target=reader, daemon=True).start()
    deadline = time.monotonic() + timeout_s
    while not ready.wait(0.05):
        if proc.poll() is not None or time.monotonic() > deadline:
            err = proc.stderr.read() if proc.poll() is not None and proc.stderr else ""
            if proc.poll() is None:
                proc.kill()
            last = err.strip().splitlines()[-1] if err.strip() else "no READY line"
            raise VehicleError(f"the MAVLink simulator did not start: {last}")
    ready_line = next(s for s in lines if s.startswith("READY"))
    tcp = next(e for e in ready_line.split()[1:] if e.startswith("tcpin:"))
    p = int(tcp.rsplit(":", 1)[1])
    return SitlProcess(proc, f"tcp:127.0.0.1:{p}", p, lines)


_launch = start_sitl


def open_vehicle(field: Field, connect: str = "tcp:127.0.0.1:5760", *, start_sitl: bool = False,
                 speedup: float = 20.0, signing_key: str | None = None, loss: float = 0.0,
                 **vehicle_kw: Any) -> tuple[MavlinkVehicle, SitlProcess | None]:
    """The vehicle for ``uavmap mission --vehicle mavlink``, and the simulator if it started one.

    With ``start_sitl`` the simulator runs on a free port with home at the field's home plot, at
    ``speedup`` times real time, and ``connect`` is ignored. The caller stops the returned process.
    """
    if field.geo is None:
        raise InputError("the field has no geo-reference, which a MAVLink mission needs: add a "
                         "[field.geo] table with lat and lon (degrees) to its TOML file",
                         field.source, field="field.geo")
    sitl = None
    if start_sitl:
        sitl = _launch(field, speedup=speedup, signing_key=signing_key, loss=loss)
        connect = sitl.connect
        vehicle_kw.setdefault("hover_s", 1.0 / max(speedup, 1.0))
    try:
        vehicle = MavlinkVehicle(field, connect, signing_key=signing_key, **vehicle_kw)
    except Exception:
        if sitl is not None:
            sitl.stop()
        raise
    return vehicle, sitl

"""The executor's vehicle over MAVLink, written against ArduCopter's GUIDED-mode conventions.

:class:`MavlinkVehicle` implements :class:`~uavmap.vehicle.Vehicle`, so the mission executor flies a
MAVLink autopilot (ArduPilot SITL, a real copter, or uavmap's own simulator, :mod:`sims`)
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
import threading
import time
from collections.abc import Callable
from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field, GeoReference
from uavmap.vehicle.ardupilot import FRAME_RELATIVE_ALT_INT, GUIDED, POSITION_ONLY, PREARM_PREFIXES, RTL
from uavmap.vehicle.base import Vehicle, VehicleError
from uavmap.vehicle.launch import SitlProcess
from uavmap.vehicle.link import Link
from uavmap.vehicle.signing import signing_key_bytes


def require_geo(field: Field) -> GeoReference:
    """The field's geo-reference; a one-line input error if it has none (a MAVLink vehicle needs one)."""
    if field.geo is None:
        raise InputError("the field has no geo-reference, which a MAVLink vehicle needs: add a "
                         "[field.geo] table with lat and lon (degrees) to its TOML file",
                         field.source, field="field.geo")
    return field.geo


class BatteryReserveError(VehicleError):
    """The battery fell to the reserve needed to get home; the vehicle was sent home (RTL)."""


class _LinkLost(Exception):
    """Internal: nothing heard from the vehicle for too long."""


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
        geo = require_geo(field)
        if not connect or not isinstance(connect, str):
            raise InputError("an empty MAVLink connection string", field="--connect")
        self.field = field
        self.geo = geo
        self.connect = connect
        self.alt_m = float(alt_m if alt_m is not None else geo.alt_m)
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
        self._link: Link | None = None
        self.process: SitlProcess | None = None
        """A simulator this vehicle started (see :func:`~uavmap.vehicle.open_vehicle`); closed with it."""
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
    def _open(self, timeout_s: float) -> Link:
        """A new link that has heard a heartbeat, or raise after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        last_error = ""
        while True:
            link: Link | None = None
            try:
                link = Link(self.connect, self.key, self.source_system, self.target_system,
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

    def _require_link(self) -> Link:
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
        """Close the link, and stop the simulator this vehicle started, if any."""
        if self._link is not None:
            self._link.close()
            self._link = None
        if self.process is not None:
            self.process.stop()
            self.process = None

    def link_texts(self) -> list[str]:
        """The last STATUSTEXT lines heard (newest last)."""
        return list(self._link.state.texts) if self._link else []


class _Unreachable(Exception):
    """Internal: no heartbeat within the bound."""

"""The executor's vehicle over MAVLink, written against ArduCopter's GUIDED-mode conventions.

:class:`MavlinkVehicle` implements :class:`~uavmap.vehicle.Vehicle`, so the mission executor flies a
MAVLink autopilot (ArduPilot SITL, a real copter, or uavmap's own simulator, :mod:`sims`)
exactly as it flies the kinematic sim. Local field metres become WGS84 through the field's
geo-reference.

How it flies
------------
- Connect with any pymavlink connection string (``tcp:127.0.0.1:5760``, ``udpin:0.0.0.0:14550``,
  a serial device), wait for a HEARTBEAT (bounded), request the data streams (ArduPilot sends
  nothing but HEARTBEAT until asked). A vehicle already armed is refused unless ``take_over``.
- Wait for a usable position as a ground station does: a 3D GPS fix, an EKF origin or
  HOME_POSITION, and a GLOBAL_POSITION_INT that is not 0, 0 (ArduPilot's report before its EKF has
  an origin); bounded by ``position_timeout_s``, saying what it still waits for.
- Set GUIDED (custom mode 4), arm (retrying with a growing pause while the autopilot refuses,
  each distinct ``PreArm:`` reason reported once; gives up after ``arm_timeout_s``), NAV_TAKEOFF
  to the geo-reference's altitude (or the one :meth:`start` is given), charged as a climb from the
  ground by the :attr:`~uavmap.vehicle.Vehicle.climb` rule, which prices the landing with it.
- Each :meth:`goto` sends SET_POSITION_TARGET_GLOBAL_INT (position only, type_mask 0x0FF8, frame
  GLOBAL_RELATIVE_ALT_INT: ``alt`` in metres above home, ArduCopter's GUIDED convention), resent every
  ``resend_s`` (no ack exists for it), and waits until the reported position is within
  ``arrival_radius_m`` and the reported height above home (GLOBAL_POSITION_INT ``relative_alt``)
  within ``arrival_alt_m`` of the target's: GUIDED sends no MISSION_ITEM_REACHED. A goto with an
  altitude flies the climb or descent (ArduCopter moves along and up at once) and charges it by the
  :attr:`~uavmap.vehicle.Vehicle.climb` rule, from the commanded height to the new one.
- :meth:`observe` hovers ``hover_s``; :meth:`return_home` commands RTL and waits for the landing.

Failsafes
---------
- Link: nothing heard from the vehicle for ``link_timeout_s`` -> stop sending targets, reconnect
  (for up to ``reconnect_timeout_s``), put the vehicle back in GUIDED (re-arming and taking off if it
  landed, e.g. after the autopilot's own GCS failsafe RTL) and resume the same target.
- Battery: if the metres left (:class:`~uavmap.vehicle.battery.BatteryGauge`: ``battery_capacity_m``,
  the simulator's SIM_BATT_M, or the autopilot's BATT_CAPACITY and current draw) fall below what
  the autopilot's RTL will use from here (:mod:`uavmap.vehicle.rtl`: climb to RTL_ALT, fly to its
  HOME_POSITION, hover RTL_LOIT_TIME, land; from its parameters where it answers) times
  ``reserve_factor`` plus ``reserve_m`` -> RTL, wait for the landing, :class:`BatteryReserveError`
  (a :class:`~uavmap.vehicle.VehicleSentHome`: the executor ends the mission there, normally).
- Geofence: a target farther than ``geofence_margin_m`` from every plot, or at a height outside
  ``(min_alt_m, max_alt_m]``, is refused before sending.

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
from uavmap.movement import Wind, wind_leg_cost
from uavmap.vehicle.ardupilot import (
    FRAME_RELATIVE_ALT_INT,
    GUIDED,
    MAX_SPEED_MPS,
    POSITION_ONLY,
    PREARM_PREFIXES,
    RTL,
    mode_name,
)
from uavmap.vehicle.base import Vehicle, VehicleError, VehicleLog, VehicleSentHome
from uavmap.vehicle.battery import BatteryGauge, BatteryReading
from uavmap.vehicle.launch import SitlProcess
from uavmap.vehicle.link import Link
from uavmap.vehicle.rtl import RtlProfile
from uavmap.vehicle.signing import signing_key_bytes


def require_geo(field: Field) -> GeoReference:
    """The field's geo-reference; a one-line input error if it has none (a MAVLink vehicle needs one)."""
    if field.geo is None:
        raise InputError("the field has no geo-reference, which a MAVLink vehicle needs: add a "
                         "[field.geo] table with lat and lon (degrees) to its TOML file",
                         field.source, field="field.geo")
    return field.geo


class BatteryReserveError(VehicleSentHome):
    """The battery fell to the reserve needed to get home; the vehicle was sent home (RTL) and landed."""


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
        Flight height above home when a goto gives none; default the geo-reference's ``alt_m``.
    speed_mps : float, optional
        Cruise speed sent with DO_CHANGE_SPEED at start; default the autopilot's own.
    signing_key : str, optional
        MAVLink2 signing passphrase (or 64 hex digits), as MAVProxy's ``signing setup``.
    arrival_radius_m : float
        Horizontal distance to a target that counts as arrived.
    arrival_alt_m : float
        Vertical distance to a target's height that counts as arrived.
    min_alt_m, max_alt_m : float
        The altitude fence: target heights above home outside ``(min_alt_m, max_alt_m]`` are refused.
    hover_s : float
        Wall seconds to hover per observation.
    connect_timeout_s, position_timeout_s, arm_timeout_s, link_timeout_s, reconnect_timeout_s : float
        Bounds on waiting for the first heartbeat, for a usable position, for the autopilot to
        accept arming (ArduPilot refuses for 30-40 s of its time after boot), on silence before
        the link counts as lost, and on getting it back.
    geofence_margin_m : float
        How far from the field's plots a target may be.
    battery_capacity_m : float, optional
        Battery capacity in metres of flight (``--battery-m``); default: the simulator's
        ``SIM_BATT_M``, else the autopilot's ``BATT_CAPACITY`` with its current draw (see
        :mod:`uavmap.vehicle.battery`); if none exists the reserve check is off and says so.
    reserve_factor, reserve_m : float
        The home reserve: what RTL uses from here x ``reserve_factor`` + ``reserve_m`` metres.
    take_over : bool
        Fly a vehicle that is already armed when we connect (otherwise refused).
    log : callable, optional
        ``log(phase, message)`` for every notable event: ``connect``, ``position``, ``home``,
        ``battery``, ``arming``, ``takeoff``, ``link``, ``mode``, ``rtl``, ``landed``, ``resume``.
    """

    def __init__(self, field: Field, connect: str = "tcp:127.0.0.1:5760", *, alt_m: float | None = None,
                 speed_mps: float | None = None, signing_key: str | bytes | None = None,
                 arrival_radius_m: float = 0.5, arrival_alt_m: float = 0.5, min_alt_m: float = 1.0,
                 max_alt_m: float = 120.0, hover_s: float = 0.5, connect_timeout_s: float = 10.0,
                 position_timeout_s: float = 120.0, arm_timeout_s: float = 120.0,
                 link_timeout_s: float = 2.0, reconnect_timeout_s: float = 30.0,
                 command_timeout_s: float = 0.3, command_retries: int = 10, resend_s: float = 0.25,
                 goto_timeout_s: float = 300.0, geofence_margin_m: float = 10.0,
                 battery_capacity_m: float | None = None, reserve_factor: float = 1.3,
                 reserve_m: float = 30.0, take_over: bool = False, source_system: int = 255,
                 target_system: int = 1, log: VehicleLog | None = None) -> None:
        geo = require_geo(field)
        if not connect or not isinstance(connect, str):
            raise InputError("an empty MAVLink connection string", field="--connect")
        for name, value in (("--arm-timeout", arm_timeout_s), ("--battery-m", battery_capacity_m)):
            if value is not None and not value > 0:
                raise InputError(f"must be a positive number, got {value:g}", field=name)
        if speed_mps is not None and not (math.isfinite(speed_mps) and 0 < speed_mps <= MAX_SPEED_MPS):
            raise InputError(f"cruise speed must be in (0, {MAX_SPEED_MPS:g}] m/s, got {speed_mps:g}",
                             field="speed_mps")
        self.field = field
        self.geo = geo
        self.connect = connect
        self.alt_m = float(alt_m if alt_m is not None else geo.alt_m)
        self.speed_mps = speed_mps
        self.key = None if signing_key in (None, "") else signing_key_bytes(signing_key)  # type: ignore[arg-type]
        self.arrival_radius_m = arrival_radius_m
        self.arrival_alt_m = arrival_alt_m
        self.min_alt_m = min_alt_m
        self.max_alt_m = max_alt_m
        self._target_alt = self.alt_m
        self._climb_energy = 0.0
        self.rtl = RtlProfile()
        """What the autopilot's RTL flies (its parameters, read with the battery source)."""
        self.hover_s = hover_s
        self.connect_timeout_s = connect_timeout_s
        self.position_timeout_s = position_timeout_s
        self.arm_timeout_s = arm_timeout_s
        self.link_timeout_s = link_timeout_s
        self.reconnect_timeout_s = reconnect_timeout_s
        self.command_timeout_s = command_timeout_s
        self.command_retries = command_retries
        self.resend_s = resend_s
        self.goto_timeout_s = goto_timeout_s
        self.margin = geofence_margin_m
        self.battery_capacity_m = battery_capacity_m
        self.battery = BatteryGauge()
        self.reserve_factor = reserve_factor
        self.reserve_m = reserve_m
        self.take_over = take_over
        self.source_system = source_system
        self.target_system = target_system
        self.log: VehicleLog = log or (lambda _phase, _message: None)
        hx, hy = field.centers[field.home]
        self.home_plot_xy = (float(hx), float(hy))
        self._home: tuple[float, float] | None = None
        self._link: Link | None = None
        self.process: SitlProcess | None = None
        """A simulator this vehicle started (see :func:`~uavmap.vehicle.open_vehicle`); closed with it."""
        self._pos_lock = threading.Lock()
        self._xy: tuple[float, float] | None = None
        self._odo_on = False
        self._distance = 0.0
        self._wind_extra = 0.0
        self._obs_energy = 0.0
        self._m_per_mah: float | None = None
        """Metres of flight per mAh of a battery whose capacity is known in both (uavmap's simulator)."""
        self._batt_ref: tuple[float, float, float] | None = None  # (mAh used, boot s, modelled metres)
        self._batt_seen = 0
        self._measured = 0.0
        """Battery-measured flight minus the modelled flight since the reference (in wind only)."""
        self._windy = False
        self._texts_read = 0
        self._cruise_mps = speed_mps or 5.0
        self._airspeed_mps = self._cruise_mps
        self.reconnects = 0
        self.targets_sent = 0
        self._started = False

    # ------------------------------------------------------------------ geometry
    def to_wgs84(self, x: float, y: float) -> tuple[float, float]:
        """Latitude and longitude of local point ``(x, y)``."""
        return self.geo.to_wgs84(x, y)

    def inside_geofence(self, x: float, y: float) -> bool:
        """Whether ``(x, y)`` is within ``geofence_margin_m`` of some plot of the field (a non-finite
        point never is)."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return False
        return self.field.distance_outside(x, y) <= self.margin + 1e-9

    @property
    def home_xy(self) -> tuple[float, float]:
        """Where RTL goes: the autopilot's HOME_POSITION in local metres (the home plot until known)."""
        link = self._link
        if link is not None and link.state.home is not None:
            self._home = self.geo.from_wgs84(link.state.home[0], link.state.home[1])
        return self._home if self._home is not None else self.home_plot_xy

    def _on_position(self, lat: float, lon: float, rel_alt: float) -> None:
        x, y = self.geo.from_wgs84(lat, lon)
        with self._pos_lock:
            if self._odo_on:
                self._measure_flight()
            if self._xy is not None and self._odo_on and rel_alt > 0.5:
                d = math.hypot(x - self._xy[0], y - self._xy[1])
                self._distance += d
                self._wind_extra += self._in_wind(x - self._xy[0], y - self._xy[1], d)
            self._xy = (x, y)

    def _measure_flight(self) -> None:
        """In wind, take the flight's energy from the battery (called with each position, under the
        position lock): at each new BATTERY_STATUS the energy flown since the reference is the mAh
        used x metres per mAh, less the battery's hover charge (``SIM_HOVER_MPS`` x seconds on the
        autopilot's clock); between readings the movement model prices the moves in the estimated
        wind, so the count is measured at every reading and modelled only since the last one. Only
        a battery known in both mAh and metres (uavmap's simulator: ``SIM_BATT_M`` and
        ``BATT_CAPACITY``) measures metres; otherwise (and in still air) the count is the model's."""
        link = self._link
        if self._m_per_mah is None or link is None:
            return
        s = link.state
        if s.consumed_mah is None or s.battery_readings == self._batt_seen:
            return
        self._batt_seen = s.battery_readings
        model = self._distance + self._wind_extra
        if self._batt_ref is None:
            self._batt_ref = (s.consumed_mah, s.boot_s, model)
            return
        est = self.wind_estimate()
        self._windy = self._windy or (est is not None and not est.calm)
        if not self._windy:
            return
        mah, boot, model0 = self._batt_ref
        hover = (self.battery.hover_mps or 0.0) * max(0.0, s.boot_s - boot)
        self._measured = (s.consumed_mah - mah) * self._m_per_mah - hover - (model - model0)

    def _in_wind(self, dx: float, dy: float, d: float) -> float:
        """Metres a move of ``(dx, dy)`` costs beyond its length in the estimated wind (the movement
        model at the autopilot's WPNAV_SPEED; a move it forbids is charged at 0.5 m/s over the ground)."""
        est = self.wind_estimate()
        if est is None or est.calm or d == 0:
            return 0.0
        w = est.vector(self.geo.heading_deg)
        cost = float(wind_leg_cost(dx, dy, w, self._airspeed_mps))  # type: ignore[arg-type]
        return (cost if math.isfinite(cost) else d * self._airspeed_mps / 0.5) - d

    def wind_estimate(self) -> Wind | None:
        """The autopilot's wind estimate (its last WIND message), ``None`` before one is heard."""
        link = self._link
        if link is None or link.state.wind is None:
            return None
        spd, frm = link.state.wind
        return Wind(round(spd, 3), round(frm, 3) % 360.0)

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
                        self._texts_read = 0
                        return link
                    time.sleep(0.01)
                link.close()
                last_error = "connection closed" if link.eof else "no heartbeat"
            if time.monotonic() >= deadline:
                raise _Unreachable(last_error)
            time.sleep(0.2)

    def open_link(self) -> None:
        """Connect (bounded by ``connect_timeout_s``) and request the streams; :meth:`start` does it too."""
        if self._link is not None:
            return
        self.log("connect", f"connecting to {self.connect}")
        try:
            self._link = self._open(self.connect_timeout_s)
        except _Unreachable as e:
            raise InputError(f"no MAVLink vehicle answered at {self.connect} within "
                             f"{self.connect_timeout_s:g} s ({e}): is the autopilot or SITL running "
                             f"(try --start-sitl)?", field="--connect") from None
        s = self._link.state
        self.log("connect", f"connected to {self.connect}: mode {mode_name(s.mode)}, "
                            f"{'armed' if s.armed else 'disarmed'}")
        self._request_streams()

    def _request_streams(self) -> None:
        link = self._require_link()
        m = link.mavutil.mavlink
        for sid, hz in ((m.MAV_DATA_STREAM_EXTENDED_STATUS, 2), (m.MAV_DATA_STREAM_POSITION, 10),
                        (m.MAV_DATA_STREAM_EXTRA1, 4), (m.MAV_DATA_STREAM_EXTRA2, 4),
                        (m.MAV_DATA_STREAM_EXTRA3, 2)):  # ArduPilot: BATTERY_STATUS is in EXTRA3
            link.send("request_data_stream", self.target_system, 1, sid, hz, 1)
        for msg_id, hz in ((m.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, 20),
                           (m.MAVLINK_MSG_ID_EXTENDED_SYS_STATE, 2),  # in no ArduPilot stream group
                           (m.MAVLINK_MSG_ID_BATTERY_STATUS, 10)):  # the energy measured in wind
            link.send("command_long", self.target_system, 1, m.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                      msg_id, int(1e6 / hz), 0, 0, 0, 0, 0)
        self._request_home()

    def _request_home(self) -> None:
        """Ask once for HOME_POSITION and GPS_GLOBAL_ORIGIN (they are not streamed); no ack awaited."""
        link = self._require_link()
        m = link.mavutil.mavlink
        for msg_id in (m.MAVLINK_MSG_ID_HOME_POSITION, m.MAVLINK_MSG_ID_GPS_GLOBAL_ORIGIN):
            link.send("command_long", self.target_system, 1, m.MAV_CMD_REQUEST_MESSAGE, 0, msg_id,
                      0, 0, 0, 0, 0, 0)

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
        self.log("link", f"link lost: nothing heard for {self.link_timeout_s:g} s; holding and reconnecting")
        if self._link is not None:
            self._link.close()
            self._link = None
        try:
            self._link = self._open(self.reconnect_timeout_s)
        except _Unreachable as e:
            raise VehicleError(f"MAVLink link to {self.connect} lost and not back within "
                               f"{self.reconnect_timeout_s:g} s ({e})") from None
        self.reconnects += 1
        self.log("link", f"link back after reconnect #{self.reconnects}")
        self._request_streams()
        state = self._link.state  # fresh: whether it still flies is told by this link, not the last one
        self._wait(lambda: state.lat is not None, 5.0, "no position after reconnecting")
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

    def _new_texts(self) -> list[str]:
        """STATUSTEXT lines heard since the last call."""
        s = self._require_link().state
        new = s.n_texts - self._texts_read
        self._texts_read = s.n_texts
        return s.texts[-new:] if 0 < new <= len(s.texts) else list(s.texts) if new > 0 else []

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
        self.log("mode", f"switching from {mode_name(link.state.mode)} to {mode_name(mode)}")
        for _ in range(5):
            result = self.command(m.MAV_CMD_DO_SET_MODE, m.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, mode)
            if result == m.MAV_RESULT_ACCEPTED:
                with link.lock:  # the next heartbeat confirms it
                    link.state.mode = mode
                return
            if result == m.MAV_RESULT_DENIED:
                raise VehicleError(f"mode {mode_name(mode)} denied by the vehicle (is MAVLink2 signing "
                                   f"on? give --signing-key)")
            try:
                self._wait(lambda: link.state.mode == mode, 1.5, "")
                return
            except VehicleError:
                continue
        raise VehicleError(f"the vehicle did not switch to {mode_name(mode)}; last mode "
                           f"{mode_name(link.state.mode)}")

    def _arm(self) -> None:
        """Arm, pausing 0.5, 1, 2, 2... s between refusals; each distinct reason is logged once."""
        link = self._require_link()
        m = link.mavutil.mavlink
        t0 = time.monotonic()
        deadline = t0 + self.arm_timeout_s
        reasons: list[str] = []
        pause = 0.5
        self._new_texts()
        self.log("arming", "arming")
        while True:
            result = self.command(m.MAV_CMD_COMPONENT_ARM_DISARM, 1)
            if result == m.MAV_RESULT_ACCEPTED:
                with link.lock:  # the next heartbeat confirms it
                    link.state.armed = True
                self.log("arming", f"armed after {time.monotonic() - t0:.1f} s")
                return
            for text in self._new_texts():
                if text.startswith(PREARM_PREFIXES):
                    reason = text.split(":", 1)[1].strip()
                    if reason not in reasons:
                        reasons.append(reason)
                        self.log("arming", f"arming refused: {reason}")
            if result == m.MAV_RESULT_DENIED and not reasons:
                reasons.append("arming denied (is MAVLink2 signing on? give --signing-key)")
            if time.monotonic() > deadline:
                raise VehicleError(f"the vehicle refused to arm for {self.arm_timeout_s:g} s "
                                   f"(--arm-timeout): {'; '.join(reasons) or 'no reason given'}")
            time.sleep(max(0.0, min(pause, deadline - time.monotonic())))
            pause = min(2 * pause, 2.0)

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
            alt = self._target_alt
            self.log("takeoff", f"taking off to {alt:g} m")
            for _ in range(10):
                result = self.command(m.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt)
                if result == m.MAV_RESULT_ACCEPTED or self._taking_off():
                    break  # an ACK lost on a lossy link: a repeat is denied once the climb began
                if not s.armed:
                    self._arm()
                time.sleep(0.1)
            else:
                raise VehicleError("the vehicle refused to take off (NAV_TAKEOFF)")
            self._wait(lambda: s.rel_alt >= alt - 0.3, self.goto_timeout_s,
                       f"take-off to {alt:g} m did not complete")
            self.log("takeoff", f"at {s.rel_alt:.1f} m above home")
            self.battery.took_off(self._battery_reading(), self.energy_m)
        if self.speed_mps:
            self.command(m.MAV_CMD_DO_CHANGE_SPEED, 1, self.speed_mps, -1)

    # ------------------------------------------------------------------ before take-off
    def _position_wait_reason(self) -> str:
        """What is still missing for a usable position ('' once there is one)."""
        s = self._require_link().state
        missing = []
        if s.lat is None:
            missing.append("position reported as 0, 0 (no EKF origin yet)" if s.zero_positions
                           else "no GLOBAL_POSITION_INT yet")
        if s.gps_fix is not None and s.gps_fix < 3:
            missing.append(f"GPS fix type {s.gps_fix} (a 3D fix is 3)")
        if s.home is None and s.origin is None:
            missing.append("no HOME_POSITION or EKF origin yet")
        return "; ".join(missing)

    def _wait_for_position(self) -> None:
        """Wait, as a ground station does, for a position the autopilot itself trusts."""
        t0 = time.monotonic()
        last_reason, last_log, last_ask = "", 0.0, t0
        s = self._require_link().state
        while reason := self._position_wait_reason():
            self._check_link()
            now = time.monotonic()
            if reason != last_reason or now - last_log > 10.0:
                self.log("position", f"waiting for a usable position: {reason}")
                last_reason, last_log = reason, now
            silent = not (s.zero_positions or s.lat is not None)
            if now - last_ask > 2.0:
                if silent:  # a stream request lost, or refused
                    self._request_streams()
                self._request_home()
                last_ask = now
            if silent and now - t0 > min(10.0, self.position_timeout_s):
                raise VehicleError(f"the vehicle sends no position (GLOBAL_POSITION_INT) though asked "
                                   f"for {min(10.0, self.position_timeout_s):g} s: is MAVLink2 signing on? "
                                   f"give --signing-key")
            if now - t0 > self.position_timeout_s:
                raise VehicleError(f"no usable position from the vehicle within "
                                   f"{self.position_timeout_s:g} s: {reason}")
            time.sleep(0.02)
        fix = f"GPS fix type {s.gps_fix}" if s.gps_fix is not None else "no GPS report"
        self.log("position", f"position {s.lat:.7f}, {s.lon:.7f} after {time.monotonic() - t0:.1f} s ({fix})")

    def _refuse_take_over(self, resuming: bool) -> None:
        s = self._require_link().state
        if not s.armed:
            return
        if self.take_over or resuming:
            why = "--take-over" if self.take_over else "resuming its journaled mission"
            self.log("connect", f"the vehicle is already armed (mode {mode_name(s.mode)}): taking it over "
                                f"({why})")
            return
        raise VehicleError(f"the vehicle at {self.connect} is already armed (mode {mode_name(s.mode)}): "
                           f"not taking over a vehicle in use; give --take-over to fly it anyway")

    def _read_param(self, name: str) -> float | None:
        return self._read_params([name]).get(name)

    def _read_params(self, names: list[str]) -> dict[str, float]:
        """The values of ``names`` the autopilot answers within 3 x 0.3 s (all asked at once)."""
        link = self._require_link()
        for _ in range(3):
            missing = [n for n in names if n not in link.state.params]
            for name in missing:
                link.send("param_request_read", self.target_system, 1, name.encode(), -1)
            t = time.monotonic()
            while time.monotonic() - t < 0.3 and any(n not in link.state.params for n in missing):
                time.sleep(0.005)
        return {n: link.state.params[n] for n in names if n in link.state.params}

    def _setup_battery(self) -> None:
        """Choose the battery source (see :mod:`uavmap.vehicle.battery`) and say which."""
        if self.battery.enabled:
            return
        if self.battery_capacity_m is not None:
            self.battery = BatteryGauge(capacity_m=self.battery_capacity_m, source="--battery-m")
        elif (sim_m := self._read_param("SIM_BATT_M")) is not None and sim_m > 0:
            self.battery_capacity_m = sim_m
            if (mah := self._read_param("BATT_CAPACITY")) is not None and mah > 0:
                self._m_per_mah = sim_m / mah
            self.battery = BatteryGauge(capacity_m=sim_m, source="the simulator's SIM_BATT_M",
                                        hover_mps=self._read_param("SIM_HOVER_MPS"))
        elif (mah := self._read_param("BATT_CAPACITY")) is not None and mah > 0 \
                and self._read_param("BATT_MONITOR") != 0:
            wpnav = self._read_param("WPNAV_SPEED")
            if self.speed_mps is None and wpnav:
                self._cruise_mps = wpnav / 100.0
            self.battery = BatteryGauge(capacity_mah=mah, source="the autopilot's BATT_CAPACITY")
        else:
            self.battery = BatteryGauge(source="no --battery-m, no BATT_CAPACITY from the autopilot")
        self.log("battery", self.battery.describe())
        if self.battery.enabled:
            self.rtl = RtlProfile.read(self._read_params)
            self.log("battery", f"home reserve = what RTL uses from here x {self.reserve_factor:g} + "
                                f"{self.reserve_m:g} m; {self.rtl.describe()}")

    # ------------------------------------------------------------------ Vehicle interface
    def start(self, alt_m: float | None = None) -> None:
        """Connect, wait for a usable position, GUIDED, arm (through PreArm), take off above home
        to ``alt_m`` (default ``alt_m`` of the constructor)."""
        self._start(resuming=False, alt_m=alt_m)

    def _start(self, resuming: bool, alt_m: float | None = None) -> None:
        self._target_alt = self.alt_m if alt_m is None else self._checked_alt(alt_m)
        if self._link is None:
            self.open_link()
            self._refuse_take_over(resuming)
        link = self._require_link()
        self._wait_for_position()
        x, y = self.position()
        if not self.inside_geofence(x, y):
            lat, lon = link.state.lat, link.state.lon
            hlat, hlon = self.field.wgs84(self.field.home)
            raise VehicleError(f"the vehicle is at {lat:.6f}, {lon:.6f}, "
                               f"{self.field.distance_outside(x, y):.0f} m from the field: start SITL "
                               f"at the field home (sim_vehicle.py -l {hlat:.6f},{hlon:.6f},0,0)")
        self._setup_battery()
        wpnav = self._with_link(lambda: self._read_param("WPNAV_SPEED"))
        # its legs' airspeed in wind: the cruise speed it is told (DO_CHANGE_SPEED), else WPNAV_SPEED
        self._airspeed_mps = self.speed_mps or (wpnav / 100.0 if wpnav else self._cruise_mps)
        if not resuming:  # the take-off's climb (and the landing it owes), before the battery's baseline
            self._climb_energy = self.climb.take_off(self._target_alt)
        self._with_link(self._get_airborne)
        hx, hy = self.home_xy
        self.log("home", f"home (the RTL point) at ({hx:.1f}, {hy:.1f}) m, "
                         f"{math.hypot(hx - self.home_plot_xy[0], hy - self.home_plot_xy[1]):.1f} m from "
                         f"the home plot's centre")
        with self._pos_lock:
            self._batt_ref, self._measured = None, 0.0  # the battery's count starts with the odometer's
        self._odo_on = True
        self._started = True

    def restore(self, x: float, y: float, distance_m: float, energy_m: float,
                alt_m: float | None = None) -> None:
        """Resume a journaled mission: take off (or take the flying vehicle back), fly to ``(x, y)``
        at ``alt_m`` (default the flight height).

        The executor calls this instead of :meth:`start` on ``--resume``. The flight back to where
        the mission stopped is not charged to the mission (the battery check still sees it: a reserve
        RTL on the way raises :class:`BatteryReserveError` with the journal's odometers kept, and
        the executor ends the mission there, normally). A vehicle still armed from the interrupted
        mission is taken over without ``take_over``.
        """
        self._start(resuming=True, alt_m=alt_m)
        self.log("resume", f"flying back to ({x:.1f}, {y:.1f}) m at {self._target_alt:g} m, where the "
                           f"mission stopped")
        try:
            self.goto(x, y)
        finally:  # the journal's odometers, also when the reserve sent it home on the way back
            with self._pos_lock:
                self._distance = float(distance_m)
                self._wind_extra = 0.0
                self._batt_ref, self._measured = None, 0.0
            self._climb_energy = 0.0
            self._obs_energy = float(energy_m) - float(distance_m)
        self.battery.took_off(self._battery_reading(), self.energy_m)  # learn metres per mAh from here

    def _checked_alt(self, alt_m: float) -> float:
        """``alt_m`` as a float if inside the altitude fence, else a :class:`VehicleError`."""
        alt = float(alt_m)
        if not (math.isfinite(alt) and self.min_alt_m < alt <= self.max_alt_m):
            raise VehicleError(f"target height {alt:g} m is outside the altitude fence "
                               f"({self.min_alt_m:g}, {self.max_alt_m:g}] m above home; not sent")
        return alt

    def goto(self, x: float, y: float, alt_m: float | None = None) -> None:
        """Fly to ``(x, y)`` local metres at ``alt_m`` above home (default: the present target height);
        return once within the arrival radius and height."""
        if not self._started:
            raise VehicleError("goto before start")
        if not self.inside_geofence(x, y):
            raise VehicleError(f"target ({x:.1f}, {y:.1f}) m is outside the geofence "
                               f"(field + {self.margin:g} m); not sent")
        before = self._target_alt
        self._target_alt = before if alt_m is None else self._checked_alt(alt_m)
        self._with_link(lambda: self._fly_to(float(x), float(y)))
        if self._target_alt != before:
            self._climb_energy += self.climb.cost(before, self._target_alt)

    def altitude_m(self) -> float:
        """Height above home from the last GLOBAL_POSITION_INT (``relative_alt``), metres."""
        return self._require_link().state.rel_alt

    def _fly_to(self, x: float, y: float) -> None:
        link = self._require_link()
        lat, lon = self.to_wgs84(x, y)
        alt = self._target_alt
        if not (math.isfinite(lat) and math.isfinite(lon) and math.isfinite(alt)
                and -90.0 <= lat <= 90.0 and -180.0 <= lon <= 180.0):  # the last guard before the radio
            raise VehicleError(f"target {lat:g}, {lon:g} at {alt:g} m is not a place on the globe; not sent")
        deadline = time.monotonic() + self.goto_timeout_s
        last_sent = 0.0
        while True:
            self._check_link()
            s = link.state
            if s.mode != GUIDED or not s.armed:
                self.log("mode", f"the vehicle left GUIDED (mode {mode_name(s.mode)}, "
                                 f"{'armed' if s.armed else 'disarmed'}); taking it back")
                self._get_airborne()
            self._check_battery()
            now = time.monotonic()
            alt = self._target_alt
            if now - last_sent >= self.resend_s:
                link.send("set_position_target_global_int", 0, self.target_system, 1,
                          FRAME_RELATIVE_ALT_INT, POSITION_ONLY, int(round(lat * 1e7)),
                          int(round(lon * 1e7)), alt, 0, 0, 0, 0, 0, 0, 0, 0)
                self.targets_sent += 1
                last_sent = now
            px, py = self.position()
            if math.hypot(px - x, py - y) <= self.arrival_radius_m and \
                    abs(s.rel_alt - alt) <= self.arrival_alt_m:
                return
            if now > deadline:
                raise VehicleError(f"did not reach ({x:.1f}, {y:.1f}) m within {self.goto_timeout_s:g} s")
            time.sleep(0.005)

    def _battery_reading(self) -> BatteryReading:
        s = self._require_link().state
        return BatteryReading(s.battery_pct, s.current_a, s.consumed_mah)

    def battery_left_m(self) -> float | None:
        """Metres of flight the battery still holds, by the chosen source; None if unknown."""
        return self.battery.metres_left(self._battery_reading(), self.energy_m, self._cruise_mps)

    def _check_battery(self) -> None:
        left = self.battery_left_m()
        if left is None:
            return
        need = self.reserve_need_m()
        if left >= need:
            return
        pct = self._require_link().state.battery_pct
        why = f"battery {pct:.0f}% (~{left:.0f} m of flight) is below the home reserve ({need:.0f} m)"
        self.log("battery", f"{why}: the vehicle was sent home (RTL)")
        self._rtl_and_land(self.goto_timeout_s)
        self._started = False
        self._odo_on = False
        raise BatteryReserveError(f"{why}; RTL landed it at home")

    def reserve_need_m(self) -> float:
        """The home reserve now: what RTL will use from here (its legs priced by the battery source,
        the way home in the estimated wind) x ``reserve_factor`` + ``reserve_m``, metres."""
        px, py = self.position()
        hx, hy = self.home_xy
        way = math.hypot(px - hx, py - hy)
        way += self._in_wind(hx - px, hy - py, way)  # in the estimated wind: its still-air metres
        legs = self.rtl.legs(way, max(0.0, self._require_link().state.rel_alt))
        rtl_m = self.battery.rtl_need_m(legs, self._battery_reading(), self.energy_m, self._cruise_mps)
        return rtl_m * self.reserve_factor + self.reserve_m

    def observe(self, cost_m: float) -> None:
        """Hover ``hover_s`` to take the picture; charge ``cost_m``."""
        def hover() -> None:
            t = time.monotonic()
            while time.monotonic() - t < self.hover_s:
                self._check_link()
                self._check_battery()
                time.sleep(0.005)
        self._with_link(hover)
        self._obs_energy += float(cost_m)

    def position(self) -> tuple[float, float]:
        """Local ``(x, y)`` metres from the last usable GLOBAL_POSITION_INT."""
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
        """Flight (the odometer; in wind the movement model in the estimated wind, measured by the
        battery where it can: :meth:`_measure_flight`) plus climbs (by the climb rule) plus
        observation costs."""
        return self._distance + self._wind_extra + self._measured + self._climb_energy + self._obs_energy

    def _rtl_and_land(self, timeout_s: float) -> None:
        link = self._require_link()
        m = link.mavutil.mavlink
        if link.state.armed and link.state.mode != RTL:
            hx, hy = self.home_xy
            self.log("rtl", f"RTL to home ({hx:.1f}, {hy:.1f}) m")
            self.command(m.MAV_CMD_NAV_RETURN_TO_LAUNCH)
        self._wait(lambda: not link.state.armed, timeout_s, "the vehicle did not land after RTL")
        x, y = self.position()
        hx, hy = self.home_xy
        self.log("landed", f"landed and disarmed at ({x:.1f}, {y:.1f}) m, {math.hypot(x - hx, y - hy):.1f} m "
                           f"from home")

    def return_home(self, timeout_s: float | None = None) -> None:
        """RTL and wait until the vehicle has landed and disarmed."""
        if not self._started:
            return
        try:
            self._with_link(lambda: self._rtl_and_land(timeout_s or self.goto_timeout_s))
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

"""The simulated quadrotor: flight physics, modes, arming and the failsafes, on a simulated clock.

Nothing here speaks MAVLink: :class:`Copter` is the vehicle's state and the rules ArduCopter applies
to it (what may arm, what a mode does, how RTL and LAND end, when a failsafe fires). The autopilot
(:mod:`sims.autopilot`) turns messages into calls on it and its state into telemetry. It tells what
happens through ``say(severity, text)``, ArduPilot's STATUSTEXT.

Positions are local metres from where it booted: east (x), north (y), up (z). As in ArduPilot,
there is no home until the EKF has an origin, home is then set there and moved to wherever the
copter arms, and RTL returns to it.

**Wind** (``SIM_WIND_SPD``, ``SIM_WIND_DIR``, ``SIM_WIND_TURB``, read live as ArduPilot's SITL does):
the copter flies its legs at WPNAV_SPEED through the air, crabbing to hold the track, so its ground
speed comes from the wind triangle and its battery pays the time in the air at that airspeed
(uavmap's movement model, :func:`uavmap.movement.wind_leg_cost`). The turbulence is an AR(1) gust
of that standard deviation per axis, correlated over :data:`uavmap.movement.GUST_TIME_S` and drawn
from the wind seed; its cross-track part drifts the copter off its line (the controller steers back). WIND
(ardupilotmega) reports the wind low-passed over :data:`WIND_ESTIMATE_S`, as an EKF's estimate.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.config import SimConfig
from uavmap.movement import GUST_TIME_S, MIN_GROUND_MPS, ground_speed
from uavmap.vehicle.ardupilot import GUIDED, LAND, LOITER, RTL, STABILIZE, mode_name

SUPPORTED_MODES = (STABILIZE, GUIDED, LOITER, RTL, LAND)
ARMABLE_MODES = (STABILIZE, GUIDED, LOITER)

Say = Callable[[int, str], None]


WIND_ESTIMATE_S = 20.0
"""Time constant of the wind estimate WIND reports, seconds."""

HOLD_M = 0.3
"""Within this of its target (and at a target once reached) the copter holds the point: no drift, its
hover paid as in calm air (SIM_HOVER_MPS): the gusts do not push it off and charge the way back."""

DRIFT_SHARE = 0.5
"""Share of the cross-track gust the position controller lets through as drift."""


class Copter:
    """State and rules of the simulated ArduCopter.

    Parameters
    ----------
    config : SimConfig
        Speeds, rates, battery and boot-time PreArm.
    params : dict
        The autopilot's parameters (shared with the parameter protocol): ``ARMING_CHECK``,
        ``FS_GCS_ENABLE`` and ``FS_GCS_TIMEOUT`` are read live.
    say : callable
        ``say(severity, text)`` sends a STATUSTEXT.
    """

    def __init__(self, config: SimConfig, params: dict[str, float], say: Say) -> None:
        self.cfg = config
        self.params = params
        self.say = say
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
        self._loiter_until = 0.0
        self.speed = config.speed_mps
        self.flown_m = 0.0
        self.battery_used_m = 0.0
        self._gusts = random.Random(config.wind_seed)
        self._gust = [0.0, 0.0]
        self.wind_estimate = [0.0, 0.0]
        """The wind the copter reports (east, north m/s, where it blows to), low-passed."""
        self._w: tuple[float, float] | None = None
        self._held: tuple[float, float, float] | None = None  # a target reached: held without drift
        self._estimated = False
        self.failsafe = ""
        self.home: tuple[float, float, float] | None = None
        self.home_changes = 0
        self._prearm_told = False
        self._ready_told = False

    @property
    def battery_pct(self) -> float:
        """Battery remaining, percent."""
        return max(0.0, 100.0 * (1.0 - self.battery_used_m / self.cfg.battery_m))

    @property
    def origin_set(self) -> bool:
        """Whether the EKF has its origin (a position to report)."""
        return self.t_sim >= self.cfg.origin_time_s

    @property
    def gps_fix(self) -> int:
        """GPS_RAW_INT fix type: 1 (no fix) at boot, 3 (3D) from 0.6 of the origin time."""
        return 3 if self.t_sim >= 0.6 * self.cfg.origin_time_s else 1

    def _set_home(self) -> None:
        self.home = (self.pos[0], self.pos[1], self.pos[2])
        self.home_changes += 1

    @property
    def boot_ms(self) -> int:
        """Simulated milliseconds since boot."""
        return int(self.t_sim * 1000) & 0xFFFFFFFF

    # ------------------------------------------------------------------ arming and modes
    def arm(self, arm: bool, force: bool) -> int:
        """Arm or disarm; a MAV_RESULT."""
        if not arm:
            if not self.landed and not force:
                self.say(mavlink.MAV_SEVERITY_CRITICAL, "Disarm: vehicle is flying")
                return mavlink.MAV_RESULT_FAILED
            self.disarm()
            return mavlink.MAV_RESULT_ACCEPTED
        if self.armed:
            return mavlink.MAV_RESULT_ACCEPTED
        reason = self.prearm_failure()
        if reason and not force:
            self.say(mavlink.MAV_SEVERITY_CRITICAL, f"PreArm: {reason}")
            return mavlink.MAV_RESULT_FAILED
        if self.mode not in ARMABLE_MODES:
            self.say(mavlink.MAV_SEVERITY_CRITICAL, "Arm: Mode not armable")
            return mavlink.MAV_RESULT_FAILED
        self.armed = True
        self.failsafe = ""
        self._set_home()  # ArduPilot: home is where the copter arms
        self.say(mavlink.MAV_SEVERITY_INFO, "Arming motors")
        return mavlink.MAV_RESULT_ACCEPTED

    def prearm_failure(self) -> str:
        """Why arming would be refused now ('' if it would not)."""
        if self.params.get("ARMING_CHECK", 1.0) == 0:
            return ""
        if self.t_sim < self.cfg.prearm_s:
            return "Need Position Estimate"
        if self.battery_pct < 10:
            return "Battery below minimum arming capacity"
        return ""

    def disarm(self) -> None:
        """Stop the motors and forget every target."""
        if self.armed:
            self.say(mavlink.MAV_SEVERITY_INFO, "Disarming motors")
        self.armed = False
        self.target = None
        self.vel_target = None
        self.rtl_phase = ""

    def set_mode(self, mode: int) -> int:
        """Switch flight mode; a MAV_RESULT."""
        if mode not in SUPPORTED_MODES:
            self.say(mavlink.MAV_SEVERITY_WARNING, f"Mode change to {mode} failed: unsupported")
            return mavlink.MAV_RESULT_FAILED
        if mode != self.mode:
            self.mode = mode
            self.target = None if mode != GUIDED else self.hold_point()
            self.vel_target = None
            self.rtl_phase = "climb" if mode == RTL else ""
            if mode in (LOITER, STABILIZE) and not self.landed:
                self.target = self.hold_point()
        return mavlink.MAV_RESULT_ACCEPTED

    @property
    def mode_name(self) -> str:
        """The current mode's ArduCopter name."""
        return mode_name(self.mode)

    def hold_point(self) -> tuple[float, float, float] | None:
        """Where the copter holds if told nothing else (None on the ground)."""
        return None if self.landed else (self.pos[0], self.pos[1], self.pos[2])

    def takeoff(self, alt: float) -> int:
        """NAV_TAKEOFF: only armed, in GUIDED, on the ground."""
        if not (self.armed and self.mode == GUIDED and self.landed) or not alt > 0:
            return mavlink.MAV_RESULT_FAILED
        self.landed = False
        self.target = (self.pos[0], self.pos[1], float(alt))
        self.say(mavlink.MAV_SEVERITY_INFO, f"Takeoff to {alt:.1f} m")
        return mavlink.MAV_RESULT_ACCEPTED

    def accepts_targets(self) -> bool:
        """Whether a position or velocity target is obeyed now (GUIDED, armed, flying)."""
        return self.mode == GUIDED and self.armed and not self.landed

    def velocity(self, vn: float, ve: float, vd: float) -> bool:
        """A velocity target for 3 s (ArduCopter's GUIDED velocity timeout); False if ignored."""
        if not self.accepts_targets():
            return False
        self.vel_target = (float(ve), float(vn), -float(vd), self.t_sim + 3.0)
        return True

    # ------------------------------------------------------------------ physics
    def step(self, dt: float) -> None:
        """Advance ``dt`` simulated seconds."""
        self.t_sim += dt
        if not self._prearm_told and self.t_sim > 0.2 and self.t_sim < self.cfg.prearm_s:
            self._prearm_told = True
            self.say(mavlink.MAV_SEVERITY_CRITICAL, f"PreArm: {self.prearm_failure()}")
        if self.home is None and self.origin_set:
            self._set_home()
            self.say(mavlink.MAV_SEVERITY_INFO, "EKF3 IMU0 origin set")
        if not self._ready_told and self.t_sim >= self.cfg.prearm_s:
            self._ready_told = True
            self.say(mavlink.MAV_SEVERITY_INFO, "EKF3 IMU0 is using GPS")
        self._w = self.wind(dt)  # the wind blows (and is estimated) on the ground too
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
            self.say(mavlink.MAV_SEVERITY_INFO, "Land complete")
            self.disarm()
        if self.battery_pct <= 0 and self.mode != LAND and not self.landed:
            self.failsafe = "battery"
            self.say(mavlink.MAV_SEVERITY_CRITICAL, "Battery failsafe: LAND")
            self.set_mode(LAND)

    def _rtl_step(self, dt: float) -> None:
        """ArduCopter's RTL: climb to RTL_ALT, fly home, hover RTL_LOIT_TIME, land (LAND_SPEED below
        LAND_ALT_LOW); the parameters are read live, as ArduPilot does."""
        hx, hy = (self.home[0], self.home[1]) if self.home is not None else (0.0, 0.0)
        rtl_alt = self.params.get("RTL_ALT", self.cfg.rtl_alt_m * 100) / 100.0
        climb_to = max(self.pos[2], rtl_alt) if self.rtl_phase == "climb" else self.pos[2]
        if self.rtl_phase == "climb":
            if self._move_to((self.pos[0], self.pos[1], climb_to), dt):
                self.rtl_phase = "return"
        elif self.rtl_phase == "return":
            if self._move_to((hx, hy, self.pos[2]), dt):
                self.rtl_phase = "loiter"
                self._loiter_until = self.t_sim + self.params.get("RTL_LOIT_TIME", 0.0) / 1000.0
        elif self.rtl_phase == "loiter":
            self.vel = [0.0, 0.0, 0.0]
            if self.t_sim >= self._loiter_until:
                self.rtl_phase = "land"
        else:
            low = self.params.get("LAND_ALT_LOW", 200.0) / 100.0
            self._move_to((hx, hy, 0.0), dt, self.cfg.land_mps if self.pos[2] < low else None)

    def wind(self, dt: float) -> tuple[float, float] | None:
        """The wind now (east, north m/s, where it blows to; mean plus gust), ``None`` in calm air;
        advances the gust and the reported estimate by ``dt`` seconds."""
        spd = self.params.get("SIM_WIND_SPD", 0.0)
        turb = self.params.get("SIM_WIND_TURB", 0.0)
        if spd <= 0 and turb <= 0:
            return None
        t = math.radians(self.params.get("SIM_WIND_DIR", 0.0))
        rho = math.exp(-dt / GUST_TIME_S)
        kick = turb * math.sqrt(1.0 - rho * rho)
        self._gust = [rho * g + kick * self._gusts.gauss(0.0, 1.0) for g in self._gust]
        w = (-spd * math.sin(t) + self._gust[0], -spd * math.cos(t) + self._gust[1])
        keep = math.exp(-dt / WIND_ESTIMATE_S) if self._estimated else 0.0
        self._estimated = True
        self.wind_estimate = [keep * e + (1 - keep) * v for e, v in zip(self.wind_estimate, w)]
        return w

    def _move_to(self, tgt: tuple[float, float, float], dt: float, vz_max: float | None = None) -> bool:
        """Straight towards ``tgt`` at cruise speed and climb rate; True once there."""
        dx, dy, dz = tgt[0] - self.pos[0], tgt[1] - self.pos[1], tgt[2] - self.pos[2]
        dh = math.hypot(dx, dy)
        vmax = vz_max if vz_max is not None else (self.cfg.climb_mps if dz > 0 else self.cfg.descent_mps)
        step_z = max(-vmax * dt, min(vmax * dt, dz))
        ux, uy = (dx / dh, dy / dh) if dh > 1e-9 else (0.0, 0.0)
        w = self._w
        if w is None or dh <= HOLD_M or tgt == self._held:  # holding a point: the hover's energy is the
            step_h = min(dh, self.speed * dt)                # observation's (or SIM_HOVER_MPS)
            self._advance(ux * step_h, uy * step_h, step_z, dt)
        else:  # at WPNAV_SPEED through the air: the wind triangle gives the speed along the track
            g = float(ground_speed(ux, uy, w, self.speed, MIN_GROUND_MPS))  # type: ignore[arg-type]
            step_h = min(dh, g * dt)
            gx, gy = self._gust
            g_along = gx * ux + gy * uy  # the gust across the track drifts the copter off it
            drift = (DRIFT_SHARE * dt * (gx - g_along * ux), DRIFT_SHARE * dt * (gy - g_along * uy))
            before = self.battery_used_m
            self._advance(ux * step_h + drift[0], uy * step_h + drift[1], step_z, dt)
            self.battery_used_m = before + self.speed * step_h / g  # time in the air x airspeed
        if dh > 1e-9:
            self.yaw = math.atan2(ux, uy)
        reached = dh - step_h < 1e-6 and abs(dz - step_z) < 1e-6
        if reached:
            self._held = tgt
        return reached

    def _advance(self, ex: float, ny: float, up: float, dt: float) -> None:
        self.pos[0] += ex
        self.pos[1] += ny
        self.pos[2] = max(0.0, self.pos[2] + up)
        self.vel = [ex / dt, ny / dt, up / dt] if dt > 0 else [0.0, 0.0, 0.0]
        d = math.hypot(ex, ny)
        self.flown_m += d
        self.battery_used_m += d

    def gcs_failsafe(self, wall_now: float, last_gcs_heartbeat: float | None) -> bool:
        """RTL if armed in GUIDED and no GCS heartbeat for FS_GCS_TIMEOUT wall seconds; True if it fired."""
        if not (self.armed and not self.landed and self.mode == GUIDED):
            return False
        if self.params.get("FS_GCS_ENABLE", 1.0) == 0 or last_gcs_heartbeat is None:
            return False
        if wall_now - last_gcs_heartbeat <= self.params.get("FS_GCS_TIMEOUT", self.cfg.gcs_timeout_s):
            return False
        self.failsafe = "gcs"
        self.say(mavlink.MAV_SEVERITY_CRITICAL, "GCS Failsafe: RTL")
        self.set_mode(RTL)
        return True

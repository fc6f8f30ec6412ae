"""What the simulator is told at start, and what it records."""

from __future__ import annotations

from dataclasses import dataclass, field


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
    rtl_loiter_s : float
        RTL hovers this long above home before landing (RTL_LOIT_TIME; ArduPilot's default is 5 s,
        ours 0 so that tests land at once).
    land_alt_low_m : float
        Below this height the landing slows to ``land_mps`` (LAND_ALT_LOW; ArduPilot's is 10 m).
    speedup : float
        Simulated seconds per wall second.
    prearm_s : float
        Simulated seconds after boot during which arming is refused with ``PreArm: Need Position
        Estimate`` (ArduPilot: 30-40 s, until its EKF uses GPS).
    origin_s : float, optional
        Simulated seconds after boot when the EKF gets its origin: before it, GLOBAL_POSITION_INT
        says 0, 0 and there is no HOME_POSITION, as in ArduPilot (default half of ``prearm_s``, at
        most 20 s). The GPS has a 3D fix from 0.6 of that time.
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
        Where to listen and send (see :class:`sims.links.LinkHub`).
    record_path : str, optional
        JSON-lines file where every received position target is appended.
    wind_mps, wind_from_deg, wind_turb_mps : float
        The wind flown in (ArduPilot's SIM_WIND_SPD, SIM_WIND_DIR, SIM_WIND_TURB: m/s, degrees it
        blows from, gust standard deviation m/s); parameters, so they can be changed in flight.
    wind_seed : int
        Seed of the gusts.
    """

    home_lat: float = 43.5296
    home_lon: float = 1.4990
    home_amsl_m: float = 150.0
    speed_mps: float = 5.0
    climb_mps: float = 2.5
    descent_mps: float = 1.5
    land_mps: float = 0.5
    rtl_alt_m: float = 15.0
    rtl_loiter_s: float = 0.0
    land_alt_low_m: float = 2.0
    speedup: float = 1.0
    prearm_s: float = 40.0
    origin_s: float | None = None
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
    wind_mps: float = 0.0
    wind_from_deg: float = 0.0
    wind_turb_mps: float = 0.0
    wind_seed: int = 0

    @property
    def origin_time_s(self) -> float:
        """When the EKF origin is set, simulated seconds after boot."""
        return self.origin_s if self.origin_s is not None else min(self.prearm_s / 2.0, 20.0)


@dataclass
class TargetRecord:
    """One position target as received: where it pointed, and whether it was obeyed."""

    t_sim: float
    kind: str
    lat: float
    lon: float
    alt_rel: float
    accepted: bool

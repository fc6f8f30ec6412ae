"""The parameter protocol: PARAM_REQUEST_LIST / _READ / PARAM_SET answered with PARAM_VALUE."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.config import SimConfig
from sims.links import Peer


def default_params(c: SimConfig) -> dict[str, float]:
    """ArduCopter's parameters the simulator honours, plus its own ``SIM_*`` ones.

    ``WPNAV_ACCEL`` is 0: the simulated copter changes speed at once (no acceleration limit).
    """
    return {"SYSID_THISMAV": float(c.sysid), "SYSID_MYGCS": 255.0, "FRAME_CLASS": 1.0,
            "WPNAV_SPEED": c.speed_mps * 100, "WPNAV_SPEED_UP": c.climb_mps * 100,
            "WPNAV_SPEED_DN": c.descent_mps * 100, "LAND_SPEED": c.land_mps * 100,
            "RTL_ALT": c.rtl_alt_m * 100, "RTL_CLIMB_MIN": 0.0, "RTL_SPEED": 0.0, "RTL_ALT_FINAL": 0.0,
            "RTL_LOIT_TIME": c.rtl_loiter_s * 1000, "LAND_SPEED_HIGH": 0.0,
            "LAND_ALT_LOW": c.land_alt_low_m * 100,
            "WPNAV_ACCEL": 0.0, "FS_GCS_ENABLE": 1.0, "FS_GCS_TIMEOUT": c.gcs_timeout_s,
            "BATT_CAPACITY": 5200.0, "PILOT_TKOFF_ALT": 0.0, "ARMING_CHECK": 1.0,
            "SIM_SPEEDUP": c.speedup, "SIM_BATT_M": c.battery_m, "SIM_HOVER_MPS": c.hover_mps,
            "SIM_WIND_SPD": c.wind_mps, "SIM_WIND_DIR": c.wind_from_deg, "SIM_WIND_TURB": c.wind_turb_mps}


def _name(value: str | bytes) -> str:
    return value if isinstance(value, str) else value.decode(errors="replace")


class ParamServer:
    """Answers the parameter protocol from ``params`` (a dict shared with the copter).

    ``on_set(name, value)`` is called after a PARAM_SET was applied; ``broadcast`` sends to every peer.
    """

    def __init__(self, params: dict[str, float], broadcast: Callable[[Any], None],
                 on_set: Callable[[str, float], None], count: Callable[[str], None]) -> None:
        self.params = params
        self.broadcast = broadcast
        self.on_set = on_set
        self.count = count

    def value(self, name: str) -> Any:
        """The PARAM_VALUE message of ``name``."""
        names = list(self.params)
        return mavlink.MAVLink_param_value_message(name.encode(), float(self.params[name]),
                                                   mavlink.MAV_PARAM_TYPE_REAL32, len(names),
                                                   names.index(name))

    def on_list(self, peer: Peer, m: Any) -> None:
        """PARAM_REQUEST_LIST: every parameter."""
        for name in self.params:
            peer.send(self.value(name))

    def on_read(self, peer: Peer, m: Any) -> None:
        """PARAM_REQUEST_READ by index, else by name; unknown names are not answered (as ArduPilot)."""
        name = _name(m.param_id)
        names = list(self.params)
        if 0 <= m.param_index < len(names):
            name = names[m.param_index]
        if name in self.params:
            peer.send(self.value(name))

    def on_set_message(self, peer: Peer, m: Any) -> None:
        """PARAM_SET of a known parameter to a finite value; the new value goes to every peer."""
        name = _name(m.param_id)
        if name not in self.params or not math.isfinite(m.param_value):
            self.count("param_unknown")
            return
        self.params[name] = float(m.param_value)
        self.on_set(name, float(m.param_value))
        self.broadcast(self.value(name))

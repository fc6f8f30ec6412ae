"""uavmap's MAVLink simulator: a quadrotor with ArduCopter's GUIDED-mode conventions.

No ArduPilot binary can be installed from a package registry, so this program plays one closely
enough that uavmap's MAVLink vehicle, mavsdk and MAVProxy all fly it, and the same executor flies
ArduPilot's real SITL unchanged. It knows where home is and nothing of fields, beliefs or plans.

Run it with ``python -m sims`` or ``uavmap sitl``; in a test, ``MavlinkSim(SimConfig(...))``.
The parts, one concept a module: :mod:`sims.config`, :mod:`sims.copter` (physics, modes, arming,
failsafes), :mod:`sims.commands`, :mod:`sims.telemetry`, :mod:`sims.params`,
:mod:`sims.mission_protocol`, :mod:`sims.links` (TCP/UDP, loss, signing), :mod:`sims.autopilot`
(the loop that joins them) and :mod:`sims.cli`.
"""

from __future__ import annotations

from typing import Any

__all__ = ["MavlinkSim", "SimConfig"]


def __getattr__(name: str) -> Any:
    """``from sims import MavlinkSim, SimConfig`` without importing pymavlink for ``sims.cli``."""
    if name == "MavlinkSim":
        from sims.autopilot import MavlinkSim

        return MavlinkSim
    if name == "SimConfig":
        from sims.config import SimConfig

        return SimConfig
    raise AttributeError(name)

"""ArduCopter's MAVLink conventions, shared by the MAVLink vehicle and uavmap's simulator.

Flight-mode numbers come from pymavlink's own table (``mavutil.mode_mapping_acm``), so they are
written once, by the people who maintain the protocol.
"""

from __future__ import annotations

from pymavlink import mavutil

COPTER_MODES: dict[str, int] = {name: number for number, name in mavutil.mode_mapping_acm.items()}
"""ArduCopter flight mode numbers by name (``COPTER_MODES["GUIDED"] == 4``)."""

STABILIZE = COPTER_MODES["STABILIZE"]
AUTO = COPTER_MODES["AUTO"]
GUIDED = COPTER_MODES["GUIDED"]
LOITER = COPTER_MODES["LOITER"]
RTL = COPTER_MODES["RTL"]
LAND = COPTER_MODES["LAND"]

POSITION_ONLY = 0x0FF8
"""SET_POSITION_TARGET type_mask ignoring velocity, acceleration, yaw and yaw rate."""
FRAME_RELATIVE_ALT_INT = 6
"""MAV_FRAME_GLOBAL_RELATIVE_ALT_INT: altitude above home."""
FORCE_ARM_MAGIC = 21196
"""param2 of MAV_CMD_COMPONENT_ARM_DISARM that skips the pre-arm checks."""
MAX_SPEED_MPS = 50.0
"""Fastest speed either side of a link sends or obeys (ArduCopter's WPNAV_SPEED tops out at 20 m/s)."""
PREARM_PREFIXES = ("PreArm:", "Arm:")
"""STATUSTEXT prefixes that explain a refused arming."""


def mode_name(number: int | None) -> str:
    """The ArduCopter name of a custom mode number (``"mode 99"`` if unknown)."""
    if number is None:
        return "unknown"
    return mavutil.mode_mapping_acm.get(int(number), f"mode {number}")

"""Vehicles and sensors: the interface the executor flies, and what implements it.

- :mod:`~uavmap.vehicle.base`: the :class:`Vehicle` and :class:`Sensor` interfaces.
- :mod:`~uavmap.vehicle.factory`: :func:`open_vehicle`, one string to a vehicle
  (``"kinematic"``, ``"sitl"``, ``"ardupilot"``, ``"tcp:127.0.0.1:5760"``, ...).
- :mod:`~uavmap.vehicle.kinematic` and :mod:`~uavmap.vehicle.camera`: the instant kinematic UAV and
  the semantic camera (the defaults of a mission); :mod:`~uavmap.vehicle.picture_camera`: the noisy
  camera with a footprint per altitude (``--camera``).
- :mod:`~uavmap.vehicle.mavlink` (vehicle), :mod:`~uavmap.vehicle.link` (transport thread),
  :mod:`~uavmap.vehicle.ardupilot` (ArduCopter's conventions), :mod:`~uavmap.vehicle.signing`,
  :mod:`~uavmap.vehicle.launch` (start uavmap's simulator or ArduPilot SITL): flying over MAVLink;
  :mod:`~uavmap.vehicle.battery` and :mod:`~uavmap.vehicle.rtl`: the battery left and what the
  autopilot's RTL will use, the home reserve.

The MAVLink modules import pymavlink; importing this package does not.
"""

from uavmap.vehicle.base import Sensor, Vehicle, VehicleError, VehicleSentHome
from uavmap.vehicle.camera import SemanticCamera
from uavmap.vehicle.factory import open_vehicle
from uavmap.vehicle.kinematic import KinematicVehicle

__all__ = ["KinematicVehicle", "SemanticCamera", "Sensor", "Vehicle", "VehicleError", "VehicleSentHome",
           "open_vehicle"]

"""One factory from a connection-like string to a vehicle, as pymavlink's ``mavlink_connection``.

>>> from uavmap.field import paper_field
>>> open_vehicle("kinematic", field=paper_field()).position()
(1.5, 1.5)
"""

from __future__ import annotations

from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.vehicle.base import Vehicle

KINDS = ("kinematic", "sitl", "ardupilot[:INSTANCE]", "tcp:HOST:PORT", "udpin:HOST:PORT", "udpout:HOST:PORT",
         "serial device")
"""What :func:`open_vehicle` accepts."""


def open_vehicle(spec: str, *, field: Field, speedup: float = 20.0, signing_key: str | None = None,
                 loss: float = 0.0, realtime: float = 0.0, sim_wind: dict[str, Any] | None = None,
                 **vehicle_kw: Any) -> Vehicle:
    """The vehicle named by ``spec``, over ``field``.

    Parameters
    ----------
    spec : str
        ``"kinematic"``: the instant kinematic UAV (``realtime`` > 0 makes it fly at that many times
        real time). ``"sitl"``: uavmap's MAVLink simulator, started on a free port at the field's home
        plot at ``speedup`` (with ``loss``), and flown over MAVLink. ``"ardupilot"`` or
        ``"ardupilot:I"``: ArduPilot's own SITL, instance I, found by
        :func:`~uavmap.vehicle.launch.find_ardupilot`. Anything else is a pymavlink connection string
        (``tcp:127.0.0.1:5760``, ``udpin:0.0.0.0:14550``, ``/dev/ttyACM0``) to an autopilot.
    field : Field
        The field flown over (MAVLink vehicles need its ``[field.geo]``).
    speedup, loss : float
        For the simulators this function starts.
    signing_key : str, optional
        MAVLink2 signing passphrase.
    sim_wind : dict, optional
        The wind a simulator started here flies in: ``wind`` (:class:`~uavmap.movement.Wind`),
        ``airspeed_mps`` and ``wind_seed`` (:func:`uavmap.mission.executor.wind_kw`); uavmap's MAVLink
        simulator then cruises at that airspeed.
    **vehicle_kw
        Passed to :class:`~uavmap.vehicle.mavlink.MavlinkVehicle` (``log``, ``arm_timeout_s``, ...).

    Returns
    -------
    Vehicle
        A simulator started here is stopped by the vehicle's ``close()``.
    """
    if not spec or not isinstance(spec, str):
        raise InputError(f"an empty vehicle; give one of {', '.join(KINDS)}", field="--connect")
    if spec == "kinematic":
        from uavmap.vehicle.kinematic import KinematicVehicle

        return KinematicVehicle(field, realtime=realtime, **(sim_wind or {}))
    from uavmap.vehicle.launch import SitlProcess, start_ardupilot, start_sitl
    from uavmap.vehicle.mavlink import MavlinkVehicle, require_geo

    require_geo(field)
    process: SitlProcess | None = None
    connect = spec
    if spec == "sitl":
        extra, speed = [], 5.0
        if sim_wind:
            extra = ["--wind", sim_wind["wind"].label(), "--wind-seed", str(sim_wind["wind_seed"])]
            speed = float(sim_wind["airspeed_mps"])
        process = start_sitl(field, speedup=speedup, signing_key=signing_key, loss=loss, speed_mps=speed,
                             extra=extra)
        vehicle_kw.setdefault("hover_s", 1.0 / max(speedup, 1.0))
    elif spec == "ardupilot" or spec.startswith("ardupilot:"):
        instance = spec.partition(":")[2] or "0"
        if not instance.isdigit():
            raise InputError(f"ardupilot:INSTANCE needs a number, got {instance!r}", field="--connect")
        process = start_ardupilot(field, instance=int(instance), speedup=speedup)
        vehicle_kw.setdefault("hover_s", 1.0 / max(speedup, 1.0))
    if process is not None:
        connect = process.connect
    try:
        vehicle = MavlinkVehicle(field, connect, signing_key=signing_key, **vehicle_kw)
    except Exception:
        if process is not None:
            process.stop()
        raise
    vehicle.process = process
    return vehicle

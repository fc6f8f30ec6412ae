"""The simulated autopilot: links, message dispatch and the loop, around the copter.

:class:`MavlinkSim` owns the parts, one concept a module:

- :mod:`sims.copter`: flight physics, modes, arming, failsafes (simulated clock);
- :mod:`sims.commands`: COMMAND_LONG/INT, SET_MODE, position targets;
- :mod:`sims.telemetry`: HEARTBEAT and the streamed messages, at the requested rates;
- :mod:`sims.params`: the parameter protocol;
- :mod:`sims.mission_protocol`: mission upload and download;
- :mod:`sims.links`: TCP/UDP links, packet loss, MAVLink2 signing.

Time
----
Nothing happens until the first client connects (ArduPilot SITL boots then). Flight physics,
battery and the boot-time PreArm run on a *simulated* clock that runs ``speedup`` times faster than
the wall clock. Link timers (our heartbeat and stream rates, the GCS failsafe timeout) run on the
wall clock, so a real GCS heartbeating at 1 Hz keeps the link alive at any speedup.

Examples
--------
>>> sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], speedup=10.0))
>>> sim.start_thread()
>>> sim.bound[0].startswith("tcpin:127.0.0.1:")
True
>>> sim.stop()
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.commands import Commander
from sims.config import SimConfig, TargetRecord
from sims.copter import Copter
from sims.links import LinkHub, Peer
from sims.mission_protocol import MissionServer
from sims.params import ParamServer, default_params
from sims.telemetry import Telemetry
from uavmap.field import GeoReference
from uavmap.vehicle.signing import signing_key_bytes

UNSIGNED_ALLOWED = ("RADIO_STATUS", "RADIO")
"""What ArduPilot still takes unsigned once signing is on."""


class MavlinkSim:
    """The simulated autopilot.

    Parameters
    ----------
    config : SimConfig
        See :class:`~sims.config.SimConfig`.

    Attributes
    ----------
    copter : Copter
        The simulated vehicle's state (position, mode, arming, battery).
    targets : list of TargetRecord
        Every position target received (also the ignored ones), for geofence checks.
    counters : dict
        Handled, ignored and refused message counts, by reason.
    """

    def __init__(self, config: SimConfig) -> None:
        self.cfg = config
        key = None if config.signing_key in (None, "") else signing_key_bytes(config.signing_key)  # type: ignore[arg-type]
        self.hub = LinkHub(config.endpoints, loss=config.loss, seed=config.seed, secret_key=key,
                           sysid=config.sysid, compid=config.compid)
        self.geo = GeoReference(config.home_lat, config.home_lon, 0.0, 0.0)
        self.lock = threading.RLock()
        self.counters: dict[str, int] = {}
        self.statustexts: list[str] = []
        self._record = open(config.record_path, "a") if config.record_path else None  # noqa: SIM115
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.params = default_params(config)
        self.copter = Copter(config, self.params, self._statustext)
        self.telemetry = Telemetry(config, self.copter, self.geo, self.hub)
        self.commander = Commander(config, self.copter, self.geo, self.telemetry, self.count, self._record)
        self.param_server = ParamServer(self.params, self.hub.broadcast, self._param_set, self.count)
        self.missions = MissionServer(self.commander.guided_target, self.count)
        self.last_gcs_heartbeat: float | None = None
        self._wall0 = time.monotonic()
        self._wall_last = self._wall0
        c, p, ms = self.commander, self.param_server, self.missions
        self._handlers: dict[str, Callable[[Peer, Any], None]] = {
            "HEARTBEAT": self._on_heartbeat,
            "COMMAND_LONG": c.on_command_long,
            "COMMAND_INT": c.on_command_int,
            "SET_MODE": c.on_set_mode,
            "SET_POSITION_TARGET_GLOBAL_INT": c.on_target_global,
            "SET_POSITION_TARGET_LOCAL_NED": c.on_target_local,
            "REQUEST_DATA_STREAM": self.telemetry.on_request_data_stream,
            "PARAM_REQUEST_LIST": p.on_list,
            "PARAM_REQUEST_READ": p.on_read,
            "PARAM_SET": p.on_set_message,
            "TIMESYNC": self._on_timesync,
            "MISSION_COUNT": ms.on_count,
            "MISSION_ITEM": ms.on_item,
            "MISSION_ITEM_INT": ms.on_item,
            "MISSION_REQUEST_LIST": ms.on_request_list,
            "MISSION_REQUEST": ms.on_request,
            "MISSION_REQUEST_INT": ms.on_request,
            "MISSION_CLEAR_ALL": ms.on_clear,
            "MISSION_ACK": self._on_ignore,
            "MISSION_SET_CURRENT": self._on_ignore,
            "SYSTEM_TIME": self._on_ignore,
        }

    # ------------------------------------------------------------------ what tests and tools read
    @property
    def bound(self) -> list[str]:
        """The endpoints actually bound (port 0 resolved)."""
        return self.hub.bound

    @property
    def port(self) -> int:
        """The TCP port of the first ``tcpin`` endpoint."""
        for b in self.bound:
            if b.startswith("tcpin:"):
                return int(b.rsplit(":", 1)[1])
        raise ValueError("no tcpin endpoint")

    @property
    def targets(self) -> list[TargetRecord]:
        """Every position target received."""
        return self.commander.targets

    @property
    def t_sim(self) -> float:
        """Simulated seconds since boot."""
        return self.copter.t_sim

    @property
    def pos(self) -> list[float]:
        """Local position east, north, up (metres from home)."""
        return self.copter.pos

    @property
    def mode(self) -> int:
        """ArduCopter custom mode number."""
        return self.copter.mode

    @property
    def armed(self) -> bool:
        """Whether the motors are armed."""
        return self.copter.armed

    @property
    def landed(self) -> bool:
        """Whether the copter is on the ground."""
        return self.copter.landed

    @property
    def rates_hz(self) -> dict[str, float]:
        """Stream rates by message name."""
        return self.telemetry.rates_hz

    @property
    def mission(self) -> dict[int, list[Any]]:
        """Stored mission items by mission type."""
        return self.missions.mission

    def count(self, key: str) -> None:
        """Add one to a counter."""
        self.counters[key] = self.counters.get(key, 0) + 1

    def stats(self) -> dict[str, Any]:
        """Counters of links and handlers, with the achieved speedup."""
        wall = max(time.monotonic() - self._wall0, 1e-9)
        return {**self.hub.stats.as_dict(), **self.counters, "t_sim": self.t_sim, "t_wall": wall,
                "speedup_achieved": self.t_sim / wall, "targets": len(self.targets)}

    # ------------------------------------------------------------------ running
    def start_thread(self) -> None:
        """Run the loop in a daemon thread (in-process tests and benchmarks)."""
        self._thread = threading.Thread(target=self.run, name="mavlink-sim", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Stop the loop and close every socket."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        self.hub.close()
        if self._record is not None:
            self._record.close()
            self._record = None
            self.commander.record = None

    def run(self, until: Callable[[], bool] | None = None) -> None:
        """The loop: read links, step the model, send what is due; until stopped."""
        self._statustext(mavlink.MAV_SEVERITY_INFO, "ArduCopter V4.5.0 (uavmap sim)")
        while not self._stop.is_set() and not (until and until()):
            for peer, msg in self.hub.poll(0.002):
                with self.lock:
                    self._dispatch(peer, msg)
            with self.lock:
                self.tick()

    def tick(self) -> None:
        """Advance simulated time to now and do everything that is due.

        As ArduPilot SITL, the autopilot boots (its clock starts, it starts sending) when the first
        client connects.
        """
        now = time.monotonic()
        dt = (now - self._wall_last) * self.cfg.speedup
        self._wall_last = now
        if not self.hub.connected:
            return
        while dt > 1e-9:
            step = min(dt, 0.05)
            self.copter.step(step)
            dt -= step
        if self.copter.gcs_failsafe(now, self.last_gcs_heartbeat):
            self.count("gcs_failsafe")
        self.missions.timeouts(now)
        self.telemetry.send_due(now)

    # ------------------------------------------------------------------ dispatch
    def _dispatch(self, peer: Peer, msg: Any) -> None:
        kind = msg.get_type()
        if self.hub.secret_key is not None and not getattr(msg, "_signed", False) \
                and kind not in UNSIGNED_ALLOWED:
            self.hub.stats.unsigned_refused += 1
            if kind in ("COMMAND_LONG", "COMMAND_INT"):
                peer.send(mavlink.MAVLink_command_ack_message(msg.command, mavlink.MAV_RESULT_DENIED))
                self._statustext(mavlink.MAV_SEVERITY_WARNING, "Unsigned command refused: signing on")
            return
        target_sys = getattr(msg, "target_system", None)
        if target_sys not in (None, 0, self.cfg.sysid):
            self.count("other_target")
            return
        peer.extra["src"] = (msg.get_srcSystem(), msg.get_srcComponent())
        handler = self._handlers.get(kind)
        if handler is None:
            self.count("unhandled")
            return
        try:
            handler(peer, msg)
        except Exception:  # a malformed field value must never take the simulator down
            self.count("handler_errors")

    def _on_ignore(self, peer: Peer, msg: Any) -> None:
        pass

    def _on_heartbeat(self, peer: Peer, msg: Any) -> None:
        if msg.get_srcSystem() != self.cfg.sysid:
            self.last_gcs_heartbeat = time.monotonic()

    def _on_timesync(self, peer: Peer, m: Any) -> None:
        if m.tc1 == 0:
            peer.send(mavlink.MAVLink_timesync_message(time.monotonic_ns(), m.ts1))

    def _param_set(self, name: str, value: float) -> None:
        if name == "WPNAV_SPEED" and value > 0:
            self.copter.speed = value / 100.0

    def _statustext(self, severity: int, text: str) -> None:
        self.statustexts.append(text)
        self.hub.broadcast(mavlink.MAVLink_statustext_message(severity, text.encode()[:50]))

"""Autopilot processes to fly against: uavmap's MAVLink simulator, or ArduPilot's own SITL.

Both are started as child processes on 127.0.0.1 and stopped by their pid. :func:`start_sitl` runs
``python -m sims`` (uavmap's simulator, installed with uavmap); :func:`start_ardupilot` runs
ArduPilot's ``run-sitl`` script (a real ArduCopter SITL binary, not installable from a registry; see
:func:`find_ardupilot`).
"""

from __future__ import annotations

import os
import random
import signal
import socket
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from dataclasses import field as dc_field
from pathlib import Path

from uavmap.field import Field
from uavmap.vehicle.base import VehicleError

ARDUPILOT_ENV = "UAVMAP_ARDUPILOT_SITL"
"""Environment variable naming a folder with ArduPilot's ``run-sitl`` (overrides the default)."""


@dataclass
class SitlProcess:
    """An autopilot running in a child process (its own session, so it is stopped with its children).

    Attributes
    ----------
    process : subprocess.Popen
        The process.
    connect : str
        The connection string to give :class:`~uavmap.vehicle.mavlink.MavlinkVehicle`.
    port : int
        Its TCP port.
    lines : list of str
        What it printed on stdout so far.
    observer : str
        A second connection string for a watcher (ArduPilot's SERIAL1), if it has one.
    """

    process: subprocess.Popen
    connect: str
    port: int
    lines: list[str] = dc_field(default_factory=list)
    observer: str | None = None

    @property
    def pid(self) -> int:
        """The process id."""
        return self.process.pid

    def stop(self, timeout_s: float = 5.0) -> None:
        """SIGTERM, then SIGKILL of its process group after ``timeout_s``."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.kill()
        self._kill_group()

    def kill(self) -> None:
        """SIGKILL, as a crash would."""
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=5.0)
        self._kill_group()

    def _kill_group(self) -> None:
        try:  # children of a wrapper script (run-sitl's arducopter) share its process group
            os.killpg(self.process.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass

    def __enter__(self) -> SitlProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def _spawn(args: list[str], ready: str, timeout_s: float, what: str, cwd: str | None = None) -> SitlProcess:
    """Start ``args`` in its own session and wait for a stdout line starting with ``ready``."""
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True, cwd=cwd)
    lines: list[str] = []
    seen = threading.Event()

    def reader() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line.rstrip("\n"))
            del lines[:-200]
            if line.startswith(ready):
                seen.set()

    threading.Thread(target=reader, daemon=True).start()
    sitl = SitlProcess(proc, "", 0, lines)
    deadline = time.monotonic() + timeout_s
    while not seen.wait(0.05):
        if proc.poll() is not None or time.monotonic() > deadline:
            sitl.stop(timeout_s=1.0)
            last = next((s for s in reversed(lines) if s.strip()),
                        f"no {ready!r} line within {timeout_s:g} s")
            raise VehicleError(f"{what} did not start: {last}")
    return sitl


def start_sitl(field: Field | None = None, *, port: int = 0, speedup: float = 20.0, loss: float = 0.0,
               signing_key: str | None = None, speed_mps: float = 5.0, prearm_s: float = 40.0,
               battery_m: float | None = None, record: str | Path | None = None, seed: int = 0,
               udpout: str = "none", extra: list[str] | None = None, timeout_s: float = 15.0) -> SitlProcess:
    """Start uavmap's simulator (``python -m sims``) at ``field``'s home plot; wait until it listens.

    Parameters
    ----------
    field : Field, optional
        Geo-referenced field whose home plot is the take-off point (default the paper field's).
    port : int
        TCP port on 127.0.0.1; 0 picks a free one.
    speedup, loss, signing_key, speed_mps, prearm_s, battery_m, record, seed, udpout
        Passed to the simulator (see ``python -m sims --help``).
    extra : list of str, optional
        More simulator options, as on its command line.
    timeout_s : float
        How long to wait for it to report ``READY``.
    """
    args = [sys.executable, "-m", "sims", "--port", str(port), "--speedup", str(speedup),
            "--loss", str(loss), "--speed", str(speed_mps), "--prearm-seconds", str(prearm_s),
            "--udpout", udpout, "--seed", str(seed)]
    if field is not None:
        lat, lon = field.wgs84(field.home)
        args += ["--home", f"{lat:.9f},{lon:.9f}"]
    if signing_key:
        args += ["--signing-key", signing_key]
    if battery_m is not None:
        args += ["--battery-m", str(battery_m)]
    if record is not None:
        args += ["--record", str(record)]
    args += extra or []
    sitl = _spawn(args, "READY", timeout_s, "the MAVLink simulator")
    ready_line = next(s for s in sitl.lines if s.startswith("READY"))
    tcp = next(e for e in ready_line.split()[1:] if e.startswith("tcpin:"))
    sitl.port = int(tcp.rsplit(":", 1)[1])
    sitl.connect = f"tcp:127.0.0.1:{sitl.port}"
    return sitl


def find_ardupilot(root: str | Path | None = None) -> Path | None:
    """The folder holding ArduPilot's ``run-sitl`` and ``arducopter``, or None if there is none.

    Looked for in ``$UAVMAP_ARDUPILOT_SITL``, then ``ROOT/../shared/ardupilot-sitl`` where ROOT is
    ``root`` or the folder above this package (the project's clone).
    """
    candidates = []
    if os.environ.get(ARDUPILOT_ENV):
        candidates.append(Path(os.environ[ARDUPILOT_ENV]))
    base = Path(root) if root is not None else Path(__file__).resolve().parents[2]
    candidates.append(base.parent / "shared" / "ardupilot-sitl")
    for c in candidates:
        binary = c / "arducopter"
        if (c / "run-sitl").is_file() and binary.is_file() and os.access(binary, os.X_OK):
            return c
    return None


def _port_free(port: int) -> bool:
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("0.0.0.0", port))  # SITL listens on every interface
        except OSError:
            return False
    return True


def free_instance(first: int = 20, last: int = 89) -> int:
    """A SITL instance number whose four TCP ports (5760 + 10 I ... + 3) are free now.

    The search starts at a random instance, so concurrent test runs rarely pick the same one.
    """
    span = last - first + 1
    start = random.randrange(span)
    for k in range(span):
        i = first + (start + k) % span
        if all(_port_free(5760 + 10 * i + d) for d in range(4)):
            return i
    raise VehicleError(f"no free ArduPilot SITL instance between {first} and {last}")


def start_ardupilot(field: Field, *, instance: int = 0, speedup: float = 5.0,
                    folder: str | Path | None = None, amsl_m: float = 150.0, heading_deg: float = 0.0,
                    timeout_s: float = 20.0) -> SitlProcess:
    """Start ArduPilot's ArduCopter SITL on ``field``'s home plot (``run-sitl LAT,LON,ALT,HDG I SPEEDUP``).

    ArduPilot sets home (its RTL point) where it arms, so starting on the home plot makes RTL land
    there. SERIAL0 is ``tcp:127.0.0.1:5760 + 10 * instance`` (the vehicle's), SERIAL1 two ports up
    (an observer's). It boots when the first client connects.
    """
    here = Path(folder) if folder is not None else find_ardupilot()
    if here is None:
        raise VehicleError("ArduPilot SITL not found: put run-sitl and arducopter in "
                           f"../shared/ardupilot-sitl beside the project, or name their folder in "
                           f"${ARDUPILOT_ENV}")
    if field.geo is None:
        raise VehicleError("the field has no geo-reference ([field.geo]) to start ArduPilot SITL at")
    lat, lon = field.wgs84(field.home)
    home = f"{lat:.9f},{lon:.9f},{amsl_m:g},{heading_deg:g}"
    sitl = _spawn([str(here / "run-sitl"), home, str(instance), f"{speedup:g}"], "Waiting for connection",
                  timeout_s, "ArduPilot SITL")
    sitl.port = 5760 + 10 * instance
    sitl.connect = f"tcp:127.0.0.1:{sitl.port}"
    sitl.observer = f"tcp:127.0.0.1:{sitl.port + 2}"
    return sitl

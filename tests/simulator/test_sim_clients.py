"""Independent MAVLink clients fly the simulator: mavsdk (native library) and MAVProxy (a process)."""

from __future__ import annotations

import queue
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sims import MavlinkSim, SimConfig
from uavmap.vehicle.ardupilot import GUIDED

pytestmark = [pytest.mark.sitl, pytest.mark.timeout(60)]


def make_sim(speedup: float) -> MavlinkSim:
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], speedup=speedup, prearm_s=1.0))
    sim.start_thread()
    return sim


def wait_for(cond, timeout: float) -> bool:  # type: ignore[no-untyped-def]
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.02)
    return False


def test_mavsdk_connects_arms_takes_off_and_goes_to_a_location() -> None:
    mavsdk = pytest.importorskip("mavsdk")
    from mavsdk.plugins.action import Action

    sim = make_sim(10.0)
    config = mavsdk.Configuration.create_with_component_type(mavsdk.ComponentType.GROUND_STATION)
    drone = mavsdk.Mavsdk(config)
    try:
        assert drone.add_any_connection(f"tcpout://127.0.0.1:{sim.port}") == mavsdk.ConnectionResult.SUCCESS
        system = drone.first_autopilot(5.0)
        assert system is not None
        action = Action(system)
        for _ in range(20):  # PreArm refuses for the first simulated second
            try:
                action.arm()
                break
            except Exception:
                time.sleep(0.2)
        assert sim.armed
        action.set_takeoff_altitude(10.0)
        action.takeoff()
        assert wait_for(lambda: sim.pos[2] > 9.5, 10)
        assert sim.mode == GUIDED
        lat, lon = sim.geo.to_wgs84(20.0, 30.0)
        action.goto_location(lat, lon, sim.cfg.home_amsl_m + 10.0, 0.0)
        assert wait_for(lambda: abs(sim.pos[0] - 20.0) < 0.2 and abs(sim.pos[1] - 30.0) < 0.2, 10)
    finally:
        drone.destroy()
        sim.stop()


def test_mavproxy_sees_heartbeat_switches_guided_arms_and_takes_off(tmp_path: Path) -> None:
    exe = Path(sys.executable).parent / "mavproxy.py"
    if not exe.exists():
        pytest.skip("MAVProxy is not installed")
    sim = make_sim(5.0)
    proc = subprocess.Popen([sys.executable, str(exe), f"--master=tcp:127.0.0.1:{sim.port}", "--no-state",
                             "--default-modules=mode,arm,cmdlong,param"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp_path,
                            bufsize=1)
    lines: queue.Queue[str] = queue.Queue()
    seen: list[str] = []

    def reader() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            seen.append(line)
            lines.put(line)

    threading.Thread(target=reader, daemon=True).start()

    def expect(text: str, timeout: float = 10.0) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                if text in lines.get(timeout=0.1):
                    return True
            except queue.Empty:
                continue
        return False

    def send(command: str) -> None:
        assert proc.stdin is not None
        proc.stdin.write(command + "\n")
        proc.stdin.flush()

    try:
        assert expect("online system 1"), "".join(seen)
        assert wait_for(lambda: sim.t_sim > 1.0, 5)
        send("mode GUIDED")
        assert expect("DO_SET_MODE: ACCEPTED"), "".join(seen)
        assert sim.mode == GUIDED
        send("arm throttle")
        assert expect("COMPONENT_ARM_DISARM: ACCEPTED"), "".join(seen)
        send("takeoff 10")
        assert expect("NAV_TAKEOFF: ACCEPTED"), "".join(seen)
        assert wait_for(lambda: sim.pos[2] > 9.5, 10)
        assert sim.armed
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=5)
        sim.stop()

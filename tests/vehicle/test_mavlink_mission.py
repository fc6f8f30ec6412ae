"""Whole missions over MAVLink: same observations as the kinematic sim, through loss, cuts and crashes."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

import pytest
from conftest import write_field

from sims import MavlinkSim, SimConfig
from uavmap.field import load_field
from uavmap.mission import MissionConfig, resume_mission, run_mission
from uavmap.vehicle import VehicleError
from uavmap.vehicle.launch import start_sitl
from uavmap.vehicle.mavlink import MavlinkVehicle

pytestmark = pytest.mark.timeout(120)


def config(path: Path) -> MissionConfig:
    """A greedy mission that ends by count (40 % of the plots), not by budget.

    A link cut or a vehicle restart costs extra flight; ending by count keeps the sequence of
    observations comparable with the kinematic run, which is what these tests check.
    """
    return MissionConfig(field=str(path), seed=2, strategy="greedy", budget_m=600.0, stop_at=0.4)


def sim_for(path: Path, **kw: Any) -> MavlinkSim:
    f = load_field(path)
    lat, lon = f.wgs84(f.home)
    kw.setdefault("speedup", 40.0)
    sim = MavlinkSim(SimConfig(endpoints=["tcpin:127.0.0.1:0"], home_lat=lat, home_lon=lon, prearm_s=1.0,
                               **kw))
    sim.start_thread()
    return sim


@pytest.fixture(scope="module")
def field_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_field(tmp_path_factory.mktemp("mav"), w=6, h=5)


@pytest.fixture(scope="module")
def kinematic(field_path: Path) -> Any:
    return run_mission(config(field_path))


def fly(field_path: Path, sim: MavlinkSim, progress: Any = None, **kw: Any) -> Any:
    v = MavlinkVehicle(load_field(field_path), f"tcp:127.0.0.1:{sim.port}", hover_s=0.01, **kw)
    return run_mission(config(field_path), vehicle=v, progress=progress)


def test_same_observations_as_kinematic_and_geofence_kept(field_path: Path, kinematic: Any) -> None:
    sim = sim_for(field_path)
    try:
        r = fly(field_path, sim)
    finally:
        sim.stop()
    assert r.observed == kinematic.observed and r.classes == kinematic.classes
    assert r.flown_m == pytest.approx(kinematic.flown_m, rel=0.05, abs=3.0)
    f = load_field(field_path)
    assert sim.targets and sim.landed is not False
    for t in sim.targets:  # every target the simulator ever received is inside field + margin
        x, y = f.geo.from_wgs84(t.lat, t.lon)
        assert f.distance_outside(x, y) <= 10.0


def test_twenty_percent_loss_same_observed_plots(field_path: Path, kinematic: Any) -> None:
    sim = sim_for(field_path, loss=0.2, seed=5)
    try:
        r = fly(field_path, sim)
        assert sim.hub.stats.rx_lost > 0 and sim.hub.stats.tx_lost > 0
    finally:
        sim.stop()
    assert r.observed == kinematic.observed


def test_link_cut_mid_flight_hold_reconnect_resume(field_path: Path, kinematic: Any) -> None:
    sim = sim_for(field_path, speedup=20.0)
    cut = threading.Event()

    def progress(state: Any) -> None:
        if len(state.observed) == 3 and not cut.is_set():
            cut.set()
            sim.hub.cut(5.0)

    lines: list[str] = []
    try:
        r = fly(field_path, sim, progress, log=lambda _p, line: lines.append(line))
    finally:
        sim.stop()
    assert cut.is_set() and any("link lost" in s for s in lines)
    assert r.observed == kinematic.observed


def test_killed_simulator_leaves_a_journal_that_resume_finishes(field_path: Path, kinematic: Any,
                                                                 tmp_path: Path) -> None:
    f = load_field(field_path)
    journal = tmp_path / "journal.jsonl"
    sitl = start_sitl(f, speedup=40.0, prearm_s=1.0)

    def progress(state: Any) -> None:
        if len(state.observed) == 4:
            sitl.kill()

    v = MavlinkVehicle(f, sitl.connect, hover_s=0.01, reconnect_timeout_s=1.5)
    try:
        with pytest.raises(VehicleError, match="lost"):
            run_mission(config(field_path), vehicle=v, journal=journal, progress=progress)
    finally:
        sitl.kill()
    assert journal.exists() and '"observation"' in journal.read_text()
    with start_sitl(f, speedup=40.0, prearm_s=1.0) as again:
        v2 = MavlinkVehicle(f, again.connect, hover_s=0.01)
        r = resume_mission(journal, vehicle=v2)
    assert r.observed == kinematic.observed
    assert r.flown_m == pytest.approx(kinematic.flown_m, rel=0.05, abs=3.0)


def test_cli_prints_each_phase_and_journals_it(field_path: Path, tmp_path: Path) -> None:
    import json
    import subprocess
    import sys

    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "uavmap", "mission", "--field", str(field_path), "--seed", "2",
                        "--strategy", "greedy", "--stop-at", "0.2", "--vehicle", "mavlink", "--start-sitl",
                        "--speedup", "40", "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    events = [json.loads(s) for s in (out / "journal.jsonl").read_text().splitlines()]
    said = [(e["phase"], e["message"]) for e in events if e["event"] == "vehicle"]
    for phase, message in said:  # the terminal shows what the journal keeps
        assert f"{phase:<8} {message}" in r.stderr
    phases = [p for p, _ in said]
    want = ["connect", "position", "battery", "arming", "takeoff", "home", "observe", "rtl", "landed"]
    assert set(want) <= set(phases) and sorted(want, key=phases.index) == want  # in this order
    assert phases.count("observe") == sum(e["event"] == "observation" for e in events)
    assert any("0, 0" in m for p, m in said if p == "position")  # our simulator boots as ArduPilot does
    assert events[-1]["event"] == "end"

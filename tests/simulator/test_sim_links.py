"""The simulator's links: a flood of silent connections cannot lock out a GCS; SIGTERM always ends it."""

from __future__ import annotations

import signal
import socket
import subprocess
import sys
import time

import pytest

pytestmark = [pytest.mark.sitl, pytest.mark.timeout(60)]

UAVMAP = [sys.executable, "-m", "uavmap"]


def test_a_flood_of_silent_connections_cannot_lock_out_a_gcs() -> None:
    from pymavlink.dialects.v20 import ardupilotmega as mavlink

    from sims.links import LinkHub

    hub = LinkHub(["tcpin:127.0.0.1:0"], max_clients=4, idle_s=1.0, silent_slots=2)
    port = int(hub.bound[0].rsplit(":", 1)[1])
    flood: list[socket.socket] = []
    try:
        gcs = socket.create_connection(("127.0.0.1", port))
        codec = mavlink.MAVLink(None, srcSystem=255)
        beat = codec.heartbeat_encode(6, 8, 0, 0, 0).pack(codec)
        heard = 0
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline:
            for _ in range(5):
                flood.append(socket.create_connection(("127.0.0.1", port)))
            gcs.sendall(beat)
            heard += sum(1 for _, m in hub.poll(0.02) if m.get_type() == "HEARTBEAT")
            # the talkers, the silent slots, and this round's burst (held until it had a round to be read)
            assert sum(p.kind == "tcp" for p in hub.peers) <= 4 + 2 + 5
        assert heard > 10, "the GCS was locked out"
        assert hub.stats.tcp_dropped >= len(flood) - 2 - 5  # all but the slots and the last burst
        flood_left = list(flood)  # still open, never a word: idle
        heard = 0
        deadline = time.monotonic() + 2.5  # silent ones are dropped after 1 s; the GCS beats at 10 Hz
        while time.monotonic() < deadline:
            gcs.sendall(beat)
            heard += sum(1 for _, m in hub.poll(0.1) if m.get_type() == "HEARTBEAT")
        assert heard >= 5 and len(flood_left) > 4
        assert sum(p.kind == "tcp" for p in hub.peers) == 1, "silent clients must be dropped"
        gcs.close()
    finally:
        for s in flood:
            s.close()
        hub.close()


def test_sitl_at_its_fastest_clock_still_ends_on_sigterm() -> None:
    from uavmap.cli.args import MAX_SPEEDUP

    argv = [*UAVMAP, "sitl", "--port", "0", "--udpout", "none", "--speedup", f"{MAX_SPEEDUP:g}"]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().startswith("READY ")
        time.sleep(1.0)
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=15)
        assert proc.returncode == 0 and "STATS" in out
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)

"""Command-line options of the MAVLink simulator, without importing it (``uavmap --help`` stays fast)."""

from __future__ import annotations

import argparse


def add_sim_arguments(p: argparse.ArgumentParser) -> None:
    """Add the simulator's options to a parser."""
    p.add_argument("--home", metavar="LAT,LON[,AMSL]", help="take-off point (default: the paper field)")
    p.add_argument("--speed", type=float, default=5.0, metavar="M/S", help="cruise speed (WPNAV_SPEED)")
    p.add_argument("--loss", type=float, default=0.0, metavar="P", help="packet loss each way, 0..1")
    p.add_argument("--signing-key", metavar="K", help="MAVLink2 signing passphrase: refuse unsigned "
                   "commands (default: unsigned)")
    p.add_argument("--speedup", type=float, default=1.0, metavar="X", help="simulated seconds per second")
    p.add_argument("--port", type=int, default=5760, help="TCP port on 127.0.0.1 (0: any free port)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1 only)")
    p.add_argument("--udpout", default="127.0.0.1:14550", metavar="HOST:PORT|none",
                   help="also send to a listening GCS there")
    p.add_argument("--prearm-seconds", type=float, default=3.0, metavar="S",
                   help="simulated seconds after boot during which arming is refused")
    p.add_argument("--battery-m", type=float, default=20_000.0, metavar="M",
                   help="battery capacity in metres of flight")
    p.add_argument("--record", metavar="FILE", help="append every position target received (JSON "
                   "lines) (default: none)")
    p.add_argument("--seed", type=int, default=0, help="seed of the packet-loss generator")

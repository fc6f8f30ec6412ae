"""``python -m sims`` (and ``uavmap sitl``): run the simulator in the foreground.

Options are added without importing the simulator, so ``uavmap --help`` stays fast.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sims.config import SimConfig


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
    p.add_argument("--prearm-seconds", type=float, default=40.0, metavar="S",
                   help="simulated seconds after boot during which arming is refused (ArduPilot: 30-40)")
    p.add_argument("--battery-m", type=float, default=20_000.0, metavar="M",
                   help="battery capacity in metres of flight")
    p.add_argument("--record", metavar="FILE", help="append every position target received (JSON "
                   "lines) (default: none)")
    p.add_argument("--seed", type=int, default=None, help="seed of the packet-loss generator (default 0; "
                   "only with --loss)")
    p.add_argument("--wind", default=None, metavar="SPEED@DIR[:GUST]",
                   help="fly in this wind: m/s @ degrees it blows from, gust standard deviation m/s "
                        "(SIM_WIND_SPD, SIM_WIND_DIR, SIM_WIND_TURB; default calm)")
    p.add_argument("--wind-seed", type=int, default=None, help="seed of the gusts (default 0; only with a "
                   "--wind that has a gust)")


def build_parser() -> argparse.ArgumentParser:
    """Options of ``python -m sims`` (``uavmap sitl`` adds ``--field``)."""
    p = argparse.ArgumentParser(prog="python -m sims", description="ArduCopter-GUIDED-like MAVLink simulator")
    add_sim_arguments(p)
    return p


def config_from_args(args: argparse.Namespace, home: tuple[float, float] | None = None) -> SimConfig:
    """A :class:`~sims.config.SimConfig` from parsed options; ``home`` overrides ``--home``."""
    from sims.config import SimConfig

    cfg = SimConfig(speed_mps=args.speed, loss=args.loss, signing_key=args.signing_key,
                    speedup=args.speedup, prearm_s=args.prearm_seconds, battery_m=args.battery_m,
                    record_path=args.record, seed=args.seed or 0, wind_seed=args.wind_seed or 0)
    if args.wind is not None:
        from uavmap.errors import InputError
        from uavmap.movement import Wind

        try:
            w = Wind.parse(args.wind)
        except InputError as e:
            raise ValueError(f"--wind: {e.message}") from None
        cfg.wind_mps, cfg.wind_from_deg, cfg.wind_turb_mps = w.speed_mps, w.from_deg, w.gust_mps
    if not 0.0 <= args.loss < 1.0:
        raise ValueError(f"--loss must be in [0, 1), got {args.loss}")
    if not args.speedup > 0 or not args.speed > 0:
        raise ValueError("--speedup and --speed must be positive")
    if home is not None:
        cfg.home_lat, cfg.home_lon = home
    elif args.home:
        parts = [float(v) for v in args.home.split(",")]
        if len(parts) not in (2, 3):
            raise ValueError("--home needs LAT,LON or LAT,LON,AMSL")
        cfg.home_lat, cfg.home_lon = parts[0], parts[1]
        if len(parts) == 3:
            cfg.home_amsl_m = parts[2]
    cfg.endpoints = [f"tcpin:{args.host}:{args.port}"]
    if args.udpout and args.udpout.lower() != "none":
        cfg.endpoints.append(f"udpout:{args.udpout}")
    return cfg


def serve(cfg: SimConfig, out: Any = sys.stdout) -> int:
    """Run a simulator in the foreground until SIGINT/SIGTERM; print ``READY <endpoints>`` first."""
    from sims.autopilot import MavlinkSim

    sim = MavlinkSim(cfg)
    stop = threading.Event()

    def _handler(_sig: int, _frame: Any) -> None:
        stop.set()

    for s in (signal.SIGINT, signal.SIGTERM):
        try:
            signal.signal(s, _handler)
        except ValueError:  # not the main thread
            pass
    out.write("READY " + " ".join(sim.bound) + "\n")
    out.flush()
    try:
        sim.run(until=stop.is_set)
    finally:
        st = sim.stats()
        sim.stop()
        out.write("STATS " + json.dumps(st) + "\n")
        out.flush()
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m sims``."""
    args = build_parser().parse_args(argv)
    try:
        cfg = config_from_args(args)
    except ValueError as e:
        sys.stderr.write(f"sims: error: {e}\n")
        return 2
    try:
        return serve(cfg)
    except OSError as e:
        sys.stderr.write(f"sims: error: cannot open {cfg.endpoints}: {e.strerror or e}\n")
        return 2

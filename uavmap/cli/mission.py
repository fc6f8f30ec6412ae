"""``uavmap mission``: fly one mission (kinematic sim or MAVLink vehicle) and report it."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from typing import Any

from uavmap.cli import args as argtypes
from uavmap.cli.flight_log import FlightLog
from uavmap.errors import InputError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("mission", help="fly a mapping mission and report its map",
                       description="Fly a mission. With no arguments: the paper's M1 field, seed 0, "
                                   "planning strategy with our SIW engine, kinematic sim, 4500 m.")
    p.add_argument("model", nargs="?", default=None,
                   help="preset (M1, M2), model TOML or .uai file (default M1)")
    p.add_argument("--field", help="field TOML to put a preset model on")
    p.add_argument("--seed", type=argtypes.seed, default=None, help="ground-truth map seed (default 0)")
    p.add_argument("--strategy", default=None,
                   help="planning | greedy | greedy-constrained | static | random")
    p.add_argument("--planner", default=None, help="engine for the planning strategy (default siw)")
    p.add_argument("--movement", default=None, help="direct | grid (default direct)")
    p.add_argument("--budget", type=argtypes.non_negative_or_inf, default=None,
                   help="energy budget, metres (default 4500; inf)")
    p.add_argument("--cost-model", default=None, help="paper (observe = 1.2 plot sides) | hover (20 m)")
    p.add_argument("--obs-cost", type=argtypes.non_negative, default=None, help="observation cost, metres")
    p.add_argument("--n", type=argtypes.positive_int, default=None,
                   help="goals per planning episode (default 5%% of plots)")
    p.add_argument("--threshold", type=argtypes.non_negative, default=None,
                   help="replanning threshold per goal (0.6)")
    p.add_argument("--radius", type=argtypes.non_negative, default=None,
                   help="expected-gain radius, metres (12)")
    p.add_argument("--stop-at", type=argtypes.fraction, default=None,
                   help="end once this share of plots is observed")
    p.add_argument("--use-budget", action="store_true", help="keep sampling past coverage")
    p.add_argument("--timeout", type=argtypes.positive, default=None,
                   help="planner time limit per episode, s (a safety net: plans are work-bounded)")
    p.add_argument("--out", help="write summary.json, figures, GeoJSON and journal.jsonl here")
    p.add_argument("--journal", help="journal file (default OUT/journal.jsonl)")
    p.add_argument("--resume", metavar="JOURNAL", help="finish the mission of this journal")
    p.add_argument("--vehicle", choices=("kinematic", "mavlink"), default="kinematic")
    p.add_argument("--realtime", type=argtypes.non_negative, default=None,
                   help="kinematic sim: fly at this many times real time (0 = instant)")
    p.add_argument("--connect", type=argtypes.connection, default=None,
                   help="MAVLink connection string (default tcp:127.0.0.1:5760)")
    p.add_argument("--start-sitl", action="store_true", help="start uavmap's MAVLink simulator too")
    p.add_argument("--speedup", type=argtypes.speedup, default=None,
                   help="simulator speed-up with --start-sitl (default 20)")
    p.add_argument("--signing-key", default=None, help="MAVLink2 signing passphrase")
    p.add_argument("--arm-timeout", type=argtypes.positive, default=None, metavar="S",
                   help="MAVLink: give up arming after S s of refusals (default 120; ArduPilot refuses "
                        "for 30-40 s after boot)")
    p.add_argument("--battery-m", type=argtypes.positive, default=None, metavar="M",
                   help="MAVLink: battery capacity in metres of flight (default: from the autopilot)")
    p.add_argument("--take-over", action="store_true",
                   help="MAVLink: fly a vehicle that is already armed when we connect")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(handler=run)


CONFIG_ARGS = {"model": ("MODEL", "model"), "field": ("--field", "field"), "seed": ("--seed", "seed"),
               "strategy": ("--strategy", "strategy"), "planner": ("--planner", "planner"),
               "movement": ("--movement", "movement"), "budget_m": ("--budget", "budget"),
               "cost_model": ("--cost-model", "cost_model"), "obs_cost_m": ("--obs-cost", "obs_cost"),
               "n_goals": ("--n", "n"), "threshold": ("--threshold", "threshold"),
               "radius_m": ("--radius", "radius"), "stop_at": ("--stop-at", "stop_at"),
               "planner_timeout_s": ("--timeout", "timeout"), "use_budget": ("--use-budget", "use_budget")}
"""Each MissionConfig key: the argument that sets it and that argument's attribute."""


def given_config(args: argparse.Namespace) -> dict[str, Any]:
    """The MissionConfig values the user gave on the command line (the others keep their defaults)."""
    values = {key: getattr(args, attr) for key, (_, attr) in CONFIG_ARGS.items()}
    values["use_budget"] = True if args.use_budget else None
    return {k: v for k, v in values.items() if v is not None}


def config_from_args(args: argparse.Namespace) -> Any:
    """A :class:`~uavmap.mission.MissionConfig` from the arguments given (defaults elsewhere)."""
    from uavmap.mission import MissionConfig

    cfg = MissionConfig()
    for key, value in given_config(args).items():
        setattr(cfg, key, value)
    return cfg


def refuse_changes_on_resume(args: argparse.Namespace, journaled: Any) -> None:
    """A resumed mission is the journal's mission: an argument that would change it is refused.

    Giving the journal's own value is accepted (it changes nothing); another value (``--budget 100``
    on a 4500 m mission) is refused, naming the argument, since applying it would fly another mission
    than the one whose first part the journal holds.
    """
    from pathlib import Path

    for key, value in given_config(args).items():
        old = getattr(journaled, key)
        same = value == old
        if not same and key in ("model", "field") and isinstance(old, str):
            same = Path(value).resolve() == Path(old).resolve()
        if not same:
            raise InputError(f"refused: a resumed mission keeps its journal's {key} = {old!r}; "
                             f"{value!r} would make it another mission (drop {CONFIG_ARGS[key][0]})",
                             args.resume, field=CONFIG_ARGS[key][0])


def check_vehicle_args(args: argparse.Namespace) -> None:
    """Refuse vehicle options that the chosen vehicle would ignore."""
    if args.vehicle == "kinematic":
        argtypes.refuse_unused({"--connect": args.connect is not None, "--start-sitl": args.start_sitl,
                                "--speedup": args.speedup is not None,
                                "--signing-key": args.signing_key is not None,
                                "--arm-timeout": args.arm_timeout is not None,
                                "--battery-m": args.battery_m is not None,
                                "--take-over": args.take_over}, "--vehicle mavlink")
    else:
        argtypes.refuse_unused({"--realtime": args.realtime is not None}, "--vehicle kinematic")
        if args.start_sitl:
            argtypes.refuse_unused({"--connect": args.connect is not None},
                                   "no --start-sitl (the simulator it starts is connected to)")
        else:
            argtypes.refuse_unused({"--speedup": args.speedup is not None}, "--start-sitl")


def check_outputs(args: argparse.Namespace) -> None:
    """Refuse, before flying, outputs that could not be written at the end."""
    from pathlib import Path

    if args.out:
        out = Path(args.out)
        if out.exists() and not out.is_dir():
            raise InputError("exists and is not a folder: --out names the folder of the report",
                             out, field="--out")
        probe = out if out.exists() else next((q for q in out.parents if q.exists()), Path("."))
        if not os.access(probe, os.W_OK):
            raise InputError(f"cannot write into {probe}", out, field="--out")
    if args.journal and Path(args.journal).is_dir():
        raise InputError("is a directory, not a journal file", args.journal, field="--journal")


class Progress:
    """A one-line live display on a terminal; silent otherwise."""

    def __init__(self, enabled: bool) -> None:
        self.enabled = enabled and sys.stderr.isatty()
        self.t0 = time.perf_counter()
        self.last = 0.0

    def __call__(self, m: Any) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self.last < 0.1:
            return
        self.last = now
        budget = m.config.budget_m
        pct = "" if math.isinf(budget) else f" ({100 * m.energy_m / budget:4.1f} %)"
        sys.stderr.write(f"\r  observed {len(m.observed):4d}/{m.field.n_plots}  energy "
                         f"{m.energy_m:7.1f} m{pct}  replans {m.replans:3d}  "
                         f"{now - self.t0:5.1f} s ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def vehicle_spec(args: argparse.Namespace) -> str:
    """The :func:`~uavmap.vehicle.open_vehicle` string the vehicle options name."""
    if args.vehicle == "kinematic":
        return "kinematic"
    return "sitl" if args.start_sitl else (args.connect or "tcp:127.0.0.1:5760")


def _vehicle(args: argparse.Namespace, config: Any, log: Any) -> Any:
    """The vehicle to fly; None for the executor's default (the instant kinematic sim)."""
    spec = vehicle_spec(args)
    if spec == "kinematic" and not args.realtime:
        return None
    from uavmap.mission import load_mission_model
    from uavmap.vehicle import open_vehicle

    field, _ = load_mission_model(config)
    if spec == "kinematic":
        return open_vehicle(spec, field=field, realtime=args.realtime)
    return open_vehicle(spec, field=field, speedup=20.0 if args.speedup is None else args.speedup,
                        signing_key=args.signing_key,
                        arm_timeout_s=120.0 if args.arm_timeout is None else args.arm_timeout,
                        battery_capacity_m=args.battery_m, take_over=args.take_over, log=log)


def run(args: argparse.Namespace) -> int:
    from uavmap.mission import resume_mission, run_mission
    from uavmap.report import summary_table, write_report

    check_vehicle_args(args)
    config = config_from_args(args)
    config.validate()
    if args.resume:
        from uavmap.mission import MissionConfig
        from uavmap.mission.journal import read_journal_lines

        if args.journal:
            raise InputError("--resume appends to the journal it names; drop --journal", field="--journal")
        line, start = read_journal_lines(args.resume)[0]
        config = MissionConfig.from_json(start["config"], args.resume, line)
        refuse_changes_on_resume(args, config)
    check_outputs(args)
    journal = args.journal or (f"{args.out}/journal.jsonl" if args.out else None)
    if journal is not None and not args.resume:
        from uavmap.mission.journal import journal_in_use

        if journal_in_use(journal):
            raise InputError("the journal is in use by another running uavmap mission; wait for it to "
                             "end or choose another --out/--journal", journal)
    progress = Progress(not (args.quiet or args.json))
    flight_log = FlightLog(args.resume or journal, echo=not args.quiet)
    vehicle = _vehicle(args, config, flight_log)
    hook: Any = progress
    if args.vehicle == "mavlink":
        def hook(m: Any) -> None:
            progress(m)
            flight_log.observed(m)
    try:
        if args.resume:
            result = resume_mission(args.resume, vehicle=vehicle, progress=hook)
        else:
            result = run_mission(config, vehicle=vehicle, journal=journal, progress=hook)
    finally:
        progress.close()
        if vehicle is not None:  # already closed by the mission, unless it failed before flying
            vehicle.close()
        flight_log.close()
    if args.out:
        write_report(result, args.out)
    if args.json:
        data = result.to_json()
        data.pop("trace", None)
        print(json.dumps(data, indent=1))
    else:
        print(summary_table(result))
        if args.out:
            print(f"\n  report: {args.out}/ (summary.json, maps.png, flight.png, quality.png"
                  f"{', estimate.geojson' if result.field.geo else ''})")
    if result.stop_reason.startswith("budget too small"):
        sys.stderr.write(f"uavmap: error: --budget: {result.stop_reason}\n")
        return 2
    return 0

"""``uavmap mission``: fly one mission (kinematic sim or MAVLink vehicle) and report it."""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from typing import Any

from uavmap.errors import InputError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("mission", help="fly a mapping mission and report its map",
                       description="Fly a mission. With no arguments: the paper's M1 field, seed 0, "
                                   "planning strategy with our SIW engine, kinematic sim, 4500 m.")
    p.add_argument("model", nargs="?", default=None,
                   help="preset (M1, M2), model TOML or .uai file (default M1)")
    p.add_argument("--field", help="field TOML to put a preset model on")
    p.add_argument("--seed", type=int, default=None, help="ground-truth map seed (default 0)")
    p.add_argument("--strategy", default=None,
                   help="planning | greedy | greedy-constrained | static | random; with a camera with "
                        "altitudes also lawnmower | two-stage | camera-greedy")
    p.add_argument("--camera", default=None, metavar="NAME|FILE",
                   help="camera preset (plot: one plot, perfect, the default; rgb) or camera TOML")
    p.add_argument("--level", type=int, default=None, help="altitude level of the lawnmower (0 = lowest)")
    p.add_argument("--planner", default=None, help="engine for the planning strategy (default siw)")
    p.add_argument("--movement", default=None, help="direct | grid (default direct)")
    p.add_argument("--budget", type=float, default=None, help="energy budget, metres (default 4500; inf)")
    p.add_argument("--cost-model", default=None, help="paper (observe = 1.2 plot sides) | hover (20 m)")
    p.add_argument("--obs-cost", type=float, default=None, help="observation cost, metres")
    p.add_argument("--n", type=int, default=None, help="goals per planning episode (default 5%% of plots)")
    p.add_argument("--threshold", type=float, default=None, help="replanning threshold per goal (0.6)")
    p.add_argument("--radius", type=float, default=None, help="expected-gain radius, metres (12)")
    p.add_argument("--stop-at", type=float, default=None, help="end once this share of plots is observed")
    p.add_argument("--use-budget", action="store_true", help="keep sampling past coverage")
    p.add_argument("--timeout", type=float, default=None, help="planner time limit per episode, s")
    p.add_argument("--out", help="write summary.json, figures, GeoJSON and journal.jsonl here")
    p.add_argument("--journal", help="journal file (default OUT/journal.jsonl)")
    p.add_argument("--resume", metavar="JOURNAL", help="finish the mission of this journal")
    p.add_argument("--vehicle", choices=("kinematic", "mavlink"), default="kinematic")
    p.add_argument("--realtime", type=float, default=0.0,
                   help="kinematic sim: fly at this many times real time (0 = instant)")
    p.add_argument("--connect", default="tcp:127.0.0.1:5760", help="MAVLink connection string")
    p.add_argument("--start-sitl", action="store_true", help="start uavmap's MAVLink simulator too")
    p.add_argument("--speedup", type=float, default=20.0, help="simulator speed-up with --start-sitl")
    p.add_argument("--signing-key", default=None, help="MAVLink2 signing passphrase")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(handler=run)


def config_from_args(args: argparse.Namespace) -> Any:
    """A :class:`~uavmap.mission.MissionConfig` from the arguments given (defaults elsewhere)."""
    from uavmap.mission import MissionConfig

    cfg = MissionConfig()
    pairs = {"model": args.model, "field": args.field, "seed": args.seed, "strategy": args.strategy,
             "planner": args.planner, "movement": args.movement, "budget_m": args.budget,
             "cost_model": args.cost_model, "obs_cost_m": args.obs_cost, "n_goals": args.n,
             "threshold": args.threshold, "radius_m": args.radius, "stop_at": args.stop_at,
             "planner_timeout_s": args.timeout, "camera": args.camera, "level": args.level}
    for key, value in pairs.items():
        if value is not None:
            setattr(cfg, key, value)
    if args.use_budget:
        cfg.use_budget = True
    if args.n is not None and args.n <= 0:
        raise InputError(f"n must be a positive number of goals, got {args.n}", field="--n")
    return cfg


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


def _vehicle(args: argparse.Namespace, config: Any) -> tuple[Any, Any]:
    """The vehicle to fly (and a simulator process to stop afterwards, if we started one)."""
    if args.vehicle == "kinematic":
        if args.realtime > 0:
            from sims.kinematic import KinematicVehicle
            from uavmap.mission import load_mission_model

            return KinematicVehicle(load_mission_model(config)[0], realtime=args.realtime), None
        return None, None
    from uavmap.mavlink_vehicle import open_vehicle
    from uavmap.mission import load_mission_model

    field, _ = load_mission_model(config)
    return open_vehicle(field, args.connect, start_sitl=args.start_sitl, speedup=args.speedup,
                        signing_key=args.signing_key)


def run(args: argparse.Namespace) -> int:
    from uavmap.mission import resume_mission, run_mission
    from uavmap.report import summary_table, write_report

    config = config_from_args(args)
    config.validate()
    if args.resume:
        from uavmap.mission import MissionConfig
        from uavmap.mission.journal import read_journal

        config = MissionConfig.from_json(read_journal(args.resume)[0]["config"])
    journal = args.journal or (f"{args.out}/journal.jsonl" if args.out else None)
    progress = Progress(not (args.quiet or args.json))
    vehicle, sitl = _vehicle(args, config)
    try:
        if args.resume:
            expect = {"model": args.model, "field": args.field, "seed": args.seed}
            result = resume_mission(args.resume, expect=expect, vehicle=vehicle, progress=progress)
        else:
            if journal is not None:
                _refuse_existing_journal(journal)
            result = run_mission(config, vehicle=vehicle, journal=journal, progress=progress)
    finally:
        progress.close()
        if sitl is not None:
            sitl.stop()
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


def _refuse_existing_journal(path: str) -> None:
    """A new mission never appends to another mission's journal.

    The journal of a finished mission is kept beside as ``NAME.1.jsonl`` (``.2``, ...) so re-running a
    command works; an unfinished one is refused: it can be resumed and must not be lost.
    """
    from pathlib import Path

    from uavmap.mission.journal import read_journal

    p = Path(path)
    if not p.exists() or p.stat().st_size == 0:
        return
    try:
        finished = read_journal(p)[-1]["event"] == "end"
    except InputError:
        finished = False
    if not finished:
        raise InputError("an unfinished mission's journal is here: resume it with --resume, or "
                         "choose another --out/--journal", p)
    n = 1
    while (kept := p.with_name(f"{p.stem}.{n}{p.suffix}")).exists():
        n += 1
    p.rename(kept)

"""``uavmap mission``: fly one mission (kinematic sim or MAVLink vehicle) and report it."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from contextlib import nullcontext
from pathlib import Path
from typing import Any

from uavmap.cli import args as argtypes
from uavmap.cli.flight_log import FlightLog
from uavmap.errors import InputError

VEHICLE_OPTIONS = {
    "realtime": ("--realtime", "kinematic"),
    "connect": ("--connect", "mavlink"),
    "start_sitl": ("--start-sitl", "mavlink"),
    "speedup": ("--speedup", "mavlink"),
    "signing_key": ("--signing-key", "mavlink"),
    "arm_timeout": ("--arm-timeout", "mavlink"),
    "battery_m": ("--battery-m", "mavlink"),
    "take_over": ("--take-over", "mavlink"),
}
"""Options that only mean something for one vehicle: given with the other, they are refused."""

DEFAULT_CONNECT = "tcp:127.0.0.1:5760"
DEFAULT_SPEEDUP = 20.0
DEFAULT_ARM_TIMEOUT = 120.0
MIN_REALTIME = 0.01
"""Slowest kinematic clock (``--realtime``): slower, a mission would outlast any session."""


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``uavmap mission`` to the ``uavmap`` parser."""
    p = sub.add_parser("mission", help="fly a mapping mission and report its map",
                       description="Fly one battery over a field and write its map and report. With no "
                                   "arguments: the paper's 25 x 17 field, model M1, seed 0, the planning "
                                   "strategy (every episode a problem of domain/uav-coverage.pddl solved by "
                                   "the orienteer engine), kinematic simulator, 4500 m budget.")
    p.add_argument("model", nargs="?", default=None, metavar="MODEL",
                   help="preset (M1, M2, M3), model TOML or .uai file (default: the --field file's [model] "
                        "if it has one, else M1)")
    p.add_argument("--field", metavar="FILE",
                   help="field TOML; its own [model], if it has one, is the model (default: the "
                        "paper's 25 x 17 field)")
    p.add_argument("--seed", type=argtypes.seed, default=None, help="ground-truth map seed (default 0)")
    p.add_argument("--strategy", default=None,
                   help=f"{argtypes.STRATEGY_LIST} (default planning)")
    p.add_argument("--camera", default=None, metavar="NAME|FILE",
                   help="camera preset (plot: one plot, perfect; rgb) or camera TOML (default plot)")
    p.add_argument("--level", type=int, default=None,
                   help="altitude level of the lawnmower, 0 = lowest (default: the highest)")
    p.add_argument("--planner", default=None,
                   help="engine of the planning strategies; `uavmap planners` lists them (default "
                        "orienteer for planning, siw for planning-paper)")
    p.add_argument("--domain", default=None, metavar="FILE",
                   help="PDDL domain every episode of planning is a problem of (default "
                        "domain/uav-coverage.pddl; examples/domains/ holds edited ones)")
    p.add_argument("--energy-threshold", type=argtypes.non_negative, default=None, dest="energy_threshold",
                   metavar="SHARE", help="planning: replan once the energy measured departs from the "
                                         "plan's prediction by more than this share (default 0.05)")
    p.add_argument("--replan-every", type=argtypes.positive_int, default=None, dest="replan_every",
                   metavar="N", help="planning: observations flown from each plan before planning again "
                                     "(default: the whole plan; the energy and wind triggers replan sooner)")
    p.add_argument("--movement", default=None, help="direct | grid (default direct)")
    p.add_argument("--budget", type=argtypes.non_negative_or_inf, default=None,
                   help="energy budget, metres, home reserve included; inf for none (default 4500)")
    p.add_argument("--cost-model", default=None,
                   help="paper (observe = 1.2 plot sides) | hover (observe = 20 m) (default paper)")
    p.add_argument("--obs-cost", type=argtypes.non_negative, default=None,
                   help="observation cost, metres (default: from --cost-model)")
    p.add_argument("--n", type=argtypes.positive_int, default=None,
                   help="goals per planning episode, fixed (default: set by --horizon)")
    p.add_argument("--horizon", default=None,
                   help="goals per episode without --n: budget (what the budget affords, capped by "
                        "--plan-time) | paper (5%% of the plots) (default budget: one mission plans "
                        "the next few goals well; `uavmap benchmark` defaults to paper, to replicate "
                        "the paper's tables)")
    p.add_argument("--plan-time", type=argtypes.positive, default=None, dest="plan_time",
                   help="planning-time target per episode, seconds, of the budget horizon (default 1)")
    p.add_argument("--threshold", type=argtypes.non_negative, default=None,
                   help="replanning threshold per goal (default 0.6)")
    p.add_argument("--radius", type=argtypes.non_negative, default=None,
                   help="expected-gain radius, metres (default 12)")
    p.add_argument("--stop-at", type=argtypes.fraction, default=None,
                   help="end once this share of plots is observed (default: no limit)")
    cover = p.add_mutually_exclusive_group()
    cover.add_argument("--use-budget", action="store_true",
                       help="keep sampling past coverage while budget lasts (the default)")
    cover.add_argument("--coverage-stop", action="store_true",
                       help="the paper's rule: end once every plot is observed or next to an observed one")
    p.add_argument("--timeout", type=argtypes.positive, default=None,
                   help="planner time limit per episode, seconds (default 10)")
    p.add_argument("--out", metavar="DIR",
                   help="write summary.json, report.html, figures, GeoJSON and journal.jsonl here "
                        "(default: print only)")
    p.add_argument("--journal", metavar="FILE", help="journal file (default OUT/journal.jsonl)")
    p.add_argument("--problems", metavar="DIR",
                   help="planning: write every episode's problem here (DIR/domain.pddl, DIR/NNNN.pddl; "
                        "`uavmap plan DIR/domain.pddl DIR/0001.pddl` re-plans an episode) (default: none, "
                        "each episode's sha256 is journaled)")
    p.add_argument("--resume", metavar="JOURNAL", help="finish the mission of this journal, or write "
                   "again the report a kill cut short if it has ended (default: a new mission)")
    p.add_argument("--force", action="store_true",
                   help="start anew where a finished mission left its journal and report: keep its "
                        "journal as journal.N.jsonl and replace the report (default: refused)")
    p.add_argument("--vehicle", choices=("kinematic", "mavlink"), default="kinematic",
                   help="kinematic: uavmap's simulated multirotor, in-process; mavlink: an autopilot "
                        "(ArduPilot GUIDED) at --connect, or our simulator with --start-sitl "
                        "(default kinematic)")
    p.add_argument("--realtime", type=argtypes.non_negative, default=None, metavar="X",
                   help="kinematic: fly at X times real time (default 0 = as fast as possible)")
    p.add_argument("--connect", type=argtypes.connection, default=None, metavar="URL",
                   help=f"mavlink: connection string (default {DEFAULT_CONNECT})")
    p.add_argument("--start-sitl", action="store_true", help="mavlink: start uavmap's MAVLink simulator")
    p.add_argument("--speedup", type=argtypes.speedup, default=None, metavar="X",
                   help="mavlink with a simulator we start (--start-sitl, --connect ardupilot:I): its "
                        f"speed-up (default {DEFAULT_SPEEDUP:g})")
    p.add_argument("--signing-key", default=None, metavar="KEY",
                   help="mavlink: MAVLink2 signing passphrase (default: unsigned)")
    p.add_argument("--arm-timeout", type=argtypes.positive, default=None, metavar="S",
                   help="mavlink: give up arming after S s of refusals (ArduPilot refuses for 30-40 s "
                        f"after boot) (default {DEFAULT_ARM_TIMEOUT:g})")
    p.add_argument("--battery-m", type=argtypes.positive, default=None, metavar="M",
                   help="mavlink: battery capacity in metres of flight (default: from the autopilot)")
    p.add_argument("--take-over", action="store_true",
                   help="mavlink: fly a vehicle that is already armed when we connect")
    argtypes.add_wind_options(p)
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress lines, no compile notice")
    p.set_defaults(handler=run, compiles=True)


def check_vehicle_options(args: argparse.Namespace) -> None:
    """Refuse options of the other vehicle (they would be ignored without a word)."""
    for key, (flag, vehicle) in VEHICLE_OPTIONS.items():
        if getattr(args, key) not in (None, False) and args.vehicle != vehicle:
            hint = " (the kinematic sim's speed is --realtime)" if key == "speedup" else ""
            raise InputError(f"applies to --vehicle {vehicle} only, not {args.vehicle}{hint}", field=flag)
    if args.speedup is not None and not (args.start_sitl or str(args.connect).startswith("ardupilot")):
        raise InputError("sets the speed of a simulator uavmap starts: add --start-sitl or --connect "
                         "ardupilot:I (a vehicle at another --connect flies at its own speed)",
                         field="--speedup")
    for key, default in (("realtime", 0.0), ("connect", DEFAULT_CONNECT), ("speedup", DEFAULT_SPEEDUP),
                         ("arm_timeout", DEFAULT_ARM_TIMEOUT)):
        if getattr(args, key) is None:  # not given: now that the check is done, the default
            setattr(args, key, default)


CONFIG_ARGS = {"model": ("MODEL", "model"), "field": ("--field", "field"), "seed": ("--seed", "seed"),
               "strategy": ("--strategy", "strategy"), "planner": ("--planner", "planner"),
               "domain": ("--domain", "domain"),
               "energy_threshold": ("--energy-threshold", "energy_threshold"),
               "replan_every": ("--replan-every", "replan_every"),
               "horizon": ("--horizon", "horizon"), "plan_time_s": ("--plan-time", "plan_time"),
               "movement": ("--movement", "movement"), "budget_m": ("--budget", "budget"),
               "cost_model": ("--cost-model", "cost_model"), "obs_cost_m": ("--obs-cost", "obs_cost"),
               "n_goals": ("--n", "n"), "threshold": ("--threshold", "threshold"),
               "radius_m": ("--radius", "radius"), "stop_at": ("--stop-at", "stop_at"),
               "planner_timeout_s": ("--timeout", "timeout"),
               "use_budget": ("--use-budget/--coverage-stop", "use_budget"),
               "wind": ("--wind", "wind"), "wind_met": ("--wind-met", "wind_met"),
               "wind_seed": ("--wind-seed", "wind_seed"), "wind_replan_mps": ("--wind-replan", "wind_replan")}
"""Each MissionConfig key: the argument that sets it and that argument's attribute."""


def given_config(args: argparse.Namespace) -> dict[str, Any]:
    """The MissionConfig values the user gave on the command line (the others keep their defaults)."""
    values = {key: getattr(args, attr) for key, (_, attr) in CONFIG_ARGS.items()}
    values["use_budget"] = True if args.use_budget else (False if args.coverage_stop else None)
    return {k: v for k, v in values.items() if v is not None}


def config_from_args(args: argparse.Namespace) -> Any:
    """A :class:`~uavmap.mission.MissionConfig` from the arguments given (defaults elsewhere).

    Without MODEL, a ``--field`` file with its own ``[model]`` table is the model.
    """
    from uavmap.mission import MissionConfig

    check_vehicle_options(args)
    cfg = MissionConfig()
    model = args.model
    if model is None and args.field is not None:
        from uavmap.readwrite.toml_model import model_table_line

        if model_table_line(args.field) is not None:
            model = args.field
    pairs = {"model": model, "field": args.field, "seed": args.seed, "strategy": args.strategy,
             "planner": args.planner, "movement": args.movement, "budget_m": args.budget,
             "cost_model": args.cost_model, "obs_cost_m": args.obs_cost, "n_goals": args.n,
             "threshold": args.threshold, "radius_m": args.radius, "stop_at": args.stop_at,
             "planner_timeout_s": args.timeout, "camera": args.camera, "level": args.level,
             "horizon": args.horizon, "plan_time_s": args.plan_time, "domain": args.domain,
             "energy_threshold": args.energy_threshold, "replan_every": args.replan_every,
             "wind": args.wind, "wind_met": args.wind_met,
             "wind_seed": args.wind_seed, "wind_replan_mps": args.wind_replan}
    for key, value in pairs.items():
        if value is not None:
            setattr(cfg, key, value)
    if args.coverage_stop:
        cfg.use_budget = False
    if args.n is not None and args.n <= 0:
        raise InputError(f"n must be a positive number of goals, got {args.n}", field="--n")
    if not (args.realtime == 0 or args.realtime >= MIN_REALTIME):
        raise InputError(f"must be 0 (as fast as possible) or at least {MIN_REALTIME:g} (100 times slower "
                         f"than real time: a 4500 m flight then lasts 25 h), got {args.realtime:g}",
                         field="--realtime")
    if not args.speedup > 0:
        raise InputError(f"must be > 0, got {args.speedup}", field="--speedup")
    refuse_unused_options(given_config(args), cfg)
    if args.vehicle == "kinematic":
        refuse_calm_wind_options(given_config(args), cfg)
    return cfg


def refuse_calm_wind_options(given: dict[str, Any], cfg: Any) -> None:
    """Refuse ``--wind-replan`` where no wind blows and ``--wind-seed`` where no gust does.

    On the kinematic vehicle the only wind is the one given (``--wind``, ``--wind-met`` or the field's
    ``[wind]``): without it the vehicle's wind estimate never moves, and without a gust there is
    nothing random to seed.
    """
    met, forecast = cfg.met_wind(), cfg.forecast()[0]
    if "wind_replan_mps" in given and met.speed_mps == 0 and forecast.speed_mps == 0 and met.gust_mps == 0:
        raise InputError("no wind blows on this mission (no --wind, --wind-met or [wind] in the field), so "
                         "the wind estimate never moves: drop --wind-replan", field="--wind-replan")
    if "wind_seed" in given and met.gust_mps == 0:
        raise InputError("seeds the gusts of the wind flown, and it has none: drop --wind-seed or give a "
                         "gust (--wind-met SPEED@DIR:GUST)", field="--wind-seed")


PLANNING_OPTIONS = ("planner", "domain", "n_goals", "horizon", "plan_time_s", "threshold", "radius_m",
                    "planner_timeout_s", "energy_threshold", "replan_every")
"""MissionConfig keys that only some strategies read (:attr:`Strategy.options`)."""


def refuse_unused_options(given: dict[str, Any], cfg: Any) -> None:
    """Refuse a planning option the chosen strategy would ignore, naming the strategies it applies to."""
    from uavmap.mission import STRATEGIES
    from uavmap.mission.strategies import strategy_options

    reads = strategy_options(cfg)
    for key in PLANNING_OPTIONS:
        if key in given and key not in reads:
            users = [n for n, c in STRATEGIES.items() if key in c.options]
            flag = CONFIG_ARGS[key][0]
            raise InputError(f"{cfg.strategy} does not use it; it applies to "
                             f"{', '.join(users) or 'no strategy'}", field=flag)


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


def check_outputs(args: argparse.Namespace) -> None:
    """Refuse, before flying, outputs that could not be written at the end.

    ``--out`` must be a folder we can write into, without a special file (a FIFO, a device, a
    directory) where a report file goes; the journal a regular file; and a new mission does not
    replace another's report without ``--force``.
    """
    from pathlib import Path

    from uavmap.files import check_folder, check_regular
    from uavmap.report import REPORT_FILES

    if args.out == "":
        raise InputError("names no folder: give the folder of the report, or drop --out", field="--out")
    if args.out:
        out = Path(args.out)
        check_regular(out / "report.html", field="--out")  # a name too long is refused here
        if out.exists() and not out.is_dir():
            raise InputError("exists and is not a folder: --out names the folder of the report",
                             out, field="--out")
        probe = out if out.exists() else next((q for q in out.parents if q.exists()), Path("."))
        if not os.access(probe, os.W_OK):
            raise InputError(f"cannot write into {probe}", out, field="--out")
        for name in (*REPORT_FILES.values(), "estimate.tif"):
            check_regular(out / name, field="--out")
        present = [name for name in REPORT_FILES.values() if (out / name).exists()]
        if present and not args.resume and not args.force and not _unfinished(out / "journal.jsonl"):
            raise InputError(f"holds the report of another mission ({present[0]}): choose another "
                             "--out, or give --force to replace it (its journal is kept as "
                             "journal.N.jsonl)", out, field="--out")
    if args.journal is not None:
        check_regular(args.journal, "journal", "--journal")
        check_folder(Path(args.journal).parent, "--journal", "journal")
    elif args.out:  # the journal goes into --out: a FIFO there would block the first event for ever
        check_regular(Path(args.out) / "journal.jsonl", "journal", "--out")
    if getattr(args, "problems", None) is not None:
        check_folder(args.problems, "--problems")


class Progress:
    """Progress while a mission flies, on stderr.

    On a terminal, one line redrawn in place (at most ten times a second); otherwise (a pipe, a log
    file, CI) a plain line at each 5 % of the plots observed, so a long run is never silent.
    """

    def __init__(self, enabled: bool, stream: Any = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        self.live = enabled and self.stream.isatty()
        self.t0 = time.perf_counter()
        self.last = 0.0
        self.step = -1
        self.state: Any = None

    def line(self, m: Any) -> str:
        """The progress text for a mission state."""
        from uavmap.report import counts_replans

        budget = m.config.budget_m
        pct = "" if math.isinf(budget) else f" ({100 * m.energy_m / budget:4.1f} % of budget)"
        episodes = f"  replans {m.replans:3d}" if counts_replans(m.config.strategy) else ""
        return (f"observed {len(m.observed):4d}/{m.field.n_plots}  distance {m.energy_m:7.1f} m{pct}"
                f"{episodes}  {time.perf_counter() - self.t0:5.1f} s")

    def __call__(self, m: Any) -> None:
        if not self.enabled:
            return
        self.state = m
        if not self.live:
            step = (20 * len(m.observed)) // m.field.n_plots
            if step > self.step:
                self.step = step
                self.stream.write(f"  {5 * step:3d} %  {self.line(m)}\n")
                self.stream.flush()
            return
        now = time.perf_counter()
        if now - self.last < 0.1:
            return
        self.last = now
        self.stream.write(f"\r  {self.line(m)} ")
        self.stream.flush()

    def close(self) -> None:
        """End the display: a last line with the final state."""
        if self.state is None:
            return
        if self.live:
            self.stream.write(f"\r  {self.line(self.state)} \n")
        else:
            self.stream.write(f"  done  {self.line(self.state)}\n")
        self.stream.flush()


def vehicle_spec(args: argparse.Namespace) -> str:
    """The :func:`~uavmap.vehicle.open_vehicle` string the vehicle options name."""
    if args.vehicle == "kinematic":
        return "kinematic"
    return "sitl" if args.start_sitl else args.connect


def _vehicle(args: argparse.Namespace, config: Any, log: Any) -> Any:
    """The vehicle to fly; None for the executor's default (the instant kinematic sim)."""
    spec = vehicle_spec(args)
    if spec == "kinematic" and args.realtime <= 0:
        return None
    from uavmap.mission import load_mission_model
    from uavmap.mission.executor import wind_kw
    from uavmap.vehicle import open_vehicle

    field, _ = load_mission_model(config)
    if spec == "kinematic":
        return open_vehicle(spec, field=field, realtime=args.realtime, sim_wind=wind_kw(config))
    return open_vehicle(spec, field=field, speedup=args.speedup, signing_key=args.signing_key,
                        sim_wind=wind_kw(config),
                        arm_timeout_s=args.arm_timeout, battery_capacity_m=args.battery_m,
                        take_over=args.take_over, log=log)


def _unfinished(journal: Any) -> bool:
    """Whether an unfinished mission's journal is at ``journal`` (its writer says to resume it)."""
    from uavmap.mission.journal import read_journal

    try:
        return journal.is_file() and not any(e["event"] == "end" for e in read_journal(journal))
    except InputError:
        return False


def report_folder(args: argparse.Namespace) -> str | None:
    """Where a mission's report goes: ``--out``; on a resume without it, the folder of a journal
    named ``journal.jsonl`` (where ``--out`` put it); else nowhere."""
    from pathlib import Path

    if args.out is not None or not args.resume:
        return args.out
    journal = Path(args.resume)
    return str(journal.parent) if journal.name == "journal.jsonl" else None


def run(args: argparse.Namespace) -> int:
    """Handler of ``uavmap mission``: fly (or resume) the mission, print its summary, write its report."""
    from uavmap.files import locked_folder, remove_stale_temporaries

    config = config_from_args(args)
    config.validate()
    ended, out_given = False, args.out is not None
    if args.resume:
        from uavmap.mission import MissionConfig
        from uavmap.mission.journal import read_journal_lines

        if args.force:
            raise InputError("--resume continues the journal's mission, --force starts anew: give one",
                             field="--force")
        if args.journal:
            raise InputError("--resume appends to the journal it names; drop --journal", field="--journal")
        numbered = read_journal_lines(args.resume)
        line, start = numbered[0]
        config = MissionConfig.from_json(start["config"], args.resume, line)
        refuse_changes_on_resume(args, config)
        ended = any(e["event"] == "end" for _, e in numbered)
        args.out = report_folder(args)
    if args.problems is not None:
        from uavmap.mission.strategies import strategy_class

        if not getattr(strategy_class(config.strategy), "uses_domain", False):
            raise InputError(f"{config.strategy} writes no problems; --problems applies to planning",
                             field="--problems")
        if args.resume:
            raise InputError("a resumed mission writes no problems (fly it again with --problems)",
                             field="--problems")
    check_outputs(args)
    if ended:
        refuse_whole_report(args, out_given)
    with locked_folder(args.out) if args.out else nullcontext():
        if args.out:
            remove_stale_temporaries(args.out)  # what a kill during an earlier report left
        return _report_again(args) if ended else _fly(args, config)


def refuse_whole_report(args: argparse.Namespace, out_given: bool) -> None:
    """An ended journal is resumed only to write its report again: refused when there is nothing
    to write (no folder given or found, or, without ``--out``, a whole report already there)."""
    from uavmap.report import missing_report_files

    if args.out is None:
        raise InputError("this mission already ended; nothing to resume (give --out DIR to write its "
                         "report there)", args.resume)
    if not out_given and not missing_report_files(args.out, geo=False):
        raise InputError(f"this mission already ended; nothing to resume (its report in {args.out} is "
                         "whole)", args.resume)


def _report_again(args: argparse.Namespace) -> int:
    """Write the report of an ended mission again, from its journal (a kill cut the first short)."""
    from uavmap.mission.executor import ended_result
    from uavmap.report import write_report

    result = ended_result(args.resume)
    written = write_report(result, args.out, args.resume)
    return _answer(args, result, written, again=True)


def _fly(args: argparse.Namespace, config: Any) -> int:
    """Fly a new or resumed mission, then write its report and print its summary."""
    from uavmap.mission import resume_mission, run_mission
    from uavmap.report import write_report

    journal = args.journal or (f"{args.out}/journal.jsonl" if args.out else None)
    if journal is not None and not args.resume:
        from uavmap.mission.journal import journal_in_use

        if journal_in_use(journal):
            raise InputError("the journal is in use by another running uavmap mission; wait for it to "
                             "end or choose another --out/--journal", journal)
    new_paths = _absent([journal, args.out, args.problems])
    # over MAVLink the flight log already prints a line per phase and per observation
    progress = Progress(not (args.quiet or args.json or args.vehicle == "mavlink"))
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
            result = run_mission(config, vehicle=vehicle, journal=journal, progress=hook,
                                 replace_journal=args.force, problems=args.problems)
    except (InputError, OSError):
        if not args.resume and not _flew(journal):  # refused before the first step: leave nothing
            _remove_new(new_paths)
        raise
    finally:
        progress.close()
        if vehicle is not None:  # already closed by the mission, unless it failed before flying
            vehicle.close()
        flight_log.close()
    if result.stop_reason.startswith("budget too small") and not args.resume:
        _remove_new(new_paths)  # refused: a mission that never took off leaves nothing behind (the
        raise InputError(result.stop_reason, field="--budget")  # --out folder made for it goes too)
    written = write_report(result, args.out, args.resume or journal) if args.out else {}
    return _answer(args, result, written)


def _absent(paths: list[str | None]) -> list[Path]:
    """Of ``paths``, and the folders above them, those that do not exist yet (deepest first)."""
    from pathlib import Path

    out: list[Path] = []
    for p in paths:
        if p:
            out += [q for q in (Path(p), *Path(p).parents) if not q.exists() and q not in out]
    return sorted(out, key=lambda q: len(q.parts), reverse=True)


def _flew(journal: str | None) -> bool:
    """Whether the journal of a new mission holds a step flown (then it is kept, whatever follows)."""
    if journal is None:
        return False
    try:
        with open(journal, "rb") as f:
            data = f.read()
    except OSError:
        return False
    return any(f'"event":"{e}"'.encode() in data for e in ("observation", "waypoint"))


def _remove_new(paths: list[Path]) -> None:
    """Remove what a refused mission made of ``paths``: its journal file, then its empty folders."""
    for q in paths:
        try:
            q.rmdir() if q.is_dir() else q.unlink()
        except OSError:
            pass


def _answer(args: argparse.Namespace, result: Any, written: dict[str, Any], again: bool = False) -> int:
    """Print a mission's summary (``--json`` or the table) and its exit code."""
    from uavmap.report import summary_table

    if result.stop_reason.startswith("budget too small"):  # one line, no summary of a mission never flown
        sys.stderr.write(f"uavmap: error: --budget: {result.stop_reason}\n")
        return 2
    if args.json:
        data = result.to_json()
        data.pop("trace", None)
        print(json.dumps(data, indent=1))
    else:
        print(summary_table(result))
        if args.out:
            files = ", ".join(p.name for name, p in written.items() if name != "html")
            print(f"\n  report{' written again' if again else ''}: {args.out}/report.html (with {files})")
    return 0

"""``uavmap bench TARGET``: benchmarks that print figures measured side by side in one run."""

from __future__ import annotations

import argparse
import importlib

from uavmap.cli import args as argtypes

TARGETS = {
    "belief": "uavmap.bench.belief",
    "planners": "uavmap.bench.planners",
    "plan": "uavmap.bench.plan_command",
    "mission": "uavmap.bench.mission",
    "mavlink": "uavmap.bench.mavlink",
    "scale": "uavmap.bench.scale",
    "camera": "uavmap.bench.camera",
    "engines": "uavmap.bench.engines",
    "peers": "uavmap.bench.peers",
    "wind": "uavmap.bench.wind",
}


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``uavmap bench TARGET`` to the ``uavmap`` parser."""
    p = sub.add_parser("bench", help="run a benchmark and print its figures",
                       description="Measure the speed of one layer (belief, planners, plan, mission, "
                                   "mavlink, scale, camera), our engines against peers (engines: PDDL "
                                   "benchmarks; peers: routing solvers on the episode problem), or the "
                                   "energy planned against the energy flown in wind (wind), and print the "
                                   "figures beside their targets; --json for a machine-readable copy.")
    p.add_argument("target", choices=sorted(TARGETS), help="what to measure")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    p.add_argument("--seeds", type=argtypes.positive_int, default=3,
                   help="seeds / repetitions where it applies (default 3)")
    p.add_argument("--json", action="store_true", help="print figures as JSON")
    p.add_argument("--strategies", nargs="+", metavar="NAME", default=None,
                   help="scale, wind: strategies to fly (default: the default strategy, then "
                        "planning-paper; wind: planning)")
    p.add_argument("--fields", nargs="+", metavar="WxH", default=None,
                   help="scale: fields to fly, of 25x17 50x50 100x100 200x200 1000x1000 (default: all; "
                        "--quick: the first two)")
    p.add_argument("--plot-size", type=float, metavar="M", default=None,
                   help="scale: plot size in metres of every field flown (default: 3 m, 1 m for 1000x1000)")
    p.add_argument("--folder", default=None, metavar="DIR",
                   help="engines: a benchmark folder (DOMAIN/domain.pddl + DOMAIN/instances/*.pddl, or "
                        "INSTANCE/domain.pddl + INSTANCE/problem.pddl); default: none, engines needs one")
    p.add_argument("--engines", nargs="+", metavar="NAME", default=None,
                   help="engines: unified-planning engine names, the first compared to the others "
                        "(default: siw enhsp)")
    p.add_argument("--instances", nargs="+", metavar="STEM", default=None,
                   help="engines: instance file stems to run, e.g. pfile1 pfile2 (default: all)")
    p.add_argument("--timeout", type=argtypes.positive, default=None,
                   help="engines: seconds per run (default 60; --quick: 10 and pfile1 only)")
    p.set_defaults(handler=_run, compiles=True)


def _run(args: argparse.Namespace) -> int:
    module = importlib.import_module(TARGETS[args.target])
    return int(module.run(args) or 0)

"""``uavmap planners``, ``uavmap plan DOMAIN PROBLEM`` and ``uavmap pddl MODEL``."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable

from uavmap.cli import args as argtypes


def register(sub: argparse._SubParsersAction) -> None:
    """Add the planning sub-commands."""
    p = sub.add_parser("planners", help="list the installed planning engines and what they take",
                       description="List the planning engines: which are installed, which PDDL variant each"
                                   " takes (numeric, cost, orienteering) and how to install the missing "
                                   "ones.")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p.set_defaults(handler=_planners)

    p = sub.add_parser("plan", help="solve a PDDL domain and problem with any engine",
                       description="Solve a PDDL domain and problem with one engine (or the first that "
                                   "takes the problem's kind), validate the plan and print it.")
    p.add_argument("domain", help="PDDL domain file")
    p.add_argument("problem", help="PDDL problem file")
    p.add_argument("--planner", default=None, help="engine name (default: chosen from the problem)")
    p.add_argument("--timeout", type=argtypes.positive, default=60.0,
                   help="time limit, seconds (default 60)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(handler=_plan, compiles=True, fast_exit=True)

    p = sub.add_parser("pddl", help="write the first planning episode of a mission as PDDL files",
                       description="Write the first planning episode of a mission as PDDL files "
                                   "(domain.pddl and problem.pddl), in the variant an engine takes, to "
                                   "read, edit or solve elsewhere.")
    p.add_argument("model", help="model: M1, M2, a TOML file or a .uai file")
    p.add_argument("--seed", type=argtypes.seed, default=0,
                   help="episode seed (default 0: the prior, from home)")
    p.add_argument("--movement", choices=("grid", "direct"), default="direct",
                   help="direct: straight lines; grid: 4-neighbour moves (default direct)")
    p.add_argument("--variant", choices=("numeric", "cost", "orienteering"), default=None,
                   help="numeric: budget as a numeric fluent; cost: action costs (classical engines); "
                        "orienteering: candidate plots with rewards, maximise the reward collected "
                        "(domain/uav-orienteering.pddl, --goals candidates from the tour); "
                        "default: the one --planner takes, else numeric; with --domain, the domain's own")
    p.add_argument("--planner", default=None,
                   help="write the variant this engine takes (e.g. fast-downward: cost) (default: none, "
                        "--variant decides)")
    p.add_argument("--domain", default=None, help="an edited domain file (default domain/uav-VARIANT.pddl)")
    p.add_argument("--goals", type=argtypes.positive_int, default=None,
                   help="number of goal plots (default 21; with --camera, goal pictures, default 8)")
    p.add_argument("--budget", type=argtypes.non_negative, default=4500.0,
                   help="flight budget, metres (default 4500)")
    p.add_argument("--obs-cost", type=argtypes.non_negative, default=3.6,
                   help="metres one observation costs (default 3.6)")
    p.add_argument("--out", default=".", help="directory for domain.pddl and problem.pddl")
    p.add_argument("--camera", default=None, metavar="NAME|FILE",
                   help="a camera with altitudes (rgb, or a camera TOML): write the first altitude-choice "
                        "episode for domain/uav-altitude.pddl (pictures (plot, level) and their footprint "
                        "facts) (default: plot, the one-plot domains)")
    p.add_argument("--fact", action="append", default=[], metavar="ATOM",
                   help="an extra fact an edited domain needs, e.g. \"(no-fly p12)\" (repeatable; a field "
                        "TOML's [pddl.facts] table is read too; default: none)")
    p.set_defaults(handler=_pddl, compiles=True)


def _planners(args: argparse.Namespace) -> int:
    from uavmap.planning import engine_table

    rows = engine_table()
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(engine_lines(rows))
    return 0


def engine_lines(rows: list[dict]) -> str:
    """The engine table as aligned text: installed engines, then the missing ones and how to get them."""
    have = [r for r in rows if r["installed"]]
    missing = [r for r in rows if not r["installed"]]
    head = ("name", "unified-planning", "takes", "about")
    cells = [head] + [(r["name"], r["up_name"], r["variant"] or "-", r["about"]) for r in have]
    w = [max(len(c[i]) for c in cells) for i in range(3)]
    lines = [f"{a:<{w[0]}}  {b:<{w[1]}}  {c:<{w[2]}}  {d}" for a, b, c, d in cells]
    lines.append("(takes: the PDDL variant the bridge hands the engine, numeric budget or action costs)")
    if missing:
        lines += ["", "not installed:"]
        wm = max(len(r["name"]) for r in missing)
        lines += [f"{r['name']:<{wm}}  {r['about']}; to get it: {r['install']}" for r in missing]
    return "\n".join(lines)


def _plan(args: argparse.Namespace) -> int:
    from uavmap.errors import InputError
    from uavmap.horizon import MAX_SECONDS
    from uavmap.planning import solve_pddl

    if args.timeout > MAX_SECONDS:  # an engine's timer overflows long before
        raise InputError(f"must be at most {MAX_SECONDS:g} s (a day), got {args.timeout:g}",
                         field="--timeout")
    if args.planner is not None and not args.planner.strip():
        raise InputError("names no engine: give one `uavmap planners` lists, or drop --planner for "
                         "the automatic choice", field="--planner")
    restore = _one_shot_gc()
    try:
        res = solve_pddl(args.domain, args.problem, args.planner, args.timeout)
    except InputError as e:
        if args.json:  # a refusal is still a JSON answer on stdout (and the usual line, exit 2)
            print(json.dumps({"status": "error", "plan": [], "cost": None, "engine": args.planner,
                              "message": str(e)}))
        raise
    finally:
        restore()
    if args.json:
        print(json.dumps(res.to_json()))
    else:
        print(f"{res.status} by {res.engine} in {res.seconds:.2f} s"
              + (f", cost {res.cost_m:g}" if res.status == "solved" else "")
              + (f": {res.message}" if res.message else ""))
        for a in res.actions:
            print(a)
    if res.status != "solved" and not args.json:
        sys.stderr.write(f"uavmap: plan: {res.status}\n")
    return 0 if res.status == "solved" else 1


GC_THRESHOLD = (100_000, 50, 100)
"""The collector's thresholds in a one-shot ``uavmap plan`` (Python's: 700, 10, 10)."""


def _one_shot_gc() -> Callable[[], None]:
    """Collect cycles rarely in a one-shot command, and never over what imports left behind.

    Reading a 425-plot problem and grounding it allocate some 10^5 objects that all stay alive; at
    Python's thresholds each full collection walks them and every object numba and unified-planning
    left behind, about 0.3 s of a 2 s run (``uavmap bench plan`` measures it). The imports are
    done first and frozen (``gc.freeze``: never scanned again); cycles are still collected, every
    10^5 allocations instead of every 700 (mypy does the same).

    Returns
    -------
    callable
        Puts the collector back as it was (a caller of ``main(argv)`` keeps its own settings).
    """
    import gc

    from uavmap._lazy_deps import plain_imports
    from uavmap.planning.engines import register_plugins

    before = gc.get_threshold()
    if plain_imports():
        return lambda: None
    gc.set_threshold(*GC_THRESHOLD)
    register_plugins()  # unified-planning, its engines, ours and numba: the long-lived part
    gc.freeze()

    def restore() -> None:
        gc.unfreeze()
        gc.set_threshold(*before)

    return restore


def _pddl(args: argparse.Namespace) -> int:
    from pathlib import Path

    from uavmap.camera import is_plot_spec
    from uavmap.errors import InputError
    from uavmap.files import check_regular
    from uavmap.mission.first_episode import first_episode
    from uavmap.pddl.extra import extra_facts
    from uavmap.pddl.generator import ProblemGenerator

    for name in ("domain.pddl", "problem.pddl"):  # a FIFO there would block the write for ever
        check_regular(Path(args.out) / name, field="--out")
    if not is_plot_spec(args.camera):
        return _pddl_camera(args)
    if args.variant == "orienteering" or (args.domain and _domain_variant(args.domain) == "orienteering"):
        return _pddl_orienteering(args)
    field, state = first_episode(args.model, args.seed, 21 if args.goals is None else args.goals, args.budget)
    variant = args.variant
    if variant is None and args.planner:
        from uavmap.planning import EpisodeDomains, spec_for

        spec_for(args.planner)
        variant = EpisodeDomains(field, args.movement, args.obs_cost).variant_for(args.planner)
        if variant is None:
            raise InputError(f"planner {args.planner!r} takes neither uavmap domain variant",
                             field="--planner")
    gen = ProblemGenerator(field, args.movement, variant or "numeric", args.obs_cost, args.domain)
    if variant is not None and gen.variant != variant:
        flag = "--variant" if args.variant is not None else "--planner"
        raise InputError(f"{gen.domain_path} is a {gen.variant} domain, not a {variant} one: drop "
                         f"{flag} or give a domain of that variant", field=flag)
    extra = extra_facts(args.model, field)
    gen.check_extra(extra, args.model)
    given = [gen.parse_fact(t) for t in args.fact]
    gen.check_extra(given, field="--fact")
    extra += given
    about = {"model": args.model, "seed": str(args.seed), "goals": str(len(state.goals))}
    d, p = gen.write(state, args.out, about, extra)
    print(f"wrote {d} and {p} ({len(gen.objects(state))} plots as objects, {len(state.goals)} goals, "
          f"{gen.variant} variant, {gen.movement} movement"
          + (f", {len(extra)} extra facts" if extra else "") + ")")
    return 0


def _domain_variant(path: str) -> str:
    """The variant a domain file is written for (checked: a bad file is the one-line error)."""
    from uavmap.pddl.domain import domain_info

    return domain_info(path).variant


def _pddl_orienteering(args: argparse.Namespace) -> int:
    """``uavmap pddl --variant orienteering``: the first episode for ``domain/uav-orienteering.pddl``."""
    from uavmap.errors import InputError
    from uavmap.mission.net_benefit import TOUR_CANDIDATES, first_orienteering_episode
    from uavmap.pddl.orienteering import OrienteeringGenerator

    for flag, value in (("--planner", args.planner), ("--fact", args.fact)):
        if value:
            raise InputError("the orienteering variant takes no --planner or --fact (solve it with "
                             "uavmap plan ... --planner net-benefit)", field=flag)
    from uavmap.pddl.domain import check_generator_needs, default_domain, domain_info

    check_generator_needs(domain_info(args.domain or default_domain("orienteering")), "orienteering")
    goals = TOUR_CANDIDATES if args.goals is None else args.goals
    field, ep = first_orienteering_episode(args.model, args.seed, goals, args.budget, args.obs_cost,
                                           args.movement)
    gen = OrienteeringGenerator(field, args.movement, args.obs_cost, args.domain)
    about = {"model": args.model, "seed": str(args.seed), "candidates": str(len(ep.rewards))}
    d, p = gen.write(ep, args.out, about)
    print(f"wrote {d} and {p} ({len(gen.objects(ep))} plots as objects, {len(ep.rewards)} candidates with "
          f"rewards, orienteering variant, {args.movement} movement)")
    return 0


def _pddl_camera(args: argparse.Namespace) -> int:
    """``uavmap pddl --camera``: the first altitude-choice episode for ``domain/uav-altitude.pddl``."""
    from uavmap.camera import load_camera
    from uavmap.errors import InputError
    from uavmap.mission.first_episode import first_picture_episode
    from uavmap.pddl.altitude import AltitudeGenerator

    for flag, value in (("--variant", args.variant), ("--planner", args.planner), ("--fact", args.fact)):
        if value:
            raise InputError("the altitude domain has one variant and no extra facts; drop it with --camera",
                             field=flag)
    camera = load_camera(args.camera)
    goals = 8 if args.goals is None else args.goals
    field, state = first_picture_episode(args.model, camera, args.seed, goals, args.budget, args.obs_cost,
                                         args.movement)
    gen = AltitudeGenerator(field, camera, args.movement, args.obs_cost, args.domain)
    about = {"model": args.model, "seed": str(args.seed), "camera": camera.name,
             "budget": f"{args.budget:g} m", "observe cost": f"{args.obs_cost:g} m"}
    d, p = gen.write(state, args.out, about)
    levels = sorted({lv for _, lv in state.goals})
    print(f"wrote {d} and {p} ({len(state.goals)} pictures from levels "
          f"{', '.join(f'{camera.levels[lv].altitude_m:g} m' for lv in levels)}, camera {camera.name}, "
          f"{args.movement} movement)")
    return 0

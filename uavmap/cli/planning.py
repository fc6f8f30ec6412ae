"""``uavmap planners``, ``uavmap plan DOMAIN PROBLEM`` and ``uavmap pddl MODEL``."""

from __future__ import annotations

import argparse
import json
import sys


def register(sub: argparse._SubParsersAction) -> None:
    """Add the planning sub-commands."""
    p = sub.add_parser("planners", help="list the installed planning engines and what they take")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p.set_defaults(handler=_planners)

    p = sub.add_parser("plan", help="solve a PDDL domain and problem with any engine")
    p.add_argument("domain", help="PDDL domain file")
    p.add_argument("problem", help="PDDL problem file")
    p.add_argument("--planner", default=None, help="engine name (default: chosen from the problem)")
    p.add_argument("--timeout", type=float, default=60.0, help="time limit, seconds (default 60)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(handler=_plan, compiles=True)

    p = sub.add_parser("pddl", help="write the first planning episode of a mission as PDDL files")
    p.add_argument("model", help="model: M1, M2, a TOML file or a .uai file")
    p.add_argument("--seed", type=int, default=0, help="episode seed (default 0: the prior, from home)")
    p.add_argument("--movement", choices=("grid", "direct"), default="direct",
                   help="direct: straight lines; grid: 4-neighbour moves (default direct)")
    p.add_argument("--variant", choices=("numeric", "cost"), default=None,
                   help="numeric: budget as a numeric fluent; cost: action costs (classical engines); "
                        "default: the one --planner takes, else numeric")
    p.add_argument("--planner", default=None,
                   help="write the variant this engine takes (e.g. fast-downward: cost) (default: none, "
                        "--variant decides)")
    p.add_argument("--domain", default=None, help="an edited domain file (default domain/uav-VARIANT.pddl)")
    p.add_argument("--goals", type=int, default=21, help="number of goal plots (default 21)")
    p.add_argument("--budget", type=float, default=4500.0, help="flight budget, metres (default 4500)")
    p.add_argument("--obs-cost", type=float, default=3.6, help="metres one observation costs (default 3.6)")
    p.add_argument("--out", default=".", help="directory for domain.pddl and problem.pddl")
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
    from uavmap.planning import solve_pddl

    try:
        if not args.timeout > 0:
            raise InputError(f"--timeout must be positive, got {args.timeout}", field="--timeout")
        res = solve_pddl(args.domain, args.problem, args.planner, args.timeout)
    except InputError as e:
        if args.json:  # a refusal is still a JSON answer on stdout (and the usual line, exit 2)
            print(json.dumps({"status": "error", "plan": [], "cost": None, "engine": args.planner,
                              "message": str(e)}))
        raise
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


def _pddl(args: argparse.Namespace) -> int:
    from uavmap.errors import InputError
    from uavmap.mission.first_episode import first_episode
    from uavmap.pddl.extra import extra_facts
    from uavmap.pddl.generator import ProblemGenerator

    field, state = first_episode(args.model, args.seed, args.goals, args.budget)
    variant = args.variant
    if variant is None and args.planner:
        from uavmap.planning import EpisodeDomains, spec_for

        spec_for(args.planner)
        variant = EpisodeDomains(field, args.movement, args.obs_cost).variant_for(args.planner)
        if variant is None:
            raise InputError(f"planner {args.planner!r} takes neither uavmap domain variant",
                             field="--planner")
    gen = ProblemGenerator(field, args.movement, variant or "numeric", args.obs_cost, args.domain)
    extra = extra_facts(args.model, field)
    gen.check_extra(extra, args.model)
    extra += [gen.parse_fact(t) for t in args.fact]
    about = {"model": args.model, "seed": str(args.seed), "goals": str(args.goals)}
    d, p = gen.write(state, args.out, about, extra)
    print(f"wrote {d} and {p} ({len(gen.objects(state))} plots as objects, {len(state.goals)} goals, "
          f"{gen.variant} variant, {gen.movement} movement"
          + (f", {len(extra)} extra facts" if extra else "") + ")")
    return 0

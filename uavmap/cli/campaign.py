"""``uavmap benchmark``: the paper's evaluation (Tables 1-2, Fig. 4) as one resumable campaign."""

from __future__ import annotations

import argparse
import shlex
import signal
import sys

from uavmap.cli import args as argtypes
from uavmap.cli.args import add_wind_options

DEFAULT_OUT = "campaign"
DEFAULT_THRESHOLDS = (0.6,)
"""The replanning thresholds a campaign sweeps without ``--thresholds``."""
DEFAULT_STOP_AT = 0.5
"""The share of plots observed at which ``--protocol paper`` ends a mission without ``--stop-at``."""
UNSET: object = object()
"""The default of an option whose absence must be told from any value it takes (``--stop-at none``)."""


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``benchmark`` sub-command."""
    p = sub.add_parser(
        "benchmark",
        help="fly every strategy on many fields and compare with the paper's tables",
        description="Fly every strategy on every field of every model (field i: seed S+i), write "
                    "DIR/table_<MODEL>.md beside the paper's Tables 1-2, DIR/quality_vs_distance_<MODEL>.png "
                    "(Fig. 4), runs.csv/checkpoints.csv, and print a summary. Re-running with the same "
                    "arguments resumes: finished runs are skipped.")
    p.add_argument("--models", nargs="+", default=["M1", "M2", "M3"], metavar="MODEL",
                   help="M1, M2, M3 or model files (default: M1 M2 M3)")
    p.add_argument("--fields", type=int, default=20, help="fields per model and budget (default 20)")
    p.add_argument("--seed", type=argtypes.seed, default=0,
                   help="base seed: field i uses seed S+i (default 0)")
    p.add_argument("--strategies", nargs="+", metavar="NAME", default=None,
                   help=f"{argtypes.STRATEGY_LIST} "
                        "(default: planning planning-tour planning-sweep planning-paper greedy "
                        "greedy-constrained static random; with --protocol paper: "
                        "planning-paper greedy greedy-constrained static random)")
    p.add_argument("--replan-every", type=argtypes.positive_int, default=None, dest="replan_every",
                   metavar="N", help="planning: observations flown from each plan before planning again "
                                     "(default: the whole plan)")
    p.add_argument("--domain", default=None, metavar="FILE",
                   help="PDDL domain the planning strategy plans its episodes in (default "
                        "domain/uav-coverage.pddl)")
    p.add_argument("--planner", default="default",
                   help="engine of the planning strategies (default: each strategy's own: orienteer for "
                        "planning, siw for planning-paper)")
    p.add_argument("--movement", default="direct", help="direct or grid (default direct)")
    p.add_argument("--cost-model", nargs="+", default=["paper", "hover"], dest="cost_models", metavar="MODEL",
                   help="paper (observe = 1.2 plot sides) and/or hover (observe = 20 m) (default both)")
    p.add_argument("--budgets", nargs="+", type=argtypes.non_negative_or_inf, default=None, metavar="M",
                   help="energy budgets in m, each strategy flown once per budget (default 1000 2000 "
                        "3000 4500; with --protocol paper: 4500)")
    p.add_argument("--budget", type=argtypes.non_negative_or_inf, default=None,
                   help="one budget, same as --budgets M (default: --budgets)")
    p.add_argument("--thresholds", nargs="+", type=argtypes.non_negative, default=None, metavar="X",
                   help="replanning thresholds to sweep (default 0.6)")
    p.add_argument("--protocol", default="equal-budget",
                   help="equal-budget: every strategy flies each budget whole, paired differences "
                        "reported (default); paper: the paper's Tables 1-2 (greedy baselines unlimited "
                        "and stopped at --stop-at, the coverage rule on)")
    p.add_argument("--ablation", action="extend", nargs="+", default=None, metavar="NAME[=VALUE]",
                   help="fly one arm per ablation on the same fields (repeatable; A+B combines knobs; "
                        "'none' is the arm without one) and write DIR/ablations.md; names: "
                        "uavmap.campaign.ablation.REGISTRY (docs/paper.md, 'Paper fidelity')"
                        "; default none: no ablation arms")
    p.add_argument("--stop-at", type=_stop_at, default=UNSET, metavar="FRACTION",
                   help="--protocol paper: end missions at this share of plots observed; 'none' to "
                        "disable (default 0.5; refused at equal budget)")
    p.add_argument("--field", default=None, metavar="FILE", help="field TOML (default: the paper's 25x17)")
    p.add_argument("--n", type=argtypes.positive_int, default=None, dest="n_goals",
                   help="goals per planning episode (default 5%% of plots)")
    p.add_argument("--use-budget", action="store_true",
                   help="planning keeps sampling past coverage while budget remains")
    p.add_argument("--horizon", default=None,
                   help="goals per planning episode without --n: paper (5%% of the plots, default: the "
                        "paper's protocol, so the tables compare with its Tables 1-2; `uavmap mission` "
                        "defaults to budget) | budget (what the budget affords, capped for a 1 s plan)")
    add_wind_options(p, replan=False)
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=argtypes.positive_int, default=None,
                       help="local processes (default: all cores)")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="run on a Dask cluster, e.g. tcp://127.0.0.1:8786 (default: local processes)")
    p.add_argument("--out", default=DEFAULT_OUT, metavar="DIR", help=f"output folder (default {DEFAULT_OUT})")
    p.add_argument("--force", action="store_true", help="reuse a folder from a campaign with other arguments")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--camera", default=None, metavar="NAME|FILE",
                   help="a camera with altitudes (rgb, or a camera TOML): run the camera benchmark "
                        "(planning with altitude choice, a lawnmower per altitude, two-stage, and the "
                        "plot camera's planning) at every --budgets, with strategies from "
                        "planning lawnmower two-stage plot camera-greedy planning-adaptive (default: "
                        "none, the paper's campaign)")
    p.set_defaults(handler=_run, compiles=True)


def command_line(spec: object, out: str) -> str:
    """The canonical ``uavmap benchmark`` command of a campaign (every argument spelled out)."""
    from uavmap.campaign import CampaignSpec

    assert isinstance(spec, CampaignSpec)
    parts = ["uavmap", "benchmark", "--models", *spec.models, "--fields", str(spec.fields),
             "--seed", str(spec.seed), "--strategies", *spec.strategies, "--planner", spec.planner,
             "--cost-model", *spec.cost_models, "--budgets", *(f"{b:g}" for b in spec.budgets),
             "--thresholds", *(f"{t:g}" for t in spec.thresholds), "--protocol", spec.protocol,
             "--stop-at", "none" if spec.stop_at is None else f"{spec.stop_at:g}"]
    if spec.movement != "direct":
        parts += ["--movement", spec.movement]
    if spec.field:
        parts += ["--field", spec.field]
    if spec.n_goals is not None:
        parts += ["--n", str(spec.n_goals)]
    if spec.use_budget:
        parts += ["--use-budget"]
    if spec.domain:
        parts += ["--domain", spec.domain]
    if spec.replan_every is not None:
        parts += ["--replan-every", str(spec.replan_every)]
    if spec.horizon != "paper":
        parts += ["--horizon", spec.horizon]
    if spec.ablations:
        parts += ["--ablation", *spec.ablations]
    for flag, value in (("--wind", spec.wind), ("--wind-met", spec.wind_met)):
        if value is not None:
            parts += [flag, value]
    parts += ["--out", out]
    return " ".join(shlex.quote(p) for p in parts)


def _interrupt(signum: int, frame: object) -> None:
    """SIGTERM as KeyboardInterrupt: the pool's clean-up (terminate the workers) then runs."""
    raise KeyboardInterrupt


def _stop_at(text: str) -> float | None:
    if text.lower() in ("none", "off", "0"):
        return None
    return argtypes.fraction(text)


def _run_camera(args: argparse.Namespace) -> int:
    from pathlib import Path

    from uavmap.campaign.camera import (
        DEFAULT_STRATEGIES,
        camera_runs,
        camera_table,
        folder_records,
        run_camera_benchmark,
    )

    strategies = args.strategies or list(DEFAULT_STRATEGIES)
    budgets = args.budgets or ([args.budget] if args.budget is not None else [1000.0, 2000.0, 3000.0, 4500.0])
    runs = camera_runs(args.models, args.fields, args.seed, budgets, args.camera, strategies,
                       args.cost_models[0])
    run_camera_benchmark(runs, args.out, workers=args.workers)
    records = folder_records(args.out, args.camera, args.cost_models[0])
    text = camera_table(records)
    (Path(args.out) / "table_camera.md").write_text(text)
    print(f"{len(runs)} runs asked, {len(records)} in {args.out}")
    print(text, end="")
    return 0



def _write_ablations(spec: object, records: list, out: str) -> str:
    """Write DIR/ablations.md (the arms beside the paper's columns); returns its text."""
    from pathlib import Path

    from uavmap.campaign.tables import ablation_rows, ablation_table, group_records

    rows = ablation_rows(group_records(spec, records))  # type: ignore[arg-type]
    text = ""
    for column in ("greedy", "planning", "greedy-constrained"):
        if any(column in r for r in rows):
            text += (f"\n## {column}: CES (eps_A/N) by share of plots observed\n\n"
                     + ablation_table(rows, column))
    Path(out, "ablations.md").write_text("# Ablations against the paper's Tables 1-2\n" + text)
    return text


def refuse_unread(args: argparse.Namespace, strategies: list[str]) -> None:
    """Refuse ``--planner``, ``--domain`` and ``--n`` when none of the strategies flown reads them."""
    from uavmap.errors import InputError
    from uavmap.mission import STRATEGIES

    reads: set[str] = set()
    for s in strategies:
        if s in STRATEGIES:  # an unknown name is the campaign's own error to report
            reads |= STRATEGIES[s].options
    for key, flag, given in (("planner", "--planner", args.planner != "default"),
                             ("domain", "--domain", args.domain is not None),
                             ("n_goals", "--n", args.n_goals is not None),
                             ("replan_every", "--replan-every", args.replan_every is not None),
                             ("threshold", "--thresholds", args.thresholds is not None),
                             ("horizon", "--horizon", args.horizon is not None)):
        if given and key not in reads:
            users = [n for n, c in STRATEGIES.items() if key in c.options]
            raise InputError(f"no strategy flown reads it; it applies to {', '.join(users)}", field=flag)
    if args.use_budget and not any(s.startswith("planning") for s in strategies):
        raise InputError("no strategy flown reads it; it applies to the planning strategies",
                         field="--use-budget")
    if args.stop_at is not UNSET and args.protocol != "paper":
        raise InputError(f"ends missions under --protocol paper only, not {args.protocol}: drop --stop-at",
                         field="--stop-at")
    if args.domain is not None:
        from uavmap.files import check_regular

        check_regular(args.domain, "domain", "--domain", missing_ok=False)


def _run(args: argparse.Namespace) -> int:
    from uavmap.camera import is_plot_spec
    from uavmap.errors import InputError

    if args.budgets and args.budget is not None:  # one would be dropped without a word
        raise InputError("--budget is one budget, --budgets several: give one of them", field="--budget")

    if not is_plot_spec(args.camera):
        return _run_camera(args)
    from uavmap.campaign import CampaignSpec, git_commit, run_campaign
    from uavmap.campaign.tables import write_campaign_report

    ablations = tuple(args.ablation or ())
    paper = args.protocol == "paper"
    strategies = args.strategies or (["planning-paper", "greedy", "greedy-constrained", "static", "random"]
                                     if paper else list(CampaignSpec().strategies))
    refuse_unread(args, strategies)
    budgets = args.budgets or ([args.budget] if args.budget is not None else None) or \
        ([4500.0] if paper else list(CampaignSpec().budgets))
    spec = CampaignSpec(
        models=tuple(args.models), fields=args.fields, seed=args.seed, strategies=tuple(strategies),
        planner=args.planner, movement=args.movement, cost_models=tuple(args.cost_models),
        budgets=tuple(float(b) for b in budgets),
        thresholds=tuple(args.thresholds or DEFAULT_THRESHOLDS), protocol=args.protocol,
        stop_at=DEFAULT_STOP_AT if args.stop_at is UNSET else args.stop_at,
        field=args.field, n_goals=args.n_goals, use_budget=args.use_budget, horizon=args.horizon or "paper",
        ablations=ablations, domain=args.domain, wind=args.wind, wind_met=args.wind_met,
        replan_every=args.replan_every,
    )
    command = command_line(spec, args.out)
    signal.signal(signal.SIGTERM, _interrupt)  # a terminated campaign stops its workers, as Ctrl-C does
    outcome = run_campaign(spec, args.out, workers=args.workers, scheduler=args.scheduler, force=args.force,
                           progress=None if args.quiet else sys.stderr, command=command)
    report = write_campaign_report(spec, outcome.records, args.out, wall_s=outcome.wall_s,
                                   flown=outcome.flown, command=command, commit=git_commit(),
                                   figures=not args.no_figures)
    print(f"{len(outcome.records)} runs in {args.out} ({outcome.flown} flown now, {outcome.skipped} "
          f"already done)")
    print(report["text"], end="")
    if spec.ablations:
        print(_write_ablations(spec, outcome.records, args.out), end="")
    for err in outcome.errors[:5]:
        sys.stderr.write(f"uavmap: run failed: {err}\n")
    if outcome.errors:
        sys.stderr.write(f"uavmap: {len(outcome.errors)} runs failed; re-run to retry them\n")
        return 1
    return 0

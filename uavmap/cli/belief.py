"""``uavmap infer``, ``uavmap gains`` and ``uavmap fields``: the belief layer on the command line.

MODEL is a preset (``M1``, ``M2``), a TOML file with ``[field]`` (and optionally ``[model]``) or a
``.uai`` file; ``--evidence`` is a UAI ``.evid`` file, ``--soft-evidence`` a file of likelihoods
(:mod:`uavmap.readwrite.soft_evidence`). Every handler is a thin wrapper over
:mod:`uavmap.mrf`, :mod:`uavmap.belief`, :mod:`uavmap.gains` and :mod:`uavmap.sampling`.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from uavmap.cli import args as argtypes

MAX_GIBBS_UPDATES = 1e9
"""Most Gibbs site updates one ``uavmap fields`` runs (maps x sweeps x plots; ~1e7 a second here)."""


def register(sub: argparse._SubParsersAction) -> None:
    """Add the belief-layer sub-commands to the ``uavmap`` parser."""
    p = sub.add_parser("infer", help="LBP marginals, MPM map and quality U of a model given evidence",
                       description="Infer a model's belief given evidence: each plot's class marginals by "
                                   "loopy belief propagation, the most probable (MPM) map and the map "
                                   "quality U.")
    _model_args(p)
    p.add_argument("--json", action="store_true", help="print marginals, map, iterations, converged, quality")
    p.set_defaults(handler=_infer, compiles=True)

    p = sub.add_parser("gains", help="expected quality gain (Eq. 4) of every plot and the best plots",
                       description="Compute the expected quality gain (the paper's Eq. 4) of observing each"
                                   " plot, and the plots a planning episode would take as goals.")
    _model_args(p)
    p.add_argument("--radius", type=argtypes.non_negative, default=12.0, metavar="M",
                   help="radius r of Eq. 4 (default 12 m; beyond the field it is the field)")
    p.add_argument("--n", type=argtypes.positive_int, default=None, metavar="N",
                   help="plots to choose (default 5%% of plots)")
    p.add_argument("--json", action="store_true", help="print gains, best plots, radius and n as JSON")
    p.set_defaults(handler=_gains, compiles=True)

    p = sub.add_parser("fields", help="draw ground-truth maps from a model by Gibbs sampling",
                       description="Draw ground-truth weed maps from a model by Gibbs sampling "
                                   "(reproducible by seed) and save them as an .npz file.")
    p.add_argument("--model", default="M1", help="preset, TOML or UAI model (default M1)")
    p.add_argument("--count", type=argtypes.positive_int, default=150, help="number of maps (default 150)")
    p.add_argument("--seed", type=argtypes.seed, default=0, help="random seed (default 0)")
    p.add_argument("--sweeps", type=argtypes.positive_int, default=None,
                   help="Gibbs sweeps per map (default 200)")
    p.add_argument("--out", default=None, metavar="FILE",
                   help="output .npz (default fields/<model>.npz)")
    p.add_argument("--json", action="store_true", help="print a JSON summary")
    p.set_defaults(handler=_fields, compiles=True)


def _model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("model", metavar="MODEL", help="preset (M1, M2), field/model TOML, or .uai file")
    p.add_argument("--evidence", metavar="FILE", help="UAI .evid evidence file (default: none, the prior)")
    p.add_argument("--soft-evidence", metavar="FILE",
                   help="soft evidence: lines of VARIABLE and K likelihoods "
                        "(see uavmap.readwrite.soft_evidence) (default: none)")


def load_whole_model(spec: str) -> Any:
    """``load_model(spec)``, and a field TOML's other tables checked as ``mission`` checks them.

    ``infer`` and ``gains`` use no ``[wind]`` or ``[pddl.facts]``, but the file is one the user
    will fly: a malformed table is refused here as it would be at take-off, not passed over.
    """
    from uavmap.readwrite import load_model

    mrf = load_model(spec)
    if spec.lower().endswith(".toml") and mrf.field is not None:
        from uavmap.movement import load_wind
        from uavmap.pddl.extra import extra_facts

        load_wind(spec)
        extra_facts(spec, mrf.field)
    return mrf


def _belief(args: argparse.Namespace):
    from uavmap.belief import Belief
    from uavmap.errors import InputError
    from uavmap.readwrite.uai import read_evid

    mrf = load_whole_model(args.model)
    evidence = read_evid(args.evidence, mrf) if args.evidence else {}
    try:
        b = Belief(mrf, evidence)
    except InputError as e:  # evidence the model makes impossible: the file's fault
        raise e.at(args.evidence, "--evidence") if args.evidence else e from None
    if args.soft_evidence:
        from uavmap.readwrite.soft_evidence import read_soft_evidence

        b.observe_likelihoods(read_soft_evidence(args.soft_evidence, mrf, evidence))
    return b


def _infer(args: argparse.Namespace) -> int:
    b = _belief(args)
    if args.json:
        print(json.dumps({"marginals": b.mrf.own_states(b.marginals), "map": b.mpm().tolist(),
                          "iterations": b.iterations, "converged": b.converged, "quality": b.quality()}))
        return 0
    mrf = b.mrf
    print(mrf.describe())
    soft = f", {len(b.soft_evidence)} softly" if b.soft_evidence else ""
    print(f"evidence: {len(b.evidence)} observed{soft}; LBP: {b.iterations} sweeps, "
          f"{'converged' if b.converged else 'NOT converged'}{' (damped)' if b.damped else ''}")
    print(f"quality U = {b.quality():.3f} of {mrf.n_vars} (expected well-classified plots)")
    print(f"mean uncertainty = {b.uncertainty().mean():.3f}")
    if mrf.field is not None:
        grid = mrf.field.to_grid(b.mpm(), fill=-1)
        print("MPM map (top row first):")
        for row in grid[::-1]:
            print(" " + "".join("." if v < 0 else str(int(v)) for v in row))
    else:
        print("MPM map: " + " ".join(str(int(v)) for v in b.mpm()))
    return 0


def _gains(args: argparse.Namespace) -> int:
    from uavmap.errors import InputError
    from uavmap.gains import best_plots, default_n, expected_gains, span_m

    b = _belief(args)
    if args.n is not None and args.n > b.mrf.n_vars:
        raise InputError(f"must be at most the model's {b.mrf.n_vars} plots, got {args.n}", field="--n")
    radius = min(args.radius, span_m(b.mrf))  # farther reaches no more plots (and would only cost time)
    g = expected_gains(b, radius)
    n = default_n(b.mrf.n_vars) if args.n is None else args.n
    best = best_plots(g, b.mrf, b.evidence, n)
    if args.json:
        print(json.dumps({"gains": [None if not math.isfinite(v) else float(v) for v in g],
                          "best": best, "radius_m": radius, "n": n,
                          "excluded": "observed plots and their neighbours"}))
        return 0
    f = b.mrf.field
    chosen = set(best)
    beside = {i for i in best if chosen.intersection(int(j) for j in b.mrf.neighbours[i])}
    print(f"{b.mrf.describe()}; {len(b.evidence)} observed; radius {radius:g} m"
          + (f" (--radius {args.radius:g} clamped to the field)" if radius < args.radius else ""))
    print(f"best {len(best)} plots (observed plots and their neighbours excluded):")
    for rank, i in enumerate(best, 1):
        where = f"  col {int(f.cols[i]):3d} row {int(f.rows[i]):3d}" if f is not None else ""
        print(f"{rank:4d}. plot {i:6d}{where}  gain {g[i]:.4f}{'  *' if i in beside else ''}")
    if beside:
        print(f"* next to another chosen plot ({len(beside)} of {len(best)}): the coverage rule excludes "
              "observed plots and their neighbours,\n  not the neighbours of chosen plots; a mission "
              "chooses its goals the same way and its plan may cover adjacent goals with one observation")
    return 0


def _fields(args: argparse.Namespace) -> int:
    import numpy as np

    from uavmap.errors import InputError, refuse_beyond_memory
    from uavmap.files import atomic_write, check_folder, check_regular, write_error
    from uavmap.kernels import worker_threads
    from uavmap.sampling import DEFAULT_SWEEPS, neighbour_agreement, sample_maps

    mrf = load_whole_model(args.model)
    refuse_beyond_memory(16.0 * args.count * mrf.n_vars, f"{args.count} maps of {mrf.n_vars} plots",
                         field="--count")
    sweeps = DEFAULT_SWEEPS if args.sweeps is None else args.sweeps
    refuse_beyond_memory(8.0 * sweeps * mrf.n_vars * worker_threads(),  # each chain's uniforms
                         f"{sweeps} sweeps of {mrf.n_vars} plots", field="--sweeps")
    updates = float(args.count) * sweeps * mrf.n_vars
    if updates > MAX_GIBBS_UPDATES:
        raise InputError(f"{args.count} maps x {sweeps} sweeps x {mrf.n_vars} plots is {updates:.3g} Gibbs "
                         f"updates, more than the {MAX_GIBBS_UPDATES:.0e} one command runs (about two "
                         "minutes here): draw fewer maps per call or fewer sweeps", field="--count")
    out = Path(args.out) if args.out else Path("fields") / f"{Path(args.model).stem.lower()}.npz"
    if out.is_dir():
        raise InputError("is a directory: give a file name such as maps.npz", out, field="--out")
    check_regular(out, "maps .npz", "--out")  # a FIFO would block the write for ever
    check_folder(out.parent, "--out")  # before the sampling, not after it
    maps = sample_maps(mrf, args.count, args.seed, sweeps)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise write_error(e, out.parent, "--out") from None
    extra: dict[str, Any] = {}
    if mrf.field is not None:
        extra = {"cols": mrf.field.cols, "rows": mrf.field.rows, "plot_size": mrf.field.plot_size}
    with atomic_write(out, "--out") as tmp, open(tmp, "wb") as fh:  # whole or not at all; a file
        # object: numpy writes exactly this name (no .npz added)
        np.savez_compressed(fh, maps=maps.astype(np.int16), model=args.model, seed=args.seed,
                            sweeps=sweeps, n_classes=mrf.n_classes, **extra)
    shares = (np.bincount(maps.ravel(), minlength=mrf.n_classes) / max(maps.size, 1)).tolist()
    agree = neighbour_agreement(maps, mrf) if len(mrf.edges) and len(maps) else float("nan")
    if args.json:
        print(json.dumps({"out": str(out), "count": len(maps), "n_plots": mrf.n_vars, "seed": args.seed,
                          "sweeps": sweeps, "class_shares": shares, "neighbour_agreement": agree}))
    else:
        print(f"wrote {len(maps)} maps of {mrf.name} ({mrf.n_vars} plots, seed {args.seed}, "
              f"{sweeps} sweeps) to {out}")
        print("class shares " + " / ".join(f"{s:.3f}" for s in shares) + f"; neighbour agreement {agree:.3f}")
    return 0

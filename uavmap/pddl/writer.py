"""PDDL text of an episode problem, written by our own generator.

The text is what a user opens (``uavmap pddl``) and what PDDL-file engines (Fast Downward, SymK,
ENHSP, LAPKT) are handed as is; independent parsers accept it (the tests read it with the ``pddl``
package and unified-planning's reader and validator). Values are metres with at most three
decimals (numeric variant) or integer decimetres (cost variant, :data:`DM_PER_M`).

A comment header says what produced the file (model, seed, budget, home plot, movement, variant)
and how plot objects are numbered. Every function value the domain reads is written (the direct
model's ``(dist p p)`` included; the grid model's domains move by one ``(step)``, so no pair
distance is needed). Only a user's own grid domain that keeps ``(dist ?p ?q)`` gets ``dist`` between
neighbours alone: no ``goto`` links other pairs, and all pairs of the 425-plot field would be
180,625 lines (the header says so).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from uavmap.pddl.episode import EpisodeState
    from uavmap.pddl.generator import ProblemGenerator

def write_pair(out_dir: str | Path, domain_text: str, problem_text: str) -> tuple[Path, Path]:
    """Write ``domain.pddl`` and ``problem.pddl`` into ``out_dir``, each whole or not at all.

    Both texts exist before either file is touched, so a problem that cannot be written (a bad
    extra fact, a value out of range) leaves the folder as it was, never a new domain beside an old
    problem; a file that cannot be written is one :class:`~uavmap.errors.InputError` naming it
    (``--out``).
    """
    from uavmap.files import check_folder, write_error, write_text_atomic

    out = Path(out_dir)
    check_folder(out, "--out")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise write_error(e, out, "--out") from None
    d, p = out / "domain.pddl", out / "problem.pddl"
    write_text_atomic(p, problem_text, "--out")
    write_text_atomic(d, domain_text, "--out")
    return d, p


DM_PER_M = 10
"""The cost variant counts integer decimetres (FD and SymK refuse fractional costs)."""


def num(x: float) -> str:
    """A metre value as PDDL text: at most 3 decimals, no exponent."""
    s = f"{x:.3f}".rstrip("0").rstrip(".")
    return s if s not in ("", "-0") else "0"


def header(gen: ProblemGenerator, state: EpisodeState, objs: list[int],
           about: dict[str, str] | None = None) -> list[str]:
    """Comment lines: what produced the problem and how plot objects are numbered."""
    f = gen.field
    ident = ", ".join(f"{k} {v}" for k, v in (about or {}).items())
    home = gen.name(state.home)
    lines = [f"; uavmap episode problem{': ' + ident if ident else ''}",
             f"; budget {num(state.budget_m)} m (home reserve included), "
             f"observation {num(gen.obs_cost_m)} m, {gen.movement} movement, {gen.variant} variant",
             f"; home plot {home} [col {int(f.cols[state.home])}, row {int(f.rows[state.home])}], "
             f"UAV at {gen.name(state.position)}, {len(state.goals)} goals (highest expected gain first)",
             f"; numbering: p<i> is plot i of the field ({f.n_plots} plots), [col, row] as in the field "
             "TOML, row 0 at the bottom:"]
    width = int(f.cols.max()) + 1 if f.n_plots else 0
    rect = f.n_plots == width * (int(f.rows.max()) + 1) and all(
        int(f.cols[i]) == i % width and int(f.rows[i]) == i // width for i in range(f.n_plots))
    if rect:
        lines.append(f";   plot i is [col i mod {width}, row i div {width}]")
    else:
        listed = objs if len(objs) <= 60 else objs[:60]
        lines.append(";   " + " ".join(f"{gen.name(p)}=[{int(f.cols[p])},{int(f.rows[p])}]" for p in listed)
                     + (" ..." if len(listed) < len(objs) else ""))
    if gen.movement == "grid" and not gen.step_form:
        lines.append("; dist is written between neighbours only (the only pairs goto links)")
    elif gen.movement == "grid":
        lines.append("; every move is one plot side, (step): the grid form of the domain")
    return lines


def problem_text(gen: ProblemGenerator, state: EpisodeState, objects: list[int] | None = None,
                 about: dict[str, str] | None = None, extra: list[tuple[str, tuple[int, ...]]] | None = None
                 ) -> str:
    """The episode's problem as PDDL text, in the generator's domain variant.

    Parameters
    ----------
    gen : ProblemGenerator
        The field, movement model, domain and observation cost.
    state : EpisodeState
        The episode.
    objects : list of int, optional
        The plots to write as objects (default: :meth:`ProblemGenerator.objects`).
    about : dict of str to str, optional
        What produced the episode (``{"model": "M1", "seed": "0"}``), for the header.
    extra : list of (str, tuple of int), optional
        Extra facts an edited domain needs, ``("no-fly", (12,))``: written when all their plots
        are objects (the others are listed as skipped in a comment).
    """
    gen.check_state(state)
    objs = gen.objects(state) if objects is None else objects
    inside = set(objs)
    n = gen.name
    st = gen.static(objs)
    cost = gen.variant == "cost"
    val = (lambda m: str(int(round(m * DM_PER_M)))) if cost else num
    covered = gen.covered(state) & inside
    lines = header(gen, state, objs, about)
    lines += ["(define (problem uav-episode)", f"  (:domain {gen.info.name})",
             "  (:requirements " + " ".join(sorted(gen.info.requirements)) + ")",
             "  (:objects " + " ".join(n(p) for p in objs) + " - plot)", "  (:init",
             f"    (at {n(state.position)})"]
    lines += [f"    (observed {n(p)})" for p in sorted(set(state.observed) & inside)]
    lines += [f"    (covered {n(p)})" for p in sorted(covered)]
    lines += [f"    (near {n(p)} {n(q)})" for (p, q), _ in st["near"]]
    lines += [f"    (link {n(p)} {n(q)})" for (p, q), _ in st["link"]]
    lines += [f"    (= (dist {n(p)} {n(q)}) {val(d)})" for (p, q), d in st.get("dist", [])]
    lines += [f"    (= (step) {val(d)})" for _, d in st.get("step", [])]
    if gen.movement == "direct":
        lines += [f"    (= (dist {n(p)} {n(p)}) 0)" for p in objs]  # every value written
    skipped = []
    for name, plots in extra or []:
        if set(plots) <= inside:
            lines.append(f"    ({name} {' '.join(n(p) for p in plots)})")
        else:
            skipped.append(f"({name} {' '.join(n(p) for p in plots)})")
    if skipped:
        lines.append("    ; not written, a plot is not an object of this episode: " + " ".join(skipped))
    lines.append(f"    (= (observe-cost) {val(gen.obs_cost_m)})")
    if cost:
        lines.append("    (= (total-cost) 0)")
    else:
        lines += [f"    (= (home-dist {n(p)}) {val(gen.flight_m(p, state.home))})" for p in objs]
        lines += ["    (= (flown) 0)", f"    (= (budget) {num(min(max(state.budget_m, 0.0), 1e9))})"]
    lines.append("  )")
    lines.append("  (:goal (and " + " ".join(f"(covered {n(g)})" for g in state.goals) + "))")
    lines.append("  (:metric minimize (" + ("total-cost" if cost else "flown") + "))")
    lines.append(")")
    return "\n".join(lines) + "\n"

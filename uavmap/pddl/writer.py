"""PDDL text of an episode problem, written by our own generator.

The text is what a user opens (``uavmap pddl``) and what PDDL-file engines (Fast Downward, SymK,
ENHSP, LAPKT) are handed as is; independent parsers accept it (the tests read it with the ``pddl``
package and unified-planning's reader). Values are metres with at most three decimals (numeric
variant) or integer decimetres (cost variant, :data:`DM_PER_M`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from uavmap.pddl.episode import EpisodeState
    from uavmap.pddl.generator import ProblemGenerator

DM_PER_M = 10
"""The cost variant counts integer decimetres (FD and SymK refuse fractional costs)."""


def num(x: float) -> str:
    """A metre value as PDDL text: at most 3 decimals, no exponent."""
    s = f"{x:.3f}".rstrip("0").rstrip(".")
    return s if s not in ("", "-0") else "0"


def problem_text(gen: ProblemGenerator, state: EpisodeState, objects: list[int] | None = None) -> str:
    """The episode's problem as PDDL text, in the generator's domain variant.

    Parameters
    ----------
    gen : ProblemGenerator
        The field, movement model, domain and observation cost.
    state : EpisodeState
        The episode.
    objects : list of int, optional
        The plots to write as objects (default: :meth:`ProblemGenerator.objects`).
    """
    gen.check_state(state)
    objs = gen.objects(state) if objects is None else objects
    inside = set(objs)
    n = gen.name
    st = gen.static(objs)
    cost = gen.variant == "cost"
    val = (lambda m: str(int(round(m * DM_PER_M)))) if cost else num
    covered = gen.covered(state) & inside
    lines = ["(define (problem uav-episode)", f"  (:domain {gen.info.name})",
             "  (:requirements " + " ".join(sorted(gen.info.requirements)) + ")",
             "  (:objects " + " ".join(n(p) for p in objs) + " - plot)", "  (:init",
             f"    (at {n(state.position)})"]
    lines += [f"    (observed {n(p)})" for p in sorted(set(state.observed) & inside)]
    lines += [f"    (covered {n(p)})" for p in sorted(covered)]
    lines += [f"    (near {n(p)} {n(q)})" for (p, q), _ in st["near"]]
    lines += [f"    (link {n(p)} {n(q)})" for (p, q), _ in st["link"]]
    lines += [f"    (= (dist {n(p)} {n(q)}) {val(d)})" for (p, q), d in st["dist"]]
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

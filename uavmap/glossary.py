"""The words of uavmap's tables and figures, written for an agronomist.

One list, read by the mission report (``report.html``) and by the documentation's glossary page, so
the two always say the same thing.

Examples
--------
>>> from uavmap.glossary import GLOSSARY, define
>>> "CES" in dict(GLOSSARY)
True
>>> define("MPM").startswith("Maximum")
True
"""

from __future__ import annotations

UNCERTAINTY_LABEL = "uncertainty (0 = certain)"
"""Axis and colour-bar label of a plot's uncertainty in every figure."""

UNCERTAINTY_FORMULA = "1 - max_k P(x_i = k | observations)"
"""How the uncertainty of plot i is computed, for captions (the label above stays plain)."""

GLOSSARY: tuple[tuple[str, str], ...] = (
    ("plot",
     "One cell of the field (3 m x 3 m on the paper's field), the unit the map is made of: each plot "
     "gets one abundance class."),
    ("abundance class",
     "How many weeds a plot holds, on a scale of K classes (K = 4 by default): 0 = fewest, "
     "K - 1 = most."),
    ("observation",
     "The UAV flies over a plot and its camera reads the plot's class (exactly, unless a camera model "
     "with misclassification is chosen)."),
    ("model (M1, M2, M3)",
     "What we assume before flying about how weeds spread: neighbouring plots tend to have similar "
     "classes (a Markov random field). M1: the same in every direction; M2: stronger along the "
     "tillage direction; M3: mostly weed-free ground with patches."),
    ("belief",
     "For every plot, the probability of each class given the plots observed so far, computed by "
     "loopy belief propagation (LBP)."),
    ("MPM",
     "Maximum posterior marginal: the estimated map gives each plot its most probable class under the "
     "belief."),
    ("uncertainty",
     f"How unsure the estimate is about a plot: {UNCERTAINTY_FORMULA}, i.e. one minus the probability "
     "of its most probable class. 0 = certain (a plot observed with a perfect camera); the largest value, "
     "1 - 1/K, means all classes are equally likely."),
    ("quality U",
     "The expected number of plots the estimated map gets right: the sum over plots of the probability "
     "of each plot's most probable class (the paper's Eq. 2). Observing plots raises it."),
    ("expected gain",
     "How much an observation of a plot is expected to raise quality U around it (the paper's Eq. 4); "
     "the planner picks the plots of highest gain as goals."),
    ("CES",
     "Share of plots whose estimated class equals the true class, from 0 to 1 (higher is better). "
     "It can only be measured in simulation, where the true map is known."),
    ("eps_A/N",
     "Mean error of the estimated map, in classes: the average over all N plots of |estimated class - "
     "true class| (lower is better; 0 = a perfect map). A is the set of observed plots."),
    ("budget",
     "The energy of one battery, counted in metres of flight; every flight leg and every observation "
     "spends some, and the UAV always keeps enough to fly home."),
    ("cost model",
     "What one observation costs, in metres of flight. 'paper': 1.2 plot sides (3.6 m), the paper's "
     "time to stabilise for a picture; 'hover': 20 m, closer to a real multirotor hovering to take a "
     "picture. With 'paper' observations are cheap and the whole small field fits one battery; with "
     "'hover' the choice of plots matters."),
    ("strategy",
     "How the UAV chooses where to fly next: the default 'planning' (a budget-aware plan), the paper's "
     "'planning-paper', or a baseline ('greedy', 'static' lattice, 'random')."),
    ("episode, replan",
     "A strategy plans a few observations (an episode), flies them and plans again. A replan is an "
     "episode started early because the observations differed too much from what the plan expected."),
    ("fallback",
     "An episode for which the planning engine gave no usable plan; the mission then flew a simple "
     "greedy step instead and noted it in the journal."),
)
"""``(term, definition)`` pairs, in the order a reader meets them."""


def define(term: str) -> str:
    """The definition of ``term`` in :data:`GLOSSARY`.

    Parameters
    ----------
    term : str
        A term exactly as listed, e.g. ``"CES"``.

    Returns
    -------
    str
        Its definition.

    Raises
    ------
    KeyError
        When the term is not in the glossary.
    """
    return dict(GLOSSARY)[term]


def glossary_html() -> str:
    """The glossary as an HTML definition list (``<dl id="glossary">``), escaped.

    Examples
    --------
    >>> glossary_html().startswith('<dl id="glossary">')
    True
    """
    import html

    items = "".join(f"<dt>{html.escape(t)}</dt><dd>{html.escape(d)}</dd>" for t, d in GLOSSARY)
    return f'<dl id="glossary">{items}</dl>'

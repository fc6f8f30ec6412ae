"""``uavmap bench mission``'s ratio line: the issue's speed target is a ratio of two rows of one run."""

from uavmap.bench.mission import default_ratio


def _row(strategy: str, cost: str, total: float) -> dict:
    return {"strategy": strategy, "cost_model": cost, "seconds": {"total": total}}


def test_ratio_sums_the_cost_models_both_strategies_flew() -> None:
    rows = [_row("planning", "paper", 1.0), _row("planning-choice", "paper", 0.5),
            _row("planning", "hover", 3.0), _row("planning-choice", "hover", 1.5),
            _row("planning-tour", "hover", 0.1), _row("planning", "wind", 9.0)]
    assert default_ratio(rows) == (1.0 + 3.0) / (0.5 + 1.5)


def test_no_ratio_without_both_strategies() -> None:
    assert default_ratio([_row("planning", "paper", 1.0), _row("static", "paper", 0.1)]) is None

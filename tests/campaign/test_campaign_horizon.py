"""The campaign's goal horizon (#10): the paper's by default, the budget horizon on request."""

from __future__ import annotations

import pytest

from uavmap.campaign import CampaignSpec
from uavmap.cli.campaign import command_line
from uavmap.errors import InputError


def test_campaign_horizon_reaches_the_missions_and_keeps_old_folders() -> None:
    paper = CampaignSpec(fields=1, strategies=("planning",)).validate()
    budget = CampaignSpec(fields=1, strategies=("planning",), horizon="budget").validate()
    assert paper.runs()[0].mission_config().horizon == "paper"
    assert budget.runs()[0].mission_config().horizon == "budget"
    assert "horizon" not in paper.manifest() and "horizon" not in paper.runs()[0].to_dict()
    assert budget.manifest()["horizon"] == "budget"
    assert "--horizon budget" in command_line(budget, "out") and "--horizon" not in command_line(paper, "out")
    with pytest.raises(InputError, match="horizon"):
        CampaignSpec(horizon="weekly").validate()

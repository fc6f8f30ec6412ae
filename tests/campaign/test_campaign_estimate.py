"""A campaign says how many runs it will fly and roughly how long, before the first one starts."""

from __future__ import annotations

import io

from helpers.campaign_fake import fake_runner

from uavmap.campaign import CampaignSpec, run_campaign
from uavmap.campaign.campaign import RUN_SECONDS, estimate_seconds


def test_the_first_line_counts_the_runs_and_estimates_their_time(tmp_path) -> None:
    spec = CampaignSpec(models=("M1",), fields=3, strategies=("planning", "static"), protocol="paper",
                        cost_models=("paper",), budgets=(4500.0,))
    stream = io.StringIO()
    run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=stream)
    first = stream.getvalue().splitlines()[0]
    assert first.startswith("campaign: 6 runs to fly on 1 worker")
    assert ", about " in first and "resumes" in first
    again = io.StringIO()
    run_campaign(spec, tmp_path, workers=1, runner=fake_runner, progress=again)
    assert "runs to fly" not in again.getvalue()  # nothing left to fly: no announcement


def test_the_default_campaign_is_announced_as_long_with_a_quick_way() -> None:
    from uavmap.campaign.campaign import announcement

    runs = CampaignSpec().runs()
    assert len(runs) > 3000
    seconds = estimate_seconds(runs, 2)
    assert 3600 < seconds < 3 * 3600
    assert "fewer --fields" in announcement(len(runs), 0, seconds, "2 workers")
    assert set(CampaignSpec().strategies) <= set(RUN_SECONDS)

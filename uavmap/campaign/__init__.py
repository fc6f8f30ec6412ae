"""A campaign: many missions over many fields, the paper's Tables 1-2 and Fig. 4 from their records.

- :mod:`uavmap.campaign.campaign`: the runs of a campaign, run locally or on Dask, recorded and
  resumable (``runs.jsonl``);
- :mod:`uavmap.campaign.tables`: tables, CSVs and figures computed from those records;
- :mod:`uavmap.campaign.paper_results`: the paper's own numbers, to print beside ours.
"""

from uavmap.campaign.campaign import (
    COST_MODELS,
    MANIFEST,
    MODELS,
    PROTOCOLS,
    RUNS,
    STRATEGIES,
    CampaignOutcome,
    CampaignSpec,
    Progress,
    Record,
    RunSpec,
    RunStore,
    comparable,
    connect_scheduler,
    execute_dask,
    execute_local,
    git_commit,
    load_campaign,
    model_name,
    run_campaign,
    run_one,
    spec_from_manifest,
    strategy_label,
)

__all__ = ["COST_MODELS", "MANIFEST", "MODELS", "PROTOCOLS", "RUNS", "STRATEGIES", "CampaignOutcome",
           "CampaignSpec", "Progress", "Record", "RunSpec", "RunStore", "comparable",
           "connect_scheduler", "execute_dask", "execute_local", "git_commit", "load_campaign",
           "model_name", "run_campaign", "run_one", "spec_from_manifest", "strategy_label"]

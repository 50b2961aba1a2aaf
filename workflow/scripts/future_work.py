"""The paper's future-work sentences judged on one scenario set's study tables (see
reproisar.jobs.future_work.make_future_work)."""
from reproisar.jobs import future_work

sm = snakemake  # noqa: F821 - injected by Snakemake
future_work.make_future_work(dict(sm.params.tables), list(sm.params.claim_ids), sm.output[0], sm.wildcards.scenario_set)

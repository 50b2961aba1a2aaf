"""The numbers of the report's page on the paper's future work as claims (:mod:`reproisar.study.claims.future_work`),
from each set's ``future_work.csv`` (rule ``future_work``)."""

from __future__ import annotations

from typing import Any, Mapping

from .. import io
from ..future_work import claim_sections
from . import page


@page("future_work", "The paper's future work, measured as claims", 77,
      reads={"claims": "results/{scenario_set}/future_work.csv"})
def future_work_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Each future-work claim the default pipeline judges, with every set's verdict."""
    return {"claims": claim_sections([io.read_table(p) for p in inputs["claims"]])}

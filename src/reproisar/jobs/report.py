"""One page of the report as a workflow job (rule ``report_page``; its own module, so that editing the report
reruns only the report, never a solve)."""

from __future__ import annotations

from ..output.report import write_page

__all__ = ["write_page"]

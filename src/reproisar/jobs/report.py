"""One page of the report as a workflow job (rule ``report_page``; its own module, so that editing the report
reruns only the report, never a solve)."""

from __future__ import annotations

from typing import Any, Mapping

from ..output.checked import write_text_with_checksum
from ..output.pages import page_text


def write_page(page: str, inputs: Mapping[str, Any], params: Mapping[str, Any], out_md) -> str:
    """Render ``page`` of :func:`reproisar.output.pages.pages` from its ``inputs`` (name -> path or paths) and
    ``params`` into ``out_md``; returns the text."""
    text = page_text(page, inputs, params)
    return write_text_with_checksum(out_md, text)

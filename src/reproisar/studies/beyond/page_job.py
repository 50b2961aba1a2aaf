"""BEYOND.md as a workflow job (rule ``beyond_report``; its own module, so that a wording edit reruns BEYOND.md
only, never a beyond-the-paper point)."""

from __future__ import annotations

from typing import Any, Mapping

from ...output import io
from ...output.checked import write_text_with_checksum
from ...output.markdown import render
from .page import beyond_context


def write_beyond(inputs: Mapping[str, Any], out_md) -> str:
    """BEYOND.md from the beyond-the-paper tables (``inputs``: bounds, multistart, crosscheck, long, sensitivity)."""
    tables = {k: io.read_table(inputs[k]) for k in ("bounds", "multistart", "crosscheck", "long", "sensitivity")}
    text = render("beyond.md.j2", **beyond_context(tables))
    return write_text_with_checksum(out_md, text)

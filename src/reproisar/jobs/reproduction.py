"""REPRODUCTION.md as a workflow job: the rendered summary and figure pages concatenated (rule ``reproduction``;
it imports no page builder, so only a changed part reruns it)."""

from __future__ import annotations

from ..output.markdown import concatenate

__all__ = ["concatenate"]

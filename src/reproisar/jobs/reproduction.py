"""REPRODUCTION.md as a workflow job: the rendered summary and figure pages concatenated (rule ``reproduction``;
it imports no page builder, so only a changed part reruns it)."""

from __future__ import annotations

from pathlib import Path

from ..output.checked import write_text_with_checksum


def concatenate(parts, out_md) -> str:
    """``parts`` (rendered Markdown files) joined in order into ``out_md``, each checked non-empty first: how
    REPRODUCTION.md is assembled from its summary and figure pages. Returns the text."""
    texts = []
    for p in parts:
        t = Path(p).read_text(encoding="utf-8").strip()
        if not t:
            raise ValueError(f"{p}: an empty report part; rerun the rule that renders it")
        texts.append(t)
    text = "\n\n".join(texts) + "\n"
    return write_text_with_checksum(out_md, text)

"""Every reference resolves: each dotted ``reproisar.…`` name and each repository path named in the README, docs/,
the generated reports, the config, and the package's docstrings and comments points at something that exists."""

import importlib
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOTTED = re.compile(r"(?<![\w/])reproisar(?:\.[A-Za-z_][A-Za-z0-9_]*)+")
PATH = re.compile(r"(?<![\w./-])((?:src|tests|workflow|config|benchmarks|docs|requirements)/[\w./-]*\w)")
#: outputs of the pipeline (not in a clone) and placeholders are not references to check
OUTPUT_PREFIXES = ("results/", "recordings/", "figures/", "logs/")
SOURCES = [ROOT / "README.md", ROOT / "CONTRIBUTING.md", *sorted((ROOT / "docs").glob("*.md")),
           ROOT / "REPRODUCTION.md",
           ROOT / "BEYOND.md", ROOT / "CHANNEL.md",
           ROOT / "CALIBRATION.md", *sorted((ROOT / "config").glob("*.yaml")),
           *sorted((ROOT / "src" / "reproisar").rglob("*.py")), *sorted((ROOT / "workflow").rglob("*.smk")),
           *sorted((ROOT / "src" / "reproisar" / "studies").glob("*/rules.smk")),
           *sorted((ROOT / "workflow" / "scripts").glob("*.py")), ROOT / "Snakefile"]


def resolves(name: str) -> bool:
    parts = name.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for attr in parts[i:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return False
        return True
    return False


def references():
    for src in SOURCES:
        if not src.is_file():
            continue
        text = src.read_text(encoding="utf-8")
        for m in DOTTED.finditer(text):
            name = m.group(0).rstrip(".")
            if name.endswith((".py", ".egg")):
                continue
            yield src, "name", name
        for m in PATH.finditer(text):
            p = m.group(1).rstrip(".")
            if any(c in p for c in "<>{}*") or p.startswith(OUTPUT_PREFIXES):
                continue
            yield src, "path", p


def test_every_reference_resolves():
    bad = sorted({f"{src.relative_to(ROOT)}: {kind} {ref}" for src, kind, ref in references()
                  if not (resolves(ref) if kind == "name" else (ROOT / ref).exists())})
    assert not bad, "references that do not resolve:\n" + "\n".join(bad)


def test_the_resolver_can_fail():
    assert resolves("reproisar.study.claims.REGISTRY") and resolves("reproisar.core.parameters.PARAMETERS")
    assert not resolves("reproisar.scenario.PARAMETERS") and not resolves("reproisar.recording.read_series")
    assert not (ROOT / "src/reproisar/scenario.py").exists()

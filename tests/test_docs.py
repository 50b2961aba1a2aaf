"""No result number is typed by hand: the prose that people read takes every result from the pipeline's files.

A *result number* here is a number followed by a unit results are quoted in (%, bit/s, Mbit/s, kbit/s, a
'×' factor, dB) or a count of claims ("14 of 19 claims"). The README and docs/ (benchmarks aside: each of
their numbers is a benchmark script's output with machine and date) must hold none outside code; the
report code that writes REPRODUCTION.md, BEYOND.md and CALIBRATION.md may hold none in its literal text,
only in values it formats from the tables. Parameter values live in the parameter table, not here.
"""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULT = re.compile(r"(?<![\w.^/-])[−-]?\d+(?:[.,·]\d+)?(?:\s?(?:%|Mbit/s|kbit/s|bit/s|×|dB\b)|\s+of\s+\d+\s+"
                    r"(?:claims|discriminating|structural))")
PROSE = [ROOT / "README.md", ROOT / "CONTRIBUTING.md",
         *sorted(p for p in (ROOT / "docs").glob("*.md") if p.name != "benchmarks.md")]
REPORT_CODE = [ROOT / "src/reproisar/output" / f for f in ("report.py", "verdicts.py", "certificates.py")] + \
    [ROOT / "src/reproisar/study/kinds.py"]


def prose_lines(text: str):
    """Lines outside fenced code, with inline code removed."""
    fenced = False
    for i, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if not fenced:
            yield i, re.sub(r"`[^`]*`", "", line)


def literal_strings(path: Path):
    """The literal text of every string in a module: plain strings and the constant parts of f-strings."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            yield node.lineno, node.value


def test_the_detector_finds_what_it_should():
    for s in ("by about 0.1 %", "737.19 vs 736.42 Mbit/s", "a 62× larger gain", "14 of 19 claims", "≈ 37 dB SNR"):
        assert RESULT.search(s), s
    for s in ("Fig. 9(a)", "C9", "eq (25)", "N^1.3", "l. 1221", "log2(1 + r²/H²)", "T = T/δ"):
        assert not RESULT.search(s), s


def test_no_result_number_is_typed_into_the_prose():
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)!r}" for p in PROSE for i, line in prose_lines(p.read_text())
           for m in RESULT.finditer(line)]
    assert not bad, "numbers without a source (take them from REPRODUCTION.md or a generated file):\n" + "\n".join(bad)


def test_no_result_number_is_typed_into_the_report_code():
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)!r}" for p in REPORT_CODE for i, s in literal_strings(p)
           for m in RESULT.finditer(s)]
    assert not bad, "literal result numbers in report code (format them from the tables):\n" + "\n".join(bad)


def test_the_generated_reports_say_who_wrote_them():
    for name in ("REPRODUCTION.md", "BEYOND.md", "CALIBRATION.md"):
        head = (ROOT / name).read_text(encoding="utf-8")[:600]
        assert "Written by" in head and "snakemake -c2" in head, name

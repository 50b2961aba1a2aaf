"""No result number is typed by hand: the prose that people read takes every result from the pipeline's files.

A *result number* here is a number followed by a unit results are quoted in (%, bit/s, Mbit/s, kbit/s, a
'×' factor, dB) or a count of claims ("14 of 19 claims"). The README and docs/ (benchmarks aside: each of
their numbers is a benchmark script's output with machine and date) must hold none outside code; the
report code and the templates that write REPRODUCTION.md and BEYOND.md may hold none in their literal text,
only in values they format from the tables. Parameter values live in the parameter table, not here.
docs/library.md's layer table lists every module of the package, and no other.
"""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULT = re.compile(r"(?<![\w.^/-])[−-]?\d+(?:[.,·]\d+)?(?:\s?(?:%|Mbit/s|kbit/s|bit/s|×|dB\b)|\s+of\s+\d+\s+"
                    r"(?:claims|discriminating|structural))")
PROSE = [ROOT / "README.md", ROOT / "CONTRIBUTING.md",
         *sorted(p for p in (ROOT / "docs").glob("*.md") if p.name != "benchmarks.md")]
REPORT_CODE = sorted((ROOT / "src/reproisar/output/pages").glob("*.py")) + \
    sorted((ROOT / "src/reproisar/studies").glob("*/page.py")) + \
    [ROOT / "src/reproisar/output" / f for f in ("maps_report.py", "beyond_report.py")] + \
    [ROOT / "src/reproisar/study/kinds.py"]
#: definitions that look like results: the −3 dB (half-power) width of a PSF, an n × n grid
DEFINITIONS = re.compile(r"[−-]3 dB (?:width|range|azimuth|\[m\])|, [−-]3 dB|\b(\d+) × \1\b")
TEMPLATES = sorted((ROOT / "src/reproisar/output/templates").glob("*.j2")) + \
    sorted((ROOT / "src/reproisar/studies").glob("*/*.j2"))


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
           for m in RESULT.finditer(DEFINITIONS.sub("", s))]
    assert not bad, "literal result numbers in report code (format them from the tables):\n" + "\n".join(bad)


def test_no_result_number_is_typed_into_a_template():
    assert TEMPLATES, "no report template found"
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)!r}" for p in TEMPLATES for i, line in prose_lines(p.read_text())
           for m in RESULT.finditer(DEFINITIONS.sub("", re.sub(r"{{[^}]*}}|{%[^%]*%}", "", line)))]
    assert not bad, "literal result numbers in a template (fill them from the tables):\n" + "\n".join(bad)


def test_the_layer_table_lists_every_module_of_the_package():
    """docs/library.md's table: per package, exactly the modules (and subpackages) under src/reproisar/."""
    table = {}
    for line in (ROOT / "docs" / "library.md").read_text().splitlines():
        m = re.match(r"\| `(\w+)` \| (.*?) \|", line)
        if m and m.group(1) in ("core", "solve", "study", "output", "jobs", "studies"):
            table[m.group(1)] = set(re.findall(r"`(\w+)`", m.group(2)))
    assert sorted(table) == ["core", "jobs", "output", "solve", "studies", "study"]
    for pkg, listed in table.items():
        d = ROOT / "src" / "reproisar" / pkg
        there = {p.stem for p in d.glob("*.py") if p.stem != "__init__"} | \
            {p.name for p in d.iterdir() if (p / "__init__.py").is_file()}  # the studies: each study's folder
        assert listed == there, f"{pkg}: missing {sorted(there - listed)}, gone {sorted(listed - there)}"


def test_the_generated_reports_say_who_wrote_them():
    for name in ("REPRODUCTION.md", "BEYOND.md"):
        head = (ROOT / name).read_text(encoding="utf-8")[:600]
        assert "Written by" in head and "snakemake -c2" in head, name

"""Which library files each kind of rule depends on (globbed per package), so that Snakemake reruns a
rule when a file it uses changes, and only then: restyling a plot does not re-solve, editing the
report reruns only the report."""

from __future__ import annotations

from pathlib import Path

_ROOT = Path(__file__).resolve().parents[1]

PARTS = {
    "runs": ("__init__.py", "core/*.py", "solve/*.py", "study/config.py", "study/errata.py", "study/record.py",
             "output/io.py", "output/recording.py", "jobs/runs.py"),
    "tables": ("core/*.py", "solve/power.py", "study/*.py", "study/claims/*.py", "output/io.py", "output/recording.py",
               "output/figures.py",
               "jobs/verify.py", "jobs/tables.py"),
    "plotting": ("core/status.py", "output/plotting.py", "output/figures.py", "jobs/figures.py"),
    "claims": ("core/status.py", "study/claims/*.py", "study/criteria.py", "study/kinds.py", "study/config.py",
               "output/figures.py", "jobs/tables.py"),
    "report": ("core/*.py", "solve/options.py", "study/*.py", "study/claims/*.py", "output/report.py",
               "output/certificates.py", "output/verdicts.py", "output/figures.py"),
    "certify": ("core/*.py", "solve/*.py", "study/*.py", "study/claims/*.py", "output/io.py", "jobs/runs.py",
                "jobs/certify.py"),
    "beyond": ("core/*.py", "solve/*.py", "study/*.py", "study/claims/*.py", "output/io.py", "jobs/beyond.py",
               "jobs/calibration.py"),
}


def library_files(part: str) -> list[str]:
    """Absolute paths of the library source files a rule of kind ``part`` depends on."""
    if part not in PARTS:
        raise ValueError(f"unknown part {part!r}; expected one of {sorted(PARTS)}")
    return sorted({str(f) for pattern in PARTS[part] for f in _ROOT.glob(pattern)})

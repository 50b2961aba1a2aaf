"""Gate on `snakemake --lint`: fail on every lint except the ones this project declines on purpose.

Declined, with the reason: "Specify a conda environment or container for each rule." -- the project runs in
one pip environment pinned by requirements/ci-lock.txt (README, Environment); per-rule conda envs would
duplicate it. Any other lint fails CI. Reads snakemake's text output on stdin; the argument is its exit code
(0: no lints; 1: lints, each judged here; anything else, or 1 without a lint, is a failure of the lint itself).
"""
import re
import sys

DECLINED = {"Specify a conda environment or container for each rule."}
text = sys.stdin.read()
rule, found = None, []
for line in text.splitlines():
    m = re.match(r"Lints for (?:rule|snakefile) (\S+)", line)
    if m:
        rule = m.group(1)
    m = re.match(r"\s+\* (.+?):?$", line)
    if m and m.group(1).rstrip(":") not in DECLINED:
        found.append(f"{rule}: {m.group(1)}")
code = int(sys.argv[1]) if len(sys.argv) > 1 else 0
seen = len(re.findall(r"^\s+\* ", text, flags=re.M))
if code not in (0, 1) or (code == 1 and not seen):
    print(f"snakemake --lint itself failed (exit code {code}):\n{text[-2000:]}")
    sys.exit(1)
if found:
    print("snakemake --lint:\n  " + "\n  ".join(found))
    sys.exit(1)
print(f"snakemake --lint: no lints beyond the declined ones ({', '.join(sorted(DECLINED))})")

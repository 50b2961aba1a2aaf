"""The guard's cost per Snakemake invocation on a built tree, against the imports it needs.

Runs :func:`reproisar.jobs.guard.guard` on this checkout's built tree (``snakemake -c2`` first) in dry-run mode,
as ``snakemake -n`` does: every run folder's checksums and recording, every image and every table checked, no file
changed. Time it from outside, side by side with the imports alone:

    farm-bench -n 5 --timeout 600 -- python benchmarks/bench_guard.py \
        --vs "python benchmarks/bench_guard.py --imports-only"

Prints the number of runs, images and table folders checked and what a real run would rebuild.
"""

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--imports-only", action="store_true", help="import what the guard needs and stop")
    args = ap.parse_args()
    from reproisar.jobs import verify
    from reproisar.jobs.guard import guard
    from reproisar.study import config as C
    from reproisar.study import scenario_sets as S

    if args.imports_only:
        return 0
    import os

    os.chdir(ROOT)
    cfg = C.load_config(ROOT / "config" / "config.yaml")
    sets = {s: S.set_config(cfg, s, ROOT) for s in S.set_names(cfg)}
    lines = guard(sets, dry_run=True)
    runs = sum(len(C.all_run_ids(c)) for c in sets.values())
    images = sum(len(C.imaged_run_ids(c)) for c in sets.values())
    print(f"{runs} runs, {images} imaged runs, {len(verify.table_folders('results'))} table folders checked; "
          f"{len(lines)} would be rebuilt", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

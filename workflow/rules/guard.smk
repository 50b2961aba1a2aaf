# The guard: before the DAG is built, every run folder, image and table whose files disagree with their checksums
# (truncated, edited) is invalidated so that this invocation rebuilds it (reproisar.jobs.guard.guard). It deletes
# only when this invocation executes jobs (EXECUTES, common.smk); under -n, --lint, --report, --dag, --unlock and
# the other options that execute none it only names what a real run would rebuild, and changes no file. A file it
# must delete or read and cannot (permissions), a missing or edited committed record (the claim map's, which no rule
# rebuilds; not when this invocation adopts a new one), or a set chosen from the map that is not exactly its point
# (an override edited by hand; not checked when this invocation draws or adopts a map, whose seed may be new), is one line naming it and exit code 1, before any job.
from reproisar.jobs.guard import guard
from reproisar.jobs.verify import GuardError

if workflow.is_main_process:
    try:
        _adopting = "map_adopt" in sys.argv  # map_adopt writes the record and the sets anew
        guard(
            SET_CFG,
            dry_run=not EXECUTES,
            records=[MAP_RECORD] if MAPS and not _adopting else [],
            # drawing a map (its seed may be new) or adopting one: the sets are what map_adopt writes from it
            map_sets=MAP_SETS if not MAP_DRAWING else {},
            map_seed=MAPS.get("seed") if MAPS else None,
            checked=checked_outputs(),
            records_missing_ok=MAP_DRAWING,
            errata=ERRATA,
        )
    except GuardError as exc:
        print(f"error: guard: {exc}", file=sys.stderr)
        sys.exit(1)

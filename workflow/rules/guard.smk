# The guard: before the DAG is built, every run folder, image and table whose files disagree with their checksums
# (truncated, edited) is invalidated so that this invocation rebuilds it (reproisar.jobs.guard.guard). It deletes
# only when this invocation executes jobs (EXECUTES, common.smk); under -n, --lint, --report, --dag, --unlock and
# the other options that execute none it only names what a real run would rebuild, and changes no file. A file it
# must delete or read and cannot (permissions), or an edited committed record (the claim map's, which no rule
# rebuilds; not when this invocation adopts a new one), is one line naming it and exit code 1, before any job.
from reproisar.jobs.guard import guard
from reproisar.jobs.verify import GuardError

if workflow.is_main_process:
    try:
        guard(SET_CFG, dry_run=not EXECUTES, records=[MAP_RECORD] if MAPS and "map_adopt" not in sys.argv else [])
    except GuardError as exc:
        print(f"error: guard: {exc}", file=sys.stderr)
        sys.exit(1)

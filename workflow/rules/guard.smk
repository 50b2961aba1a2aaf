# The guard: before the DAG is built, every run folder, image and table whose files disagree with their checksums
# (truncated, edited) is invalidated so that this invocation rebuilds it (reproisar.jobs.guard.guard). It deletes
# only when this invocation executes jobs (EXECUTES, common.smk); under -n, --lint, --report, --dag, --unlock and
# the other options that execute none it only names what a real run would rebuild, and changes no file.
from reproisar.jobs.guard import guard

if workflow.is_main_process:
    guard(SET_CFG, dry_run=not EXECUTES)

# The guard: before the DAG is built, every run folder, image and table whose files disagree with their checksums
# (truncated, edited) is invalidated so that this invocation rebuilds it. It deletes only when this invocation
# executes jobs (EXECUTES, common.smk); under -n, --lint, --report, --dag, --unlock and the other options that
# execute none it only names what a real run would rebuild, and changes no file.
if workflow.is_main_process:
    # a run folder whose files disagree with the checksums in its summary.json, or whose recording does not read back
    for _s in SETS:
        R.invalidate_corrupt_runs(
            [f"{ROOTS[_s]['runs']}/{r}" for r in RUN_IDS[_s]],
            {f"{ROOTS[_s]['runs']}/{r}": f"{ROOTS[_s]['recordings']}/{r}.rrd" for r in RUN_IDS[_s]},
            dry_run=not EXECUTES,
            downstream=ROOTS[_s]["check"],
        )
    # a run's images: an edited or partial image file or a swapped recording reruns that run's imaging
    R.invalidate_corrupt_images(
        [
            (
                f"{ROOTS[_s]['imaging']}/{r}.csv",
                f"{ROOTS[_s]['imaging']}/{r}.npz",
                f"{ROOTS[_s]['recordings']}/imaging/{r}.rrd",
            )
            for _s in SETS
            for r in C.imaged_run_ids(SET_CFG[_s])
        ],
        dry_run=not EXECUTES,
    )
    # an edited table (its checksum, written beside it, differs) is deleted so that its job reruns: every folder of
    # results/ that holds a table (every table goes through reproisar.output.io.write_table, which writes the
    # checksum), the run folders aside (summary.json holds their checksums)
    R.invalidate_edited_tables(R.table_folders("results"), dry_run=not EXECUTES)

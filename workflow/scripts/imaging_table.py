"""Check every imaged run of one set, then write its imaging table (see reproisar.jobs.imaging)."""
from reproisar.jobs import imaging

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = imaging.make_imaging_table(sm.params.run_ids, sm.input.tables, sm.input.images, sm.input.recordings,
                                    sm.params.imaging, sm.output[0])
    print(f"imaging table: {len(df)} rows", file=log)

"""Check every imaged run of one set, then write its imaging table (see reproisar.studies.imaging.job)."""
from reproisar.studies.imaging import job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = job.make_imaging_table(sm.params.run_ids, sm.input.tables, sm.input.images, sm.input.recordings,
                                sm.params.imaging, sm.output[0])
    print(f"imaging table: {len(df)} rows", file=log)

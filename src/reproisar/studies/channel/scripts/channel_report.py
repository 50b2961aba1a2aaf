"""Write CHANNEL.md (see reproisar.studies.channel.channel_page and channel.md.j2)."""
from reproisar.studies.channel import channel_page_job as channel_report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    channel_report.write_channel(dict(zip(sm.params.sets, sm.input.rain)), dict(zip(sm.params.sets, sm.input.sites)),
                                 dict(zip(sm.params.sets, sm.input.margin)), sm.params.settings, sm.output[0],
                                 claims_csvs=list(sm.input.claims))
    print("CHANNEL.md written", file=log)

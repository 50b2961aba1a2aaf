"""Write CHANNEL.md (see reproisar.output.channel_report and templates/channel.md.j2)."""
from reproisar.jobs import channel_report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    channel_report.write_channel(dict(zip(sm.params.sets, sm.input.rain)), dict(zip(sm.params.sets, sm.input.sites)),
                                 dict(zip(sm.params.sets, sm.input.margin)), sm.params.settings, sm.output[0],
                                 claims_csvs=list(sm.input.claims))
    print("CHANNEL.md written", file=log)

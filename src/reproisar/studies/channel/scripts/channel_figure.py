"""Draw the rain study's figure (see reproisar.studies.channel.channel_page_job)."""
from reproisar.studies.channel import channel_page_job as channel_report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    channel_report.draw_channel_figure(dict(zip(sm.params.sets, sm.input.sites)),
                                       dict(zip(sm.params.sets, sm.input.cdf)), sm.output.png)
    print("channel figure written", file=log)

"""The claim map's figures and report section (see reproisar.jobs.map_page.draw)."""
from reproisar.jobs import map_design, map_page
from reproisar.jobs.map_summary import TABLE_NAMES

sm = snakemake  # noqa: F821 - injected by Snakemake
o = sm.output
text = map_page.draw(map_design.map_config(sm.params.cfg), sm.input.record,
                     {k: getattr(sm.input, k) for k in TABLE_NAMES},
                     {"verdict_count": list(o.verdict_count), "boundaries_figure": list(o.boundaries_figure),
                      "page": o.page})
with open(sm.log[0], "w") as log:
    print(f"report/maps.md: {len(text.split())} words", file=log)

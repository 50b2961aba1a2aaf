# The claim map (not part of the default target): snakemake -c2 maps
# A scrambled Sobol design over the six effective coordinates of reproisar.study.maps (config `maps`), judged
# on every claim in batch jobs whose points follow from their index alone (a killed map resumes; a cluster
# profile spreads the batches), then the map's tables and figure under results/maps/.
from reproisar.study.maps import n_batches

MAPS = CFG["maps"] or {"seed": 0, "points": 0, "batch_size": 1}  # a config without a map: no batch
MAP_BATCHES = list(range(n_batches(MAPS)))
#: what a map job reads (its one param): the link-budget scenario, the grids, the AO options, the box, the map
MAP_CFG = {**{k: CFG[k] for k in ("scenario", "figures", "ao", "calibration")}, "maps": MAPS}


rule map_batch:
    """One batch of the map: every point's coordinates, raw parameters, verdicts and margins."""
    input:
        lib("map_batch.py"),
    output:
        "results/maps/batches/batch_{batch}.csv",
    log:
        "logs/maps/batch_{batch}.log",
    benchmark:
        "results/benchmarks/maps/batch_{batch}.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_batch.py"


rule map_summary:
    """Where each claim holds, the largest sets holding at once, every pair, the verdict-count figure."""
    input:
        lib("map_summary.py"),
        batches=expand("results/maps/batches/batch_{batch}.csv", batch=MAP_BATCHES),
    output:
        points="results/maps/points.csv",
        coordinates="results/maps/coordinates.csv",
        claims="results/maps/claims.csv",
        largest="results/maps/largest.csv",
        pairs="results/maps/pairs.csv",
        png="results/maps/verdict_count.png",
        pdf="results/maps/verdict_count.pdf",
    log:
        "logs/maps/summary.log",
    benchmark:
        "results/benchmarks/maps/summary.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_summary.py"


rule maps:
    """The claim map: snakemake -c2 maps."""
    input:
        rules.map_summary.output,


rule map_replay:
    """The map's first batch judged again against the committed one (config/maps_first_batch.csv): CI fails
    if a verdict, an error or a number differs (numbers to 1e-6 relative), naming the first point and column."""
    input:
        lib("map_replay.py"),
        saved="config/maps_first_batch.csv",
        again="results/maps/batches/batch_0.csv",
    output:
        "results/maps/replay.txt",
    log:
        "logs/maps/replay.log",
    script:
        "../scripts/map_replay.py"

# snakemake --profile workflow/profiles/local-cluster: every job through the cluster-generic executor,
# each started by submit.sh as its own process (a local stand-in for a scheduler; see the README)
executor: cluster-generic
cluster-generic-submit-cmd: workflow/profiles/local-cluster/submit.sh
jobs: 4
latency-wait: 5

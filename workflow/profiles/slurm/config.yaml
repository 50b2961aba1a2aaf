# snakemake --profile workflow/profiles/slurm (after: pip install snakemake-executor-plugin-slurm)
# (one job per AO run, as locally); adjust the account and partition.
executor: slurm
jobs: 100
latency-wait: 60
default-resources:
  slurm_account: my_account
  slurm_partition: my_partition
  runtime: 30
  mem_mb: 2048
set-resources:
  long_apertures:
    runtime: 60

#!/usr/bin/env bash
# A stand-in for a scheduler's submit command (sbatch, qsub) for snakemake-executor-plugin-cluster-generic:
# starts the job script Snakemake hands over as a separate background process on this machine and prints
# a job id. The workflow tests use it to prove that the DAG runs with every job in its own process, as it
# would on a cluster (shared paths, no state in memory between jobs, resources declared).
set -euo pipefail
jobscript="${!#}"
log_dir="${CLUSTER_LOG_DIR:-logs/cluster}"
mkdir -p "$log_dir"
nohup bash "$jobscript" > "$log_dir/$(basename "$jobscript").out" 2>&1 &
echo "local-$!"

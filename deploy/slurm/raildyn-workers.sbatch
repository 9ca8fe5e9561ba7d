#!/bin/bash
# An array of raildyn workers on a Slurm cluster: each array task is one node's worth of
# worker processes that drain the queue and end before the walltime.
#
#   export RAILDYN_DATABASE_URL=postgresql+psycopg://raildyn@db.example/raildyn
#   sbatch --array=0-31 deploy/slurm/raildyn-workers.sbatch
#
# The workers need the database (PostgreSQL reachable from the compute nodes, or a SQLite
# file on a shared file system for one node). Each task stops claiming LONGEST_JOB_SECONDS
# before its walltime, finishes the job it runs, and exits 0; a task whose queue stays empty
# for RAILDYN_EXIT_WHEN_IDLE seconds exits 0 at once and frees its node. A task killed at the
# walltime anyway loses nothing: its leases expire and other workers reclaim the jobs.
# docs/architecture.md "Running beyond one machine"; tests/service/test_deploy.py runs this
# script locally.
#SBATCH --job-name=raildyn-workers
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --output=raildyn-workers-%A_%a.log
set -euo pipefail

WALLTIME_SECONDS=${WALLTIME_SECONDS:-14400}          # keep equal to --time above
LONGEST_JOB_SECONDS=${LONGEST_JOB_SECONDS:-600}      # RAILDYN_JOB_TIMEOUT
RAILDYN_EXIT_WHEN_IDLE=${RAILDYN_EXIT_WHEN_IDLE:-300}
: "${RAILDYN_DATABASE_URL:?set RAILDYN_DATABASE_URL to the queue database}"

exec raildyn worker \
    --concurrency "${SLURM_CPUS_PER_TASK:-1}" \
    --database-url "$RAILDYN_DATABASE_URL" \
    --exit-when-idle "$RAILDYN_EXIT_WHEN_IDLE" \
    --stop-claiming-after "$((WALLTIME_SECONDS - LONGEST_JOB_SECONDS))"

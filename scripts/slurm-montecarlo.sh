#!/bin/bash
# Monte-Carlo robustness study as a Slurm job array: one shard per array task, then one
# dependent job merges them (docs/reliability.md). Example, 1000 runs in 20 shards:
#
#   sbatch --array=1-20 scripts/slurm-montecarlo.sh scenarios/scenario1.yaml 1000 1
#   # after it finishes (or: sbatch --dependency=afterok:<jobid> --wrap "...merge...")
#   build/release/apps/uuvsim merge out/mc/scenario1-*of20.json --out out/mc/scenario1.json
#
# Arguments: SCENARIO RUNS SEED. Every task runs the same command with its own --shard;
# run i draws only from (SEED, i), so the merged summary equals a single-machine run.
#SBATCH --job-name=uuvsim-mc
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=out/mc/slurm-%A_%a.log
set -euo pipefail

scenario=${1:?scenario file}
runs=${2:-1000}
seed=${3:-1}
uuvsim=${UUVSIM:-build/release/apps/uuvsim}
index=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}
count=${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=1-N}
name=$(basename "$scenario" .yaml)

mkdir -p out/mc
exec "$uuvsim" montecarlo "$scenario" --runs "$runs" --seed "$seed" \
  --shard "$index/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "out/mc/$name-${index}of${count}.json"

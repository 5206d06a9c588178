#!/bin/bash
# A sharded bake as a Slurm array job (README.md, "Sharded bakes"): array task I
# runs `affine-shaders bake SHADER --size SIZE --shard I/8 --out DIR`, which writes
# DIR/shards/SHADER/part-I-of-8. A task whose part is already there exits at once,
# so resubmitting the array after a failure redoes only the shards that are missing.
#
# Submit it, then the merge once every task has succeeded (submit.sh does both):
#
#   jid=$(sbatch --parsable --export=ALL,SHADER=wood,SIZE=2048,DIR=/shared/bake \
#         deploy/slurm/bake-array.sbatch)
#   sbatch --dependency=afterok:${jid%%;*} --wrap "affine-shaders merge /shared/bake"
#
# DIR must be a folder every node sees (NFS, Lustre, ...). BAKE_ARGS adds bake flags
# (e.g. BAKE_ARGS="--threshold 0.01"); every shard of a bake needs the same ones.
# The shard count is the array's: --array=0-15 on the sbatch line makes 16 shards.
#SBATCH --job-name=bake-shard
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --output=bake-shard-%A_%a.out
set -euo pipefail
: "${SHADER:=wood}" "${SIZE:=512}" "${DIR:=$PWD/out}" "${BAKE_ARGS:=}"
# shellcheck disable=SC2086 # BAKE_ARGS is a list of flags, split on purpose
exec "${AFFINE_SHADERS:-affine-shaders}" bake "$SHADER" --size "$SIZE" $BAKE_ARGS \
    --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "$DIR"

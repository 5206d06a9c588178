#!/bin/bash
# Submits a sharded bake and its merge (README.md, "Sharded bakes"):
#
#   deploy/slurm/submit.sh SHADER SIZE DIR [bake flags...]
#
# The array job bake-array.sbatch bakes the shards into DIR; a merge job that
# Slurm starts only after every task succeeded (--dependency=afterok) writes the
# five files of the whole bake into DIR. Prints the two job ids.
set -euo pipefail
if [ $# -lt 3 ]; then
    echo "usage: $0 SHADER SIZE DIR [bake flags...]" >&2
    exit 2
fi
shader=$1 size=$2 dir=$3
shift 3
bin=${AFFINE_SHADERS:-affine-shaders}
jid=$(SHADER=$shader SIZE=$size DIR=$dir BAKE_ARGS="$*" AFFINE_SHADERS=$bin \
    sbatch --parsable --export=ALL "$(dirname "$0")/bake-array.sbatch")
jid=${jid%%;*}
mid=$(sbatch --parsable --dependency="afterok:$jid" --job-name=bake-merge \
    --output=bake-merge-%j.out --wrap "exec '$bin' merge '$dir'")
echo "shards: job $jid, merge: job ${mid%%;*}"

#!/bin/bash
# One shard of an aubs batch command per task of a Slurm array job (docs/slurm.md).
#
#   sbatch --array=0-$((N-1)) scripts/slurm/array.sbatch COMMAND OUT_DIR [OPTIONS...]
#
# COMMAND is metrics, lag, infer or train (a --sweep). Task K (0-based) runs
# `aubs COMMAND OPTIONS --shard slurm ...` and writes its part into OUT_DIR:
#   metrics  OUT_DIR/part-(K+1).json      (merge: scripts/slurm/merge.sbatch)
#   lag      OUT_DIR/part-(K+1).csv       (merge: scripts/slurm/merge.sbatch)
#   infer    OUT_DIR/<recording>.csv      (the shards' recordings are disjoint: nothing to merge)
#   train    OUT_DIR/<configuration>.pth  (a --sweep: this shard's configurations, each with its
#                                          .aubsmodel manifest and test metrics beside it)
# Every output is written atomically (a temporary file renamed into place), so a requeued or
# preempted task leaves its previous part or none, never half of one.
# To rerun only some shards, give the whole count: sbatch --array=2,5 --export=ALL,AUBS_SHARDS=N ...
# AUBS names the aubs binary (default: aubs on PATH).
#SBATCH --job-name=aubs-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --output=aubs-%x-%A_%a.log
#SBATCH --requeue
set -euo pipefail
if (( $# < 2 )); then
  echo "usage: sbatch --array=0-(N-1) $0 metrics|lag|infer|train OUT_DIR [OPTIONS...]" >&2
  exit 2
fi
aubs="${AUBS:-aubs}"
command="$1"
out="$2"
shift 2
shard="slurm"
if [[ -n "${AUBS_SHARDS:-}" ]]; then shard="slurm/${AUBS_SHARDS}"; fi
part="$out/part-$((SLURM_ARRAY_TASK_ID + 1))"
mkdir -p "$out"
case "$command" in
  metrics) exec "$aubs" metrics "$@" --shard "$shard" --out "$part.json" ;;
  lag)     exec "$aubs" lag "$@" --shard "$shard" --out "$part.csv" ;;
  infer)   exec "$aubs" infer "$@" --shard "$shard" --out "$out" ;;
  train)   exec "$aubs" train "$@" --shard "$shard" --out "$out" ;;
  *) echo "$0: unknown command '$command' (metrics, lag, infer or train)" >&2; exit 2 ;;
esac

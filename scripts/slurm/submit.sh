#!/bin/bash
# Submits an aubs batch command as an N-task array job and its merge as a job that depends on it
# (docs/slurm.md). Prints the two job ids.
#
#   scripts/slurm/submit.sh N COMMAND OUT_DIR RESULT [OPTIONS...]
#   e.g. scripts/slurm/submit.sh 16 metrics parts all.json --gt gt --pred GRU=pred
#
# sbatch options for both jobs go in SBATCH_* variables (SBATCH_PARTITION, SBATCH_ACCOUNT, ...).
set -euo pipefail
if (( $# < 4 )); then
  echo "usage: $0 N metrics|lag|infer|train OUT_DIR RESULT [OPTIONS...]" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
count="$1" command="$2" out="$3" result="$4"
shift 4
if ! [[ "$count" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N must be a whole number of at least 1, got '$count'" >&2
  exit 2
fi
array=$(sbatch --parsable --array=0-$((count - 1)) "$here/array.sbatch" "$command" "$out" "$@")
echo "array job $array: $count shards of aubs $command into $out"
if [[ "$command" != infer ]]; then
  merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" "$here/merge.sbatch" "$command" "$out" "$count" "$result")
  echo "merge job $merge: $result once every shard has succeeded"
fi

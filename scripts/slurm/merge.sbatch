#!/bin/bash
# Merges the N parts that scripts/slurm/array.sbatch wrote into OUT_DIR (docs/slurm.md); submit it
# with --dependency=afterok:ARRAY_JOB_ID so that it runs once every shard has succeeded.
#
#   sbatch --dependency=afterok:JOB scripts/slurm/merge.sbatch COMMAND OUT_DIR N RESULT [OPTIONS...]
#
# Every part 1..N is named, so a missing shard stops the merge with its file name, exit 2. For a
# training sweep N is the number of configurations: every one must have left its manifest.
#SBATCH --job-name=aubs-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --output=aubs-%x-%j.log
set -euo pipefail
if (( $# < 4 )); then
  echo "usage: sbatch $0 metrics|lag|train OUT_DIR N RESULT [OPTIONS...]" >&2
  exit 2
fi
aubs="${AUBS:-aubs}"
command="$1" out="$2" count="$3" result="$4"
shift 4
parts=()
case "$command" in
  metrics) for ((k = 1; k <= count; ++k)); do parts+=("$out/part-$k.json"); done ;;
  lag)
    # A lag table's shards hold disjoint recordings: the table is the first part's header and
    # every part's rows (grouped by shard, not interleaved as one run orders them). Written beside
    # the result and renamed into place, so that a half table is never left under its name.
    for ((k = 1; k <= count; ++k)); do
      [[ -f "$out/part-$k.csv" ]] || { echo "$0: $out/part-$k.csv is missing (shard $k of $count)" >&2; exit 2; }
      parts+=("$out/part-$k.csv")
    done
    tmp="$(mktemp "$(dirname "$result")/.$(basename "$result").XXXXXX")"
    { head -n 1 "${parts[0]}"; for p in "${parts[@]}"; do tail -n +2 "$p"; done; } > "$tmp"
    chmod 644 "$tmp" && mv -f "$tmp" "$result"
    exit 0 ;;
  train)
    shopt -s nullglob
    parts=("$out"/*.aubsmodel)
    if (( ${#parts[@]} != count )); then
      echo "$0: $out holds ${#parts[@]} trained configurations, expected $count (see the tasks' logs)" >&2
      exit 2
    fi ;;
  *) echo "$0: nothing to merge for '$command'" >&2; exit 2 ;;
esac
exec "$aubs" merge "${parts[@]}" --out "$result" "$@"

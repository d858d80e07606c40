#!/usr/bin/env bash
# Fuzz campaigns: builds the libFuzzer targets (clang, ASan + UBSan, coverage) into build/fuzz and
# runs each over its committed corpus, ONE AT A TIME and at nice 19 (the machine is shared), until
# a budget: min(10,000,000 executions, 30 minutes) per target unless told otherwise. Prints per
# target the executions, exec/s, coverage (edges, features), corpus size and findings; appends the
# same line to build/fuzz/campaigns.tsv.
#   scripts/fuzz.sh                               every target, 10M executions or 30 min each
#   scripts/fuzz.sh --time 300 fuzz_pth fuzz_gltf two targets, 5 minutes (or 10M runs) each
#   scripts/fuzz.sh --runs 100000                 every target, 100k executions
#   scripts/fuzz.sh fuzz_npy -- -only_ascii=1     extra libFuzzer flags after --
#   scripts/fuzz.sh --no-build fuzz_npy           run the binaries as last built
#   scripts/fuzz.sh --nice 0 fuzz_eaf             at another priority (a core of its own)
# The CPU seconds column says how much of the time the fuzzer really ran: on a busy machine a
# 30-minute campaign at nice 19 may get a fraction of a core.
# Findings (crash-*, leak-*, timeout-*, oom-*) land in build/fuzz/findings/<target>/; reproduce one
# with build/fuzz/fuzz/<target> FILE. New inputs go to build/fuzz/scratch/<target>, so the committed
# corpus stays small: minimise into it by hand with
#   build/fuzz/fuzz/<target> -merge=1 fuzz/corpus/<target> build/fuzz/scratch/<target>
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

time_budget=1800
runs_budget=10000000
targets=()
extra=()
build_first=1
niceness=19
while (($#)); do
  case "$1" in
    --time) time_budget="$2"; shift 2 ;;
    --runs) runs_budget="$2"; shift 2 ;;
    --no-build) build_first=0; shift ;;
    --nice) niceness="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,20p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
# One target per fuzz/fuzz_<reader>.cpp (fuzz/CMakeLists.txt builds the same list).
((${#targets[@]})) || mapfile -t targets < <(cd "$root/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')

# The longest input worth trying per format: a header and a few rows or entries, a few frames of a
# JSON export, a small checkpoint or GLB. Larger inputs slow every execution without reaching code
# the small ones do not (the row and entry loops are the same for row 3 and row 3000).
max_len() {
  case "$1" in
    fuzz_openface|fuzz_format_detect|fuzz_eaf|fuzz_pth) echo 20000 ;;  # OpenFace's header alone is ~3 kB
    fuzz_npy) echo 4096 ;;
    *) echo 8192 ;;
  esac
}

"$root/scripts/install-deps.sh"
if ! command -v clang++ >/dev/null; then
  sudo_cmd=""; [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  $sudo_cmd apt-get -o DPkg::Lock::Timeout=600 install -y -qq clang
fi
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
build="$root/build/fuzz"
if [[ ! -f "$build/build.ninja" ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DAUBS_BUILD_GUI=OFF -DAUBS_BUILD_TESTS=OFF -DAUBS_BUILD_BENCH=OFF -DAUBS_BUILD_FUZZERS=ON >/dev/null
fi
((build_first == 0)) || nice -n 19 cmake --build "$build" --target "${targets[@]}"

# Crashes, sanitizer reports, leaks, hangs, memory blow-ups. (slow-unit-* files are not counted:
# libFuzzer writes them for any input that took over 10 s of wall time, which CPU starvation alone
# causes on a shared machine; rerun one to see its real time.)
count_findings() { find "$1" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l; }

summary="$build/campaigns.tsv"
[[ -f "$summary" ]] || printf 'date\ttarget\texecutions\tseconds\tcpu_seconds\texec_per_s\tcov\tft\tcorpus\tfindings\n' >"$summary"
printf '%-22s %12s %8s %8s %8s %7s %7s %7s %s\n' target executions seconds cpu_s exec/s cov ft corpus findings
for t in "${targets[@]}"; do
  corpus="$root/fuzz/corpus/$t" findings="$build/findings/$t" scratch="$build/scratch/$t" log="$build/logs/$t.log"
  mkdir -p "$corpus" "$findings" "$scratch" "$build/logs"
  before=$(count_findings "$findings")
  start=$(date +%s)
  # -rss_limit_mb: a reader that allocates gigabytes for a few kB of input is a finding (the
  # readers refuse files larger than memory before allocating). -timeout: ASan + UBSan make every
  # input slower and nice 19 on a shared machine can starve the fuzzer for seconds (a 10 s limit
  # reported an input that takes 0.1 s), so 30 s per input means a real hang.
  TIMEFORMAT='%U %S'
  { time nice -n "$niceness" "$build/fuzz/$t" -artifact_prefix="$findings/" -print_final_stats=1 -rss_limit_mb=2048 -timeout=30 \
    -max_len="$(max_len "$t")" -runs="$runs_budget" -max_total_time="$time_budget" "${extra[@]}" \
    "$scratch" "$corpus" >"$log" 2>&1 || true; } 2>"$log.cpu"
  cpu=$(awk '{ printf "%.0f", $1 + $2 }' "$log.cpu")
  seconds=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
  new=$(( $(count_findings "$findings") - before ))
  printf '%-22s %12s %8s %8s %8s %7s %7s %7s %s\n' "$t" "${execs:-?}" "$seconds" "${cpu:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$new"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "${execs:-?}" "$seconds" "${cpu:-?}" "${rate:-?}" \
    "${cov:-?}" "${ft:-?}" "${corp:-?}" "$new" >>"$summary"
  ((new == 0)) || grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error)' "$log" | head -5 | sed 's/^/    /' || true
done

#!/usr/bin/env bash
# The headless command line (AUBS_BUILD_GUI=OFF), as a cluster node without a display builds it:
# configures build/headless without the studio, tests or benchmarks, builds `aubs` alone, and
# checks that it links no VTK, MPI, X11 or Qt Gui, that `aubs render` says it is not built in
# (exit 2), and that the rest works (inspect on a bundled file). Cheap after a dev build: ccache
# serves the core objects. Run by CI (.ci/run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
build=build/headless
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAUBS_BUILD_GUI=OFF -DAUBS_BUILD_TESTS=OFF -DAUBS_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --parallel "${AUBS_BUILD_JOBS:-$(nproc)}" --target aubs
aubs="$build/studio/cli/aubs"

fail() { echo "check-headless: $*" >&2; exit 1; }
# The libraries aubs names itself (not what FFmpeg's own dependencies pull in).
needed="$(readelf -d "$aubs" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
if grep -Ei 'vtk|mpi|libX11|Qt6Gui|Qt6Widgets|Qt6Svg|Qt6OpenGL' <<<"$needed"; then
  fail "$aubs links the libraries above, which the headless build must not"
fi
if grep -E '^(VTK_DIR|MPI_C_COMPILER|X11_X11_LIB):' "$build/CMakeCache.txt"; then
  fail "the headless configure looked for VTK, MPI or X11 ($build/CMakeCache.txt, above)"
fi

set +e
out="$("$aubs" render --avatar x.glb --set jawOpen=1 --out /tmp/x.png 2>&1)"
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "aubs render exited $rc, expected 2: $out"
grep -q "not built in" <<<"$out" || fail "aubs render did not say it is not built in: $out"
"$aubs" inspect resources/demo/S07-001.csv >/dev/null || fail "aubs inspect failed on the bundled demo capture"
echo "check-headless: $aubs links no VTK, X11 or Qt Gui; render is not built in (exit 2); inspect works"

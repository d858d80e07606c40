#!/usr/bin/env bash
# Fails when the last ctest run in a build folder (default build/dev) skipped anything: in CI
# (CI=true) every test's requirement (../shared data, OpenGL, a display, a codec) is there, so a
# skip means a test did not run. QtTest's QSKIP leaves the exit code 0, which CTest counts as a
# pass: the skips are read from the tests' own output in CTest's log.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
log="$root/${1:-build/dev}/Testing/Temporary/LastTest.log"
[[ -f "$log" ]] || { echo "check-no-skips: no ctest log at $log" >&2; exit 1; }
# QtTest: "SKIP   : TestClass::function() reason"; CTest itself: "***Skipped" / "Not Run".
skips="$(grep -E '^SKIP +: |\*\*\*Skipped|\*\*\*Not Run' "$log" || true)"
if [[ -n "$skips" ]]; then
  echo "check-no-skips: tests skipped in $log:" >&2
  echo "$skips" >&2
  exit 1
fi
echo "check-no-skips: no test skipped ($(grep -c '^Totals: ' "$log") QtTest executables reported)"

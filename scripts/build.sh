#!/usr/bin/env bash
# Configures and builds aubs-studio into build/<preset> (default: dev). Used by run-demo.sh and
# test.sh; safe to run again (incremental with Ninja and ccache).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-dev}"
shift || true
cd "$root"
# Paths relative to the checkout in ccache's keys: another clone (CI's) reuses this one's objects.
export CCACHE_BASEDIR="$root"
# Debug info would otherwise put the build folder into every key, and no other clone would hit.
export CCACHE_NOHASHDIR=true
if [[ ! -f "build/$preset/build.ninja" ]]; then
  cmake --preset "$preset" >/dev/null
fi
jobs="${AUBS_BUILD_JOBS:-$(nproc)}"
cmake --build "build/$preset" --parallel "$jobs" "$@"
# The dev build's Python module is what `python3 -c "import aubs"` finds: a .pth file in Debian
# python3's user site folder names build/dev/python (docs/python.md; `cmake --install` installs
# it instead). Rewritten on every build, so it always names this checkout.
if [[ "$preset" == dev && -d "build/dev/python/aubs" && -x /usr/bin/python3 ]]; then
  site="$(/usr/bin/python3 -m site --user-site 2>/dev/null || true)"
  if [[ -n "$site" ]] && mkdir -p "$site" 2>/dev/null; then
    echo "$root/build/dev/python" > "$site/aubs-studio.pth"
  fi
fi

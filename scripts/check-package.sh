#!/usr/bin/env bash
# Builds the Debian packages of a build folder (default build/dev: aubs and aubs-studio, see
# cmake/Packaging.cmake), installs them with apt-get (which brings their dependencies), runs the
# installed programs on their bundled files as a user would, and removes them again. Needs root
# (or sudo). Run by CI (.ci/run) on its Debian 12 machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/${1:-build/dev}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
fail() { echo "check-package: $*" >&2; exit 1; }

targets=(aubs)
if grep -q '^AUBS_BUILD_GUI:BOOL=ON' "$build/CMakeCache.txt"; then targets+=(aubs-studio); fi
build_targets=("${targets[@]}")
if [[ -d "$build/python" ]]; then targets+=(python3-aubs); build_targets+=(_aubs); fi
cmake --build "$build" --parallel "${AUBS_BUILD_JOBS:-$(nproc)}" --target "${build_targets[@]}"
rm -f "$build"/aubs_*.deb "$build"/aubs-studio_*.deb "$build"/python3-aubs_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
debs=()
for t in "${targets[@]}"; do
  deb="$(ls "$build/${t}"_*.deb 2>/dev/null | head -1)"
  [[ -n "$deb" ]] || fail "cpack wrote no package for $t"
  debs+=("$deb")
  echo "check-package: $(basename "$deb"): $(dpkg-deb -f "$deb" Depends | cut -c1-200)..."
done

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get install -y -qq -o DPkg::Lock::Timeout=600 --no-install-recommends "${debs[@]}" >/dev/null
trap '$SUDO apt-get remove -y -qq -o DPkg::Lock::Timeout=600 "${targets[@]}" >/dev/null || true' EXIT

# Outputs are captured before they are searched: with pipefail, aubs's own exit code (2 for the
# unknown command) or grep -q closing the pipe early would fail the pipeline.
out="$(/usr/bin/aubs --version)"
[[ "$out" == "aubs "* ]] || fail "/usr/bin/aubs --version: $out"
if [[ " ${targets[*]} " == *" aubs-studio "* ]]; then
  capture=/usr/share/aubs-studio/demo/S07-001.csv
  [[ -f /usr/share/aubs-studio/avatars/ict_arkit_head.glb ]] || fail "the package installed no avatar"
else
  capture="$root/resources/demo/S07-001.csv"
fi
out="$(/usr/bin/aubs inspect "$capture")"
[[ "$out" == *livelinkface* ]] || fail "/usr/bin/aubs inspect $capture: $out"
out="$(LANG=ja_JP.UTF-8 /usr/bin/aubs frobnicate 2>&1 || true)"
[[ "$out" == *"不明なコマンド"* ]] || fail "/usr/bin/aubs does not follow LANG=ja_JP.UTF-8: $out"
if [[ " ${targets[*]} " == *" aubs-studio "* ]]; then
  shot="$(mktemp --suffix=.png)"
  # From an empty folder, so that nothing but the installed files can be found beside it.
  (cd "$(mktemp -d)" && xvfb-run -a -s "-screen 0 1920x1080x24" /usr/bin/aubs-studio --demo --size 1280x800 --screenshot "$shot")
  [[ -s "$shot" ]] || fail "the installed aubs-studio wrote no screenshot"
  echo "check-package: the installed studio opened its demo ($shot)"
fi
if [[ " ${targets[*]} " == *" python3-aubs "* ]]; then
  # -s: without the user site folder, whose .pth names the build tree (scripts/build.sh).
  out="$(cd "$(mktemp -d)" && /usr/bin/python3 -s -c "import aubs; print(aubs.__file__); print(len(aubs.read('$capture')))")"
  [[ "$out" == /usr/lib/python3*"/aubs/__init__.py"* ]] || fail "the installed module is not the one imported: $out"
  echo "check-package: the installed python3-aubs reads the capture ($(tail -1 <<<"$out") frames)"
fi
echo "check-package: ${debs[*]##*/} install and run"

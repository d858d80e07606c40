#!/usr/bin/env bash
# Installs the Debian 12 packages aubs-studio needs to build, test and run, and only those that
# are missing: safe to run again. Needs root (or sudo) only when something is missing.
set -euo pipefail

# Build and runtime libraries.
BUILD_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-svg-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqcustomplot-dev
  libvtk9-dev libopencv-dev libeigen3-dev libtinygltf-dev nlohmann-json3-dev libminizip-dev zlib1g-dev
  libgl1-mesa-dri
  libavformat-dev libavcodec-dev libswresample-dev libavutil-dev libebur128-dev
  qt6-multimedia-dev libsoundtouch-dev
  qt6-qpa-plugins
  # CJK glyphs for the Japanese interface (without one, every kanji is an empty box).
  fonts-noto-cjk
  # Qt's own strings (--help's "Usage:", dialog buttons) in the interface language.
  qt6-translations-l10n
  # The aubs Python module (python/).
  python3-dev pybind11-dev python3-numpy
)
# For tests and screenshots in a virtual X display.
TEST_PACKAGES=(xvfb xauth)
# Sound tests: a private PulseAudio the tests start themselves (tests/sound_server.h), speech made
# by espeak-ng, measured by sox and muxed by ffmpeg.
TEST_PACKAGES+=(pulseaudio pulseaudio-utils espeak-ng sox ffmpeg)
# tests/cluster: a real single-node Slurm started by test_slurm.
TEST_PACKAGES+=(slurm-wlm munge)
# python/tests: the module against SciPy and pandas.
TEST_PACKAGES+=(python3-pytest python3-scipy python3-pandas)

wanted=("${BUILD_PACKAGES[@]}")
if [[ "${1:-}" == "--with-test-tools" ]]; then
  wanted+=("${TEST_PACKAGES[@]}")
fi

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if (( ${#missing[@]} == 0 )); then
  exit 0
fi

echo "aubs-studio: installing missing Debian packages: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
$SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"

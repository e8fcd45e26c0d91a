#!/usr/bin/env bash
# KJO Sim developer entry point. On a fresh Debian 12 machine (as root, or with sudo):
#   bash tools/dev.sh gui    install what is missing, build, start the GUI on the default scenario
#   bash tools/dev.sh test   install what is missing, build, run the whole test suite (what CI runs)
#   bash tools/dev.sh build  install and build only
# Dependencies come from Debian packages only; nothing is downloaded from anywhere else.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="build/default"

packages=(
  cmake make g++ pkg-config
  qt6-base-dev qt6-charts-dev libgl-dev libxkbcommon-dev
  libeigen3-dev nlohmann-json3-dev libcli11-dev catch2
  fonts-dejavu-core
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  echo "dev.sh: installing ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {
  cmake --preset default >/dev/null
  cmake --build --preset default
}

case "${1:-}" in
  build)
    install_missing
    build
    ;;
  test)
    install_missing
    build
    ctest --preset default -j2
    ;;
  gui)
    install_missing
    build
    exec "$build_dir/app/kjosim" "${@:2}"
    ;;
  *)
    echo "usage: bash tools/dev.sh gui|test|build" >&2
    exit 2
    ;;
esac

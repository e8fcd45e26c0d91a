#!/usr/bin/env bash
# KJO Sim developer entry point. On a fresh Debian 12 machine (as root, or with sudo):
#   bash tools/dev.sh gui    install what is missing, build, start the GUI on the default scenario
#   bash tools/dev.sh test   install what is missing, build, run the whole test suite (what CI runs)
#   bash tools/dev.sh build  install and build only
#   bash tools/dev.sh fuzz [SECONDS]   run each libFuzzer parser target (default 60 s each)
#   bash tools/dev.sh package  build the Debian package build/default/kjosim_<version>_amd64.deb
# `test` runs, in order: the Release suite; the suite again under AddressSanitizer +
# UndefinedBehaviorSanitizer (without the tests labelled long_numerics: the paper's long runs and
# the GUI/CLI agreement, minutes at -O0 over code the rest of the suite already runs under the
# sanitizers); the threaded tests under ThreadSanitizer; every fuzz target for
# KJOSIM_FUZZ_SECONDS (default 30) seconds. Each stage prints its wall time.
# Dependencies come from Debian packages only; nothing is downloaded from anywhere else.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="build/default"

packages=(
  cmake make g++ pkg-config
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libgl-dev libxkbcommon-dev
  libeigen3-dev nlohmann-json3-dev libcli11-dev catch2
  fonts-dejavu-core
  gnuplot-nox python3
  librsvg2-bin
)
# Only for `test` and `fuzz`: the sanitizer and fuzzing toolchain.
check_packages=(clang libclang-rt-14-dev)
# Only for `package` and its check: CPack's dpkg-shlibdeps, and the package's checkers.
package_packages=(dpkg-dev lintian desktop-file-utils appstream file man-db)

install_missing() {
  local missing=()
  for p in "${packages[@]}" "$@"; do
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

stage() {  # stage NAME COMMAND...: runs and reports the wall time
  local name="$1" start
  shift
  start=$(date +%s)
  echo "== dev.sh: $name"
  "$@"
  echo "== dev.sh: $name done in $(($(date +%s) - start)) s"
}

sanitized_suite() {
  cmake --preset debug >/dev/null
  cmake --build --preset debug
  ctest --preset debug -j2
}

thread_suite() {
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ctest --preset tsan -j2 -L tsan
}

fuzz_all() {
  local seconds="$1"
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
  for target in profile trajectory session csv; do
    # Work on a copy of the seed corpus; new findings land in build/fuzz/findings/<target>.
    local corpus="build/fuzz/corpus/$target" findings="build/fuzz/findings/$target"
    rm -rf "$corpus" && mkdir -p "$corpus" "$findings"
    cp tests/fuzz/corpus/"$target"/* "$corpus"/
    echo "fuzz_$target: ${seconds} s"
    "build/fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=8192 \
      -dict=tests/fuzz/json.dict -artifact_prefix="$findings/" -print_final_stats=1 \
      "$corpus" 2>&1 | grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)|ERROR|SUMMARY" || true
    if compgen -G "$findings/*" >/dev/null; then
      echo "fuzz_$target found a failing input in $findings: copy it to tests/fuzz/crashes/$target/" >&2
      return 1
    fi
  done
}

package() {  # the Debian package from the Release build (docs/packaging.md)
  build
  rm -f "$build_dir"/kjosim_*.deb
  (cd "$build_dir" && cpack -G DEB)
  ls -l "$build_dir"/kjosim_*_amd64.deb
}

case "${1:-}" in
  build)
    install_missing
    build
    ;;
  test)
    install_missing "${check_packages[@]}"
    stage "Release build" build
    stage "Release tests" ctest --preset default -j2
    stage "AddressSanitizer + UndefinedBehaviorSanitizer suite" sanitized_suite
    stage "ThreadSanitizer suite" thread_suite
    stage "fuzzing" fuzz_all "${KJOSIM_FUZZ_SECONDS:-30}"
    stage "Slurm + GNU Parallel cluster" bash tools/cluster-check.sh "$build_dir/app/kjosim-cli"
    install_missing "${package_packages[@]}" && stage "Debian package: build, lintian, install, run, remove" bash tools/package-check.sh "$build_dir"
    ;;
  fuzz)
    install_missing "${check_packages[@]}"
    fuzz_all "${2:-60}"
    ;;
  package)
    install_missing "${package_packages[@]}"
    package
    ;;
  gui)
    install_missing
    build
    exec "$build_dir/app/kjosim" "${@:2}"
    ;;
  *)
    echo "usage: bash tools/dev.sh gui|test|build|package|fuzz [SECONDS]" >&2
    exit 2
    ;;
esac

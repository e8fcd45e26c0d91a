#!/usr/bin/env bash
# KJO Sim developer entry point. On a fresh Debian 12 machine (as root, or with sudo):
#   bash tools/dev.sh gui    install what is missing, build, start the GUI on the default scenario
#   bash tools/dev.sh test   install what is missing, build, run the whole test suite (what CI runs)
#   bash tools/dev.sh build  install and build only
#   bash tools/dev.sh fuzz [SECONDS]   build and run each libFuzzer target (default 60 s each)
#   bash tools/dev.sh package  build the Debian package build/default/kjosim_<version>_amd64.deb
# `test` runs these stages in order, each a `stage` line below (build only what the stage runs):
#   Release build      everything (app, CLI, tests, benchmarks), g++ -O3
#   Release tests      every ctest entry
#   cluster            tools/cluster-check.sh: a real one-node Slurm cluster and GNU Parallel run
#                      a sharded study; merged = the local study, byte for byte (docs/cluster.md)
#   package            tools/package-check.sh: the .deb built, lintian, installed with apt-get,
#                      run from outside the tree, removed, nothing left (docs/packaging.md)
#   sanitizer build    one clang build (-O1, line tables only, lld, asserts on): the test
#                      executables with AddressSanitizer + UndefinedBehaviorSanitizer and, from
#                      the same engine library, the libFuzzer parser targets (preset `debug`);
#                      not the executables of the tests labelled long_numerics (the paper's long
#                      runs and the GUI/CLI agreement: minutes under ASan over code the rest of
#                      the suite already runs there), nor the GUI app only those tests start
#   sanitizer tests    every ctest entry but those labelled long_numerics and layout_variants
#                      (the layout tests in German, pseudo and at 150/200 % and the untranslated-
#                      word walk: geometry and words over the code ui.layout runs there already)
#   fuzzing            each target (the parsers, the emitted scripts' quoting) for
#                      KJOSIM_FUZZ_SECONDS (default 30) seconds from its
#                      seed corpus, two at a time (one per core)
#   ThreadSanitizer    clang -O1 (preset `tsan`): only kjosim_ui_thread_tests (the engine, the
#                      UI library and the test sources of the rooms labelled tsan), and runs
#                      those rooms
# Each stage prints its wall time and the CPU time (user + sys) of everything it ran.
# Dependencies come from Debian packages only; nothing is downloaded from anywhere else.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build_dir="build/default"
# ccache (CMakeLists.txt uses it when installed): paths relative to this checkout and no hash
# of the build folder, so a second clone (CI's, a worktree) reuses what this machine compiled.
export CCACHE_BASEDIR="$here" CCACHE_NOHASHDIR=1
# rcc writes each resource file's mtime into qrc_*.cpp; a fresh clone's files are all new, so
# without a fixed date that object would never come from the cache (the resources never read it).
export QT_RCC_SOURCE_DATE_OVERRIDE=1

packages=(
  cmake make g++ pkg-config ccache
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libgl-dev libxkbcommon-dev
  qt6-l10n-tools qt6-translations-l10n
  libeigen3-dev nlohmann-json3-dev libcli11-dev catch2
  fonts-dejavu-core
  gnuplot-nox python3
  librsvg2-bin
  libnlopt-cxx-dev libssl-dev
  poppler-utils
)
# Only for `test` and `fuzz`: the sanitizer and fuzzing toolchain (clang, its sanitizer runtimes,
# the lld linker, and llvm for llvm-symbolizer: file:line in sanitizer reports).
check_packages=(clang libclang-rt-14-dev lld llvm)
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

stage() {  # stage NAME COMMAND...: runs it and reports its wall time and CPU time
  local name="$1"
  shift
  echo "== dev.sh: $name"
  local TIMEFORMAT="== dev.sh: $name done in %0R s (CPU: %0U s user + %0S s sys)"
  time "$@"
}

sanitizer_build() {  # the ASan + UBSan test executables and the fuzz targets: one configure
  cmake --preset debug >/dev/null
  cmake --build --preset debug
}

thread_suite() {
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ctest --preset tsan -j2 -L tsan
}

fuzz_one() {  # fuzz_one TARGET SECONDS: fuzz from a copy of the seed corpus, output in its log
  local target="$1" seconds="$2"
  local corpus="build/debug/fuzz/corpus/$target" findings="build/debug/fuzz/findings/$target"
  rm -rf "$corpus" "$findings" && mkdir -p "$corpus" "$findings"
  cp tests/fuzz/corpus/"$target"/* "$corpus"/
  local dict=tests/fuzz/json.dict
  if [ -f "tests/fuzz/$target.dict" ]; then dict="tests/fuzz/$target.dict"; fi
  "build/debug/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=8192 \
    -dict="$dict" -artifact_prefix="$findings/" -print_final_stats=1 \
    "$corpus" >"build/debug/fuzz/$target.log" 2>&1 || true
}

fuzz_all() {  # fuzz_all SECONDS: every target, two at a time (one per core)
  local seconds="$1" failed=0
  cmake --preset debug >/dev/null
  cmake --build --preset debug --target fuzz_profile fuzz_trajectory fuzz_session fuzz_protocol fuzz_csv fuzz_motion fuzz_recording fuzz_emit
  mkdir -p build/debug/fuzz
  for pair in "profile trajectory" "session protocol" "csv motion" "recording emit"; do
    for target in $pair; do fuzz_one "$target" "$seconds" & done
    wait
  done
  for target in profile trajectory session protocol csv motion recording emit; do
    echo "fuzz_$target: ${seconds} s"
    grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)|ERROR|SUMMARY" \
      "build/debug/fuzz/$target.log" || true
    # New findings land in build/debug/fuzz/findings/<target>.
    if compgen -G "build/debug/fuzz/findings/$target/*" >/dev/null; then
      echo "fuzz_$target found a failing input in build/debug/fuzz/findings/$target:" \
        "copy it to tests/fuzz/crashes/$target/" >&2
      failed=1
    elif ! grep -q "^Done " "build/debug/fuzz/$target.log"; then
      echo "fuzz_$target did not run to its end: see build/debug/fuzz/$target.log" >&2
      failed=1
    fi
  done
  return "$failed"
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
    stage "Slurm + GNU Parallel cluster" bash tools/cluster-check.sh "$build_dir/app/kjosim-cli"
    install_missing "${package_packages[@]}"
    stage "Debian package: build, lintian, install, run, remove" bash tools/package-check.sh "$build_dir"
    stage "sanitizer build (ASan + UBSan tests, fuzz targets)" sanitizer_build
    stage "ASan + UBSan tests" ctest --preset debug -j2
    stage "fuzzing" fuzz_all "${KJOSIM_FUZZ_SECONDS:-30}"
    stage "ThreadSanitizer suite" thread_suite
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

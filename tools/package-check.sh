#!/usr/bin/env bash
# The Debian package, checked the way a clinic's IT would meet it (issue 16):
#   1. build it (cpack -G DEB in the Release build folder, which `dev.sh test` has just built);
#   2. lintian: no errors (the warnings are listed and judged in docs/packaging.md);
#   3. desktop-file-validate and appstreamcli validate on the installed files;
#   4. apt-get install ./kjosim_*.deb (so its dependencies resolve);
#   5. from a folder outside the source tree, with a private HOME: kjosim-cli run, profiles
#      (the installed folder, found relative to the executable), validate
#      /usr/share/kjosim/profiles/*.json, and the GUI offscreen with --autostart --quit-after;
#   6. remove the package and check that every file `dpkg -L` listed is gone.
# Needs root (it installs into /usr). Usage: bash tools/package-check.sh [BUILD_DIR]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$(cd "${1:-$here/build/default}" && pwd)"
apt_opts=(-y -q -o DPkg::Lock::Timeout=300)  # other apt users on the machine: wait, don't fail
fail() { echo "package-check: FAILED: $*" >&2; exit 1; }
step() { echo "-- package-check: $*"; }

if [ "$(id -u)" -ne 0 ]; then fail "run as root (it installs the package)"; fi
if dpkg-query -W -f='${Status}' kjosim 2>/dev/null | grep -q "install ok installed"; then
  fail "a kjosim package is already installed; remove it first (apt-get remove kjosim)"
fi

step "building the package in $build_dir"
cmake --build "$build_dir" -j2 >/dev/null
rm -f "$build_dir"/kjosim_*.deb
(cd "$build_dir" && cpack -G DEB >/dev/null)
deb=("$build_dir"/kjosim_*_amd64.deb)
[ -f "${deb[0]}" ] || fail "cpack wrote no kjosim_*_amd64.deb"
deb="${deb[0]}"
step "$(basename "$deb"): $(du -h "$deb" | cut -f1)"
dpkg-deb --field "$deb" Package Version Architecture Section Maintainer Depends

step "lintian (errors fail; warnings are judged in docs/packaging.md)"
lintian --fail-on error --display-info "$deb" || fail "lintian reported errors"

work="$(mktemp -d /tmp/kjosim-package-check-XXXXXX)"
trap 'apt-get remove "${apt_opts[@]}" kjosim >/dev/null 2>&1 || true; rm -rf "$work"' EXIT

step "apt-get install $deb"
DEBIAN_FRONTEND=noninteractive apt-get install "${apt_opts[@]}" "$deb" >"$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; fail "apt-get install"; }
dpkg -L kjosim >"$work/files.txt"

step "desktop-file-validate and appstreamcli validate"
desktop-file-validate /usr/share/applications/kjosim.desktop
appstreamcli validate --no-net /usr/share/metainfo/kjosim.metainfo.xml
for size in 16 22 24 32 48 64 128 256; do
  file "/usr/share/icons/hicolor/${size}x${size}/apps/kjosim.png" |
    grep -q "PNG image data, $size x $size" || fail "icon ${size}x${size}"
done
[ -f /usr/share/icons/hicolor/scalable/apps/kjosim.svg ] || fail "scalable icon"
man -w kjosim kjosim-cli >/dev/null || fail "man pages"

# Outside the source tree, nothing from the build: a fresh HOME, no KJOSIM_* variables, /usr/bin.
cd "$work"
run_env=(env -i HOME="$work/home" PATH=/usr/bin:/bin LANG=C.UTF-8)
mkdir -p "$work/home"
step "kjosim-cli run (in $work)"
"${run_env[@]}" kjosim-cli run --duration 2 --out run.csv >metrics.json
grep -q '"verdict"' metrics.json || fail "kjosim-cli run printed no metrics"
[ "$(wc -l <run.csv)" -eq 2002 ] || fail "run.csv has $(wc -l <run.csv) lines, not 2002"
step "kjosim-cli profiles"
"${run_env[@]}" kjosim-cli profiles | tee profiles.txt
grep -q "^bundled: /usr/share/kjosim/profiles (installed: /usr/share/kjosim)" profiles.txt ||
  fail "the bundled profiles were not found in /usr/share/kjosim"
[ "$(grep -c " bundled " profiles.txt)" -eq "$(ls /usr/share/kjosim/profiles/*.json | wc -l)" ] ||
  fail "not every installed profile is listed"
step "kjosim-cli validate /usr/share/kjosim/profiles/*.json"
"${run_env[@]}" kjosim-cli validate /usr/share/kjosim/profiles/*.json
"${run_env[@]}" kjosim-cli run --profile spastic-adult --duration 1 \
  --trajectory /usr/share/kjosim/profiles/trajectories/seated-extension.json >/dev/null
step "kjosim offscreen: --autostart --quit-after"
"${run_env[@]}" QT_QPA_PLATFORM=offscreen kjosim --autostart --speed max --duration 2 \
  --quit-at-end --quit-after 60 >gui.json
cat gui.json
grep -q '"state":"Finished"' gui.json || fail "the GUI run did not finish"
step "kjosim --help without a display"
"${run_env[@]}" kjosim --help | grep -q -- "--quit-after" || fail "kjosim --help"
cd /

step "apt-get remove kjosim"
DEBIAN_FRONTEND=noninteractive apt-get remove "${apt_opts[@]}" kjosim >/dev/null
left=0
while IFS= read -r path; do
  if [ -d "$path" ]; then
    # A folder may stay only if another package owns it too (e.g. /usr/share/man/man1).
    if ! dpkg-query -S "$path" >/dev/null 2>&1 && [ "$path" != "/." ]; then
      echo "left behind: folder $path" >&2
      left=1
    fi
  elif [ -e "$path" ] || [ -L "$path" ]; then
    echo "left behind: $path" >&2
    left=1
  fi
done <"$work/files.txt"
[ "$left" -eq 0 ] || fail "files of the package remain after apt-get remove"
step "ok: $(wc -l <"$work/files.txt") paths (files and folders) installed, all removed"

#!/usr/bin/env bash
# The clinic report's page PNGs in docs/screenshots (README "Clinic report"), from the real
# programs: kjosim --report (headless) on three sessions -- the default scenario, the
# spasm-episodes profile for 30 s (its first spasm is at 21 s) with an ITSMC comparison, and the
# seated extension with the bundled rehearsal (kjosim-cli study) -- and on the tuned session of
# `kjosim-cli tune` with its tuned.report.json (only the tuning section's pages are kept), and
# the seated extension from the rest angle (Start = approach: the band on the exercise preview
# and on every chart; the pages from the preview to the charts are kept).
# pdftoppm -png -r 70: one PNG per page. Builds nothing: run it after a build.
#   bash tools/report-screenshots.sh [BUILD_DIR]        (default build/default)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
build="${1:-build/default}"
gui="$root/$build/app/kjosim"
cli="$root/$build/app/kjosim-cli"
out="$root/docs/screenshots"
for exe in "$gui" "$cli"; do [ -x "$exe" ] || { echo "no $exe: build first" >&2; exit 2; }; done
command -v pdftoppm >/dev/null || { echo "needs pdftoppm (apt-get install poppler-utils)" >&2; exit 2; }
work="$(mktemp -d /tmp/kjosim-clinic.XXXXXX)"
trap 'rm -rf "$work"' EXIT
export KJOSIM_PROFILES_DIR="$root/profiles" XDG_CONFIG_HOME="$work/config" \
  XDG_CACHE_HOME="$work/cache" XDG_DATA_HOME="$work/data"
cd "$work"
mkdir trajectories
cp "$root/profiles/trajectories/paper-sinusoid.json" "$root/profiles/trajectories/seated-extension.json" trajectories/
session() {  # NAME PROFILE TRAJECTORY RUN
  printf '{\n  "kind": "session",\n  "version": 1,\n  "profile": "%s",\n  "trajectory": "trajectories/%s",\n  "run": %s\n}\n' \
    "$2" "$3" "$4" >"$1.json"
}
session default reference-adult paper-sinusoid.json '{ "duration_s": 20 }'
session spasm-episodes spasm-episodes paper-sinusoid.json '{ "duration_s": 30 }'
session approach reference-adult seated-extension.json \
  '{ "duration_s": 20.0, "start": "approach", "approach_s": 3.0 }'
session seated-extension reference-adult seated-extension.json \
  '{ "duration_s": 20.0, "dt_s": 0.001, "theta0_deg": 90.0 }'
"$cli" study "$root/profiles/studies/seated-extension-rehearsal.json" --out rehearsal >/dev/null
"$cli" tune --session default.json --budget 60 --out tuned.json >/dev/null || [ $? -eq 4 ]  # 4: target missed, kept
"$gui" --session default.json --report report-default.pdf
"$gui" --session spasm-episodes.json --compare itsmc --report report-spasm-compare.pdf
"$gui" --session seated-extension.json --study rehearsal --report report-rehearsal.pdf
"$gui" --session tuned.json --tune-report tuned.report.json --report report-tuning.pdf
"$gui" --session approach.json --report report-approach.pdf
rm -f "$out"/report-*.png
for name in report-default report-spasm-compare report-rehearsal; do
  pdftoppm -png -r 70 "$name.pdf" "$out/$name"
done
# The tuning report: the pages from the tuning section's heading to the appendix.
first="$(for p in $(seq 1 "$(pdfinfo report-tuning.pdf | awk '/^Pages:/ {print $2}')"); do
  pdftotext -f "$p" -l "$p" report-tuning.pdf - | grep -q "Tuning of the controller" && echo "$p" && break
done)"
last="$(for p in $(seq "$first" 99); do
  pdftotext -f "$p" -l "$p" report-tuning.pdf - | grep -q "Appendix: the session file" && echo "$((p - 1))" && break
done)"
pdftoppm -png -r 70 -f "$first" -l "$last" report-tuning.pdf "$out/report-tuning"
# The approach: the pages from the exercise preview to the end of the charts.
pages() { seq 1 "$(pdfinfo "$1" | awk '/^Pages:/ {print $2}')"; }
first="$(for p in $(pages report-approach.pdf); do
  pdftotext -f "$p" -l "$p" report-approach.pdf - | grep -q "Preview of θd" && echo "$p" && break
done)"
last="$(for p in $(pages report-approach.pdf); do
  pdftotext -f "$p" -l "$p" report-approach.pdf - | grep -q "^Metrics$" && echo "$p" && break
done)"
pdftoppm -png -r 70 -f "$first" -l "$last" report-approach.pdf "$out/report-approach"
ls "$out"/report-*.png

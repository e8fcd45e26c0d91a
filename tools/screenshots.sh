#!/usr/bin/env bash
# Takes the README/docs screenshots from the real application under Xvfb, at the three sizes the
# GUI is checked at (1024x700 is the smallest supported). Builds nothing: run it after a build.
#   bash tools/screenshots.sh [BUILD_DIR] [DISPLAY_NUMBER]     (default build/default, :97)
# Writes docs/screenshots/main-1024x700.png, main-1280x800.png, main-1920x1080.png (the default
# scenario run to its end at max speed, then compared with ITSMC), clinical-{en,de}-1024x700.png
# and -1920x1080.png (the clinical view in English and German), compare-1024x700.png (the
# Compare tab, two comparisons) and designer-1024x700.png (the trajectory designer with a broken
# limit). Needs Xvfb and ImageMagick's import. Fresh settings (XDG_CONFIG_HOME) for every shot.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/default}"
disp="${2:-97}"
app="$build/app/kjosim"
out="docs/screenshots"
[ -x "$app" ] || { echo "no $app: build first (cmake --build $build)" >&2; exit 2; }
command -v Xvfb >/dev/null && command -v import >/dev/null ||
  { echo "needs Xvfb and ImageMagick (apt-get install xvfb imagemagick)" >&2; exit 2; }
mkdir -p "$out"
settings="$(mktemp -d)"
trap 'rm -rf "$settings"; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null || true' EXIT

# shot SIZE FILE WAIT_S ARGS...: a fresh Xvfb of that size, the app, a screenshot after WAIT_S.
shot() {
  local size="$1" file="$2" wait_s="$3"; shift 3
  Xvfb ":$disp" -screen 0 "${size}x24" -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
  rm -rf "${settings:?}"/*
  XDG_CONFIG_HOME="$settings" DISPLAY=":$disp" "$app" "$@" --quit-after "$((wait_s + 3))" \
    >/dev/null 2>&1 &
  local pid=$!
  sleep "$wait_s"
  DISPLAY=":$disp" import -window root "$out/$file"
  wait "$pid" || true
  kill "$xvfb" 2>/dev/null || true
  wait "$xvfb" 2>/dev/null || true
  xvfb=""
  echo "wrote $out/$file ($size)"
}

for size in 1024x700 1280x800 1920x1080; do
  shot "$size" "main-$size.png" 8 --autostart --speed max --compare itsmc
done
# The clinical view (a first start's) in English and in German, the default run at its end.
for size in 1024x700 1920x1080; do
  shot "$size" "clinical-en-$size.png" 8 --autostart --speed max --language en
  shot "$size" "clinical-de-$size.png" 8 --autostart --speed max --language de
done
shot 1024x700 compare-1024x700.png 8 --autostart --speed max --compare itsmc,ffoasmc:sign \
  --tab compare
shot 1024x700 designer-1024x700.png 5 --trajectory docs/screenshots/fast-return.json \
  --tab exercise

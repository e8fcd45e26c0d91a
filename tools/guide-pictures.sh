#!/usr/bin/env bash
# Takes the built-in guide's pictures (resources/guide/.../img/) from the real application under
# Xvfb at 1024x700, in one language, driven by the keys a user presses (xdotool). Builds nothing:
# run it after a build.
#   bash tools/guide-pictures.sh LANGUAGE [BUILD_DIR] [DISPLAY_NUMBER]   (en or de; build/default, :95)
# Writes first-run, patient, exercise, rehearse, tune and report.png: English into
# resources/guide/img/, another language into resources/guide/LANGUAGE/img/. Each is reduced to
# 820 px wide and 256 colours (the guide is compiled into the program). Needs Xvfb, openbox,
# xdotool, ImageMagick and poppler-utils. Fresh settings (XDG_CONFIG_HOME) for every picture.
set -euo pipefail
cd "$(dirname "$0")/.."
lang="${1:?usage: guide-pictures.sh en|de [BUILD_DIR] [DISPLAY]}"
build="${2:-build/default}"
disp="${3:-95}"
app="$build/app/kjosim"
[ -x "$app" ] || { echo "no $app: build first (cmake --build $build)" >&2; exit 2; }
for tool in Xvfb openbox xdotool import convert pdftoppm; do
  command -v "$tool" >/dev/null || { echo "needs $tool" >&2; exit 2; }
done
if [ "$lang" = en ]; then out=resources/guide/img; else out="resources/guide/$lang/img"; fi
mkdir -p "$out"
work="$(mktemp -d)"
xvfb="" wm="" pid=""
cleanup() {
  for p in $pid $wm $xvfb; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

# reduce SHOT NAME: the guide's size and colours.
reduce() {
  convert "$1" -resize 820x -strip -dither None -colors 255 "PNG8:$out/$2.png"
  echo "wrote $out/$2.png"
}

# picture NAME KEYS ARGS...: a fresh Xvfb, a window manager and the app; after it has settled the
# KEYS (xdotool words, "sleep:S" waits S seconds) are pressed, then the screen is taken.
picture() {
  local name="$1" keys="$2"; shift 2
  Xvfb ":$disp" -screen 0 1024x700x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
  DISPLAY=":$disp" openbox >/dev/null 2>&1 &
  wm=$!
  sleep 1
  rm -rf "$work/settings" "$work/user"
  mkdir -p "$work/settings" "$work/user"
  XDG_CONFIG_HOME="$work/settings" KJOSIM_USER_DIR="$work/user" DISPLAY=":$disp" \
    "$app" --language "$lang" "$@" >"$work/app.log" 2>&1 &
  pid=$!
  sleep 5
  DISPLAY=":$disp" xdotool search --sync --onlyvisible --class kjosim windowactivate --sync \
    >/dev/null 2>&1 || true
  # The window fills the screen (the smallest supported size).
  DISPLAY=":$disp" xdotool key super+Up >/dev/null 2>&1 || true
  for k in $keys; do
    case "$k" in
      sleep:*) sleep "${k#sleep:}" ;;
      *) DISPLAY=":$disp" xdotool key --delay 120 "$k"; sleep 0.3 ;;
    esac
  done
  sleep 1
  DISPLAY=":$disp" import -window root "$work/$name.png"
  reduce "$work/$name.png" "$name"
  kill "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  kill "$wm" "$xvfb" 2>/dev/null || true
  wait "$wm" "$xvfb" 2>/dev/null || true
  pid="" wm="" xvfb=""
}

# The first run: the default scenario run to its end at full speed, in the clinical view.
picture first-run "sleep:6" --autostart --speed max
picture patient "alt+1"
picture exercise "alt+2"
picture rehearse "alt+6"
# Tune for this patient: the run first, then the Controller tab (Alt+3 shows the engineering view)
# and the button, the tab's first control after the tab bar (Tab, Space).
picture tune "sleep:6 alt+3 sleep:1 Tab space sleep:1" --autostart --speed max
# The report's first page, written headless as a user's --report does.
# The default scenario as a session file (the reference adult, the paper's sinusoid, 20 s).
mkdir -p "$work/trajectories"
cp profiles/trajectories/paper-sinusoid.json "$work/trajectories/"
printf '{\n  "kind": "session",\n  "version": 1,\n  "profile": "reference-adult",\n  "trajectory": "trajectories/paper-sinusoid.json",\n  "run": { "duration_s": 20 }\n}\n' \
  >"$work/default.json"
KJOSIM_PROFILES_DIR="$PWD/profiles" QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME="$work/settings" \
  "$app" --language "$lang" --session "$work/default.json" --report "$work/report.pdf" >/dev/null
pdftoppm -png -r 90 -f 1 -l 1 "$work/report.pdf" "$work/report"
reduce "$(ls "$work"/report*.png | head -1)" report

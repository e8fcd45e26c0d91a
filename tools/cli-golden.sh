#!/usr/bin/env bash
# Writes the outputs of a fixed set of kjosim-cli commands to OUTDIR, so that a refactoring can
# show them byte-identical before and after: `tools/cli-golden.sh CLI OUTDIR`, then
# `diff -r OLD NEW`. Every command is deterministic (fixed seeds, --jobs fixed); the folder names
# written to files and messages are replaced by OUT and REPO, wall-clock times by WALL,
# so two checkouts compare equal.
set -uo pipefail
cli=$(realpath "$1"); out=$2
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"; out=$(realpath "$out")
cd "$here/profiles"
n=0
run() { # NAME ARGS...: stdout, stderr (paths made relative) and exit code of one command
  local name=$1; shift
  "$cli" "$@" >"$out/$name.out" 2>"$out/$name.err"; echo $? >"$out/$name.rc"
  sed -i "s#$out#OUT#g; s#$here#REPO#g" "$out/$name.out" "$out/$name.err"
  n=$((n + 1))
}
run schema schema
run profiles profiles
run paper-claims paper --claims
for c in ffoasmc itsmc ismc pd sta; do
  run "run-$c" run --profile reference-adult --trajectory trajectories/seated-extension.json \
    --controller "$c" --duration 6 --out "$out/run-$c.csv"
done
run run-device run --profile spastic-adult --trajectory trajectories/paper-sinusoid.json \
  --device typical --start approach --duration 8 --set k=3 rho=2 --out "$out/run-device.csv"
# A session with external_torque (pushes held until the next row), and one that breaks its rules.
traj="$here/profiles/trajectories/seated-extension.json"
printf '{"kind": "session", "profile": "reference-adult", "trajectory": "%s", "run": {"duration_s": 4}, "external_torque": [[0.5, 8], [1.2, 0], [2.0004, -5.5], [2.6, 0]]}' \
  "$traj" >"$out/pushed-session.json"
run run-pushed run --session "$out/pushed-session.json" --out "$out/run-pushed.csv"
printf '{"kind": "session", "profile": "reference-adult", "trajectory": "%s", "run": {"duration_s": 4}, "external_torque": [[1, 8], [0.5, 0], [5, 1], [2, 400]]}' \
  "$traj" >"$out/bad-pushes.json"
run validate-bad-pushes validate "$out/bad-pushes.json"
run run-bad-set run --set nonsense=1
run run-bad-profile run --profile /nonexistent.json
run validate-all validate reference-adult.json spastic-adult.json trajectories/seated-extension.json studies/seated-extension-rehearsal.json
printf '{"kind": "profile", "version": 1, "name": 3}' >"$out/bad-profile.json"
run validate-bad validate "$out/bad-profile.json"
python3 - "$out/small-study.json" <<'PY'
import json, sys
s = json.load(open("studies/seated-extension-rehearsal.json"))
s["members"] = 6; s["base"]["trajectory"] = "REPO_TRAJ"; s["base"]["run"]["duration_s"] = 4.0
open(sys.argv[1], "w").write(json.dumps(s).replace("REPO_TRAJ", __import__("os").path.abspath("trajectories/seated-extension.json")))
PY
run study study "$out/small-study.json" --out "$out/study" --jobs 2
run study-emit study "$out/small-study.json" --out "$out/emit" --emit slurm --shards 2
run tune tune --profile reference-adult --trajectory trajectories/seated-extension.json \
  --budget 12 --jobs 2 --long-session 0 --variations none --out "$out/tuned.json"
# The files name the output folder and hold wall-clock times: make both comparable.
find "$out" -type f ! -name '*.csv' -exec sed -i -E "s#$out#OUT#g; s#$here#REPO#g; \
  s#(\"wall(_time)?_s\": ?)[0-9.e+-]+#\1WALL#g" {} +
echo "cli-golden: $n commands -> $out"

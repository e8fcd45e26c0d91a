#!/usr/bin/env bash
# The 14-plant table of a tuned session (docs/tuning.md "Figures"), with kjosim-cli run only:
#
#   tools/tune-check.sh TUNED.json [--long S] [--device ideal|typical]
#
# Plants: the 6 bundled profiles with the tuned controller, and 8 variants of the session's own
# profile: moving mass -20 % / +20 % (body mass, orthosis mass and orthosis inertia scaled, so J
# and tau_g scale alike), friction -20 % / +20 % (knee and orthosis viscous and Coulomb
# friction), and the 4 mass x friction corners. Then the session itself over a long run
# (default 300 s). Each run is judged on what issue 13 asks: RMS error after 2 s <= 0.25 deg,
# peak |current| after 0.5 s <= 0.8 i_max, chattering (total variation of the current per
# second after 2 s) <= 5 A/s; the verdict is shown beside. Figures come from the run's CSV.
# With start = approach (the typical device) "after 2 s" is after the approach instead, from
# the run's judged_from_s, as the verdict and the tuner take it.
#
# --device D passes `--device D` to every run: a session tuned with `tune --device typical`
# carries the device in its own profile, which the 6 bundled profiles would replace by the ideal
# loop; --device typical puts the device on every plant (and checks an ideal-loop set on it).
#
# Environment: KJOSIM_CLI (default build/default/app/kjosim-cli), KJOSIM_PROFILES_DIR (default
# profiles/ of this tree). Exit 0 when at least 12 of the 14 plants and the long run pass.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ $# -lt 1 ]]; then
  echo "usage: tools/tune-check.sh TUNED.json [--long S] [--device ideal|typical]" >&2
  exit 2
fi
tuned="$1"
shift
long_s=300
device=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --long) long_s="$2"; shift 2 ;;
    --device) device="$2"; shift 2 ;;
    *) echo "tune-check: unknown option $1" >&2; exit 2 ;;
  esac
done
export KJOSIM_CLI="${KJOSIM_CLI:-$here/build/default/app/kjosim-cli}"
export KJOSIM_PROFILES_DIR="${KJOSIM_PROFILES_DIR:-$here/profiles}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

python3 - "$tuned" "$long_s" "$work" "$device" <<'EOF'
import csv, json, math, os, subprocess, sys

tuned, long_s, work, device = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4]
cli = os.environ["KJOSIM_CLI"]
profiles_dir = os.environ["KJOSIM_PROFILES_DIR"]
session = json.load(open(tuned))

def figures(sess, name, duration=None):
    path = os.path.join(work, "s.json")
    out = os.path.join(work, "run.csv")
    json.dump(sess, open(path, "w"))
    args = [cli, "run", "--session", path, "--out", out]
    if duration:
        args += ["--duration", str(duration)]
    if device:
        args += ["--device", device]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        return dict(name=name, rms=math.inf, peak=math.inf, chat=math.inf, verdict="aborted",
                    imax=sess["profile"]["drive"]["i_max_A"])
    metrics = json.loads(p.stdout)
    verdict = metrics["verdict"]
    after_s = metrics.get("judged_from_s", 2.0)  # the end of the approach, else 2 s
    se2 = n = 0
    peak = 0.0
    var = 0.0
    last = None
    t0 = t1 = None
    with open(out) as f:
        for row in csv.DictReader(f):
            t = float(row["t_s"]); e = math.degrees(float(row["error_rad"])); i = float(row["current_A"])
            if t >= after_s:
                se2 += e * e; n += 1
                if last is not None: var += abs(i - last)
                last = i
                t0 = t if t0 is None else t0
                t1 = t
            if t >= 0.5:
                peak = max(peak, abs(i))
    chat = var / (t1 - t0) if t1 and t1 > t0 else 0.0
    return dict(name=name, rms=math.sqrt(se2 / n) if n else math.inf, peak=peak, chat=chat,
                verdict=verdict, imax=sess["profile"]["drive"]["i_max_A"])

def passes(r):
    return r["rms"] <= 0.25 and r["peak"] <= 0.8 * r["imax"] and r["chat"] <= 5.0

rows = []
for fn in sorted(os.listdir(profiles_dir)):
    if not fn.endswith(".json"):
        continue
    prof = json.load(open(os.path.join(profiles_dir, fn)))
    if prof.get("kind") != "profile":
        continue
    prof.pop("kind", None); prof.pop("version", None)
    s = json.loads(json.dumps(session)); s["profile"] = prof
    rows.append(figures(s, fn[:-5]))

def variant(mass, fric):
    s = json.loads(json.dumps(session))
    p = s["profile"]
    p["patient"]["body_mass_kg"] *= mass
    p["orthosis"]["mass_kg"] *= mass
    p["orthosis"]["inertia_kgm2"] *= mass
    for k in ("knee_viscous_Nms_per_rad", "knee_coulomb_Nm"):
        p["patient"][k] *= fric
    for k in ("viscous_Nms_per_rad", "coulomb_Nm"):
        p["orthosis"][k] *= fric
    name = "own " + ("mass %+d %%" % round((mass - 1) * 100) if mass != 1 else "") + \
        (" " if mass != 1 and fric != 1 else "") + \
        ("friction %+d %%" % round((fric - 1) * 100) if fric != 1 else "")
    return figures(s, name)

for m, f in [(0.8, 1), (1.2, 1), (1, 0.8), (1, 1.2), (0.8, 0.8), (0.8, 1.2), (1.2, 0.8), (1.2, 1.2)]:
    rows.append(variant(m, f))

print("%-32s %10s %12s %9s %12s %8s  %s" % ("plant", "RMS deg", "peak>0.5s A", "0.8imax A",
                                            "chatter A/s", "verdict", "pass"))
for r in rows:
    print("%-32s %10.4f %12.3f %9.2f %12.3f %8s  %s" % (r["name"], r["rms"], r["peak"], 0.8 * r["imax"],
                                                        r["chat"], r["verdict"], "yes" if passes(r) else "NO"))
ok = sum(passes(r) for r in rows)
print("passing: %d of %d plants" % (ok, len(rows)))
long_ok = True
if long_s > 0:
    r = figures(session, "long %g s" % long_s, long_s)
    long_ok = passes(r)
    print("%-32s %10.4f %12.3f %9.2f %12.3f %8s  %s" % (r["name"], r["rms"], r["peak"], 0.8 * r["imax"],
                                                        r["chat"], r["verdict"], "yes" if long_ok else "NO"))
sys.exit(0 if ok >= 12 and long_ok else 1)
EOF

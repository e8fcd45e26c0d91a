#!/usr/bin/env bash
# Prints the tables of figures quoted in docs/engine.md, computed from kjosim-cli runs, so that
# tools/check-docs.sh can rerun them (<!-- check-docs: bash tools/doc-tables.sh NAME -->).
#   bash tools/doc-tables.sh error-after-10s   RMS / max |e| over t >= 10 s, in degrees
#   bash tools/doc-tables.sh run-metrics       metrics JSON of 20 s runs
# `kjosim-cli` must be on PATH (check-docs.sh puts the built one there).
set -euo pipefail
export DOC_TABLE="${1:?usage: doc-tables.sh error-after-10s|run-metrics}"
exec python3 - <<'PY'
import json, math, os, subprocess, tempfile

def run(args, csv=None):
    cmd = ["kjosim-cli", "run"] + args.split() + (["--out", csv] if csv else [])
    return json.loads(subprocess.run(cmd, check=True, stdout=subprocess.PIPE).stdout)

def g4(x):
    return "%.4g" % x

table = os.environ["DOC_TABLE"]
if table == "error-after-10s":
    print("| run | RMS error, t ≥ 10 s (deg) | max error, t ≥ 10 s (deg) |")
    print("|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "x.csv")
        for args in ["", "--switching sign", "--controller itsmc", "--controller ismc",
                     "--regressor extended", "--set Mbar=0.05667",
                     "--set Mbar=0.05667 --controller itsmc"]:
            run(args, csv)
            sq, n, mx = 0.0, 0, 0.0
            with open(csv) as f:
                next(f)
                for line in f:
                    fields = line.split(",")
                    if float(fields[0]) < 10:
                        continue
                    e = abs(float(fields[5])) * 180 / math.pi
                    sq += e * e
                    n += 1
                    mx = max(mx, e)
            label = "`kjosim-cli run" + (" " + args if args else "") + "`"
            if not args:
                label += " (paper defaults, FFOASMC)"
            print("| %s | %.3f | %.3f |" % (label, math.sqrt(sq / n), mx))
elif table == "run-metrics":
    print("| run | RMS error, all (deg) | reaching time | peak current (A) | chattering index (A/s) | saturation (s) |")
    print("|---|---|---|---|---|---|")
    for args in ["", "--switching sign", "--switching sat", "--switching tanh",
                 "--controller itsmc", "--controller ismc", "--regressor extended",
                 "--set Mbar=0.05667", "--psi0 nominal", "--fractional reference"]:
        m = run(args)
        reach = "not reached" if m["reaching_time_s"] is None else "%.3f s" % m["reaching_time_s"]
        print("| `kjosim-cli run%s` | %.3f | %s | %s | %s | %s |" % (
            (" " + args) if args else "", m["rms_error_rad"] * 180 / math.pi, reach,
            g4(m["peak_current_A"]), g4(m["chattering_index_A_per_s"]),
            g4(m["saturation_time_s"])))
else:
    raise SystemExit("doc-tables.sh: unknown table " + table)
PY

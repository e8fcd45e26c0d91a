#!/usr/bin/env bash
# Prints the tables of docs/device.md from kjosim-cli runs, so that tools/check-docs.sh can rerun
# them (<!-- check-docs: bash tools/device-table.sh NAME -->):
#   bash tools/device-table.sh parts-paper    ideal / each part of the typical device / all, paper's gains
#   bash tools/device-table.sh parts-tuned    the same with the gain set tuned on the ideal loop
#   bash tools/device-table.sh saturation     adaptation while saturated: continue vs freeze
#   bash tools/device-table.sh long-session   chattering of a 300 s session, chi_min 0 vs 0.01
#   bash tools/device-table.sh exercises      the typical device on every bundled exercise
#   bash tools/device-table.sh tuned-device   the ideal-loop set next to the sets tuned with the device on
#   bash tools/device-table.sh noise-floor    chattering against the velocity gain M̄·ρ on the device
# Each row names the kjosim-cli command that produced it. `kjosim-cli` must be on PATH (check-docs.sh
# puts the built one there); run from the repository root.
set -euo pipefail
export DEVICE_TABLE="${1:?usage: device-table.sh parts-paper|parts-tuned|saturation|long-session|exercises|tuned-device|noise-floor}"
exec python3 - <<'PY'
import csv, json, math, os, subprocess, tempfile

# The set `kjosim-cli tune` found for the default scenario on the ideal loop (docs/device.md).
TUNED = ("--switching sat --set rho=15.26 k=1.896 Mbar=0.3296 lambda=0.77 beta=0.8652 "
         "eta=0.05486 mu=0.2098 gamma=27.39 phi=0.05")
# The best sets `kjosim-cli tune --device typical` found (docs/device.md "Tuned with the device
# on"): the default exercise, and the seated extension (--trajectory ...seated-extension.json).
DEVICE_TUNED = ("--set rho=59.06 k=24.49 Mbar=0.01628 lambda=0.9159 beta=0.5398 eta=0.03297 "
                "mu=0.1211 gamma=0.01")
DEVICE_TUNED_SEATED = ("--set rho=92.42 k=11.64 Mbar=0.01268 lambda=0.99 beta=0.5917 "
                       "eta=0.01428 mu=0.06586 gamma=0.01557")
SEATED = "--trajectory profiles/trajectories/seated-extension.json"
PARTS = ["encoder", "noise", "velocity_filter", "delay", "current_lag", "approach", "chi_floor",
         "freeze"]
AFTER_S = 5.0  # start-up over in every row: 3 s approach + the verdict's 2 s, or 2 s of a paper start

def run(args, tmp):
    out = os.path.join(tmp, "run.csv")
    cmd = ["kjosim-cli", "run"] + args.split() + ["--out", out]
    m = json.loads(subprocess.run(cmd, check=True, stdout=subprocess.PIPE).stdout)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return m, rows

def window(rows, t0, t1=float("inf")):
    """RMS |e| (deg), max |e| (deg) and chattering (A/s: total variation of current_A per
    second) over the rows with t0 <= t <= t1."""
    sq, n, mx, tv, first, last, prev = 0.0, 0, 0.0, 0.0, None, None, None
    for r in rows:
        t = float(r["t_s"])
        if t < t0 - 1e-9 or t > t1 + 1e-9:
            continue
        e = abs(float(r["error_rad"])) * 180 / math.pi
        sq, n, mx = sq + e * e, n + 1, max(mx, e)
        i = float(r["current_A"])
        if prev is not None:
            tv += abs(i - prev)
        prev = i
        first = t if first is None else first
        last = t
    return math.sqrt(sq / n), mx, tv / (last - first)

def label(args):
    return "`kjosim-cli run" + (" " + args if args else "") + "`"

table = os.environ["DEVICE_TABLE"]
with tempfile.TemporaryDirectory() as tmp:
    if table in ("parts-paper", "parts-tuned"):
        gains = "" if table == "parts-paper" else TUNED + " "
        print("| device | RMS error, t ≥ 5 s (deg) | chattering, t ≥ 5 s (A/s) | peak current (A) | verdict | command |")
        print("|---|---|---|---|---|---|")
        rows = [("ideal (the paper's loop)", "")]
        rows += [("%s alone" % p, "--device typical --device-parts %s" % p) for p in PARTS]
        rows += [("typical device (all parts)", "--device typical")]
        for name, device in rows:
            args = (gains + device).strip()
            m, r = run(args, tmp)
            rms, _, chat = window(r, AFTER_S)
            print("| %s | %.3f | %.2f | %.2f | %s | %s |" % (
                name, rms, chat, m["peak_current_A"], m["verdict"], label(args)))
    elif table == "saturation":
        print("| start-up | adaptation | max \\|ψ̂\\| | RMS error, t ≥ 5 s (deg) | peak current, t ≥ 5 s (A) | saturated (s) | command |")
        print("|---|---|---|---|---|---|---|")
        cases = [("paper start, paper's gains, 8 A", ""),
                 ("paper start, paper's gains, 1.2 A drive", "--set i_max=1.2"),
                 ("paper start, matched M̄ = 0.05, ρ = 20, γ = 30", "--set Mbar=0.05 rho=20 gamma=30"),
                 ("paper start, ρ = 50, k = 10, γ = 100", "--set rho=50 k=10 gamma=100")]
        for name, extra in cases:
            for mode in ("continue", "freeze"):
                args = ("--adaptation-when-saturated %s %s" % (mode, extra)).strip()
                m, r = run(args, tmp)
                psi = max(abs(float(x[k])) for x in r for k in ("psi_1", "psi_2", "psi_3", "psi_4"))
                rms, _, _ = window(r, AFTER_S)
                peak = max(abs(float(x["current_A"])) for x in r if float(x["t_s"]) >= AFTER_S)
                print("| %s | %s | %.3f | %.3f | %.2f | %.3f | %s |" % (
                    name, mode, psi, rms, peak, m["saturation_time_s"], label(args)))
    elif table == "long-session":
        print("| χ floor | chattering, first 20 s (A/s) | chattering, last 60 s (A/s) | ratio | command |")
        print("|---|---|---|---|---|")
        for chi in ("0", "0.01"):
            args = "--duration 300 --set chi_min=%s" % chi
            _, r = run(args, tmp)
            # As the verdict: the total variation of the current per second of the window.
            _, _, first = window(r, 0.0, 20.0)
            _, _, last = window(r, 240.0, 300.0)
            print("| chi_min = %s | %.2f | %.2f | %.2f | %s |" % (chi, first, last, last / first, label(args)))
    elif table == "exercises":
        print("| exercise | RMS error, t ≥ 5 s (deg) | peak current (A) | verdict | command |")
        print("|---|---|---|---|---|")
        exercises = [""] + ["--trajectory profiles/trajectories/" + f
                            for f in sorted(os.listdir("profiles/trajectories"))]
        for ex in exercises:
            args = ("--device typical " + ex).strip()
            m, r = run(args, tmp)
            rms, _, _ = window(r, AFTER_S)
            print("| %s | %.3f | %.2f | %s | %s |" % (
                ex.split("/")[-1] if ex else "default (paper sinusoid)", rms, m["peak_current_A"],
                m["verdict"], label(args)))
    elif table == "tuned-device":
        print("| gain set | loop | RMS error after start-up (deg) | chattering after start-up (A/s) | peak current (A) | verdict | command |")
        print("|---|---|---|---|---|---|---|")
        cases = [("tuned on the ideal loop", "ideal", TUNED),
                 ("tuned on the ideal loop", "typical device", TUNED + " --device typical"),
                 ("tuned with the device on", "ideal", DEVICE_TUNED),
                 ("tuned with the device on", "typical device", DEVICE_TUNED + " --device typical"),
                 ("tuned with the device on, seated extension", "ideal", SEATED + " " + DEVICE_TUNED_SEATED),
                 ("tuned with the device on, seated extension", "typical device",
                  SEATED + " " + DEVICE_TUNED_SEATED + " --device typical")]
        for name, loop, args in cases:
            m, r = run(args, tmp)
            # After start-up as the verdict and the tuner take it: the end of the approach with
            # the device, 2 s after a paper start on the ideal loop.
            rms, _, chat = window(r, m.get("judged_from_s", 2.0))
            print("| %s | %s | %.3f | %.2f | %.2f | %s | %s |" % (
                name, loop, rms, chat, m["peak_current_A"], m["verdict"], label(args)))
    elif table == "noise-floor":
        print("| M̄ (A·s²/rad) | ρ (1/s) | velocity gain M̄·ρ (A·s/rad) | RMS error after start-up (deg) | chattering after start-up (A/s) | command |")
        print("|---|---|---|---|---|---|")
        # k, gamma, eta, mu at the floor of their range: only M̄·ρ·ė feeds the sensor's noise in.
        for mbar, rho in (("0.057", "0.01"), ("0.057", "0.3"), ("0.057", "1"), ("0.057", "10")):
            args = ("--device typical --set Mbar=%s rho=%s k=0.01 gamma=0.0001 eta=0.001 mu=0.0001"
                    % (mbar, rho))
            m, r = run(args, tmp)
            rms, _, chat = window(r, m["judged_from_s"])
            print("| %s | %s | %.4g | %.3f | %.2f | %s |" % (
                mbar, rho, float(mbar) * float(rho), rms, chat, label(args)))
    else:
        raise SystemExit("device-table.sh: unknown table " + table)
PY

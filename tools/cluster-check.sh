#!/usr/bin/env bash
# The real cluster test of `kjosim-cli study --emit` (docs/cluster.md), what CI runs:
#   bash tools/cluster-check.sh [build/default/app/kjosim-cli]
# 1. installs slurm-wlm, munge and GNU Parallel if missing (Debian 12 packages);
# 2. brings up a one-node Slurm cluster as plain background processes (munged, slurmctld,
#    slurmd; no systemd), every key, state, spool, log, pid and socket path under one temporary
#    folder, every address pinned to 127.0.0.1, on free ports;
# 3. runs a small study (4 shards x 50 members of a 2 s seated extension) unsharded here, then
#    emits its job array and submits it with submit.sh, with shard 3 made to fail: checks that
#    tasks 1, 2, 4 complete, task 3 fails and the merge job waits (DependencyNeverSatisfied);
#    cancels that merge, resubmits task 3 alone (`submit.sh 3`), waits for the new merge, and
#    checks members.csv, summary.json, envelope.csv and worst-session.json are byte-identical
#    to the unsharded run;
# 4. the same with the emitted GNU Parallel script: shard 2 made to fail (--halt now,fail=1
#    stops the rest), then `parallel.sh --resume-failed` reruns only the unfinished shards;
# 5. tears the cluster down by the pids it recorded (also from the EXIT trap when a step fails)
#    and checks that no process it started is left.
# Every client call is wrapped in `timeout`; waits are deadlines, polled every 0.5 s.
# KJOSIM_CLUSTER_KEEP=1 keeps the temporary folder (logs) for inspection.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$(realpath "${1:-$here/build/default/app/kjosim-cli}")"
t_start=$(date +%s%N)
elapsed() { echo "$(( ($(date +%s%N) - t_start) / 1000000 )) ms"; }
say() { echo "cluster-check [$(elapsed)]: $*"; }
fail() {
  echo "cluster-check: FAILED: $*" >&2
  exit 1
}

[ -x "$cli" ] || fail "$cli is not an executable (build first: cmake --build build/default)"

# --- 1. packages ---------------------------------------------------------------------------
missing=()
for p in slurm-wlm munge parallel; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

# --- teardown, by recorded pids only -------------------------------------------------------
tmp="$(mktemp -d /tmp/kjosim-cluster-XXXXXX)"
chmod 0755 "$tmp"  # munged checks every folder above its socket
pids=()            # the daemons started here, in start order
mark="KJOSIM_CLUSTER_CHECK=$tmp"  # in the environment of every daemon (and so of every job)

# Pids of live processes whose environment carries $mark: what the daemons started (slurmstepd
# and the job scripts detach from slurmd, so they are not its children).
marked_pids() {
  grep -lzxF "$mark" /proc/[0-9]*/environ 2>/dev/null | sed -E 's|^/proc/([0-9]+)/environ$|\1|' || true
}

# A zombie is not alive: an orphan's zombie waits for pid 1 to reap it, which may never come.
# Marked processes that are not the daemons: the jobs' (see submit.sh below), slurmscriptd.
marked_jobs() {
  local pid
  for pid in $(marked_pids); do
    [[ " ${pids[*]} " == *" $pid "* ]] || echo "$pid"
  done
}

alive() {
  local stat
  stat="$(cat "/proc/$1/stat" 2>/dev/null)" || return 1
  stat="${stat##*) }"
  [ "${stat%% *}" != Z ]
}

teardown() {
  local code=$? pid i left=()
  trap - EXIT
  # Jobs first (slurmstepd and the job scripts outlive slurmd), then the daemons, newest first.
  if [ -n "${SLURM_CONF:-}" ] && alive "${pids[1]:-0}"; then
    timeout 5 scancel --user="$(id -un)" 2>/dev/null || true
    local until=$(($(date +%s%N) + 3000000000))
    while [ -n "$(timeout 5 squeue -h -o %i 2>/dev/null)" ] && [ "$(date +%s%N)" -lt "$until" ]; do
      sleep 0.1
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    if alive "${pids[i]}"; then kill -TERM "${pids[i]}" 2>/dev/null || true; fi
  done
  for pid in $(marked_jobs); do kill -TERM "$pid" 2>/dev/null || true; done
  local deadline=$(($(date +%s%N) + 5000000000))
  while [ "$(date +%s%N)" -lt "$deadline" ]; do
    left=()
    # shellcheck disable=SC2046  # one pid per word
    for pid in $(printf '%s\n' "${pids[@]}" $(marked_pids) | sort -u); do
      alive "$pid" && left+=("$pid")
    done
    [ ${#left[@]} -eq 0 ] && break
    [ -n "${KJOSIM_CLUSTER_DEBUG:-}" ] && echo "teardown: waiting for ${left[*]} [$(elapsed)]" >&2
    sleep 0.1
  done
  if [ ${#left[@]} -gt 0 ]; then
    echo "cluster-check: still running after SIGTERM, killed: ${left[*]}" >&2
    for pid in "${left[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
    code=1
  fi
  if [ "$code" -ne 0 ]; then
    for log in "$tmp"/log/*.log; do
      [ -f "$log" ] && { echo "--- $log (last lines)" >&2; tail -n 15 "$log" >&2; }
    done
  fi
  if [ "${KJOSIM_CLUSTER_KEEP:-0}" = 1 ] || [ "$code" -ne 0 ]; then
    echo "cluster-check: kept $tmp" >&2
  else
    rm -rf "$tmp"
  fi
  [ "$code" -eq 0 ] && say "torn down; nothing left running; total $(elapsed)"
  exit "$code"
}
trap teardown EXIT
trap 'echo "cluster-check: FAILED at line $LINENO: $BASH_COMMAND" >&2' ERR
trap 'exit 130' INT TERM

# Runs until `cond` succeeds (polled every 0.5 s) or the deadline passes.
wait_for() {  # wait_for SECONDS WHAT COMMAND...
  local seconds="$1" what="$2" deadline
  shift 2
  deadline=$(($(date +%s%N) + seconds * 1000000000))
  until "$@"; do
    [ "$(date +%s%N)" -lt "$deadline" ] || fail "$what: not after $seconds s"
    sleep 0.5
  done
}

# --- 2. the cluster ------------------------------------------------------------------------
free_port() {  # a TCP port nothing listens on, from a range unlikely to be in use
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 20000))
    if ! ss -Hltn "sport = :$p" 2>/dev/null | grep -q .; then echo "$p"; return; fi
  done
  fail "no free port"
}
mkdir -p "$tmp"/{munge,ctld,spool,log,run}
chmod 0755 "$tmp/munge" "$tmp/run"
chmod 0700 "$tmp/ctld" "$tmp/spool"
mungekey -c -k "$tmp/munge/munge.key" >/dev/null 2>&1 || fail "mungekey"
chmod 0600 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
env "$mark" munged -F --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/run/munged.pid" --log-file="$tmp/log/munged.log" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/log/munged.out" 2>&1 &
pids+=($!)

node="kjosim-node"
# slurmctld runs only where the hostname is the SlurmctldHost; its address is pinned below.
host="$(hostname -s)"
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
# The node's real CPUs and memory (a RealMemory above the real one would drain the node).
hw="$(slurmd -C | head -n 1 | sed -E 's/^NodeName=[^ ]+ //; s/ UpTime=.*//')"
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=kjosimcheck
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/ctld
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
MinJobAge=300
KillWait=2
NodeName=$node NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=check Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

wait_for 10 "munged's socket" test -S "$socket"
env "$mark" slurmctld -D -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
env "$mark" slurmd -D -N "$node" -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
node_idle() {
  timeout 5 scontrol -o show node "$node" 2>/dev/null | grep -qE "State=IDLE( |$)"
}
wait_for 20 "the node to be idle" node_idle
say "one-node cluster up (slurmctld :$ctld_port, slurmd :$slurmd_port, $hw)"

# --- 3. the study, unsharded here, then as a Slurm job array --------------------------------
study="$tmp/small.json"
cat >"$study" <<EOF
{"kind": "study", "name": "cluster check", "members": 50, "seed": 7,
 "base": {"profile": "reference-adult",
          "trajectory": "$here/profiles/trajectories/seated-extension.json",
          "run": {"duration_s": 2, "theta0_deg": 90}},
 "variations": [{"field": "patient.body_mass_kg", "percent": 15, "distribution": "normal"},
                {"field": "patient.knee_coulomb_Nm", "percent": 30},
                {"field": "drive.km_Nm_per_A", "range": [7.6, 8.4]}],
 "envelope_bin_s": 0.05}
EOF
export KJOSIM_PROFILES_DIR="$here/profiles" KJOSIM_USER_DIR=/nonexistent
timeout 60 "$cli" study "$study" --out "$tmp/local" >/dev/null
say "unsharded local run done"

compare() {  # compare DIR: the merged study against the local one, byte for byte
  local f
  for f in members.csv summary.json envelope.csv worst-session.json; do
    cmp -s "$tmp/local/$f" "$1/$f" || fail "$1/$f differs from the unsharded run's"
  done
}
job_field() {  # job_field ID FIELD: FIELD=... of every record of `scontrol -o show job ID`
  timeout 5 scontrol -o show job "$1" | grep -oE "(^| )$2=[^ ]*" | sed -E "s/^ ?$2=//"
}
job_done() {  # every record of the job (all tasks of an array) in a final state
  local states
  states="$(job_field "$1" JobState)" || return 1
  [ -n "$states" ] && ! grep -qvE "^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY)$" <<<"$states"
}
job_pending_reason() { [ "$(job_field "$1" Reason)" = "$2" ]; }

slurm_dir="$tmp/slurm"
timeout 30 "$cli" study "$study" --emit slurm --shards 4 --out "$slurm_dir" >/dev/null
: >"$slurm_dir/shards/3"  # a file where task 3's folder goes: `study` exits 2
# sbatch hands its environment, the mark included, to the jobs: so the teardown can check that
# none of them is left. (Not SBATCH_EXPORT=ALL,...: that makes slurmd load root's login
# environment for every job, 3 s each on a loaded machine.)
ids="$(env "$mark" timeout 20 bash "$slurm_dir/submit.sh")"
array_id="$(sed -nE 's/^array job: ([0-9]+).*/\1/p' <<<"$ids")"
merge_id="$(sed -nE 's/^merge job: ([0-9]+).*/\1/p' <<<"$ids")"
if [ -z "$array_id" ] || [ -z "$merge_id" ]; then fail "submit.sh printed no job ids: $ids"; fi
wait_for 30 "array job $array_id" job_done "$array_id"
states="$(timeout 5 scontrol -o show job "$array_id" |
  sed -nE 's/.*ArrayTaskId=([0-9]+) .*JobState=([A-Z_]+).*/\1:\2/p' | sort | tr '\n' ' ')"
[ "$states" = "1:COMPLETED 2:COMPLETED 3:FAILED 4:COMPLETED " ] ||
  fail "array tasks ended as '$states', expected shard 3 alone to fail"
wait_for 10 "merge job $merge_id to give up" job_pending_reason "$merge_id" DependencyNeverSatisfied
say "array $array_id: tasks 1 2 4 completed, 3 failed; merge $merge_id held (DependencyNeverSatisfied)"

timeout 5 scancel "$merge_id"
rm "$slurm_dir/shards/3"
ids="$(env "$mark" timeout 20 bash "$slurm_dir/submit.sh" 3)"
array_id="$(sed -nE 's/^array job: ([0-9]+).*/\1/p' <<<"$ids")"
merge_id="$(sed -nE 's/^merge job: ([0-9]+).*/\1/p' <<<"$ids")"
wait_for 30 "merge job $merge_id" job_done "$merge_id"
[ "$(job_field "$merge_id" JobState)" = COMPLETED ] || fail "merge job $merge_id did not complete"
[ "$(job_field "$array_id" JobState)" = COMPLETED ] || fail "resubmitted task 3 did not complete"
compare "$slurm_dir/merged"
say "task 3 resubmitted alone ($array_id), merge $merge_id: byte-identical to the unsharded run"

# --- 4. GNU Parallel -----------------------------------------------------------------------
par_dir="$tmp/parallel"
timeout 30 "$cli" study "$study" --emit parallel --shards 4 --out "$par_dir" >/dev/null
: >"$par_dir/shards/2"
if env "$mark" timeout 60 bash "$par_dir/parallel.sh" >"$tmp/log/parallel-1.out" 2>&1; then
  fail "parallel.sh succeeded with shard 2 made to fail"
fi
[ ! -e "$par_dir/merged/summary.json" ] || fail "parallel.sh merged after a failed shard"
ok_before="$(awk -F'\t' 'NR > 1 && $7 == 0 { print $1 }' "$par_dir/parallel.joblog" | sort | tr '\n' ' ')"
rm "$par_dir/shards/2"
env "$mark" timeout 60 bash "$par_dir/parallel.sh" --resume-failed >"$tmp/log/parallel-2.out" 2>&1 ||
  fail "parallel.sh --resume-failed: $(tail -n 3 "$tmp/log/parallel-2.out")"
compare "$par_dir/merged"
# Each shard succeeded exactly once: --resume-failed did not rerun the finished ones.
runs="$(awk -F'\t' 'NR > 1 && $7 == 0 { print $1 }' "$par_dir/parallel.joblog" | sort | tr '\n' ' ')"
[ "$runs" = "1 2 3 4 " ] || fail "joblog's successful shards are '$runs', expected each once"
say "GNU Parallel: shard 2 failed (done before: ${ok_before:-none}), --resume-failed finished it: byte-identical"

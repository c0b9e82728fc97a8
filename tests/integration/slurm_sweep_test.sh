#!/usr/bin/env bash
# scripts/sweep-on-slurm against a real Slurm: starts a one-node cluster on the loopback
# address (munged, slurmctld and slurmd, configured in a temporary directory, stopped at
# the end), runs a 4-shard sweep of the default experiment and checks that the merged
# summary equals a local sweep of the same seeds. Then a shard that fails: the merge must
# stay undone, the failure must name the shard, and --resubmit must finish the sweep.
# Fails, with the daemons' logs, when the cluster cannot start.
# Usage: slurm_sweep_test.sh HARNESS SOURCE_DIR WORK_DIR
set -euo pipefail
harness=$1 source_dir=$2 work=$3
scenario="$source_dir/maps/demo/narrowing_corridor.scenario.yaml"
seeds=8

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log}
chmod 755 "$work/munge"

show_logs() {
  for log in "$work"/munge/munged.log "$work"/log/*.log; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 40 "$log"; }
  done
}
fail() {
  echo "FAIL: $*" >&2
  show_logs >&2
  exit 1
}
pids=()
stop_cluster() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  [ -f "$work/munge/munged.pid" ] && kill "$(cat "$work/munge/munged.pid")" 2> /dev/null || true
  wait 2> /dev/null || true
}
trap stop_cluster EXIT

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" > /dev/null || fail "$tool is not installed (scripts/install-deps installs slurm-wlm and munge)"
done

# Two free TCP ports on the loopback address, for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
user=$(id -un)

mungekey --create --keyfile="$work/munge/munge.key" || fail "mungekey could not write a key"
chmod 600 "$work/munge/munge.key"
munged --socket="$work/munge/munge.socket" --key-file="$work/munge/munge.key" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" --force || fail "munged did not start"

cat > "$work/slurm.conf" << EOF
ClusterName=formationtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=testnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=testnode Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -i > "$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N testnode > "$work/log/slurmd.out" 2>&1 &
pids+=($!)

wait_for() {  # $1: seconds, $2: what, then the command that must succeed
  local limit=$1 what=$2
  shift 2
  local start=$SECONDS
  until "$@" > /dev/null 2>&1; do
    [ $((SECONDS - start)) -lt "$limit" ] || fail "$what within $limit s"
    sleep 1
  done
}
node_idle() { sinfo -h -n testnode -o %t | grep -q '^idle'; }
wait_for 60 "the node did not come up idle" node_idle
echo "cluster up: slurmctld on port $ctld_port, slurmd on $slurmd_port"

job_state() { scontrol show job "$1" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
job_done() { [ "$(job_state "$1")" = COMPLETED ]; }
job_ids() {  # the array's and the merge's ids from sweep-on-slurm's output
  array=$(sed -n 's/^shards: job array \([0-9]*\).*/\1/p' <<< "$1")
  merge=$(sed -n 's/^merge: job \([0-9]*\).*/\1/p' <<< "$1")
  [ -n "$array" ] && [ -n "$merge" ] || fail "sweep-on-slurm did not print the job ids:\n$1"
}

# The local sweep the cluster's must equal.
"$harness" sweep "$scenario" --seeds $seeds --jobs 2 --out "$work/local" > /dev/null ||
  fail "the local sweep failed"

# 1. Four shards and a merge.
export FORMATION_HARNESS="$harness"
out=$("$source_dir/scripts/sweep-on-slurm" "$scenario" --seeds $seeds --shards 4 --out "$work/cluster") ||
  fail "sweep-on-slurm refused: $out"
echo "$out"
job_ids "$out"
wait_for 300 "the merge job $merge did not complete" job_done "$merge"
python3 - "$work/local" "$work/cluster" << 'EOF' || fail "the merged summary differs from the local sweep's"
import json, sys
local, cluster = sys.argv[1], sys.argv[2]
a = json.load(open(local + "/summary.json"))
b = json.load(open(cluster + "/summary.json"))
keys = ["runs", "successes", "graceful_stops", "timeouts", "collisions", "success_rate", "first_seed",
        "last_seed", "failed_runs", "faults", "scenario_file", "inputs_fingerprint", "build_fingerprint", "replay"]
bad = [k for k in keys if a[k] != b[k]]
if open(local + "/runs.csv").read() != open(cluster + "/runs.csv").read():
    bad.append("runs.csv")
if len(b.get("shards", [])) != 4:
    bad.append("shards")
print("differs in:", bad) if bad else print("merged summary equals the local sweep: %d runs" % b["runs"])
sys.exit(1 if bad else 0)
EOF

# 2. A shard that cannot write its output fails; the merge waits; --resubmit finishes it.
out=$("$source_dir/scripts/sweep-on-slurm" "$scenario" --seeds $seeds --shards 4 --out "$work/retry" -- --hold) ||
  fail "sweep-on-slurm refused: $out"
job_ids "$out"
touch "$work/retry/shards/2"  # a file where shard 2's directory goes
scontrol release "$array" "$merge"
shard_failed() { [ -f "$work/retry/shards/2.failed" ] && [ "$(job_state "${array}_2")" = FAILED ]; }
wait_for 300 "shard 2 did not fail" shard_failed
merge_waits() { scontrol show job "$merge" | grep -q 'Reason=DependencyNeverSatisfied'; }
wait_for 60 "the merge did not stay pending on the failed shard" merge_waits
[ ! -e "$work/retry/summary.json" ] || fail "a summary was written although shard 2 failed"
grep -q "resubmit $work/retry 2" "$work/retry/shards/2.failed" "$work/retry/slurm/shard-2.log" ||
  fail "the failure does not say which shard to resubmit"
rm "$work/retry/shards/2"
resubmitted=$("$source_dir/scripts/sweep-on-slurm" --resubmit "$work/retry" 2) || fail "--resubmit refused"
echo "$resubmitted"
shard_job=$(sed -n 's/^shard 2: job \([0-9]*\).*/\1/p' <<< "$resubmitted")
new_merge=$(sed -n 's/^merge: job \([0-9]*\).*/\1/p' <<< "$resubmitted")
scontrol release "$shard_job" "$new_merge"  # --hold was saved with the sweep's sbatch options
wait_for 300 "the resubmitted merge $new_merge did not complete" job_done "$new_merge"
cmp -s "$work/local/runs.csv" "$work/retry/runs.csv" || fail "the resubmitted sweep's runs differ from the local sweep's"
[ "$(job_state "$merge")" = CANCELLED ] || fail "the first merge job was left queued ($(job_state "$merge"))"
echo "a failed shard left the merge undone, named itself, and --resubmit finished the sweep"

#!/bin/bash
# A real Slurm, on this machine: `pneumap run --slurm` submitted to a
# single-node cluster (munged, slurmctld and slurmd on localhost, with a
# slurm.conf generated in a temporary folder), as on a cluster.
#
#   1. A small study submitted with --slurm gives, once its merge job has
#      run, the cases and labels a local `pneumap run` of it gives.
#   2. A case longer than its task's time limit (--time 00:01:00) is
#      stopped by Slurm's SIGTERM, recorded `stopped` with a checkpoint;
#      each new submission sends it again and it goes on from its
#      checkpoint until it is done.
#
# Usage: slurm_cluster_test.sh PNEUMAP_BINARY. Needs root (it starts the
# daemons). Installs Debian's slurm-wlm and munge when they are missing.
# Exit 0 passed, 1 failed, 77 skipped: where the daemons cannot start it
# says so and ctest counts it skipped, not passed.

set -uo pipefail
pneumap=$(readlink -f "${1:?usage: slurm_cluster_test.sh PNEUMAP_BINARY}")
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
say() { echo "[$(date +%H:%M:%S)] $*"; }

[ "$(id -u)" = 0 ] || skip "starting munged, slurmctld and slurmd needs root"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  say "installing slurm-wlm and munge"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null 2>&1 ||
    skip "slurm-wlm and munge are not installed and apt-get could not install them"
fi

work=$(mktemp -d /tmp/pneumap-slurm-XXXXXX)
export SLURM_CONF=$work/slurm.conf
stop_daemons() {
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
  done
  sleep 1
  rm -rf "$work"
}
trap stop_daemons EXIT

# --- the cluster ---------------------------------------------------------
mkdir -p "$work/munge" "$work/state" "$work/spool"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" ||
  skip "munged did not start: $(tail -3 "$work/munge/munged.log" 2>/dev/null)"

host=$(hostname -s)
# Ports of its own, so that a Slurm already on this machine is left alone.
cat > "$SLURM_CONF" <<CONF
ClusterName=pneumaptest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
KillWait=30
MinJobAge=300
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -i || skip "slurmctld did not start: $(tail -3 "$work/slurmctld.log" 2>/dev/null)"
slurmd || skip "slurmd did not start: $(tail -3 "$work/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && break
  sleep 0.5
done
[ "$(sinfo -h -o %T 2>/dev/null)" = idle ] ||
  skip "the node did not come up: $(sinfo 2>&1 | tail -2); $(tail -3 "$work/slurmd.log" 2>/dev/null)"
say "cluster up: $(sinfo -h -o '%P %D %T %C')"

# Waits until the queue is empty (at most $1 s).
wait_for_queue() {
  local limit=$1 start=$SECONDS
  while [ -n "$(squeue -h -o %i 2>/dev/null)" ]; do
    (( SECONDS - start > limit )) && fail "jobs still in the queue after ${limit} s: $(squeue 2>&1)"
    sleep 2
  done
}
sql() { "$pneumap" query --db "$1" "$2" | tail -n +2; }

cd "$work" || fail "no work folder"
cat > base.yaml <<'YAML'
pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed_until_gas}
particles: {count: 60, init: random}
gas: {velocity: 10.0, start: 0.01, cell: 4.0e-3}
time: {duration: 0.04}
output: {every: 0.005}
YAML
cat > small.yaml <<'YAML'
study: small
scene: base.yaml
sweep: {particles.seed: [1, 2], gas.velocity: [8.0, 12.0]}
YAML

# --- 1. the same cases and labels as a local run -------------------------
say "local run of the small study"
"$pneumap" run small.yaml --db local/small.sqlite -j 2 --quiet || fail "the local run failed"
say "submitting it to Slurm"
submit=$("$pneumap" run small.yaml --slurm --db cluster/small.sqlite --max-parallel 2 2>&1) || fail "submission: $submit"
echo "$submit"
t0=$SECONDS
wait_for_queue 300
say "queue empty after $(( SECONDS - t0 )) s"
labels="SELECT r.case_key, r.status, (SELECT regime FROM labels l WHERE l.run_id = r.id) FROM runs r ORDER BY r.case_key"
local_labels=$(sql local/small.sqlite "$labels")
cluster_labels=$(sql cluster/small.sqlite "$labels")
echo "local:";   echo "$local_labels"
echo "cluster:"; echo "$cluster_labels"
[ "$(echo "$cluster_labels" | grep -c ',done,')" = 4 ] || fail "the merged database does not hold 4 done cases"
[ "$local_labels" = "$cluster_labels" ] || fail "the merged database's labels differ from the local run's"
shards=$(ls cluster/small.slurm/shards/*.sqlite | wc -l)
[ "$shards" = 4 ] || fail "expected 4 shards, found $shards"
echo "wall seconds per case on the cluster: $(sql cluster/small.sqlite "SELECT group_concat(round(wall_seconds, 1), ' ') FROM runs")"
again=$("$pneumap" run small.yaml --slurm --db cluster/small.sqlite 2>&1) || fail "resubmission: $again"
echo "$again" | grep -q "nothing to submit" || fail "a finished study was submitted again: $again"
say "1 passed: 4 cases, labels equal, a second submission sends nothing"

# --- 2. a time limit stops a case; it goes on from its checkpoint --------
# The case is sized from this machine's speed to 200 s of wall on one core
# by a 0.1 s calibration run (which counts the start-up as well: the case
# then takes about two thirds of that), so that the one-minute limit,
# enforced within 60 to 90 s of the start, stops it. Its flow is the same
# throughout (a periodic pipe, gas from t = 0, particles spread at random).
# Should the machine run it faster than that and the limit not stop it, it
# is tried once more at three times the length.
cat > long-base.yaml <<'YAML'
pipe: {orientation: horizontal, length: 0.4, diameter: 0.04, ends: periodic}
particles: {count: 500, init: random}
gas: {velocity: 12.0, start: 0.0, cell: 4.0e-3}
time: {duration: 0.1}
output: {every: 0.01}
YAML
"$pneumap" sim long-base.yaml --out calibrate --quiet || fail "the calibration run failed"
per_second=$(grep -o '"wall_seconds_per_simulated_second": [0-9.e+-]*' calibrate/summary.json | awk '{print $2}')
# One attempt: the long case at `duration` s, resubmitted until it is done.
# Sets stopped_rounds and rounds.
attempt() {
  local name=$1 duration=$2
  sed "s/duration: 0.1}/duration: $duration}/" long-base.yaml > "$name-scene.yaml"
  grep -q "duration: $duration" "$name-scene.yaml" || fail "could not size the long case"
  printf 'study: %s\nscene: %s-scene.yaml\nsweep: {particles.seed: [1]}\n' "$name" "$name" > "$name.yaml"
  folder=cluster/$name.slurm/shards/$name/particles.seed=1
  db=cluster/$name.sqlite
  rounds=0 stopped_rounds=0
  while (( rounds < 8 )); do
    rounds=$((rounds + 1))
    out=$("$pneumap" run "$name.yaml" --slurm --db "$db" --time 00:01:00 2>&1) || fail "submission: $out"
    echo "$out"
    t0=$SECONDS
    wait_for_queue 400
    status=$(sql "$db" "SELECT status FROM runs")
    reached=$(grep -o '"simulated_seconds": [0-9.e+-]*' "$folder/summary.json" | awk '{print $2}')
    say "round $rounds: $(( SECONDS - t0 )) s in the queue; status $status; simulated up to $reached of $duration s"
    if [ "$status" = stopped ]; then
      stopped_rounds=$((stopped_rounds + 1))
      [ -f "$folder/checkpoint.bin" ] || fail "a stopped case left no checkpoint"
      grep -q '"status": "stopped"' "$folder/summary.json" || fail "summary.json of a stopped case does not say stopped"
    fi
    [ "$status" = done ] && break
  done
  [ "$status" = done ] || fail "the long case did not finish in $rounds rounds"
}
duration=$(awk -v r="$per_second" 'BEGIN { d = 200 / r; if (d < 0.2) d = 0.2; printf "%.2f", d }')
say "this machine: ${per_second} s of wall per simulated second; the long case runs ${duration} s"
attempt limit "$duration"
if (( stopped_rounds == 0 )); then  # this machine ran it faster than the calibration said
  duration=$(awk -v d="$duration" 'BEGIN { printf "%.2f", 3 * d }')
  say "the time limit did not stop it: again, three times as long (${duration} s)"
  attempt limit-longer "$duration"
fi
(( stopped_rounds >= 1 )) || fail "the time limit never stopped the long case"
from=$(grep -o '"restarted_from": [0-9.e+-]*' "$folder/summary.json" | awk '{print $2}')
[ -n "$from" ] || fail "the finished case did not go on from a checkpoint"
echo "the case: stopped by its time limit $stopped_rounds times, finished in round $rounds from the checkpoint at t = $from s;" \
  "$(sql "$db" "SELECT round(wall_seconds, 1) || ' s of wall in all, label ' || (SELECT regime FROM labels) FROM runs")"
grep -h "TIME LIMIT" "${db%.sqlite}.slurm/logs/"* || true
say "2 passed"
echo "PASSED"

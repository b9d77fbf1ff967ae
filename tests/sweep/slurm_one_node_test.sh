#!/usr/bin/env bash
# A sweep on a real Slurm cluster of one node: this test writes a slurm.conf naming this
# host into a temporary folder, starts munged (its own key and socket), slurmctld and
# slurmd, submits a small sweep as a job array, waits for it with a deadline, and checks
# the collected index against the same plan run locally: the same metrics, bit for bit.
# Every daemon it started is stopped on exit, also when a check fails.
# Usage: slurm_one_node_test.sh EYEHAND_PROGRAM ASSETS_DIR
set -euo pipefail
program="$1"
assets="$2"

fail() { echo "FAIL: $*" >&2; exit 1; }
[[ $(id -u) -eq 0 ]] || fail "must run as root: slurmd launches jobs and munged authenticates them for a cluster started here (CI runs as root)"
for tool in munged slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$tool" > /dev/null || fail "$tool is not installed (slurm-wlm and munge are in tools/deps.txt)"
done

tmp="$(mktemp -d /tmp/eyehand-slurm-test.XXXXXX)"
conf="$tmp/slurm.conf"
export SLURM_CONF="$conf"

stop_daemon() {  # pid file, name
  [[ -f "$1" ]] || return 0
  local pid
  pid="$(cat "$1")"
  kill "$pid" 2> /dev/null || return 0
  for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || return 0; sleep 0.1; done
  echo "$2 ($pid) did not stop on SIGTERM; killing it" >&2
  kill -9 "$pid" 2> /dev/null || true
}
cleanup() {
  local status=$?
  if [[ -f "$tmp/slurmctld.pid" ]]; then
    scancel --quiet --user=root 2> /dev/null || true
    for _ in $(seq 50); do [[ -z "$(squeue -h 2> /dev/null)" ]] && break; sleep 0.1; done
  fi
  stop_daemon "$tmp/slurmd.pid" slurmd
  stop_daemon "$tmp/slurmctld.pid" slurmctld
  stop_daemon "$tmp/munge/munged.pid" munged
  if [[ $status -ne 0 ]]; then
    echo "--- logs (test failed) ---" >&2
    tail -n 30 "$tmp"/log/*.log "$tmp"/munge/munged.log "$tmp"/slurm_sweep/slurm/*.out 2> /dev/null >&2 || true
  fi
  rm -rf "$tmp"
  exit $status
}
trap cleanup EXIT

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --force --socket "$tmp/munge/munge.socket" --key-file "$tmp/munge/munge.key" \
  --pid-file "$tmp/munge/munged.pid" --log-file "$tmp/munge/munged.log" --seed-file "$tmp/munge/munged.seed" \
  || fail "munged did not start"

# Ports of our own, so that another cluster on this machine is never disturbed.
base_port=$((20000 + ($$ % 10000) * 2))
host="$(hostname -s)"
memory_mb=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 3 / 4))
cat > "$conf" << CONF
ClusterName=eyehand$$
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
SlurmctldPort=$base_port
SlurmdPort=$((base_port + 1))
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=eyehand Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$conf" || fail "slurmctld did not start"
slurmd -f "$conf" || fail "slurmd did not start"
for _ in $(seq 300); do
  [[ "$(sinfo -h -o %T 2> /dev/null)" == idle ]] && break
  sleep 0.1
done
[[ "$(sinfo -h -o %T)" == idle ]] || fail "the node never became idle: $(sinfo -h 2>&1)"
echo "one-node cluster up on $host (ports $base_port, $((base_port + 1)))"

# A small sweep: the pointing experiment trained on a small collected data set, three
# seeds, two points per array task.
"$program" pointing collect --samples 140 --seed 5 --out "$tmp/data" > "$tmp/collect.log" 2>&1 || fail "collect: $(tail -3 "$tmp/collect.log")"
cat > "$tmp/plan.yaml" << PLAN
experiment: pointing reproduce
settings: {restarts: 1, data: $tmp/data}
seeds: [1, 2, 3]
rigs: [$assets/rigs/sim.yaml]
slurm: {time: "00:10:00", memory: 1G, cpus: 1, points_per_task: 2}
PLAN

"$program" sweep "$tmp/plan.yaml" --out "$tmp/slurm_sweep" --slurm --dry-run > "$tmp/dry.txt"
grep -q '^#SBATCH --array=0-1$' "$tmp/dry.txt" || fail "dry run: no 2-task array in $(cat "$tmp/dry.txt")"
[[ ! -e "$tmp/slurm_sweep" ]] || fail "--dry-run wrote the sweep folder"

submit() {
  local out
  out="$("$program" sweep "$tmp/plan.yaml" --out "$tmp/slurm_sweep" --slurm --partition eyehand)"
  echo "$out" >&2
  sed -n 's/^submitted job \([0-9]*\):.*/\1/p' <<< "$out"
}
wait_for_job() {  # job id, deadline in seconds
  local deadline=$((SECONDS + $2))
  while [[ -n "$(squeue -h -j "$1" 2> /dev/null)" ]]; do
    ((SECONDS < deadline)) || fail "job $1 still queued or running after $2 s: $(squeue -j "$1")"
    sleep 0.2
  done
}

# First submission, cancelled (as a preemption would) once a point is finished: the
# points under way are left half-written.
first="$(submit)"
[[ -n "$first" ]] || fail "no job id from the first submission"
deadline=$((SECONDS + 300))
until compgen -G "$tmp/slurm_sweep/points/*/status.json" > /dev/null; do
  ((SECONDS < deadline)) || fail "no point finished within 300 s under job $first"
  sleep 0.2
done
scancel "$first"
wait_for_job "$first" 60
declare -A kept
for status in "$tmp"/slurm_sweep/points/*/status.json; do kept["$status"]="$(stat -c %Y.%y "$status")"; done
echo "job $first cancelled with ${#kept[@]} of 3 points finished"
((${#kept[@]} < 3)) || fail "every point finished before the cancellation; nothing was interrupted"

# Resubmitted: only the array tasks with unfinished points run; finished points are kept.
job="$(submit)"
[[ -n "$job" ]] || fail "no job id from the resubmission"
grep -q "^#SBATCH --array=" "$tmp/slurm_sweep/slurm/$job.job" || fail "no script recorded for job $job"
wait_for_job "$job" 300
for status in "${!kept[@]}"; do
  [[ "$(stat -c %Y.%y "$status")" == "${kept[$status]}" ]] || fail "$status was redone after the resubmission"
done
"$program" sweep status "$tmp/slurm_sweep" || fail "not every point finished under Slurm"
"$program" sweep collect "$tmp/slurm_sweep" > /dev/null
ls "$tmp"/slurm_sweep/slurm/"${job}"_*.out > /dev/null || fail "no array task output files"
grep -h '^array task' "$tmp"/slurm_sweep/slurm/"${job}"_*.out | sort
! compgen -G "$tmp/slurm_sweep/points/*.partial" > /dev/null || fail "half-written points left: $(ls "$tmp/slurm_sweep/points")"

# A second submission finds nothing left to do.
again="$("$program" sweep "$tmp/plan.yaml" --out "$tmp/slurm_sweep" --slurm)"
[[ "$again" == *"nothing to submit"* ]] || fail "resubmitting a finished sweep: $again"

# The same plan on this machine: every column but the wall time must be identical.
"$program" sweep "$tmp/plan.yaml" --out "$tmp/local_sweep" --jobs 2 > /dev/null
without_wall_time() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_s") w = i }
           { $w = ""; print }' OFS=, "$1"
}
diff <(without_wall_time "$tmp/slurm_sweep/index.csv") <(without_wall_time "$tmp/local_sweep/index.csv") \
  || fail "the Slurm sweep's index differs from the local run's"
rows=$(($(wc -l < "$tmp/slurm_sweep/index.csv") - 1))
done_rows=$(grep -c ',done,' "$tmp/slurm_sweep/index.csv" || true)
[[ $rows -eq 3 && $done_rows -eq 3 ]] || fail "expected 3 done points, index has $rows rows, $done_rows done"
echo "PASS: $rows points under Slurm (job $first cancelled, job $job resumed), metrics identical to the local run"

#!/usr/bin/env bash
# End-to-end test of scripts/experiments_slurm.sh on a real Slurm: starts munged, slurmctld and
# slurmd for this machine alone (Debian packages slurm-wlm and munge; run as root), all with a
# generated configuration, key and state in a temporary folder, and tears them down at the end.
#   scripts/test_slurm.sh [EXPERIMENT]        (default risk-bounds; build/bin/riskplan must exist)
# 1. A 3-task job array of EXPERIMENT --quick --runs 6: its last task merges, and the merged tables
#    must equal an unsharded run's (timing columns aside). A merge job submitted with
#    --dependency=afterok on that array (RISKPLAN_SLURM_MERGE=job) must give the same tables.
# 2. The same array where task 1 cannot write its shard: that task fails, the merge refuses with a
#    message naming shard 1, nothing is merged, and the afterok merge job never runs.
# It takes about 35 s; ctest runs it (scripts.slurm_*, tests/scripts/tests.cmake). Exit status 77
# (ctest: skipped) when it cannot run here: not root, or Slurm / munge not installed.
set -euo pipefail

name="${1:-risk-bounds}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${RISKPLAN_CLI:-$root/build/bin/riskplan}"
[[ -x "$cli" ]] || { echo "$cli not built: run scripts/run.sh --version first" >&2; exit 1; }
((EUID == 0)) || { echo "$0: skipped: run as root (it starts munged, slurmctld and slurmd)" >&2; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null ||
    { echo "$0: skipped: $tool missing (Debian packages slurm-wlm munge)" >&2; exit 77; }
done

work="$(mktemp -d /tmp/riskplan-slurm.XXXXXX)"
log() { printf '[test_slurm] %s\n' "$*" >&2; }
teardown() {
  local pidfile
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [[ -s "$pidfile" ]] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [[ -s "$pidfile" ]] && kill -9 "$(cat "$pidfile")" 2>/dev/null || true
  done
  if [[ "${KEEP:-0}" == 1 ]]; then log "kept $work"; else rm -rf "$work"; fi
}
trap teardown EXIT
fail() {
  log "FAILED: $*"
  for f in "$work"/slurmctld.log "$work"/slurmd.log; do [[ -f "$f" ]] && tail -20 "$f" >&2; done
  exit 1
}

# --- munge: its own key and socket ---------------------------------------------------------------
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/jobs"
chmod 700 "$work/munge"
mungekey --create --keyfile "$work/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged --force --key-file "$work/munge/munge.key" --socket "$socket" \
  --pid-file "$work/munged.pid" --log-file "$work/munged.log" --seed-file "$work/munge/seed"

# --- slurm.conf for this host alone ---------------------------------------------------------------
host="$(hostname -s)"
cpus="$(nproc)"
memory_mb="$(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo)"
conf="$work/slurm.conf"
# Two free TCP ports, so that this test runs beside another Slurm (or another run of itself).
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 30000))
    ss -Hltn "sport = :$p" 2>/dev/null | grep -q . || { echo "$p"; return; }
  done
}
ctld_port="$(free_port)"
slurmd_port="$(free_port)"
[[ "$slurmd_port" != "$ctld_port" ]] || slurmd_port=$((ctld_port + 1))
cat >"$conf" <<EOF
ClusterName=riskplan-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
MinJobAge=600
NodeName=$host CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$conf"
slurmctld -f "$conf"
slurmd -f "$conf"
for ((i = 0; i < 60; i++)); do
  state="$(sinfo -h -n "$host" -o %t 2>/dev/null || true)"
  [[ "$state" == idle* ]] && break
  sleep 1
done
[[ "${state:-}" == idle* ]] || fail "the node did not come up (state '${state:-none}')"
log "slurm up on $host ($cpus CPUs), configuration $conf"

# Waits until none of the jobs is queued or running.
wait_jobs() {
  local i
  for ((i = 0; i < 600; i++)); do
    [[ -z "$(squeue -h -j "$1" 2>/dev/null)" ]] && return 0
    sleep 1
  done
  fail "jobs $1 still queued after 600 s"
}
# The JobState of every task of a job, one per line ("COMPLETED", "FAILED", ...).
job_states() { scontrol show job "$1" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }

args=(--quick --runs 6 --seed 3)
submit_array() {  # OUT [sbatch options...]
  local out="$1"
  shift
  # --mem: the script asks for 2G per task, more than a small test machine may offer.
  sbatch --parsable --array=0-2 --mem=500M --chdir="$root" --output="$work/jobs/slurm-%A_%a.out" \
    --export="ALL,RISKPLAN_CLI=$cli" "$@" "$root/scripts/experiments_slurm.sh" \
    "$name" "$out" "${args[@]}"
}
submit_merge() {  # JOB OUT
  sbatch --parsable --dependency="afterok:$1" --kill-on-invalid-dep=yes --mem=500M --chdir="$root" \
    --output="$work/jobs/merge-%j.out" --export="ALL,RISKPLAN_CLI=$cli" \
    "$root/scripts/experiments_slurm.sh" --merge 3 "$name" "$2"
}

"$cli" experiment "$name" "${args[@]}" --no-progress --out "$work/unsharded" >/dev/null

# --- 1. success: the last task merges; so does an afterok merge job -------------------------------
array=$(submit_array "$work/ok")
array_job=$(submit_array "$work/ok-job" --export="ALL,RISKPLAN_CLI=$cli,RISKPLAN_SLURM_MERGE=job")
merge_job=$(submit_merge "$array_job" "$work/ok-job")
log "submitted array $array, array $array_job with merge job $merge_job"
wait_jobs "$array,$array_job,$merge_job"
[[ "$(job_states "$array" | sort -u)" == COMPLETED ]] || fail "array $array: $(job_states "$array")"
[[ "$(job_states "$merge_job")" == COMPLETED ]] || fail "merge job: $(job_states "$merge_job")"
for out in "$work/ok" "$work/ok-job"; do
  [[ -s "$out/merged/summary.md" ]] || fail "$out/merged/summary.md was not written"
  /usr/bin/python3 "$root/tests/scripts/compare_experiment_csv.py" "$work/unsharded" \
    "$out/merged" >&2 || fail "$out/merged differs from the unsharded run"
done

# --- 2. failure: task 1 cannot create its shard folder --------------------------------------------
mkdir -p "$work/bad" "$work/bad-job"
echo "not a folder" >"$work/bad/shard-1"
echo "not a folder" >"$work/bad-job/shard-1"
array=$(submit_array "$work/bad")
array_job=$(submit_array "$work/bad-job" --export="ALL,RISKPLAN_CLI=$cli,RISKPLAN_SLURM_MERGE=job")
merge_job=$(submit_merge "$array_job" "$work/bad-job")
log "submitted failing array $array, array $array_job with merge job $merge_job"
wait_jobs "$array,$array_job,$merge_job"
states="$(job_states "$array" | sort | tr '\n' ' ')"
[[ "$states" == "COMPLETED COMPLETED FAILED " || "$states" == "COMPLETED FAILED FAILED " ]] ||
  fail "array $array: task states $states"
[[ -e "$work/bad/shard-1.failed" && ! -e "$work/bad/merged" ]] || fail "a failed shard was merged"
grep -h "not merging $work/bad: of 3 shards, 1 failed (1)" "$work/jobs/slurm-${array}_"*.out >&2 ||
  fail "no task refused the merge with a message naming shard 1"
merge_state="$(job_states "$merge_job")"
[[ "$merge_state" == CANCELLED || "$merge_state" == PENDING ]] ||
  fail "the afterok merge job ran although a task failed ($merge_state)"
[[ ! -e "$work/bad-job/merged" ]] || fail "the merge job merged a failed array"
log "OK: merged tables equal the unsharded run; a failed task stops the merge"

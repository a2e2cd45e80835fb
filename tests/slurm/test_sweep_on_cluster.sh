#!/usr/bin/env bash
# A sweep run locally and through a real one-node Slurm cluster (scripts/slurm-cluster) gives byte-identical
# summary.csv files, also when array tasks are cancelled (pending and running) and the sweep is resubmitted.
# Fails, never skips, when the cluster cannot start. docs/sweeps.md "Running a sweep on Slurm".
# usage: test_sweep_on_cluster.sh INFOSEARCH_CLI SLURM_CLUSTER_SCRIPT
set -euo pipefail

cli=$1
cluster=$2
start_time=$(date +%s)
# A short path: munge's socket lives under it (Unix socket paths are limited to 108 bytes).
work=$(mktemp -d /tmp/infosearch-slurm-XXXXXX)
chmod 0755 "$work"  # munged (user munge) must reach its socket inside
state=$work/cluster

cleanup() {
  local rc=$?
  "$cluster" stop "$state" >/dev/null 2>&1 || echo "test: stopping the cluster failed" >&2
  if [ "$rc" -eq 0 ]; then rm -rf "$work"; else echo "test: kept $work for inspection" >&2; fi
  exit "$rc"
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "--- $* ($(( $(date +%s) - start_time )) s)"; }

step "starting the cluster in $state"
"$cluster" start "$state" || fail "the test cluster did not start (reason above)"
ctld=$(cat "$state/run/slurmctld.pid")
"$cluster" start "$state" >/dev/null || fail "a second start of a running cluster failed"
[ "$(cat "$state/run/slurmctld.pid")" = "$ctld" ] || fail "a second start restarted slurmctld"
"$cluster" status "$state" | grep -q ': up' || fail "status does not say up"
export SLURM_CONF=$state/slurm.conf

# 2 strategies x 2 seeds on a 20x20 grid, evaluated at trials 1..4, then every 4 up to 12.
# shellcheck disable=SC2054  # the commas are the CLI's lists
plan=(--env reacher2 --resolution 20 --strategies informed,random --seeds 1-2 --trials 12
      --eval-schedule 1:4,4 --quiet)

job_ids() { sed -n 's/.*"job_id": *"\([0-9]*\)".*/\1/p' "$1/slurm/jobs.json"; }
task_state() {  # task_state JOB INDEX: Slurm's state word, empty once it left the queue
  squeue --me -h -r -t all -o '%F|%K|%T' | awk -F'|' -v j="$1" -v k="$2" '$1 == j && $2 == k {print $3}'
}

step "local sweep"
"$cli" sweep "${plan[@]}" --jobs 2 --out "$work/local" || fail "local sweep failed"
[ -s "$work/local/summary.csv" ] || fail "local sweep wrote no summary.csv"

step "slurm sweep with --wait"
"$cli" sweep "${plan[@]}" --scheduler slurm --wait --out "$work/on slurm" || fail "slurm sweep --wait failed"
[ -s "$work/on slurm/slurm/sweep.sbatch" ] || fail "no slurm/sweep.sbatch"
grep -q -- '--array=0-3$' "$work/on slurm/slurm/sweep.sbatch" || fail "sweep.sbatch lacks --array=0-3"
[ "$(job_ids "$work/on slurm" | wc -l)" -eq 1 ] || fail "jobs.json should hold one job"
for k in 0 1 2 3; do [ -s "$work/on slurm/slurm/task-$k.log" ] || fail "no task log task-$k.log"; done
cmp "$work/local/summary.csv" "$work/on slurm/summary.csv" || fail "summary.csv differs between local and slurm"

step "resubmitting a finished sweep submits nothing"
out=$("$cli" sweep --scheduler slurm --out "$work/on slurm" 2>&1) || fail "resubmitting a finished sweep failed: $out"
[ "$(job_ids "$work/on slurm" | wc -l)" -eq 1 ] || fail "a finished sweep was submitted again: $out"

step "slurm sweep (live), held: cancel task 3 while pending and task 0 once running"
# --live: simulated runs take seconds, long enough to cancel one mid-run; their outcomes equal the table's.
"$cli" sweep "${plan[@]}" --live --scheduler slurm --sbatch-arg=--hold --out "$work/cancel" \
  || fail "held slurm sweep failed"
job=$(job_ids "$work/cancel")
[ -n "$job" ] || fail "no job id in $work/cancel/slurm/jobs.json"
[ "$(task_state "$job" 3)" = PENDING ] || fail "task 3 of held job $job is not pending"
scancel "${job}_3"
scontrol release "$job"
# Cancel run r0000 as soon as its log has a trial (within 30 s).
log0=$work/cancel/runs/r0000/trials.jsonl
for _ in $(seq 1 300); do
  [ -s "$log0" ] && break
  sleep 0.1
done
scancel "${job}_0"
echo "cancelled task 0 with $( (cat "$log0" 2>/dev/null || true) | wc -l) trials logged"
for _ in $(seq 1 100); do
  case "$(task_state "$job" 0)" in PENDING|RUNNING|COMPLETING) sleep 0.1 ;; *) break ;; esac
done
status=$("$cli" sweep --status "$work/cancel") || fail "sweep --status failed"
echo "$status"
grep -q "slurm job $job" <<<"$status" || fail "sweep --status does not mention job $job"
grep -q "^  r0000: " <<<"$status" || fail "run r0000 is not partial after its task was cancelled mid-run"
[ -e "$work/cancel/runs/r0003/trials.jsonl" ] && [ -s "$work/cancel/runs/r0003/trials.jsonl" ] \
  && fail "run r0003 started although its task was cancelled while pending"

step "resubmitting and waiting"
"$cli" sweep --scheduler slurm --wait --out "$work/cancel" || fail "resubmitted sweep failed"
[ "$(job_ids "$work/cancel" | wc -l)" -eq 2 ] || fail "the resubmission should add exactly one job"
second=$(job_ids "$work/cancel" | tail -n 1)
grep -q -- '--array=.*3' "$work/cancel/slurm/sweep.sbatch" || fail "the resubmission does not run task 3"
status=$("$cli" sweep --status "$work/cancel") || fail "sweep --status failed"
echo "$status"
grep -q "slurm job $second" <<<"$status" || fail "sweep --status does not mention job $second"
cmp "$work/local/summary.csv" "$work/cancel/summary.csv" \
  || fail "summary.csv after cancel + resubmit differs from the local one"

step "sbatch refusing and sbatch missing give clear errors"
set +e
out=$("$cli" sweep "${plan[@]}" --scheduler slurm --partition no-such-partition --out "$work/refused" 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "a refused submission exited 0"
if ! grep -q "sbatch refused" <<<"$out" || ! grep -qi "partition" <<<"$out"; then
  fail "a refused submission does not say why: $out"
fi
set +e
out=$(PATH=/nonexistent "$cli" sweep --scheduler slurm --out "$work/refused" 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "a submission without sbatch exited 0"
grep -q "sbatch" <<<"$out" || fail "a submission without sbatch does not name it: $out"

step "all passed"

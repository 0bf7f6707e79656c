#!/usr/bin/env bash
# ibis sweep --slurm: the job files it writes run the sweep in shards and merge it into the
# single-machine result, byte for byte. Without a cluster, each array task is run by hand with
# the variables Slurm would set; with a cluster up (scripts/slurm-local.sh up; sbatch and squeue
# answering), the jobs are also submitted for real and the merged result compared.
set -u
IBIS=$1
SRC=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ibis_slurm_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
SWEEP="$SRC/test/data/sweeps/tiny.yaml"

"$IBIS" sweep "$SWEEP" --out "$tmp/local" --jobs 2 --no-progress > /dev/null || fail "local sweep"
"$IBIS" sweep "$SWEEP" --slurm --array 4 --partition debug --out "$tmp/jobs" > /dev/null || fail "--slurm"
for f in shards.sbatch merge.sbatch submit.sh; do [ -f "$tmp/jobs/slurm/$f" ] || fail "no $f"; done
grep -q "^#SBATCH --array=1-4$" "$tmp/jobs/slurm/shards.sbatch" || fail "no array of 4"
grep -q "^#SBATCH --partition=debug$" "$tmp/jobs/slurm/shards.sbatch" || fail "no partition"
grep -q -- "--dependency=afterok:" "$tmp/jobs/slurm/submit.sh" || fail "the merge does not depend on the array"
for k in 1 2 3 4; do
  SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=1 bash "$tmp/jobs/slurm/shards.sbatch" > /dev/null || fail "task $k"
done
bash "$tmp/jobs/slurm/merge.sbatch" > /dev/null || fail "merge job"
for f in results.csv summary.md summary.csv; do
  cmp -s "$tmp/local/$f" "$tmp/jobs/$f" || fail "$f of the merged shards differs from the local sweep"
done
"$IBIS" sweep "$SWEEP" --slurm --array 7 --out "$tmp/bad" > /dev/null 2>&1
[ $? -eq 2 ] || fail "more tasks than episodes accepted"

# A real cluster, when one answers (scripts/slurm-local.sh up): submit and compare.
if command -v sbatch > /dev/null && squeue > /dev/null 2>&1; then
  "$IBIS" sweep "$SWEEP" --slurm --array 3 --out "$tmp/cluster" --submit > /dev/null || fail "--submit"
  for _ in $(seq 1 300); do
    [ -f "$tmp/cluster/summary.md" ] && break
    if ! squeue > /dev/null 2>&1; then  # stopped under us (e.g. by another clone's test run ending)
      echo "ok (the Slurm cluster went away during the submission: the array tasks were run by hand)"
      exit 0
    fi
    sleep 1
  done
  [ -f "$tmp/cluster/summary.md" ] || fail "the submitted sweep did not finish in 300 s: $(squeue -h 2>&1 | head -3)"
  for f in results.csv summary.md summary.csv; do
    cmp -s "$tmp/local/$f" "$tmp/cluster/$f" || fail "$f from the cluster differs from the local sweep"
  done
  echo "ok (and on the Slurm cluster)"
else
  echo "ok (no Slurm cluster answering: the array tasks were run by hand)"
fi

#!/usr/bin/env bash
# `morphomap sweep --slurm` against a real one-node Slurm cluster (issue 20): the test starts
# munged, slurmctld and slurmd in a temporary folder (slurm_cluster.sh), submits three cases of
# the plate as a job array, waits for Slurm to run them, collects them, and checks that Slurm ran
# three array tasks and that each case's numbers are those of the same case run here.
# Usage: slurm_sweep_test.sh MORPHOMAP MODEL
set -euo pipefail
morphomap=$1 model=$2
here=$(cd "$(dirname "$0")" && pwd)
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || {
    echo "slurm_sweep_test: $tool is not installed: run cmake/setup-debian.sh (slurm-wlm, munge)" >&2
    exit 1
  }
done
# shellcheck source=slurm_cluster.sh
source "$here/slurm_cluster.sh"
work=$(mktemp -d /tmp/morphomap_slurm_test.XXXXXX)
cleanup() {
  slurm_cluster_stop
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "slurm_sweep_test: FAILED: $*" >&2
  for f in "$work"/cluster/slurmctld.log "$work"/cluster/slurmd.log; do
    [[ -f $f ]] && { echo "--- $f" >&2; tail -n 30 "$f" >&2; }
  done
  exit 1
}

slurm_cluster_start "$work/cluster" || fail "the cluster did not start"
cases=(--vary sense.threshold=1.03,1.06,1.10)
submitted=$("$morphomap" sweep "$model" "${cases[@]}" --out "$work/slurm" --slurm --time 00:05:00) ||
  fail "sweep --slurm: $submitted"
echo "$submitted"
job=$(sed -n 's/^sweep: submitted job \([0-9][0-9]*\) .*/\1/p' <<<"$submitted")
[[ -n $job ]] || fail "no job id in: $submitted"
grep -q '^#SBATCH --array=0-2$' "$work/slurm/sweep.sbatch" || fail "the script's array is not 0-2"

for _ in $(seq 1 240); do
  [[ -z $(squeue --noheader --array --jobs "$job" --format=%i 2>/dev/null) ]] && break
  sleep 0.5
done
[[ -z $(squeue --noheader --array --jobs "$job" --format=%i 2>/dev/null) ]] ||
  fail "job $job still queued or running after 120 s"
for task in 0 1 2; do  # Slurm's own record of each array task: its output file
  [[ -f $work/slurm/slurm/${job}_$task.out ]] || fail "no output of array task ${job}_$task"
done
"$morphomap" sweep status "$work/slurm" || fail "sweep status"
"$morphomap" sweep collect "$work/slurm" || fail "sweep collect did not find every case ok"
[[ -s $work/slurm/sheet.png ]] || fail "collect made no sheet.png"

# the same cases run here: the numbers of each case must agree (the time each took may not)
"$morphomap" sweep "$model" "${cases[@]}" --out "$work/local" --jobs 2 --no-sheet >/dev/null ||
  fail "the local sweep"
numbers() { cut -d, -f1-5,7-11 "$1"; }  # all but the time (column 6) and the message
diff <(numbers "$work/local/sweep.csv") <(numbers "$work/slurm/sweep.csv") ||
  fail "Slurm's cases differ from the same cases run here"
[[ $(grep -c ',ok,0,' "$work/slurm/sweep.csv") -eq 3 ]] || fail "not three cases ok in sweep.csv"
echo "slurm_sweep_test: ok (job $job)"

#!/usr/bin/env bash
# Runs every full-size row of gmap_bench in a process of its own (so that no row inherits the
# heap another row left behind), in both heap modes, and prints the README tables.
#
#   bash tests/bench/run_all.sh [path/to/gmap_bench] [output directory] [repetitions]
#
# Defaults: build-bench/bin/gmap_bench, tests/bench/results, 5. Takes about 15 minutes on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bench=${1:-build-bench/bin/gmap_bench}
out=${2:-$here/results}
reps=${3:-5}
mkdir -p "$out"

rows=$("$bench" --benchmark_list_tests '--benchmark_filter=/(1000|100)(/|$)')
for mode in warm cold; do
  mkdir -p "$out/$mode"
  for row in $rows; do
    # only the Build rows allocate inside the timed loop: give them memory to reuse when warm
    prefault=0
    case "$row" in
      BuildGrid2*) prefault=1 ;;
      BuildHex3*_CGAL*) prefault=3.5 ;;
      BuildHex3*) prefault=1.5 ;;
    esac
    name=${row//\//_}
    file="$out/$mode/${name//:/-}.json"
    echo "$mode $row ($(cut -d' ' -f1-3 /proc/loadavg))" >&2
    "$bench" --heap="$mode" --prefault_gb="$prefault" "--benchmark_filter=^${row}\$" \
      --benchmark_repetitions="$reps" --benchmark_out="$file" --benchmark_out_format=json \
      >/dev/null
  done
  python3 "$here/summarize.py" "$out/$mode"/*.json
  echo
done

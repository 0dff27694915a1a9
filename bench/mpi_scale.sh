#!/usr/bin/env bash
# wtex-encode as one process, under `mpirun -np 1` and under `mpirun -np 2`
# on one session: wall time, peak RSS of each process (/usr/bin/time -v),
# rank 0's collectives (calls, bytes, seconds; from --timings) and whether
# the three files are byte-identical. Prints a markdown table
# (docs/scale.md). Hand-run.
#   bench/mpi_scale.sh SESSION [wtex-encode options…]
#   WTEX_BIN=build/release/bin WTEX_MPI_RUNS="single 1 2" bench/mpi_scale.sh out/fish-session --ratio 20
set -euo pipefail
session=$1
shift
bin=${WTEX_BIN:-build/release/bin}
runs=${WTEX_MPI_RUNS:-single 1 2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cores=$(nproc)
echo "| run | threads per process | wall s | peak RSS per process (GiB) | collectives on rank 0 | MB received by rank 0 | s in collectives on rank 0 | share of the wall | bytes as one process |"
echo "|---|---|---|---|---|---|---|---|---|"
reference=""
for run in $runs; do
  out="$tmp/$run.wtex"
  json="$tmp/$run.json"
  if [ "$run" = single ]; then
    threads=$cores
    launch=()
  else
    threads=$(( cores / run > 0 ? cores / run : 1 ))
    # --bind-to none: OpenMPI binds each of up to 2 processes to one core by
    # default, which would put all of a process's threads on that core.
    launch=(mpirun -np "$run" --bind-to none --oversubscribe --mca btl self,vader)
  fi
  start=$(date +%s.%N)
  "${launch[@]}" sh -c '/usr/bin/time -v -o "$0.${OMPI_COMM_WORLD_RANK:-0}" "$@"' "$tmp/$run.time" \
    "$bin/wtex-encode" "$session" -o "$out" --timings "$json" --threads "$threads" -q "$@" > "$tmp/$run.log" 2>&1 || {
    echo "| $run | failed: $(tail -1 "$tmp/$run.log") |"; continue; }
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  rss=$(for f in "$tmp/$run.time".*; do awk -F': ' '/Maximum resident/ {printf "%.2f ", $2 / 1048576}' "$f"; done)
  read -r calls received seconds < <(python3 -c '
import json, sys
j = json.load(open(sys.argv[1])).get("mpi", {})
print(j.get("collectives", 0), j.get("bytes_received", 0) / 1e6, j.get("collective_seconds", 0.0))' "$json")
  [ -z "$reference" ] && reference="$out"
  same=$(cmp -s "$reference" "$out" && echo yes || echo NO)
  share=$(echo "scale=1; 100 * $seconds / $wall" | bc)
  label=$([ "$run" = single ] && echo "one process" || echo "mpirun -np $run")
  printf '| %s | %s | %.1f | %s| %s | %.1f | %.2f | %s%% | %s |\n' "$label" "$threads" "$wall" "$rss" "$calls" \
    "$received" "$seconds" "$share" "$same"
done

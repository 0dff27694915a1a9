#!/usr/bin/env bash
# Peak RSS per encoder stage (docs/performance.md, "Encoding at scale"): runs
# one niced wtex-encode, samples its VmRSS every 2 s beside the stage its
# progress line shows, and prints the largest RSS per stage in GiB.
#
#   bench/stage_rss.sh SESSION OUT.wtex [wtex-encode options...]
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: bench/stage_rss.sh SESSION OUT.wtex [options...]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${WTEX_BIN:-$root/build/release/bin}
session=$1 out=$2
shift 2
log=$(mktemp) samples=$(mktemp)
trap 'rm -f "$log" "$samples"' EXIT
nice "$bin/wtex-encode" "$session" -o "$out" --force "$@" 2> "$log" > /dev/null &
pid=$!
while kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/VmRSS/ { print $2 }' "/proc/$pid/status" 2> /dev/null || true)
  stage=$(tr '\r' '\n' < "$log" | tail -1 | cut -c1-26 | sed 's/ *$//')
  [ -n "$rss" ] && echo "$rss|$stage" >> "$samples"
  sleep 2
done
wait "$pid" || { echo "stage_rss.sh: wtex-encode failed:" >&2; tail -3 "$log" >&2; exit 1; }
awk -F'|' '{ s = $2 == "" ? "(start)" : $2; if (!(s in peak)) order[++n] = s; if ($1 > peak[s]) peak[s] = $1 }
           END { for (i = 1; i <= n; ++i) printf "%-28s %.2f GiB\n", order[i], peak[order[i]] / 1048576 }' "$samples"

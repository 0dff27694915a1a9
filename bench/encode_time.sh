#!/usr/bin/env bash
# Wall time, peak RSS and result of wtex-encode on one session, run REPEATS
# times (median printed), optionally beside a baseline build alternated with
# it in the same run, so that the ratio of the two is measured under the same
# load. Prints a markdown table (docs/performance.md, "Encode time").
#   bench/encode_time.sh SESSION [wtex-encode options...]
#   WTEX_BASELINE=/path/to/old/wtex-encode WTEX_REPEATS=3 bench/encode_time.sh out/fish-session --ratio 20
set -euo pipefail
session=${1:?usage: bench/encode_time.sh SESSION [wtex-encode options...]}
shift
bin=${WTEX_BIN:-build/release/bin/wtex-encode}
baseline=${WTEX_BASELINE:-}
repeats=${WTEX_REPEATS:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One encode: "wall_s rss_gib passes psnr ratio" on stdout (passes: the budget iterations).
run_one() {
  local exe=$1 tag=$2
  shift 2
  /usr/bin/time -v -o "$tmp/time" "$exe" "$session" -o "$tmp/$tag.wtex" --force --timings "$tmp/$tag.json" "$@" \
    > "$tmp/log" 2>&1 || { echo "$exe failed:" >&2; tail -3 "$tmp/log" >&2; exit 1; }
  python3 - "$tmp/time" "$tmp/$tag.json" <<'PY'
import json, sys
time_lines = open(sys.argv[1]).read().splitlines()
def field(name):
    return next(l.split(': ', 1)[1] for l in time_lines if name in l)
wall = field('Elapsed (wall clock)')
parts = [float(p) for p in wall.split(':')]
seconds = parts[-1] + 60 * parts[-2] + (3600 * parts[-3] if len(parts) > 2 else 0)
rss_gib = int(field('Maximum resident set size')) / 2**20
t = json.load(open(sys.argv[2]))
print(f"{seconds:.2f} {rss_gib:.2f} {t['budget_iterations']} {t['psnr_texel_db']:.2f} {t['ratio']:.2f}")
PY
}

median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }

: > "$tmp/new.rows"
: > "$tmp/old.rows"
for ((i = 0; i < repeats; ++i)); do
  [[ -n $baseline ]] && run_one "$baseline" old "$@" >> "$tmp/old.rows"
  run_one "$bin" new "$@" >> "$tmp/new.rows"
done
[[ -n $baseline ]] && cmp -s "$tmp/old.wtex" "$tmp/new.wtex" && same=yes || same=no

echo "| build | wall s (median of $repeats) | peak RSS GiB | budget passes | PSNR dB | ratio |"
echo "|---|---|---|---|---|---|"
row() {
  local name=$1 rows=$2
  printf '| %s | %s | %s | %s | %s | %s:1 |\n' "$name" "$(cut -d' ' -f1 "$rows" | median)" \
    "$(cut -d' ' -f2 "$rows" | sort -n | tail -1)" "$(tail -1 "$rows" | cut -d' ' -f3)" \
    "$(tail -1 "$rows" | cut -d' ' -f4)" "$(tail -1 "$rows" | cut -d' ' -f5)"
}
[[ -n $baseline ]] && row "baseline ($baseline)" "$tmp/old.rows"
row "$bin" "$tmp/new.rows"
if [[ -n $baseline ]]; then
  ratio=$(echo "scale=2; $(cut -d' ' -f1 "$tmp/old.rows" | median) / $(cut -d' ' -f1 "$tmp/new.rows" | median)" | bc)
  echo
  echo "speed-up ${ratio}x; containers byte-identical: $same; load average $(cut -d' ' -f1-3 /proc/loadavg)"
fi

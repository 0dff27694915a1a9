#!/usr/bin/env bash
# Encoder memory and time over face counts (docs/performance.md, "Encoding at
# scale"). Hand-run, never by CI: the 1M-face scene takes hours on 2 cores.
#
#   bench/scale_table.sh [-m M] [--ratio R] [--store auto|memory|disk] [SCENE...]
#
# SCENE: a file in assets/scenes/ without .json (default: fish duck-70k).
# Each scene is simulated once into out/scale/<scene>-session (kept for the
# next run), then encoded; both under /usr/bin/time -v, niced. Prints one
# Markdown row per scene; the logs stay in out/scale/.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${WTEX_BIN:-$root/build/release/bin}
out=$root/out/scale
m=16
ratio=20
store=auto
scenes=()
while [ $# -gt 0 ]; do
  case $1 in
    -m) m=$2; shift 2 ;;
    --ratio) ratio=$2; shift 2 ;;
    --store) store=$2; shift 2 ;;
    -*) echo "scale_table.sh: unknown option $1" >&2; exit 2 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[ ${#scenes[@]} -gt 0 ] || scenes=(fish duck-70k)
mkdir -p "$out"

# "wall seconds peak-RSS-GB" from a /usr/bin/time -v log.
time_figures() {
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + t[i] }
              /Maximum resident set size/ { rss = $2 / 1048576 }
              END { printf "%.1f %.2f", s, rss }' "$1"
}

echo "| scene | faces | simulate s | simulate GB | encode s | encode peak GB | store | valid samples | µs per valid sample | ratio | PSNR dB |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for scene in "${scenes[@]}"; do
  json=$root/assets/scenes/$scene.json
  [ -f "$json" ] || { echo "scale_table.sh: $json: no such scene" >&2; exit 2; }
  session=$out/$scene-session
  if [ ! -f "$session/session.json" ]; then
    nice /usr/bin/time -v "$bin/wtex-simulate" "$json" -o "$session" --quiet 2> "$out/$scene-simulate.time"
  fi
  sim="n/a n/a"
  [ -f "$out/$scene-simulate.time" ] && sim=$(time_figures "$out/$scene-simulate.time")
  tag=$scene-m$m-r$ratio-$store
  nice /usr/bin/time -v "$bin/wtex-encode" "$session" -o "$out/$tag.wtex" -m "$m" --ratio "$ratio" \
    --sample-store "$store" -q --timings "$out/$tag.json" --force > "$out/$tag.log" 2> "$out/$tag.time"
  read -r enc_s enc_gb <<< "$(time_figures "$out/$tag.time")"
  read -r faces samples ratio_got psnr used <<< "$(python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
print(r["faces"], r["valid_samples"], "%.2f" % r["ratio"], "%.2f" % r["psnr_texel_db"], r["sample_store"])' "$out/$tag.json")"
  us=$(awk -v s="$enc_s" -v n="$samples" 'BEGIN { printf "%.2f", (n > 0 ? 1e6 * s / n : 0) }')
  read -r sim_s sim_gb <<< "$sim"
  echo "| $scene | $faces | $sim_s | $sim_gb | $enc_s | $enc_gb | $used | $samples | $us | $ratio_got | $psnr |"
done

#!/usr/bin/env bash
# Rate-distortion of the compact residual quantization step (--compact-step,
# a multiple of the selection threshold) at matched bytes: one wtex-encode per
# (step, ratio) on one session, and the coefficient section's bits per kept
# coefficient from wtex-inspect. Prints a markdown table (docs/results.md,
# "Quantization step"). Hand-run: about 30 s per encode on fish.
#   bench/compact_step_sweep.sh [SESSION] [BIN_DIR]
#   WTEX_STEPS="1 1.5 2" WTEX_RATIOS="20 100" bench/compact_step_sweep.sh out/fish-session
set -euo pipefail
session=${1:-out/fish-session}
bin=${2:-build/release/bin}
steps=${WTEX_STEPS:-0.75 1 1.25 1.5 1.75 2}
ratios=${WTEX_RATIOS:-20 100}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| ratio | --compact-step | PSNR (texel) dB | ratio reached | kept coefficients | bits per kept coefficient | encode s |"
echo "|---|---|---|---|---|---|---|"
for r in $ratios; do
  for f in $steps; do
    out="$tmp/r$r-f$f.wtex"
    start=$(date +%s.%N)
    log=$("$bin/wtex-encode" "$session" -o "$out" --storage compact --ratio "$r" --compact-step "$f" -q 2>&1) || {
      echo "| $r | $f | failed: $(echo "$log" | tail -1) | | | | |"; continue; }
    secs=$(echo "$(date +%s.%N) - $start" | bc)
    psnr=$(echo "$log" | sed -n 's/^PSNR (texel) *\([0-9.]*\) dB.*/\1/p')
    reached=$(echo "$log" | sed -n 's/.*-> ratio \([0-9.]*\):1.*/\1/p')
    inspect=$("$bin/wtex-inspect" "$out")
    section=$(echo "$inspect" | awk '$2 == "coefficients" {print $5}')
    kept=$(echo "$inspect" | sed -n 's/.* \([0-9]*\) entries,.*/\1/p')
    bits=$(echo "scale=3; $section * 8 / $kept" | bc)
    printf '| %s | %s | %s | %s:1 | %s | %s | %.1f |\n' "$r" "$f" "$psnr" "$reached" "$kept" "$bits" "$secs"
  done
done

#!/usr/bin/env bash
# --texel-density auto against fixed patch sides at matched bytes
# (docs/performance.md, "Texel density from the views").
#
#   bench/texel_density.sh SESSION_DIR [RATIO] [SIDES...]
#
# For each fixed side m (default 16 8 4) it encodes at --ratio RATIO
# (default 20), then encodes auto at the ratio that gives the same container
# bytes (auto's raw bytes / m's container bytes), and scores both with
# wtex-eval. The texel PSNR of two layouts is over different texel samples;
# the image-space PSNR (the re-rendered photographs against the captured
# ones) is what compares them. Prints one row per encode: layout, container
# bytes, ratio of its own raw samples, texel PSNR, image PSNR, encode wall
# seconds and peak RSS (/usr/bin/time -v).
set -euo pipefail
session=${1:?usage: bench/texel_density.sh SESSION_DIR [RATIO] [SIDES...]}
ratio=${2:-20}
shift $(( $# >= 2 ? 2 : 1 ))
sides=("$@")
[ ${#sides[@]} -gt 0 ] || sides=(16 8 4)
bin=${WTEX_BIN:-build/release/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

json_field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

# encode NAME ARGS...: one encode and its score; prints the row.
encode() {
  local name=$1
  shift
  /usr/bin/time -v "$bin/wtex-encode" "$session" -o "$tmp/$name.wtex" --timings "$tmp/$name.json" --quiet "$@" \
    2> "$tmp/$name.time" > /dev/null
  "$bin/wtex-eval" "$tmp/$name.wtex" "$session" --quiet -o "$tmp/$name.eval.json"
  python3 - "$name" "$tmp/$name.json" "$tmp/$name.eval.json" "$tmp/$name.time" <<'EOF'
import json, re, sys
name, enc, ev, tv = sys.argv[1:]
e, v = json.load(open(enc)), json.load(open(ev))
t = open(tv).read()
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 2**20
print(f"{name:<10} {e['container_bytes']:>10} {e['ratio']:>8.2f} {v['psnr_db']:>8.2f} {v['psnr_image_db']:>8.2f} "
      f"{e['total_seconds']:>8.2f} {rss:>6.2f}")
EOF
}

printf '%-10s %10s %8s %8s %8s %8s %6s\n' layout bytes ratio "texel dB" "image dB" "encode s" GiB
# auto's raw bytes (its valid samples x 3) come from a first auto encode.
encode auto-r"$ratio" --texel-density auto --ratio "$ratio"
raw_auto=$(json_field "$tmp/auto-r$ratio.json" raw_bytes)
for m in "${sides[@]}"; do
  encode "m=$m" -m "$m" --ratio "$ratio"
  bytes=$(json_field "$tmp/m=$m.json" container_bytes)
  matched=$(python3 -c "print($raw_auto / $bytes)")
  encode "auto@m=$m" --texel-density auto --ratio "$matched"
done

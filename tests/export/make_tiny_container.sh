#!/usr/bin/env bash
# ctest fixture "tiny_container": a 144-face sphere, 8 turntable views of
# 64x64 pixels, simulated and encoded with the real tools into OUT_DIR/tiny.wtex
# (a few seconds), for the export and embed tests.
# usage: make_tiny_container.sh BIN_DIR OUT_DIR
set -euo pipefail
bin="$1"
out="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$out"
mkdir -p "$out"
"$bin/wtex-simulate" "$here/tiny_scene.json" -o "$out/session" --quiet
"$bin/wtex-encode" "$out/session" -o "$out/tiny.wtex" -m 8 --coefficients 4000 > "$out/encode.log"
test -s "$out/tiny.wtex"

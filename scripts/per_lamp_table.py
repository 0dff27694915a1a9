#!/usr/bin/python3
"""Markdown table: one n-D encode against one encode per lamp, at matched bytes.

Usage: per_lamp_table.py RD.json PARTS_DIR RATIOS

RD.json is wtex-rd's sweep of the whole turntable × lamp session (its
wavelet-texture points); PARTS_DIR holds one folder per lamp
(split_session.py) with wtex-encode's --timings JSON `wt-R.json` for each
ratio R of the comma list RATIOS. The per-lamp PSNR is over the union of
the lamps' samples: the mean of their squared errors weighted by their
sample counts, so both columns score the same samples.
"""
import glob
import json
import math
import os
import sys


def mse_of(psnr_db):
    return 255.0 ** 2 / 10 ** (psnr_db / 10)  # PSNR = 10 log10(255² / MSE)


def refusal(parts, ratio):
    """The first lamp's reason when some lamp's encode at this ratio failed, else None."""
    for lamp in sorted(glob.glob(os.path.join(parts, "*", ""))):
        if not os.path.exists(os.path.join(lamp, f"wt-{ratio}.json")):
            err = os.path.join(lamp, f"wt-{ratio}.err")
            text = open(err).read().strip() if os.path.exists(err) else "no output"
            return text.splitlines()[-1] if text else "no output"
    return None


def per_lamp(parts, ratio):
    errors = samples = raw = stored = 0
    runs = sorted(glob.glob(os.path.join(parts, "*", f"wt-{ratio}.json")))
    for path in runs:
        with open(path) as f:
            r = json.load(f)
        errors += mse_of(r["psnr_texel_db"]) * r["valid_samples"]
        samples += r["valid_samples"]
        raw += r["raw_bytes"]
        stored += r["container_bytes"]
    if not runs or samples == 0:
        sys.exit(f"per_lamp_table.py: no wt-{ratio}.json under {parts}")
    return 10 * math.log10(255.0 ** 2 / (errors / samples)), raw / stored, len(runs)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        sweep = json.load(f)
    print("| ratio | one n-D encode (turntable × lamp) | one encode per lamp (turntable only) | n-D gain |")
    print("|---|---|---|---|")
    for text in sys.argv[3].split(","):
        target = float(text)
        nd = [p for p in sweep["points"] if p["method"] == "wavelet-texture" and p["target_ratio"] == target]
        if not nd or not nd[0]["reached"]:
            print(f"| {text}:1 | unreachable | | |")
            continue
        nd = nd[0]
        why = refusal(sys.argv[2], text)
        if why:
            print(f"| {text}:1 | {nd['psnr_db']:.2f} dB at {nd['ratio']:.2f}:1 | unreachable: {why} | |")
            continue
        psnr, ratio, lamps = per_lamp(sys.argv[2], text)
        print(f"| {text}:1 | {nd['psnr_db']:.2f} dB at {nd['ratio']:.2f}:1 | {psnr:.2f} dB at {ratio:.2f}:1 "
              f"({lamps} files) | {nd['psnr_db'] - psnr:+.2f} dB |")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Plot a wtex-rd sweep: PSNR (dB) against compression ratio, one line per method
(wavelet-texture, image-based, model-only, eigen-texture, jpeg2000).

Usage: plot_rd.py RD.json OUT.png   (written to a temporary file, then renamed)
"""
import json
import os
import sys

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


# The paper's method solid, the wavelet baselines dashed, the two external
# baselines (eigen-texture, OpenJPEG) dotted, so five curves stay readable.
STYLES = {
    "wavelet-texture": {"marker": "o", "ls": "-", "color": "C0"},
    "image-based": {"marker": "s", "ls": "--", "color": "C1"},
    "model-only": {"marker": "v", "ls": "--", "color": "C2"},
    "eigen-texture": {"marker": "D", "ls": ":", "color": "C3"},
    "jpeg2000": {"marker": "^", "ls": ":", "color": "C4"},
}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        sweep = json.load(f)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    methods = []
    for p in sweep["points"]:
        if p["method"] not in methods:
            methods.append(p["method"])
    for m in methods:
        pts = [p for p in sweep["points"] if p["method"] == m and p["reached"] and p["psnr_db"] != "inf"]
        if not pts:
            continue
        if m == "model-only" and len(pts) == 1:  # paper storage: one fixed size
            ax.axhline(pts[0]["psnr_db"], ls="--", color="gray", label=f"model-only ({pts[0]['ratio']:.1f}:1)")
            continue
        pts.sort(key=lambda p: p["ratio"])
        ax.plot([p["ratio"] for p in pts], [p["psnr_db"] for p in pts], label=m, **STYLES.get(m, {"marker": "o"}))
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}:1"))
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("compression ratio (raw 8-bit texel samples / container bytes without mesh)")
    ax.set_ylabel("texel-space PSNR [dB]")
    ax.set_title(f"{os.path.basename(sweep['session'].rstrip('/'))}, storage {sweep['storage']}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    tmp = sys.argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, sys.argv[2])


if __name__ == "__main__":
    main()

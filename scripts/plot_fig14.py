#!/usr/bin/python3
"""An image grid after the paper's Fig. 14 from wtex-eval --at-images folders.

Usage: plot_fig14.py WORK_DIR POINTS OUT.png

WORK_DIR holds, for point i < POINTS and container C (model.wtex, wt-R.wtex),
the folder pI-C/ (input.png, decoded.png) and pI-C.json written by
`wtex-eval C SESSION --at ... --at-images WORK_DIR/pI-C --json WORK_DIR/pI-C.json`.
One row per point: the input, the model alone, wavelet-texture at each ratio,
each titled with its PSNR against the input at that point.
"""
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def columns(work):
    ratios = sorted(int(re.search(r"wt-(\d+)\.wtex$", p).group(1)) for p in glob.glob(os.path.join(work, "wt-*.wtex")))
    return [("model", "model only")] + [(f"wt-{r}", f"wavelet-texture {r:,}:1") for r in ratios]


def at_text(at):
    short = {"light_azimuth": "φl", "light_zenith": "θl", "view_azimuth": "φv", "view_zenith": "θv"}
    return ", ".join(f"{short.get(k, k)} {v:g}°" for k, v in at.items())


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    work, points, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    cols = columns(work)
    fig, axes = plt.subplots(points, len(cols) + 1, figsize=(2.0 * (len(cols) + 1), 2.2 * points), squeeze=False)
    for i in range(points):
        with open(os.path.join(work, f"p{i}-model.json")) as f:
            at = json.load(f)["at"]
        axes[i][0].imshow(matplotlib.image.imread(os.path.join(work, f"p{i}-model", "input.png")), interpolation="nearest")
        axes[i][0].set_title("input", fontsize=8)
        axes[i][0].set_ylabel(at_text(at), fontsize=7)
        for j, (stem, label) in enumerate(cols, start=1):
            with open(os.path.join(work, f"p{i}-{stem}.json")) as f:
                psnr = json.load(f)["psnr_db"]
            image = matplotlib.image.imread(os.path.join(work, f"p{i}-{stem}", "decoded.png"))
            axes[i][j].imshow(image, interpolation="nearest")
            value = "∞" if psnr == "inf" else f"{psnr:.1f}"
            axes[i][j].set_title(f"{label}\n{value} dB", fontsize=8)
    for row in axes:
        for ax in row:
            ax.set_xticks([])
            ax.set_yticks([])
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)


if __name__ == "__main__":
    main()

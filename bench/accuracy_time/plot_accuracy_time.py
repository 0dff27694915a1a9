#!/usr/bin/python3
"""Plots of a wtex-bench accuracy-time sweep (matplotlib, Agg).

Usage: plot_accuracy_time.py ALL.csv PARETO.csv OUT_DIR

Writes OUT_DIR/<knob>.png for every knob in ALL.csv (texel and image PSNR
against frame ms and against encode seconds; the effects knob against
simulate seconds and frame ms) and OUT_DIR/pareto.png (every codec setting,
texel PSNR against frame ms, with the Pareto front). Each file is written to
a temporary name and renamed.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else None


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def panel(ax, rows, xkey, xlabel):
    pts = [(number(r, xkey), number(r, "psnr_texel_db"), number(r, "psnr_image_db"), r) for r in rows]
    pts = [p for p in pts if p[0] is not None and p[1] is not None]
    missing = [r["setting"] for r in rows if r["status"] == "ok" and number(r, xkey) is None]
    if pts:
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="tab:blue", label="texel space")
        ax.plot([p[0] for p in pts], [p[2] for p in pts], "s--", color="tab:orange", label="image space",
                markersize=4)
        for x, y, _, r in pts:
            ax.annotate(r["value"] + (" *" if r["default"] == "1" else ""), (x, y), textcoords="offset points",
                        xytext=(4, 4), fontsize=7)
    # Times spread over more than a decade (the budget knob) read better on a log axis.
    if pts and min(p[0] for p in pts) > 0 and max(p[0] for p in pts) > 10 * min(p[0] for p in pts):
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("PSNR (dB)")
    ax.grid(True, alpha=0.3)
    if missing:
        ax.text(0.02, 0.02, "not timed: " + ", ".join(missing), transform=ax.transAxes, fontsize=7, color="gray")
    if pts:
        ax.legend(fontsize=7, loc="best")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    with open(sys.argv[2], newline="") as f:
        front = list(csv.DictReader(f))
    out = sys.argv[3]
    knobs = []
    for r in rows:
        if r["knob"] not in knobs:
            knobs.append(r["knob"])
    for k in knobs:
        kr = [r for r in rows if r["knob"] == k]
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        if k == "effects":
            panel(axes[0], kr, "simulate_s", "wtex-simulate seconds")
            panel(axes[1], kr, "frame_ms", "frame ms (GPU decode + draw), new view")
        else:
            panel(axes[0], kr, "frame_ms", "frame ms (GPU decode + draw), new view")
            panel(axes[1], kr, "encode_s", "wtex-encode seconds")
        failed = [r["setting"] for r in kr if r["status"] == "failed"]
        not_run = [r["setting"] for r in kr if r["status"] == "not-run"]
        title = "knob: " + k + "   (* = default)"
        if failed:
            title += "   failed: " + ", ".join(failed)
        if not_run:
            title += "   not run (time limit): " + ", ".join(not_run)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        save(fig, os.path.join(out, k + ".png"))

    fig, ax = plt.subplots(figsize=(8, 5))
    codec = [r for r in rows if r["knob"] != "effects" and r["status"] == "ok" and number(r, "frame_ms") is not None]
    for i, k in enumerate([k for k in knobs if k != "effects"]):
        pts = [r for r in codec if r["knob"] == k]
        if pts:
            ax.scatter([number(r, "frame_ms") for r in pts], [number(r, "psnr_texel_db") for r in pts], s=18,
                       label=k, color=plt.cm.tab10(i % 10))
    if front:
        xs = [number(r, "frame_ms") for r in front]
        ys = [number(r, "psnr_texel_db") for r in front]
        ax.step(xs, ys, where="post", color="black", linewidth=1, label="Pareto front")
        for r, x, y in zip(front, xs, ys):
            ax.annotate(r["knob"] + ": " + r["setting"], (x, y), textcoords="offset points", xytext=(4, -10),
                        fontsize=6)
    xs_all = [number(r, "frame_ms") for r in codec]
    if xs_all and min(xs_all) > 0 and max(xs_all) > 10 * min(xs_all):
        ax.set_xscale("log")
    ax.set_xlabel("frame ms (GPU decode + draw), new view")
    ax.set_ylabel("texel-space PSNR (dB)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("every codec setting of the sweep", fontsize=10)
    fig.tight_layout()
    save(fig, os.path.join(out, "pareto.png"))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Prints docs/results.md's hard-suite summary: per scene, where the dB go.

  hard_split_table.py RESULTS_DIR EVAL_DIR SCENE...

RESULTS_DIR holds each scene's wtex-rd sweep (hard-SCENE.json); EVAL_DIR its
wtex-eval report of the wavelet-texture container at 20:1 (SCENE-wt20.eval.json),
whose model_split and albedo give the per-component columns.
"""
import json
import sys


def best_other(points, ratio):
    """The best PSNR of any method but wavelet-texture that reached `ratio`."""
    others = [p["psnr_db"] for p in points
              if p["method"] != "wavelet-texture" and p["target_ratio"] == ratio and p["reached"]]
    return max(others) if others else None


def wavelet(points, ratio):
    for p in points:
        if p["method"] == "wavelet-texture" and p["target_ratio"] == ratio and p["reached"]:
            return p["psnr_db"]
    return None


def fmt(v, signed=False):
    if v is None:
        return "—"
    return f"{v:+.2f}" if signed else f"{v:.2f}"


def margin(a, b):
    return None if a is None or b is None else a - b


def main():
    results_dir, eval_dir, scenes = sys.argv[1], sys.argv[2], sys.argv[3:]
    print("| scene | albedo vs truth | diffuse part | lobe | model alone | wavelet-texture 20:1 "
          "| best other 20:1 | margin 20:1 | margin 50:1 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for scene in scenes:
        points = json.load(open(f"{results_dir}/hard-{scene}.json"))["points"]
        ev = json.load(open(f"{eval_dir}/{scene}-wt20.eval.json"))
        split = ev.get("model_split", {})
        albedo = ev.get("albedo_psnr_db")
        wt20, wt50 = wavelet(points, 20.0), wavelet(points, 50.0)
        b20, b50 = best_other(points, 20.0), best_other(points, 50.0)
        print(f"| {scene} | {fmt(albedo)} | {fmt(split.get('diffuse_psnr_db'))} | "
              f"{fmt(split.get('specular_psnr_db'))} | {fmt(split.get('model_psnr_db'))} | {fmt(wt20)} | "
              f"{fmt(b20)} | {fmt(margin(wt20, b20), True)} | {fmt(margin(wt50, b50), True)} |")


if __name__ == "__main__":
    main()

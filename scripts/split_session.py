#!/usr/bin/python3
"""Split an image session along one sampling axis into one session per value.

Usage: split_session.py SESSION_DIR AXIS_NAME OUT_DIR

Writes OUT_DIR/<axis>_<k>/session.json for every value k of AXIS_NAME: the
same camera, lights and mesh, the axis removed, and only the images taken at
that value (their files linked, not copied). docs/results.md uses it to
compare one n-D encode of a turntable × lamp session with one encode per
lamp, each a 1-axis tensor.
"""
import json
import os
import sys


def split(session_dir, axis_name, out_dir):
    with open(os.path.join(session_dir, "session.json")) as f:
        session = json.load(f)
    names = [a["name"] for a in session["axes"]]
    if axis_name not in names:
        sys.exit(f"split_session.py: {session_dir}/session.json has no axis '{axis_name}' (axes: {', '.join(names)})")
    if len(names) < 2:
        sys.exit(f"split_session.py: {session_dir}/session.json has one axis only: nothing to split")
    a = names.index(axis_name)
    images = {image["file"] for image in session["images"]}
    # The mesh and what it references (buffers, textures): every other file.
    shared = [n for n in os.listdir(session_dir)
              if n != "session.json" and n not in images and os.path.isfile(os.path.join(session_dir, n))]
    for k in range(len(session["axes"][a]["values"])):
        part = dict(session)
        part["axes"] = [ax for i, ax in enumerate(session["axes"]) if i != a]
        part["images"] = []
        for image in session["images"]:
            if image["indices"][a] != k:
                continue
            kept = dict(image)
            kept["indices"] = [v for i, v in enumerate(image["indices"]) if i != a]
            part["images"].append(kept)
        part.pop("ground_truth", None)  # its noise-free image list follows the full grid
        target = os.path.join(out_dir, f"{axis_name}_{k}")
        os.makedirs(target, exist_ok=True)
        for name in shared + [image["file"] for image in part["images"]]:
            dst = os.path.join(target, name)
            os.makedirs(os.path.dirname(dst) or target, exist_ok=True)
            if not os.path.lexists(dst):
                os.symlink(os.path.abspath(os.path.join(session_dir, name)), dst)
        with open(os.path.join(target, "session.json"), "w") as f:
            json.dump(part, f, indent=1)
        print(target)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    split(*sys.argv[1:])


if __name__ == "__main__":
    main()

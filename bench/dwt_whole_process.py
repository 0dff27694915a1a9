"""Whole-process DWT: `wtex-dwt forward` against a Python script doing
np.load, pywt.wavedecn, pywt.coeffs_to_array and np.save, both run as child
processes on the same .npy file in one run, timed the same way (wall clock
from spawn to exit, plus the child's user and system CPU seconds and peak RSS
from wait4), median of --repeats runs each, alternating so that both see the
same machine state. Both write the same Mallat layout (the test suite checks
wtex-dwt against PyWavelets); wtex-dwt is timed with its default fsync and
with --no-sync (numpy's np.save does not fsync).

Workload (issue 22): float32 (3072, 16, 16, 64), 201 MB, db2, periodization,
3 levels over axes 1-3.

Usage: /usr/bin/python3 bench/dwt_whole_process.py [--dwt build/release/bin/wtex-dwt]
       [--blocks 3072] [--repeats 3] [--dir /tmp] [--threads 0]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

PYWT_SCRIPT = """
import sys, warnings
import numpy as np
import pywt
warnings.simplefilter("ignore", UserWarning)  # level 3 on length 16: fine for periodization
x = np.load(sys.argv[1])
c = pywt.wavedecn(x, "db2", mode="periodization", level=3, axes=(1, 2, 3))
arr, _ = pywt.coeffs_to_array(c, axes=(1, 2, 3))
np.save(sys.argv[2], arr)
"""


def timed(cmd):
    """Wall seconds, user+sys CPU seconds and peak RSS (MB) of one child."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().decode()
    proc.stderr.close()
    if status != 0:
        sys.exit(f"failed ({status}): {' '.join(cmd)}\n{err}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dwt", default="build/release/bin/wtex-dwt")
    ap.add_argument("--blocks", type=int, default=3072)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--dir", default=tempfile.gettempdir())
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(dir=a.dir) as work:
        src = os.path.join(work, "x.npy")
        rng = np.random.default_rng(7)
        np.save(src, rng.standard_normal((a.blocks, 16, 16, 64), dtype=np.float32))
        script = os.path.join(work, "pywt_forward.py")
        with open(script, "w") as f:
            f.write(PYWT_SCRIPT)
        out = os.path.join(work, "c.npy")
        dwt = [a.dwt, "forward", src, "-o", out, "--wavelet", "db2", "--levels", "3", "--axes", "1,2,3",
               "--threads", str(a.threads)]
        runs = {
            "python (np.load, pywt.wavedecn, np.save)": [sys.executable, script, src, out],
            "wtex-dwt forward": dwt,
            "wtex-dwt forward --no-sync": dwt + ["--no-sync"],
        }
        figures = {name: [] for name in runs}
        load_before = os.getloadavg()[0]
        for _ in range(a.repeats):
            for name, cmd in runs.items():
                figures[name].append(timed(cmd))
                os.remove(out)
        mb = os.path.getsize(src) / 1e6
        print(f"input {src}: float32 ({a.blocks}, 16, 16, 64), {mb:.0f} MB; median of {a.repeats}; "
              f"load average {load_before:.1f} before, {os.getloadavg()[0]:.1f} after")
        print(f"{'program':44s} {'wall s':>8s} {'cpu s':>8s} {'peak MB':>8s} {'wall x':>7s} {'cpu x':>7s}")
        first = figures[next(iter(runs))]
        base_wall = statistics.median(w for w, _, _ in first)
        base_cpu = statistics.median(c for _, c, _ in first)
        for name, rows in figures.items():
            wall = statistics.median(w for w, _, _ in rows)
            cpu = statistics.median(c for _, c, _ in rows)
            rss = statistics.median(r for _, _, r in rows)
            # wall, cpu > 0: a process that reads 200 MB takes measurable time.
            print(f"{name:44s} {wall:8.3f} {cpu:8.3f} {rss:8.0f} {base_wall / wall:6.2f}x {base_cpu / cpu:6.2f}x")


if __name__ == "__main__":
    main()

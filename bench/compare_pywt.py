"""DWT throughput: PyWavelets vs the wtex fast transform on the paper's workload.

Workload: float32 tensor (blocks, 16, 16, 64), db2, periodization, 3 levels
over axes 1-3 (blocks = 12288 by default: 805 MB). pywt runs wavedecn and
waverecn (one thread: pywt has no threading); the C++ figures come from
bench_dwt (Google Benchmark) run in the same invocation, on one thread and on
all cores. Prints one table with both and the ratios.

Usage: /usr/bin/python3 bench/compare_pywt.py [--bench build/release/bin/bench_dwt]
       [--blocks 12288] [--repeats 2]
"""
import argparse
import json
import os
import subprocess
import sys
import time
import warnings

import numpy as np
import pywt


def time_pywt(blocks, repeats):
    rng = np.random.default_rng(7)
    x = rng.standard_normal((blocks, 16, 16, 64), dtype=np.float32)
    warnings.simplefilter("ignore", UserWarning)  # level 3 on length 16 "has boundary effects": fine for periodization
    fwd, inv, fwd_cpu, inv_cpu = [], [], [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        coeffs = pywt.wavedecn(x, "db2", mode="periodization", level=3, axes=(1, 2, 3))
        t1, c1 = time.perf_counter(), time.process_time()
        y = pywt.waverecn(coeffs, "db2", mode="periodization", axes=(1, 2, 3))
        t2, c2 = time.perf_counter(), time.process_time()
        fwd.append(t1 - t0)
        inv.append(t2 - t1)
        fwd_cpu.append(c1 - c0)
        inv_cpu.append(c2 - c1)
        del coeffs
    err = float(np.max(np.abs(y - x)))
    n = x.size / 1e6
    return {"wall": (n / min(fwd), n / min(inv)), "cpu": (n / min(fwd_cpu), n / min(inv_cpu)), "err": err}


def run_cpp(bench, blocks):
    out = subprocess.run(
        [bench, f"--blocks={blocks}", "--benchmark_format=json", "--benchmark_min_time=2",
         "--benchmark_filter=BM_(Forward|Inverse)Db2"],
        check=True, capture_output=True, text=True).stdout
    wall, cpu = {}, {}
    elems = blocks * 16 * 16 * 64 / 1e6
    for b in json.loads(out)["benchmarks"]:
        name, threads = b["name"].split("/")[:2]  # BM_ForwardDb2/1/real_time
        assert b["time_unit"] == "ms"
        wall[(name, int(threads))] = b["Melem_per_s"]
        cpu[(name, int(threads))] = elems / (b["cpu_time"] / 1e3)  # main thread's CPU time
    return wall, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--bench", default=os.path.join(root, "build", "release", "bin", "bench_dwt"))
    ap.add_argument("--blocks", type=int, default=12288)
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"compare_pywt.py: {args.bench}: benchmark binary not found (build target bench_dwt)")

    shape = (args.blocks, 16, 16, 64)
    print(f"workload: float32 {shape} ({np.prod(shape) * 4 / 1e6:.0f} MB), db2, periodization, 3 levels, axes 1-3")
    print(f"pywt {pywt.__version__}, numpy {np.__version__}; {os.cpu_count()} CPUs")
    print("load average before: %.2f %.2f %.2f" % os.getloadavg())
    py = time_pywt(args.blocks, args.repeats)
    print(f"pywt round-trip max abs error {py['err']:.2e}")
    wall, cpu = run_cpp(args.bench, args.blocks)
    print("load average after:  %.2f %.2f %.2f" % os.getloadavg())
    threads = sorted({t for (_, t) in wall})
    print()
    print("Throughput in million elements per second (wall clock; pywt is single-threaded):")
    print(f"{'direction':<10} {'pywt':>8} " + " ".join(f"{'wtex ' + str(t) + 'T':>10} {'ratio':>6}" for t in threads))
    for i, (label, key) in enumerate((("forward", "BM_ForwardDb2"), ("inverse", "BM_InverseDb2"))):
        p = py["wall"][i]
        cols = " ".join(f"{wall[(key, t)]:>10.1f} {wall[(key, t)] / p:>5.1f}x" for t in threads)
        print(f"{label:<10} {p:>8.1f} {cols}")
    print()
    print("One thread, per CPU-second (insensitive to other processes competing for the cores):")
    print(f"{'direction':<10} {'pywt':>8} {'wtex 1T':>10} {'ratio':>6}")
    for i, (label, key) in enumerate((("forward", "BM_ForwardDb2"), ("inverse", "BM_InverseDb2"))):
        p = py["cpu"][i]
        print(f"{label:<10} {p:>8.1f} {cpu[(key, 1)]:>10.1f} {cpu[(key, 1)] / p:>5.1f}x")


if __name__ == "__main__":
    main()

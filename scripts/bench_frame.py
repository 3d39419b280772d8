#!/usr/bin/env python3
"""Frame overhead benchmark (docs/tape.md, "Frame overhead"): runs `hfsketch render --stats`
of each binary given on the sphere, the chair (600x600) and the tiger (300x300), the binaries
alternating, and prints the median of each pass (ms), of their sum "frame" (the passes from
the tiles to the read-back), of the whole command's wall time and of its CPU time (all threads:
less disturbed by other load on the machine than the wall times).

    scripts/bench_frame.py --runs 5 OLD_BINARY NEW_BINARY
"""
import argparse
import json
import resource
import statistics
import subprocess
import time

CASES = [("sphere", "models/sphere.hf", "600x600"), ("chair", "models/chair.hf", "600x600"),
         ("tiger", "models/tiger.hf", "300x300")]
FRAME_PASSES = ["tiles", "megapixels", "pixels", "surface colour", "strokes", "colour strokes",
                "lines", "composite", "colour", "readback"]


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(binary, model, size):
    cpu = children_cpu_s()
    start = time.monotonic()
    out = subprocess.run([binary, "render", model, "-o", "/tmp/bench_frame.png", "--size", size,
                          "--stats"], check=True, capture_output=True, text=True).stderr
    wall = 1000.0 * (time.monotonic() - start)
    cpu = 1000.0 * (children_cpu_s() - cpu)
    ms = json.loads(out.strip().splitlines()[-1])["ms"]
    ms["frame"] = sum(ms.get(name, 0.0) for name in FRAME_PASSES)
    ms["command"] = wall
    ms["command cpu"] = cpu
    return ms


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("binaries", nargs="+")
    args = parser.parse_args()
    for name, model, size in CASES:
        times = {k: [] for k in range(len(args.binaries))}
        for binary in args.binaries:
            run(binary, model, size)  # the shader cache warm
        for _ in range(args.runs):
            for k, binary in enumerate(args.binaries):
                times[k].append(run(binary, model, size))
        keys = list(times[0][0])
        print(f"{name} {size}, median of {args.runs} (ms):")
        print("  " + " ".join(f"{k:>10}" for k in ["binary"] + keys))
        for k in range(len(args.binaries)):
            row = [statistics.median(r.get(key, 0.0) for r in times[k]) for key in keys]
            print("  " + f"{k:>10}" + " ".join(f"{v:10.1f}" for v in row))


main()

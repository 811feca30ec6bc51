#!/usr/bin/python3
"""The window while 10^5 elements optimise (issue 14): frames per second and
the time from a snapshot's publication by the worker to the first frame that
shows it, as the window says when it stops (src/app/gui/frame_stats.h).
Under Xvfb the GL is Mesa's llvmpipe: software rendering on the CPU cores
the optimiser also uses, so these figures are a floor for a GPU desktop.

usage: bench/bench_window.py [--vdt build/vdt] [--frames 120]
"""
import argparse
import re
import subprocess
import sys

# About 10^5 elements each: a disk of 50,000 points has ~100,000 triangles,
# a cube of 16,000 points ~100,000 tets.
RUNS = [("2D, disk, 50000 points", ["--random", "50000"]),
        ("3D, cube, 16000 points", ["--random", "16000", "--dim", "3", "--domain", "cube"])]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vdt", default="build/vdt")
    ap.add_argument("--frames", type=int, default=120)
    a = ap.parse_args()
    print("window 1280x800 under Xvfb (llvmpipe, software), playing; %d frames each" % a.frames)
    for name, args in RUNS:
        cmd = ["xvfb-run", "-a", a.vdt, "gui", "--play", "--frames", str(a.frames), "--size", "1280x800"] + args
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
        text = p.stdout + p.stderr
        rate = re.search(r"frame rate: (.*)", text)
        stop = re.search(r"stopped after \d+ frames at (iteration \d+)", text)
        if p.returncode != 0 or not rate:
            print("%s: failed (exit %d)\n%s" % (name, p.returncode, text[-2000:]))
            sys.exit(1)
        print("%s: %s; reached %s" % (name, rate.group(1), stop.group(1) if stop else "?"))


if __name__ == "__main__":
    main()

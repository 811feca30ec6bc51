#!/usr/bin/python3
"""Issue 12's 2D target: `vdt optimize --random 10000 --best` (the disk,
min angle >= 30 degrees) over several seeds, against the plain run on the
same points and CGAL's Delaunay mesher + Lloyd on the unit disk with about
as many vertices (bench/tools/cgal_lloyd_disk2.cpp: CGAL places its own
vertices, boundary included; vdt keeps the scene's vertex count and its
convex hull). Prints a Markdown table: min angle, % of triangles with an
angle below 30 degrees, seconds; and the median and the count of seeds at
or above 30 degrees.

usage: bench/compare_disk2.py [--vdt build/vdt] [--n 10000] [--seeds 12]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

from cgal_tool import cgal_tool


def run(cmd):
    start = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if r.returncode != 0:
        sys.exit("%s failed (exit %d):\n%s" % (" ".join(cmd), r.returncode, r.stdout + r.stderr))
    return r.stdout, seconds


def vdt_row(vdt, n, seed, extra, work):
    out = os.path.join(work, "s%d%s" % (seed, "".join(extra)))
    _, seconds = run([vdt, "optimize", "--random", str(n), "--seed", str(seed), "--quiet", "--no-pictures",
                      "--out", out] + extra)
    with open(os.path.join(out, "stats.json")) as f:
        s = json.load(f)
    return s["before"]["angle_min_deg"], s["after"]["angle_min_deg"], \
        100.0 * s["after"]["frac_min_angle_lt_30"], seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vdt", default="build/vdt")
    ap.add_argument("--n", type=int, default=10000)
    ap.add_argument("--seeds", type=int, default=12)
    args = ap.parse_args()
    vdt = os.path.abspath(args.vdt)
    cgal = cgal_tool(os.path.dirname(vdt), "cgal_lloyd_disk2")
    print("| run | vertices | min angle before | min angle after | % below 30° | seconds |")
    print("|---|---:|---:|---:|---:|---:|")
    best = []
    with tempfile.TemporaryDirectory() as work:
        for seed in range(1, args.seeds + 1):
            for extra in ([], ["--best"]):
                before, after, below, seconds = vdt_row(vdt, args.n, seed, extra, work)
                name = "vdt optimize %s(seed %d)" % ("--best " if extra else "", seed)
                print("| %s | %d | %.4f | %.2f | %.3f | %.1f |" % (name, args.n, before, after, below, seconds))
                if extra:
                    best.append(after)
    line, _ = run([cgal, str(args.n), "100"])
    f = line.split()
    c = dict(zip(f[0::2], f[1::2]))
    print("| CGAL Mesh_2 + lloyd_optimize_mesh_2 (100 iterations) | %s | | %.2f | %.3f | %.1f |" %
          (c["vertices"], float(c["min_angle"]), float(c["below30_pct"]),
           float(c["refine_s"]) + float(c["lloyd_s"])))
    print()
    print("--best: median %.2f°, %d of %d seeds at or above 30°, lowest %.2f°" %
          (statistics.median(best), sum(1 for a in best if a >= 30.0), len(best), min(best)))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""2D Delaunay, whole process (issue 14): `vdt triangulate --in POINTS.xyz
--out MESH.off` against a CGAL program doing the same (read the points,
Delaunay_triangulation_2, write OFF; bench/tools/cgal_triangulate2.cpp, its
I/O as fast as vdt's), on the same file of N uniform random points in the
unit disk. The two alternate K times; the script prints each one's median
wall time and the median of the pairs' ratios, and checks that both wrote
the same triangles.

usage: bench/whole_process2.py [--vdt build/vdt] [--n 1000000] [--runs 5]
"""
import argparse
import os
import random
import statistics
import subprocess
import sys
import time

from cgal_tool import cgal_tool


def write_points(path, n, seed):
    rng = random.Random(seed)
    with open(path, "w") as f:
        k = 0
        while k < n:
            x, y = 2 * rng.random() - 1, 2 * rng.random() - 1
            if x * x + y * y < 1:
                f.write("%r %r\n" % (x, y))
                k += 1


def triangles(path):
    with open(path) as f:
        assert f.readline().strip() == "OFF"
        nv, nf, _ = map(int, f.readline().split())
        pts = [tuple(map(float, f.readline().split()[:2])) for _ in range(nv)]
        tris = set()
        for _ in range(nf):
            a, b, c = map(int, f.readline().split()[1:4])
            tris.add(tuple(sorted((pts[a], pts[b], pts[c]))))
    return tris


def timed(cmd):
    start = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if r.returncode != 0:
        sys.exit("%s failed (exit %d):\n%s" % (" ".join(cmd), r.returncode, r.stdout + r.stderr))
    return seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vdt", default="build/vdt")
    ap.add_argument("--n", type=int, default=1000000)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--dir", default="build/bench_whole_process2")
    a = ap.parse_args()
    os.makedirs(a.dir, exist_ok=True)
    cgal = cgal_tool(os.path.dirname(os.path.abspath(a.vdt)), "cgal_triangulate2")
    points = os.path.join(a.dir, "points_%d.xyz" % a.n)
    if not os.path.exists(points):
        write_points(points, a.n, 1)
    vdt_off, cgal_off = os.path.join(a.dir, "vdt.off"), os.path.join(a.dir, "cgal.off")
    vdt_cmd = [a.vdt, "triangulate", "--in", points, "--out", vdt_off]
    cgal_cmd = [cgal, points, cgal_off]
    timed(vdt_cmd)  # warm the page cache for both
    timed(cgal_cmd)
    v, c = [], []
    for _ in range(a.runs):
        v.append(timed(vdt_cmd))
        c.append(timed(cgal_cmd))
    same = triangles(vdt_off) == triangles(cgal_off)
    print("2D Delaunay, whole process (read .xyz, build, write .off), %d points, %d alternating runs" %
          (a.n, a.runs))
    print("  vdt triangulate   median %.3f s" % statistics.median(v))
    print("  CGAL program      median %.3f s" % statistics.median(c))
    print("  vdt / CGAL        %.2f (median of the pairs' ratios)" %
          statistics.median(x / y for x, y in zip(v, c)))
    print("  same triangles:   %s" % ("yes" if same else "NO"))
    if not same:
        sys.exit(1)


if __name__ == "__main__":
    main()

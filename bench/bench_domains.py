#!/usr/bin/python3
"""Time per iteration of `vdt optimize` on Gmsh meshes of real domains against
the convex case of the same size.

For each domain (3D: a torus, a box with a spherical cavity; 2D: a plate with
two round holes) and each target size (10^4 and 10^5 vertices by default),
Gmsh makes the raw mesh (Mesh.Optimize=0, tests/tools/gmsh_domain.py; the
mesh size is tuned once so the vertex count lands near the target), and
`vdt optimize --in FILE` runs the fast scheme for a few iterations with the
domain's boundary kept. The convex case is `vdt optimize --random N` with N
the domain mesh's vertex count (3D: the cube scene, 2D: the disk scene):
the Delaunay mesh of random points, its hull fixed. Both use all cores.
Figures: vertices, simplices, median seconds per iteration (iterations 2..,
from history.csv), and the ratio domain / convex.

usage: bench/bench_domains.py [--vdt build/vdt] [--sizes 10000,100000]
                              [--iters 6] [--shapes torus,box-cavity,plate-holes]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
GMSH_DOMAIN = os.path.join(HERE, "..", "tests", "tools", "gmsh_domain.py")

# Mesh size that gives roughly 10^4 vertices, from one measured run each;
# the count scales as size^-dim.
SIZE_AT_1E4 = {"torus": 0.070, "box-cavity": 0.090, "plate-holes": 0.0257}
DIM = {"torus": 3, "box-cavity": 3, "plate-holes": 2}


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: %s\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))
    return r.stdout


def make_mesh(shape, target, folder):
    ext = ".mesh" if DIM[shape] == 3 else ".off"
    path = os.path.join(folder, "%s_%d%s" % (shape, target, ext))
    size = SIZE_AT_1E4[shape] * (1e4 / target) ** (1.0 / DIM[shape])
    for _ in range(2):
        run(["/usr/bin/python3", GMSH_DOMAIN, shape, path, "--size", repr(size)])
        vertices = count_vertices(path)
        if abs(vertices - target) < 0.2 * target:
            break
        size *= (vertices / target) ** (1.0 / DIM[shape])
    return path, vertices


def count_vertices(path):
    with open(path) as f:
        if path.endswith(".off"):
            f.readline()
            return int(f.readline().split()[0])
        lines = iter(f)
        for line in lines:
            if line.strip().lower() == "vertices":
                return int(next(lines))
    raise ValueError(path)


def optimize(vdt, scene, iters, out):
    run([vdt, "optimize", *scene, "--out", out, "--iters", str(iters), "--tol", "0", "--quiet", "--no-pictures"])
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    seconds = [float(r["seconds"]) for r in rows[2:]] or [float(r["seconds"]) for r in rows[1:]]
    with open(os.path.join(out, "stats.json")) as f:
        stats = json.load(f)
    return statistics.median(seconds), stats


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vdt", default=os.path.join(HERE, "..", "build", "vdt"))
    ap.add_argument("--sizes", default="10000,100000")
    ap.add_argument("--iters", type=int, default=6)
    ap.add_argument("--shapes", default="torus,box-cavity,plate-holes")
    a = ap.parse_args()
    print("| domain | vertices | simplices | s/iteration | convex case s/iteration | ratio | boundary kept |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for shape in a.shapes.split(","):
            for target in (int(s) for s in a.sizes.split(",")):
                path, vertices = make_mesh(shape, target, tmp)
                t_domain, s_domain = optimize(a.vdt, ["--in", path], a.iters, os.path.join(tmp, "d"))
                convex = ["--random", str(vertices), "--dim", str(DIM[shape])]
                t_convex, _ = optimize(a.vdt, convex, a.iters, os.path.join(tmp, "c"))
                print("| %s | %d | %d | %.4f | %.4f | %.2f | %s |" % (
                    shape, vertices, s_domain["before"]["simplices"], t_domain, t_convex, t_domain / t_convex,
                    s_domain["boundary"]["kept"]), flush=True)


if __name__ == "__main__":
    main()

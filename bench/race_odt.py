#!/usr/bin/python3
"""vdt against CGAL's odt_optimize_mesh_3 on the same cube mesh (issue 14:
"optimisation to convergence of cube 10^4 in less than CGAL's
odt_optimize_mesh_3 on a 10^4-vertex cube mesh, from the same run").

CGAL's Mesh_3 meshes the cube [-1, 1]^3 without its optimisers
(bench/tools/cgal_odt_cube.cpp, compiled on first use into
build/cgal_odt_cube, ~20 s) and times odt_optimize_mesh_3 on it with CGAL's
defaults (to convergence); vdt then optimises that same raw mesh to
convergence (`vdt optimize --in RAW.mesh`, the default fast scheme, boundary
fixed; its own stats.json time, the optimisation alone). Both results are
evaluated by `vdt eval`. CGAL's ODT also moves the boundary vertices over
the domain's surface; vdt keeps them.

usage: bench/race_odt.py [--vdt build/vdt] [--cell-size 0.19] [--threads N]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

from cgal_tool import cgal_tool


def evaluate(vdt, mesh):
    r = subprocess.run([vdt, "eval", mesh], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def row(name, seconds, e):
    return "%-40s %9.2f %8.3f %8.2f %8.2f %9.2f" % (name, seconds, e["dihedral_min_deg"], e["dihedral_max_deg"],
                                                  100 * e["frac_min_dihedral_lt_10"], 100 * e["energy_ratio"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vdt", default="build/vdt")
    ap.add_argument("--cell-size", type=float, default=0.19)
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args()
    tool = cgal_tool(os.path.dirname(os.path.abspath(a.vdt)), "cgal_odt_cube")
    with tempfile.TemporaryDirectory() as tmp:
        raw, odt, out = (os.path.join(tmp, n) for n in ("raw.mesh", "cgal_odt.mesh", "vdt"))
        r = subprocess.run([tool, str(a.cell_size), raw, odt], capture_output=True, text=True, check=True)
        vertices = int(re.search(r"VERTICES (\d+)", r.stdout).group(1))
        tets = int(re.search(r"TETS (\d+)", r.stdout).group(1))
        cgal_s = float(re.search(r"ODT_SECONDS (\S+)", r.stdout).group(1))
        cmd = [a.vdt, "optimize", "--in", raw, "--out", out, "--no-pictures", "--quiet"]
        if a.threads:
            cmd += ["--threads", str(a.threads)]
        subprocess.run(cmd, capture_output=True, text=True, check=True)
        stats = json.load(open(os.path.join(out, "stats.json")))
        vdt_s = float(stats["seconds"])
        print("cube [-1,1]^3 by CGAL Mesh_3 (cell size %g): %d vertices, %d tets" % (a.cell_size, vertices, tets))
        print("%-40s %9s %8s %8s %8s %9s" % ("", "seconds", "min dih", "max dih", "% <10deg", "E ratio %"))
        print(row("raw mesh", 0.0, evaluate(a.vdt, raw)))
        print(row("CGAL odt_optimize_mesh_3", cgal_s, evaluate(a.vdt, odt)))
        print(row("vdt optimize (%d iterations%s)" % (stats["iterations"], ", converged" if stats["converged"] else ""),
                  vdt_s, evaluate(a.vdt, os.path.join(out, "after.mesh"))))
        print("vdt / CGAL time: %.2f (target < 1)" % (vdt_s / cgal_s))


if __name__ == "__main__":
    main()

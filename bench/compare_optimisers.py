#!/usr/bin/python3
"""Compare vdt's 3D optimiser with Gmsh's, Netgen's and CGAL's on the same input.

For each shape (default: a sphere of radius 1 and the box with a spherical
cavity, from tests/tools/gmsh_domain.py) Gmsh meshes the geometry without
optimisation (Mesh.Optimize=0) at a given mesh size, and these rows are made
from it:

  raw                     the Gmsh mesh itself (Mesh.Optimize=0)
  vdt                     `vdt optimize --in RAW --out DIR --quiet --no-pictures`
                          (default: fast scheme, never-worse)
  vdt --allow-worse       the same with --allow-worse: the pure ascent, without
                          the never-worse rule, for reference
  vdt --polish            the same with --polish: the non-Delaunay last pass
  vdt --best              the same with --best
  Gmsh Optimize=1         Gmsh's own optimiser: the same geometry and mesh size
                          meshed with Mesh.Optimize=1 (it moves vertices and
                          swaps; the vertex count is reported, not assumed)
  Gmsh + Netgen           that Gmsh mesh, then Netgen's OptimizeVolumeMesh.
                          This stands in for Gmsh's Mesh.OptimizeNetgen=1, which
                          Debian's Gmsh refuses ("Netgen optimizer is not
                          compiled in this version of Gmsh")
  Netgen                  Netgen's OptimizeVolumeMesh (Debian python3-netgen) on
                          the raw mesh; it collapses and splits edges, so the
                          vertex count changes (it is reported)
  CGAL remeshing          CGAL::tetrahedral_isotropic_remeshing on the raw mesh
                          (bench/tools/cgal_remesh.cpp, compiled on first use
                          into build/cgal_remesh, ~20 s): target edge length the
                          input's mean, 3 iterations, remesh_boundaries(false);
                          it splits and collapses edges, so the vertex count
                          changes. CGAL's Mesh_3 optimisers (odt, lloyd,
                          perturb, exude) are not compared: they work on a
                          complex made from CGAL's own domain oracle, not on a
                          given tet mesh.

Every quality number comes from one implementation here: each tet's six
dihedral angles, computed from the written file (read with meshio). Columns:
vertices (those used by a tet), tets, min and max dihedral over all tets, the
percentage of tets whose smallest dihedral is below 10, 20 and 30 degrees and
of tets whose largest is above 160 degrees, the mesh volume's relative change
from the raw mesh (below 1e-14, round-off, printed as 0), and seconds: the
wall time of the command that made the row (for the Gmsh rows that includes
meshing, so subtract the raw row's time to get Gmsh's optimiser alone; for
Netgen only its OptimizeVolumeMesh call, for CGAL only the remeshing call).
vdt's own stats.json is used only as a cross-check of the min and max
dihedral (a note is printed where they differ by more than 1e-3 degrees).

usage: bench/compare_optimisers.py [--vdt build/vdt] [--shapes sphere,box-cavity]
                                   [--sizes sphere=0.12,box-cavity=0.143]
                                   [--quick] [--no-best] [--no-allow-worse]
                                   [--no-netgen] [--netgen-timeout S] [--no-cgal]
                                   [--out DIR]

--sizes gives Gmsh's mesh size per shape (a bare number applies to all
shapes); the defaults give 2566 vertices on the sphere (the issue's case) and
about 2800 on the box-cavity. --quick uses coarser sizes (a few hundred
vertices) for a smoke run of a few seconds.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import meshio
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
GMSH_DOMAIN = os.path.join(HERE, "..", "tests", "tools", "gmsh_domain.py")
PYTHON = "/usr/bin/python3"

# Gmsh mesh size per shape: the default is the sphere (2566 vertices)
# and a box-cavity near 3000 vertices (the count is not monotonic in the size:
# 0.141 gives 3363, 0.143 gives 2821, 0.145 gives 2751).
DEFAULT_SIZES = {"sphere": 0.12, "box-cavity": 0.143, "torus": 0.10}
QUICK_SIZES = {"sphere": 0.25, "box-cavity": 0.3, "torus": 0.2}

# --------------------------------------------------------------------------
# Quality: one implementation for every row


def read_tets(path):
    """Points and tets (index array n x 4) of a mesh file, via meshio."""
    m = meshio.read(path)
    blocks = [c.data for c in m.cells if c.type == "tetra"]
    if not blocks:
        raise RuntimeError("%s: no tetrahedra" % path)
    return np.asarray(m.points, dtype=float)[:, :3], np.concatenate(blocks).astype(np.int64)


def dihedral_angles(points, tets):
    """Each tet's six dihedral angles in degrees (n x 6).

    The angle at edge (i, j) is pi minus the angle between the outward normals
    of the two faces that share it, the faces opposite the other two vertices
    k and l. A flat tet gets angles of 0 and 180 degrees.
    """
    v = points[tets]  # n x 4 x 3
    normals = []
    for a in range(4):
        b, c, d = [x for x in range(4) if x != a]
        n = np.cross(v[:, c] - v[:, b], v[:, d] - v[:, b])
        # Point away from the opposite vertex a.
        side = np.einsum("ij,ij->i", n, v[:, a] - v[:, b])
        n[side > 0] *= -1
        length = np.linalg.norm(n, axis=1)
        normals.append(n / np.where(length > 0, length, 1.0)[:, None])
    angles = []
    for i in range(4):
        for j in range(i + 1, 4):
            k, l = [x for x in range(4) if x not in (i, j)]
            cos = np.clip(np.einsum("ij,ij->i", normals[k], normals[l]), -1.0, 1.0)
            angles.append(180.0 - np.degrees(np.arccos(cos)))
    return np.stack(angles, axis=1)


def volume(points, tets):
    v = points[tets]
    six = np.einsum("ij,ij->i", np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), v[:, 3] - v[:, 0])
    return float(np.abs(six).sum() / 6)


def quality(path):
    points, tets = read_tets(path)
    ang = dihedral_angles(points, tets)
    lo, hi = ang.min(axis=1), ang.max(axis=1)
    n = len(tets)
    return {
        "vertices": len(np.unique(tets)),
        "tets": n,
        "min": float(lo.min()),
        "max": float(hi.max()),
        "below10": 100.0 * np.count_nonzero(lo < 10) / n,
        "below20": 100.0 * np.count_nonzero(lo < 20) / n,
        "below30": 100.0 * np.count_nonzero(lo < 30) / n,
        "above160": 100.0 * np.count_nonzero(hi > 160) / n,
        "volume": volume(points, tets),
    }


# --------------------------------------------------------------------------
# The optimisers


def run(cmd, timeout=None):
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    seconds = time.perf_counter() - t0
    if r.returncode != 0:
        raise RuntimeError("failed (%d): %s\n%s%s" % (r.returncode, " ".join(cmd), r.stdout[-2000:], r.stderr[-2000:]))
    return seconds, r.stdout


def gmsh_mesh(shape, size, out, optimize):
    cmd = [PYTHON, GMSH_DOMAIN, shape, out, "--size", repr(size)]
    if optimize:
        cmd.append("--optimize")
    return run(cmd)[0]


def vdt_optimize(vdt, src, folder, extra):
    shutil.rmtree(folder, ignore_errors=True)
    seconds, _ = run([vdt, "optimize", "--in", src, "--out", folder, "--quiet", "--no-pictures", *extra])
    with open(os.path.join(folder, "stats.json"), encoding="utf-8") as f:
        stats = json.load(f)
    return seconds, os.path.join(folder, "after.mesh"), stats


def netgen_optimize(src, out, timeout):
    """Netgen's OptimizeVolumeMesh in a child process (it prints a lot and
    may take long); returns the seconds of the call itself."""
    _, stdout = run([PYTHON, os.path.abspath(__file__), "--netgen-worker", src, out], timeout=timeout)
    for line in stdout.splitlines():
        if line.startswith("NETGEN_SECONDS "):
            return float(line.split()[1])
    raise RuntimeError("netgen worker printed no time")


def netgen_worker(src, out):
    """Loads SRC into a Netgen mesh (tets, and the boundary triangles as one
    face descriptor), runs OptimizeVolumeMesh with Netgen's defaults and
    writes OUT (Medit .mesh, via meshio)."""
    import netgen.meshing as ngm
    from netgen.csg import Pnt

    m = meshio.read(src)
    tets = np.concatenate([c.data for c in m.cells if c.type == "tetra"])
    tris = np.concatenate([c.data for c in m.cells if c.type == "triangle"])
    mesh = ngm.Mesh(dim=3)
    ids = [mesh.Add(ngm.MeshPoint(Pnt(*map(float, p[:3])))) for p in m.points]
    fd = mesh.Add(ngm.FaceDescriptor(surfnr=1, domin=1, domout=0, bc=1))
    for t in tris:
        mesh.Add(ngm.Element2D(fd, [ids[i] for i in t]))
    for t in tets:
        # Netgen's tets have the opposite orientation to Gmsh's: without the
        # swap its badness is ~1e15 and it optimises nothing.
        mesh.Add(ngm.Element3D(1, [ids[t[0]], ids[t[2]], ids[t[1]], ids[t[3]]]))
    t0 = time.perf_counter()
    mesh.OptimizeVolumeMesh()
    seconds = time.perf_counter() - t0
    points = np.array([[p[0], p[1], p[2]] for p in mesh.Points()])
    cells = np.array([[v.nr - 1 for v in e.vertices] for e in mesh.Elements3D()])
    meshio.write(out, meshio.Mesh(points, [("tetra", cells)]), file_format="medit")
    print("NETGEN_SECONDS %r" % seconds)


def cgal_binary(build_dir):
    """build/cgal_remesh, compiled from bench/tools/cgal_remesh.cpp when missing or
    older than its source; None (and why) where that fails."""
    src = os.path.join(HERE, "tools", "cgal_remesh.cpp")
    exe = os.path.join(build_dir, "cgal_remesh")
    if os.path.exists(exe) and os.path.getmtime(exe) >= os.path.getmtime(src):
        return exe, None
    if not shutil.which("g++") or not os.path.exists("/usr/include/CGAL/tetrahedral_remeshing.h"):
        return None, "no g++ or no CGAL headers (libcgal-dev), CGAL row skipped"
    os.makedirs(build_dir, exist_ok=True)
    cmd = ["g++", "-O2", "-std=c++17", "-DNDEBUG", src, "-o", exe, "-lgmp", "-lmpfr"]
    print("compiling %s (once, ~20 s) ..." % exe, file=sys.stderr, flush=True)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return None, "compiling cgal_remesh failed: " + (r.stderr.strip().splitlines() or ["?"])[0]
    return exe, None


def cgal_remesh(exe, src, out, timeout):
    _, stdout = run([exe, src, out, "3"], timeout=timeout)
    for line in stdout.splitlines():
        if line.startswith("CGAL_SECONDS "):
            return float(line.split()[1])
    raise RuntimeError("cgal_remesh printed no time")


# --------------------------------------------------------------------------
# The table


def fmt_row(shape, name, q, raw, seconds):
    dv = (q["volume"] - raw["volume"]) / raw["volume"]
    return "| %s | %s | %d | %d | %.2f | %.2f | %.3f | %.2f | %.2f | %.3f | %s | %.2f |" % (
        shape, name, q["vertices"], q["tets"], q["min"], q["max"], q["below10"], q["below20"], q["below30"],
        q["above160"], "0" if abs(dv) < 1e-14 else "%.1e" % dv, seconds)


HEADER = ("| input | optimiser | vertices | tets | min dihedral ° | max dihedral ° | % min < 10° | % min < 20° "
          "| % min < 30° | % max > 160° | volume Δ (rel.) | seconds |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|")


def parse_sizes(text, shapes, quick):
    sizes = dict(QUICK_SIZES if quick else DEFAULT_SIZES)
    if text:
        for item in text.split(","):
            if "=" in item:
                k, v = item.split("=", 1)
                sizes[k] = float(v)
            else:
                sizes.update({s: float(item) for s in shapes})
    missing = [s for s in shapes if s not in sizes]
    if missing:
        sys.exit("compare_optimisers: no size for %s (--sizes SHAPE=H)" % ",".join(missing))
    return sizes


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--netgen-worker":
        netgen_worker(sys.argv[2], sys.argv[3])
        return
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--vdt", default=os.path.join(HERE, "..", "build", "vdt"))
    ap.add_argument("--shapes", default="sphere,box-cavity", help="gmsh_domain.py 3D shapes")
    ap.add_argument("--sizes", default="", help="Gmsh mesh size: SHAPE=H,... or one H for all")
    ap.add_argument("--quick", action="store_true", help="coarse meshes, a smoke run of seconds")
    ap.add_argument("--no-best", action="store_true", help="skip the vdt --best row")
    ap.add_argument("--no-allow-worse", action="store_true", help="skip the vdt --allow-worse row")
    ap.add_argument("--no-netgen", action="store_true", help="skip the Netgen rows")
    ap.add_argument("--netgen-timeout", type=float, default=300, help="seconds per Netgen or CGAL run")
    ap.add_argument("--no-cgal", action="store_true", help="skip the CGAL row")
    ap.add_argument("--out", help="keep every mesh in this folder (default: a temporary one)")
    a = ap.parse_args()
    shapes = a.shapes.split(",")
    sizes = parse_sizes(a.sizes, shapes, a.quick)
    vdt = os.path.abspath(a.vdt)
    if not os.access(vdt, os.X_OK):
        sys.exit("compare_optimisers: no vdt at %s (--vdt)" % vdt)
    have_netgen = not a.no_netgen
    if have_netgen:
        try:
            import netgen.meshing  # noqa: F401
        except ImportError:
            have_netgen = False
            print("note: no python3-netgen, Netgen rows skipped", file=sys.stderr)

    notes = []
    cgal = None
    if not a.no_cgal:
        cgal, why = cgal_binary(os.path.dirname(vdt))
        if why:
            notes.append(why)

    tmp = None
    if a.out:
        folder = os.path.abspath(a.out)
        os.makedirs(folder, exist_ok=True)
    else:
        tmp = tempfile.TemporaryDirectory()
        folder = tmp.name
    print(HEADER, flush=True)
    try:
        for shape in shapes:
            h = sizes[shape]
            label = "%s h=%g" % (shape, h)
            raw_path = os.path.join(folder, "%s_raw.mesh" % shape)
            t_raw = gmsh_mesh(shape, h, raw_path, optimize=False)
            raw = quality(raw_path)
            print(fmt_row(label, "raw Gmsh (Optimize=0)", raw, raw, t_raw), flush=True)

            variants = [("vdt optimize", [])]
            if not a.no_allow_worse:
                variants.append(("vdt optimize --allow-worse", ["--allow-worse"]))
            if not a.no_best:
                variants.append(("vdt optimize --polish", ["--polish"]))
                variants.append(("vdt optimize --best", ["--best"]))
            for name, extra in variants:
                sub = os.path.join(folder, "%s_vdt%s" % (shape, "".join(extra).replace("-", "_")))
                t, path, stats = vdt_optimize(vdt, raw_path, sub, extra)
                q = quality(path)
                print(fmt_row(label, name, q, raw, t), flush=True)
                check = stats_dihedrals(stats)
                if check and (abs(check[0] - q["min"]) > 1e-3 or abs(check[1] - q["max"]) > 1e-3):
                    notes.append("%s, %s: stats.json says %.4f°–%.4f°, the script %.4f°–%.4f°" % (
                        shape, name, check[0], check[1], q["min"], q["max"]))

            gmsh_path = os.path.join(folder, "%s_gmsh_opt.mesh" % shape)
            t_gmsh = gmsh_mesh(shape, h, gmsh_path, optimize=True)
            print(fmt_row(label, "Gmsh Optimize=1", quality(gmsh_path), raw, t_gmsh), flush=True)

            if have_netgen:
                netgen_rows = (("Gmsh Optimize=1 + Netgen", gmsh_path, t_gmsh),
                               ("Netgen OptimizeVolumeMesh", raw_path, 0.0))
                for name, src, base in netgen_rows:
                    out = src.replace(".mesh", "_netgen.mesh")
                    try:
                        t = netgen_optimize(src, out, a.netgen_timeout)
                    except (RuntimeError, subprocess.TimeoutExpired) as e:
                        notes.append("%s, %s: %s" % (shape, name, str(e).splitlines()[0]))
                        continue
                    print(fmt_row(label, name, quality(out), raw, base + t), flush=True)

            if cgal:
                out = raw_path.replace(".mesh", "_cgal.mesh")
                try:
                    t = cgal_remesh(cgal, raw_path, out, a.netgen_timeout)
                    print(fmt_row(label, "CGAL tetrahedral remeshing", quality(out), raw, t), flush=True)
                except (RuntimeError, subprocess.TimeoutExpired) as e:
                    notes.append("%s, CGAL: %s" % (shape, str(e).splitlines()[0]))
    finally:
        if tmp:
            tmp.cleanup()
    for n in notes:
        print("\nnote: " + n)


def stats_dihedrals(stats):
    """vdt's own min and max dihedral of the optimised mesh (stats.json)."""
    after = stats.get("after", {})
    if "dihedral_min_deg" in after and "dihedral_max_deg" in after:
        return after["dihedral_min_deg"], after["dihedral_max_deg"]
    return None


if __name__ == "__main__":
    main()

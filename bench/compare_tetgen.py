#!/usr/bin/env python3
"""Compare vdt's 3D optimiser with TetGen's mesh optimisation on the same points.

For each size N: the cube scene's points (vdt, --random N --dim 3 --domain
cube --seed S), their Delaunay tetrahedralisation, vdt's optimised mesh
(`vdt optimize`, fast scheme) and TetGen's optimised mesh on the same vertex
set. All quality numbers are computed here by one implementation, so the
columns are comparable; vdt's own stats.json is used only as a cross-check.

TetGen 1.5.0 (Debian's /usr/bin/tetgen) runs its optimiser only with -q
after -r or -p: on a plain .node file -O is ignored, and `-r -O...` alone
reconstructs the mesh and writes it back unchanged (the script checks this
each run). The variant used here, on TetGen's own Delaunay mesh tg.1.*, is

    tetgen -V -rq1000/0O<level>/7S0o/<angle> tg.1

-r        reconstruct the Delaunay mesh that `tetgen tg.node` wrote;
-q1000/0  refinement with bounds that no tet violates (radius-edge 1000,
          no dihedral bound): it inserts nothing and switches the optimiser on;
-S0       no Steiner points at all: sliver splitting (scheme bit 4) and the
          boundary splitting that -q would do are refused, so the vertex set
          stays the input's (the script checks the count and the hull);
-O#/7     flips (1) + vertex smoothing (2) + sliver splitting (4, void under
          -S0). In -r mode the interior vertices are free volume vertices, so
          smoothing may move them; hull vertices stay fixed, as in vdt. TetGen
          smooths only the vertices of tets with a max dihedral > 179 degrees
          (a built-in bound without a switch), so few vertices move;
-o/#      flips target tets whose max dihedral exceeds # (TetGen's default 165).

The level is 3 by default, not the issue's 9: it bounds the link level of
TetGen's edge-removal flip search (and the pass count, 2^level - 1). On
1000 random points level 3 took 0.3-0.6 s, level 4 40 s (and was no
better), and level 9 was killed unfinished after 25 minutes (about 13 minutes
of CPU time); --tetgen-level 9 runs it anyway. Even level 3 is erratic: on
2000 points (seed 3) one run spent 63 s in its flip search.
Note that TetGen's flips remove edges, so its meshes have fewer tets than
the Delaunay mesh of the same points; the fractions below are per mesh.

Standard library only. Usage:
    python3 bench/compare_tetgen.py [--vdt build/vdt] [--sizes 1000,10000]
                                    [--seed 1] [--out DIR]
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

# --------------------------------------------------------------------------
# Mesh files


def _data_lines(path):
    """Non-empty lines of a TetGen file, '#' comments removed, as token lists."""
    with open(path, encoding="utf-8") as f:
        for lineno, line in enumerate(f, 1):
            tokens = line.split("#", 1)[0].split()
            if tokens:
                yield lineno, tokens


def read_node(path):
    """TetGen .node: points and the map from file index to position."""
    lines = _data_lines(path)
    try:
        _, header = next(lines)
        count = int(header[0])
    except (StopIteration, ValueError, IndexError):
        raise RuntimeError(f"{path}: no .node header")
    points, index = [], {}
    for lineno, tok in lines:
        if len(points) == count:
            break
        if len(tok) < 4:
            raise RuntimeError(f"{path}:{lineno}: expected 'index x y z'")
        index[int(tok[0])] = len(points)
        points.append((float(tok[1]), float(tok[2]), float(tok[3])))
    if len(points) != count:
        raise RuntimeError(f"{path}: header says {count} points, file has {len(points)}")
    return points, index


def read_ele(path, index):
    """TetGen .ele (4 nodes a tet): tets as tuples of positions in the .node list."""
    lines = _data_lines(path)
    try:
        _, header = next(lines)
        count, corners = int(header[0]), int(header[1])
    except (StopIteration, ValueError, IndexError):
        raise RuntimeError(f"{path}: no .ele header")
    if corners != 4:
        raise RuntimeError(f"{path}: {corners} nodes per tet, expected 4")
    tets = []
    for lineno, tok in lines:
        if len(tets) == count:
            break
        try:
            tets.append(tuple(index[int(t)] for t in tok[1:5]))
        except (KeyError, ValueError):
            raise RuntimeError(f"{path}:{lineno}: bad or unknown vertex index")
    if len(tets) != count:
        raise RuntimeError(f"{path}: header says {count} tets, file has {len(tets)}")
    return tets


def read_tetgen(stem):
    points, index = read_node(stem + ".node")
    return points, read_ele(stem + ".ele", index)


def read_medit(path):
    """Medit ASCII .mesh: the Vertices and Tetrahedra sections (1-based)."""
    tokens = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            tokens.extend(line.split("#", 1)[0].split())
    points, tets = [], []
    dim, i = 3, 0
    try:
        while i < len(tokens):
            key = tokens[i].lower()
            if key == "dimension":
                dim, i = int(tokens[i + 1]), i + 2
            elif key in ("vertices", "tetrahedra"):
                n, i = int(tokens[i + 1]), i + 2
                width = dim + 1 if key == "vertices" else 5  # coordinates or 4 vertices, then a reference
                for _ in range(n):
                    rec = tokens[i:i + width]
                    if len(rec) < width:
                        raise IndexError
                    if key == "vertices":
                        points.append(tuple(float(x) for x in rec[:3]))
                    else:
                        tets.append(tuple(int(v) - 1 for v in rec[:4]))
                    i += width
            else:
                i += 1
    except (ValueError, IndexError):
        raise RuntimeError(f"{path}: malformed Medit file")
    if any(not 0 <= v < len(points) for t in tets for v in t):
        raise RuntimeError(f"{path}: a tet refers to a vertex that does not exist")
    if not points or not tets:
        raise RuntimeError(f"{path}: no Vertices or no Tetrahedra section")
    return points, tets


def read_vtk(path):
    """Legacy ASCII VTK unstructured grid of tetrahedra (0-based)."""
    with open(path, encoding="utf-8") as f:
        tokens = f.read().split()
    points, tets = [], []
    try:
        i = tokens.index("POINTS")
        n = int(tokens[i + 1])
        vals = tokens[i + 3:i + 3 + 3 * n]
        points = [tuple(float(x) for x in vals[k:k + 3]) for k in range(0, 3 * n, 3)]
        i = tokens.index("CELLS")
        m = int(tokens[i + 1])
        i += 3
        for _ in range(m):
            k = int(tokens[i])
            if k != 4:
                raise RuntimeError(f"{path}: a cell with {k} points (tetrahedra only)")
            tets.append(tuple(int(v) for v in tokens[i + 1:i + 5]))
            i += 5
    except (ValueError, IndexError):
        raise RuntimeError(f"{path}: malformed legacy VTK file")
    if len(points) != n or any(not 0 <= v < n for t in tets for v in t):
        raise RuntimeError(f"{path}: malformed legacy VTK file")
    return points, tets


def read_mesh_any(stem):
    """A vdt output mesh `stem.*`, whichever 3D format vdt wrote."""
    if os.path.exists(stem + ".mesh"):
        return read_medit(stem + ".mesh")
    if os.path.exists(stem + ".ele") and os.path.exists(stem + ".node"):
        return read_tetgen(stem)
    if os.path.exists(stem + ".vtk"):
        return read_vtk(stem + ".vtk")
    raise RuntimeError(f"none of {stem}.mesh, {stem}.node + .ele, {stem}.vtk exists")


# --------------------------------------------------------------------------
# Quality measures


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


# Edge (a, b) of a tet and the two faces meeting at it, named by the vertex
# each face leaves out.
_EDGES = ((0, 1, 2, 3), (0, 2, 1, 3), (0, 3, 1, 2), (1, 2, 0, 3), (1, 3, 0, 2), (2, 3, 0, 1))
# Face i (opposite vertex i) with a cyclic order that makes all four
# normals point the same way (all in or all out, by the tet's orientation).
_FACES = ((1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2))


def dihedrals_deg(p):
    """The six interior dihedral angles of tet p (4 points), in degrees.

    With N_i twice the area vector of face i (consistently oriented) and
    6V = |det|, the angle at edge e between faces i and j is
    atan2(6V * |e|, -N_i . N_j): both arguments are well conditioned on
    slivers, where acos of the normals' cosine is not. Orientation-free.
    """
    n = []
    for a, b, c in _FACES:
        n.append(_cross(_sub(p[b], p[a]), _sub(p[c], p[a])))
    six_v = abs(_dot(_sub(p[3], p[0]), n[3]))
    out = []
    for a, b, i, j in _EDGES:
        e = _sub(p[b], p[a])
        out.append(math.degrees(math.atan2(six_v * math.sqrt(_dot(e, e)), -_dot(n[i], n[j]))))
    return out


def hull_vertices(tets):
    """Vertices of the faces that belong to one tet only (the boundary)."""
    count = {}
    for t in tets:
        for skip in range(4):
            f = tuple(sorted(t[k] for k in range(4) if k != skip))
            count[f] = count.get(f, 0) + 1
    hull = set()
    for f, c in count.items():
        if c == 1:
            hull.update(f)
    return hull


def measure(points, tets):
    """The issue's numbers for one mesh."""
    hull = hull_vertices(tets)
    used = set()
    dmin, dmax = 180.0, 0.0
    lt10 = lt20 = interior_slivers = 0
    for t in tets:
        used.update(t)
        d = dihedrals_deg([points[v] for v in t])
        lo, hi = min(d), max(d)
        dmin, dmax = min(dmin, lo), max(dmax, hi)
        if lo < 10.0:
            lt10 += 1
            if not any(v in hull for v in t):
                interior_slivers += 1
        if lo < 20.0:
            lt20 += 1
    m = len(tets)
    return {
        "vertices": len(used),
        "hull_vertices": len(hull),
        "tets": m,
        "dihedral_min_deg": dmin,
        "dihedral_max_deg": dmax,
        "frac_min_dihedral_lt_10": lt10 / m,
        "frac_min_dihedral_lt_20": lt20 / m,
        "interior_slivers": interior_slivers,
        "volume": sum(abs(_dot(_sub(points[t[3]], points[t[0]]),
                                _cross(_sub(points[t[1]], points[t[0]]), _sub(points[t[2]], points[t[0]]))))
                      for t in tets) / 6.0,
    }


def displacement(before_pts, after_pts):
    """(vertices moved, largest move) between two lists of the same vertices."""
    moved, largest = 0, 0.0
    for a, b in zip(before_pts, after_pts):
        d = math.dist(a, b)
        if d > 0.0:
            moved += 1
            largest = max(largest, d)
    return moved, largest


# --------------------------------------------------------------------------
# Running the tools


def run(cmd, cwd=None, timeout=None):
    """Run cmd; returns (seconds, stdout+stderr). Raises with the tool's own words."""
    t0 = time.perf_counter()
    try:
        r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, text=True, timeout=timeout)
    except FileNotFoundError:
        raise RuntimeError(f"{cmd[0]}: not found")
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"{' '.join(cmd)}: no result within {timeout} s")
    seconds = time.perf_counter() - t0
    if r.returncode != 0:
        tail = "\n".join(r.stdout.strip().splitlines()[-5:])
        raise RuntimeError(f"{' '.join(cmd)} failed (exit {r.returncode}):\n{tail}")
    return seconds, r.stdout


def vdt_points(vdt, n, seed, workdir):
    """The cube scene's points and vdt's Delaunay mesh, as TetGen files."""
    seconds, _ = run([vdt, "triangulate", "--random", str(n), "--dim", "3", "--domain", "cube",
                      "--seed", str(seed), "--out", os.path.join(workdir, "points.ele")])
    return os.path.join(workdir, "points"), seconds


def vdt_optimize(vdt, n, seed, workdir):
    out = os.path.join(workdir, f"vdt_{n}")
    if os.path.exists(out):
        shutil.rmtree(out)
    seconds, _ = run([vdt, "optimize", "--random", str(n), "--dim", "3", "--domain", "cube",
                      "--seed", str(seed), "--out", out, "--quiet", "--no-pictures"])
    with open(os.path.join(out, "stats.json"), encoding="utf-8") as f:
        stats = json.load(f)
    return out, stats, seconds


def _tetgen_stats(log):
    """TetGen's own smallest and largest dihedral (its -V statistics), for a cross-check."""
    m = re.search(r"Smallest dihedral:\s*([0-9.eE+-]+)\s*\|\s*Largest dihedral:\s*([0-9.eE+-]+)", log)
    return (float(m.group(1)), float(m.group(2))) if m else None


def tetgen_delaunay(tetgen, node_path, workdir):
    """`tetgen tg.node`: TetGen's Delaunay tetrahedralisation (tg.1.*)."""
    stem = os.path.join(workdir, "tg")
    shutil.copyfile(node_path, stem + ".node")
    seconds, log = run([tetgen, "-V", "tg.node"], cwd=workdir)
    # (TetGen prints dihedral statistics only when it reconstructs or refines.)
    return stem + ".1", seconds, _tetgen_stats(log)


def tetgen_optimize(tetgen, switches, workdir, name, timeout):
    """`tetgen -r... tg.1`: reconstruct TetGen's Delaunay mesh and optimise it.

    Run in its own folder so that variants do not overwrite each other's tg.2.*.
    """
    sub = os.path.join(workdir, name)
    os.makedirs(sub, exist_ok=True)
    for ext in (".node", ".ele"):
        shutil.copyfile(os.path.join(workdir, "tg.1" + ext), os.path.join(sub, "tg.1" + ext))
    seconds, log = run([tetgen, "-V"] + switches + ["tg.1"], cwd=sub, timeout=timeout)
    m = re.search(r"Optimization seconds:\s*([0-9.eE+-]+)", log)
    if not m:
        raise RuntimeError("tetgen did not run its optimiser (no 'Optimization seconds' line)")
    report = {"optimization_seconds": float(m.group(1)), "dihedral_range": _tetgen_stats(log)}
    for key, pat in (("removed_edges", r"Removed (\d+) edges"), ("smoothed_points", r"Smoothed (\d+) points"),
                     ("split_slivers", r"Split (\d+) (?:bad tets|slivers)")):
        m = re.search(pat, log)
        report[key] = int(m.group(1)) if m else 0
    return os.path.join(sub, "tg.2"), seconds, report


# --------------------------------------------------------------------------
# Report


def fmt_row(name, q, seconds):
    return (f"| {name} | {q['vertices']} | {q['tets']} | {q['dihedral_min_deg']:.3g} | "
            f"{q['dihedral_max_deg']:.3f} | {100 * q['frac_min_dihedral_lt_10']:.2f} | "
            f"{100 * q['frac_min_dihedral_lt_20']:.2f} | {q['interior_slivers']} | "
            + (f"{seconds:.2f}" if seconds is not None else "–") + " |")


def fall(before, after):
    """Relative fall (%) of the fraction of tets with min dihedral < 10°."""
    b = before["frac_min_dihedral_lt_10"]
    return 100.0 * (b - after["frac_min_dihedral_lt_10"]) / b if b > 0 else float("nan")


CROSS_KEYS = ("dihedral_min_deg", "dihedral_max_deg", "frac_min_dihedral_lt_10", "frac_min_dihedral_lt_20",
              "interior_slivers")


def cross_check_vdt(label, ours, theirs, warnings):
    """vdt's stats.json against our numbers for the same mesh (~1e-9)."""
    if not isinstance(theirs, dict):
        warnings.append(f"vdt stats.json has no '{label}' object")
        return
    for key in CROSS_KEYS:
        if key not in theirs:
            continue
        a, b = float(ours[key]), float(theirs[key])
        if abs(a - b) > 1e-9 * max(1.0, abs(a)):
            warnings.append(f"{label}.{key}: ours {a!r}, vdt's stats.json {b!r}")


def cross_check_tetgen(label, ours, theirs, warnings):
    """TetGen's printed dihedral range (5 significant digits) against ours."""
    if theirs is None:
        warnings.append(f"{label}: no dihedral statistics in TetGen's output")
        return
    for a, b, what in ((ours["dihedral_min_deg"], theirs[0], "min"), (ours["dihedral_max_deg"], theirs[1], "max")):
        if abs(a - b) > 1e-4 * max(abs(a), 1e-3):
            warnings.append(f"{label}: our {what} dihedral {a:.6g}, TetGen's {b:.6g}")


TABLE_HEAD = ["| mesh | vertices | tets | min dihedral (°) | max dihedral (°) | % min dihedral < 10° "
              "| % < 20° | interior slivers | seconds |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]


def compare_size(args, n):
    """One size: returns (table lines, note lines, warnings, summary dict)."""
    workdir = os.path.join(args.out, f"n{n}")
    os.makedirs(workdir, exist_ok=True)
    rows, notes, warnings = [], [], []
    summary = {"n": n}

    # The points, and vdt's own Delaunay mesh of them.
    if args.node:
        node_path, vdt_del = args.node, None
    else:
        try:
            stem, _ = vdt_points(args.vdt, n, args.seed, workdir)
        except RuntimeError as e:
            raise RuntimeError(f"vdt could not make the cube scene's points: {e}")
        node_path = stem + ".node"
        vdt_del = read_tetgen(stem)

    # TetGen's Delaunay mesh: the common "before".
    tg_del_stem, tg_del_s, tg_del_range = tetgen_delaunay(args.tetgen, node_path, workdir)
    tg_del = read_tetgen(tg_del_stem)
    q_before = measure(*tg_del)
    if tg_del_range is not None:
        cross_check_tetgen("TetGen Delaunay", q_before, tg_del_range, warnings)

    # Evidence for the switches: -r -O without -q reconstructs the mesh and
    # writes it back unchanged (TetGen's optimiser does not run).
    try:
        sub = os.path.join(workdir, "tetgen_r_only")
        os.makedirs(sub, exist_ok=True)
        for ext in (".node", ".ele"):
            shutil.copyfile(tg_del_stem + ext, os.path.join(sub, "tg.1" + ext))
        plain = f"-rO{args.tetgen_level}/7"
        _, log = run([args.tetgen, "-V", plain, "tg.1"], cwd=sub, timeout=args.tetgen_timeout)
        r_pts, r_tets = read_tetgen(os.path.join(sub, "tg.2"))
        unchanged = (r_pts == tg_del[0] and sorted(tuple(sorted(t)) for t in r_tets)
                     == sorted(tuple(sorted(t)) for t in tg_del[1]))
        ran = "Optimization seconds" in log
        notes.append(f"- TetGen `{plain}` alone (no -q): optimiser {'ran' if ran else 'not run'}, output "
                     f"{'identical to' if unchanged else 'DIFFERENT from'} the Delaunay mesh "
                     f"({len(r_pts)} vertices, {len(r_tets)} tets).")
        cross_check_tetgen("TetGen Delaunay", q_before, _tetgen_stats(log), warnings)
    except RuntimeError as e:
        warnings.append(f"tetgen -r check: {e}")
    rows.append(fmt_row("Delaunay (before; TetGen)", q_before, tg_del_s))
    summary["before"] = q_before
    hull_before = hull_vertices(tg_del[1])
    if vdt_del is not None:
        q_vdt_del = measure(*vdt_del)
        if q_vdt_del["tets"] != q_before["tets"] or abs(q_vdt_del["dihedral_min_deg"] - q_before["dihedral_min_deg"]) > 1e-9:
            warnings.append(f"vdt's and TetGen's Delaunay meshes differ: {q_vdt_del['tets']} vs "
                            f"{q_before['tets']} tets, min dihedral {q_vdt_del['dihedral_min_deg']:.9g} vs "
                            f"{q_before['dihedral_min_deg']:.9g}")
            rows.append(fmt_row("Delaunay (vdt triangulate)", q_vdt_del, None))

    # vdt.
    if not args.node:
        try:
            out, stats, vdt_s = vdt_optimize(args.vdt, n, args.seed, workdir)
            before_pts, before_tets = read_mesh_any(os.path.join(out, "before"))
            after_pts, after_tets = read_mesh_any(os.path.join(out, "after"))
            q_vdt_before = measure(before_pts, before_tets)
            q_vdt = measure(after_pts, after_tets)
            cross_check_vdt("before", q_vdt_before, stats.get("before"), warnings)
            cross_check_vdt("after", q_vdt, stats.get("after"), warnings)
            if q_vdt_before["tets"] != q_before["tets"]:
                warnings.append(f"vdt's before mesh has {q_vdt_before['tets']} tets, TetGen's Delaunay "
                                f"{q_before['tets']}")
            secs = float(stats.get("seconds", vdt_s))
            rows.append(fmt_row(f"vdt fast (after; {stats.get('iterations', '?')} iterations)", q_vdt, secs))
            summary["vdt"] = q_vdt
            moved, largest = displacement(before_pts, after_pts)
            notes.append(f"- vdt: {len(before_pts)} -> {len(after_pts)} vertices, {moved} moved (largest move "
                         f"{largest:.3g}); tets with min dihedral < 10°: "
                         f"{round(q_vdt_before['frac_min_dihedral_lt_10'] * q_vdt_before['tets'])} -> "
                         f"{round(q_vdt['frac_min_dihedral_lt_10'] * q_vdt['tets'])}; seconds = the optimiser's "
                         f"own time (stats.json), wall time of `vdt optimize` {vdt_s:.2f} s.")
        except (RuntimeError, OSError, ValueError, KeyError, IndexError) as e:
            warnings.append(f"vdt optimize: {e}")

    # TetGen's optimiser, one row per -o/ angle.
    summary["tetgen"] = {}
    for angle in args.tetgen_angles:
        switches = [f"-rq1000/0O{args.tetgen_level}/7S0o/{angle:g}"]
        label = " ".join(switches)
        try:
            stem, secs, report = tetgen_optimize(args.tetgen, switches, workdir, f"tetgen_o{angle:g}",
                                                 args.tetgen_timeout)
        except RuntimeError as e:
            warnings.append(f"tetgen {label}: {e}")
            continue
        tg = read_tetgen(stem)
        q = measure(*tg)
        cross_check_tetgen(f"TetGen {label}", q, report["dihedral_range"], warnings)
        rows.append(fmt_row(f"TetGen `{label}` (after)", q, secs))
        summary["tetgen"][label] = q
        same = len(tg[0]) == len(tg_del[0])
        if same:
            moved, largest = displacement(tg_del[0], tg[0])
            hull_moved = sum(1 for v in hull_before if tg_del[0][v] != tg[0][v])
            moved_text = f"{moved} moved (largest move {largest:.3g}; {hull_moved} hull vertices moved)"
        else:
            moved_text = "Steiner points added"
            warnings.append(f"TetGen {label} added Steiner points: {len(tg_del[0])} -> {len(tg[0])} vertices")
        if hull_vertices(tg[1]) != hull_before:
            warnings.append(f"TetGen {label} changed the hull vertices")
        notes.append(f"- TetGen `{label}`: {len(tg_del[0])} -> {len(tg[0])} vertices, {moved_text}; "
                     f"{report['removed_edges']} edges removed by flips, {report['smoothed_points']} "
                     f"smoothing moves, {report['split_slivers']} slivers split; tets with min dihedral "
                     f"< 10°: {round(q_before['frac_min_dihedral_lt_10'] * q_before['tets'])} -> "
                     f"{round(q['frac_min_dihedral_lt_10'] * q['tets'])}; TetGen's own optimisation time "
                     f"{report['optimization_seconds']:.2f} s.")

    falls = []
    if "vdt" in summary:
        falls.append(f"vdt {fall(q_before, summary['vdt']):.1f} %")
    for label, q in summary["tetgen"].items():
        falls.append(f"TetGen `{label}` {fall(q_before, q):.1f} %")
    source = (f"points of {os.path.basename(args.node)}" if args.node
              else f"cube scene, N = {n}, seed {args.seed}")
    table = ([f"### {source}", ""] + TABLE_HEAD + rows +
             ["", "Relative fall of the fraction of tets with min dihedral < 10° (target ≥ 70 %): "
              + (", ".join(falls) or "–") + ".",
              "Seconds: wall time of `tetgen` (Delaunay; TetGen's -r run: reconstruction, optimisation, "
              "output), vdt's optimiser time from its stats.json.", ""])
    return table, notes, warnings, summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--vdt", default="build/vdt", help="vdt executable (default build/vdt)")
    ap.add_argument("--tetgen", default="tetgen", help="TetGen executable (default: tetgen on PATH)")
    ap.add_argument("--sizes", default="1000,10000", help="comma-separated point counts (default 1000,10000)")
    ap.add_argument("--seed", type=int, default=1, help="scene seed (default 1)")
    ap.add_argument("--out", default=None, help="work directory (default: a new temporary one)")
    ap.add_argument("--tetgen-level", type=int, default=3, choices=range(1, 10),
                    help="TetGen -O level (default 3; 4 and up are very slow, see the docstring)")
    ap.add_argument("--tetgen-angles", default="165,120",
                    help="TetGen -o/ values, one row each: tets whose max dihedral exceeds it are "
                         "optimised (default 165,120; 165 is TetGen's default)")
    ap.add_argument("--tetgen-timeout", type=float, default=600.0, help="seconds per TetGen run (default 600)")
    ap.add_argument("--node", default=None,
                    help="TetGen alone on the points of this .node file (no vdt; first size only)")
    ap.add_argument("--json", default=None, help="also write all numbers to this JSON file")
    args = ap.parse_args()
    try:
        sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
        args.tetgen_angles = [float(a) for a in args.tetgen_angles.split(",") if a.strip()]
        if not sizes or min(sizes) < 5 or not all(0 < a < 180 for a in args.tetgen_angles):
            raise ValueError
    except ValueError:
        ap.error("--sizes wants counts of at least 5, --tetgen-angles angles in (0, 180), comma-separated")
    if shutil.which(args.tetgen) is None:
        sys.exit(f"compare_tetgen: TetGen not found ('{args.tetgen}'); install it: apt-get install tetgen")
    if args.node:
        args.node = os.path.abspath(args.node)
        if not os.path.exists(args.node):
            sys.exit(f"compare_tetgen: {args.node}: no such file")
        sizes = sizes[:1]
    elif not (os.path.isfile(args.vdt) and os.access(args.vdt, os.X_OK)):
        sys.exit(f"compare_tetgen: vdt executable '{args.vdt}' not found; build it (scripts/setup.sh) or pass --vdt")
    args.out = os.path.abspath(args.out or tempfile.mkdtemp(prefix="vdt_tetgen_"))
    os.makedirs(args.out, exist_ok=True)

    t0 = time.perf_counter()
    ok, summaries = True, []
    for n in sizes:
        try:
            table, notes, warnings, summary = compare_size(args, n)
        except (RuntimeError, OSError) as e:
            print(f"compare_tetgen: N = {n}: {e}", file=sys.stderr)
            ok = False
            continue
        print("\n".join(table + notes))
        for w in warnings:
            print(f"WARNING: {w}")
        print(flush=True)
        ok = ok and not warnings
        summaries.append(summary)
    print(f"Total time {time.perf_counter() - t0:.1f} s; files under {args.out}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"seed": args.seed, "tetgen_level": args.tetgen_level, "sizes": summaries}, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

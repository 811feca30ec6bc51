#!/usr/bin/python3
"""Makes a test domain with Gmsh's Python API (python3-gmsh) and writes it.

usage: gmsh_domain.py SHAPE OUT [--size H] [--optimize] [--msh 2.2|4.1] [--binary]

SHAPE: 3D  sphere, torus, box-cavity (a box with a spherical cavity),
           cylinder-cavity, l-bracket, two-regions (two boxes sharing a face,
           one physical volume each)
       2D  plate-holes (a plate with two round holes), notched-square, l-shape,
           two-squares (two unit squares sharing an edge, one physical
           surface each)
OUT's extension picks the format (.msh, .mesh, .vtk, ...); a 2D mesh can
also be written as .off (by this script: Gmsh has no OFF writer), with
every coordinate in full precision. The raw mesh
(Mesh.Optimize=0) unless --optimize. Physical groups: every volume (3D) or
surface (2D) and every boundary entity gets one, so .msh files carry them.
"""
import argparse
import sys

import gmsh


def build(shape):
    occ = gmsh.model.occ
    if shape == "sphere":
        occ.addSphere(0, 0, 0, 1)
    elif shape == "torus":
        occ.addTorus(0, 0, 0, 1, 0.4)
    elif shape == "box-cavity":
        box = occ.addBox(-1, -1, -1, 2, 2, 2)
        ball = occ.addSphere(0, 0, 0, 0.5)
        occ.cut([(3, box)], [(3, ball)])
    elif shape == "cylinder-cavity":
        cyl = occ.addCylinder(0, 0, -1, 0, 0, 2, 1)
        ball = occ.addSphere(0, 0, 0, 0.4)
        occ.cut([(3, cyl)], [(3, ball)])
    elif shape == "l-bracket":
        a = occ.addBox(0, 0, 0, 2, 1, 0.5)
        b = occ.addBox(0, 0, 0, 0.5, 1, 2)
        occ.fuse([(3, a)], [(3, b)])
    elif shape == "two-regions":
        a = occ.addBox(0, 0, 0, 1, 1, 1)
        b = occ.addBox(1, 0, 0, 1, 1, 1)
        occ.fragment([(3, a)], [(3, b)])
    elif shape == "plate-holes":
        plate = occ.addRectangle(0, 0, 0, 3, 2)
        h1 = occ.addDisk(0.9, 1, 0, 0.4, 0.4)
        h2 = occ.addDisk(2.1, 1, 0, 0.3, 0.3)
        occ.cut([(2, plate)], [(2, h1), (2, h2)])
    elif shape == "notched-square":
        sq = occ.addRectangle(0, 0, 0, 1, 1)
        notch = occ.addRectangle(0.45, 0.5, 0, 0.1, 0.5)
        occ.cut([(2, sq)], [(2, notch)])
    elif shape == "two-squares":
        a = occ.addRectangle(0, 0, 0, 1, 1)
        b = occ.addRectangle(1, 0, 0, 1, 1)
        occ.fragment([(2, a)], [(2, b)])
    elif shape == "l-shape":
        a = occ.addRectangle(0, 0, 0, 2, 1)
        b = occ.addRectangle(0, 0, 0, 1, 2)
        occ.fuse([(2, a)], [(2, b)])
    else:
        sys.exit("gmsh_domain.py: unknown shape " + shape)
    occ.synchronize()
    dim = 3 if gmsh.model.getEntities(3) else 2
    for tag, (d, t) in enumerate(gmsh.model.getEntities(dim), start=1):
        gmsh.model.addPhysicalGroup(dim, [t], tag)
        gmsh.model.setPhysicalName(dim, tag, "region%d" % tag)
    bounds = [t for _, t in gmsh.model.getEntities(dim - 1)]
    gmsh.model.addPhysicalGroup(dim - 1, bounds, 100)
    gmsh.model.setPhysicalName(dim - 1, 100, "boundary")
    return dim


def write_off(path):
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(tags)}
    _, _, nodes = gmsh.model.mesh.getElements(2)
    tris = [index[int(t)] for block in nodes for t in block]
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(tags), len(tris) // 3))
        for i in range(len(tags)):
            f.write("%r %r 0\n" % (float(coords[3 * i]), float(coords[3 * i + 1])))
        for i in range(0, len(tris), 3):
            f.write("3 %d %d %d\n" % tuple(tris[i : i + 3]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("shape")
    ap.add_argument("out")
    ap.add_argument("--size", type=float, default=0.25)
    ap.add_argument("--optimize", action="store_true")
    ap.add_argument("--msh", default="4.1")
    ap.add_argument("--binary", action="store_true")
    a = ap.parse_args()
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("Mesh.MeshSizeMax", a.size)
    gmsh.option.setNumber("Mesh.MeshSizeMin", a.size / 2)
    gmsh.option.setNumber("Mesh.Optimize", 1 if a.optimize else 0)
    gmsh.option.setNumber("Mesh.MshFileVersion", float(a.msh))
    gmsh.option.setNumber("Mesh.Binary", 1 if a.binary else 0)
    gmsh.model.add(a.shape)
    dim = build(a.shape)
    gmsh.model.mesh.generate(dim)
    if a.out.lower().endswith(".off"):
        write_off(a.out)
    else:
        gmsh.write(a.out)
    gmsh.finalize()


if __name__ == "__main__":
    main()

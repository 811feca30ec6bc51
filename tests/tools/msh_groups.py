#!/usr/bin/python3
"""How Gmsh and meshio see the physical groups of a .msh file: prints one
JSON line {"gmsh": {"DIM:TAG": N, ...}, "meshio": {"DIM:TAG": N, ...},
"names": {"DIM:TAG": NAME, ...}} where N counts the triangles (DIM 2) or
tetrahedra (DIM 3) of the group, and names are Gmsh's. Exit 1 when a reader
fails.

usage: msh_groups.py FILE
"""
import json
import sys
from collections import Counter

import meshio

DIMS = {"triangle": 2, "tetra": 3}
GMSH_TYPES = {2: 2, 3: 4}  # dimension -> linear simplex element type


def gmsh_view(path):
    import gmsh

    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    counts, names = {}, {}
    for dim, tag in gmsh.model.getPhysicalGroups():
        if dim not in GMSH_TYPES:
            continue
        n = 0
        for e in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
            tags, _ = gmsh.model.mesh.getElementsByType(GMSH_TYPES[dim], e)
            n += len(tags)
        counts["%d:%d" % (dim, tag)] = n
        names["%d:%d" % (dim, tag)] = gmsh.model.getPhysicalName(dim, tag)
    gmsh.finalize()
    return counts, names


def meshio_view(path):
    m = meshio.read(path)
    counts = Counter()
    for block, tags in zip(m.cells, m.cell_data.get("gmsh:physical", [])):
        if block.type in DIMS:
            for t in tags:
                if t != 0:
                    counts["%d:%d" % (DIMS[block.type], t)] += 1
    return dict(counts)


def main():
    path = sys.argv[1]
    counts, names = gmsh_view(path)
    print(json.dumps({"gmsh": counts, "meshio": meshio_view(path), "names": names}))


if __name__ == "__main__":
    main()

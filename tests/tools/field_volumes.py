#!/usr/bin/python3
"""How meshio and Gmsh see a tetrahedral mesh file: prints one JSON line,
{"meshio": {"tets": N, "negative": K, "min_volume": V},
 "gmsh": {"tets": N, "negative": K, "min_jacobian": J}}
where a volume is det[b-a, c-a, d-a] / 6 of the cell as meshio reads it and
a Jacobian is Gmsh's own determinant at the tet's centre. "gmsh" is null for
formats Gmsh does not open (.ele). Exit 1 when a reader fails.

usage: field_volumes.py FILE
"""
import json
import os
import sys

import meshio
import numpy as np


def meshio_view(path):
    m = meshio.read(path)
    tets = np.concatenate([c.data for c in m.cells if c.type == "tetra"])
    p = m.points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6
    return {"tets": int(len(vol)), "negative": int((vol <= 0).sum()), "min_volume": float(vol.min())}


def gmsh_view(path):
    if os.path.splitext(path)[1].lower() not in (".msh", ".mesh", ".vtk"):
        return None
    import gmsh

    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    jac, det, _ = gmsh.model.mesh.getJacobians(4, [0.25, 0.25, 0.25])
    dets = np.asarray(det)
    gmsh.finalize()
    return {"tets": int(len(dets)), "negative": int((dets <= 0).sum()), "min_jacobian": float(dets.min())}


def main():
    path = sys.argv[1]
    print(json.dumps({"meshio": meshio_view(path), "gmsh": gmsh_view(path)}))


if __name__ == "__main__":
    main()

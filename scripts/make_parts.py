#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Makes the small CAD parts shipped in data/: B-rep solids with fillets built with
gmsh's OpenCASCADE kernel, meshed, with per-triangle ground truth.

For each part writes NAME.off and NAME.gt (one line per OFF face: '<B-rep surface id>
<class>', class 0 = plane (face patch), 1 = fillet (blend between two or more planes),
2 = node blend (any other blend)).

Usage: /usr/bin/python3 scripts/make_parts.py OUTDIR [NAME ...]
Needs Debian's gmsh and python3-gmsh."""
import os
import sys

import gmsh


def fillet_every_edge(volume, radius):
    edges = [tag for _, tag in gmsh.model.getEntities(1)]
    gmsh.model.occ.fillet([volume], edges, [radius], removeVolume=True)
    gmsh.model.occ.synchronize()


def box_part(dx, dy, dz, radius):
    def build():
        v = gmsh.model.occ.addBox(0, 0, 0, dx, dy, dz)
        gmsh.model.occ.synchronize()
        fillet_every_edge(v, radius)
    return build


def bracket_part(radius):
    def build():
        a = gmsh.model.occ.addBox(0, 0, 0, 3, 0.8, 1.5)
        b = gmsh.model.occ.addBox(0, 0, 0, 0.8, 2.2, 1.5)
        fused, _ = gmsh.model.occ.fuse([(3, a)], [(3, b)])
        gmsh.model.occ.synchronize()
        fillet_every_edge(fused[0][1], radius)
    return build


# name: (builder, mesh size); sizes keep each file well under a megabyte
PARTS = {
    "demo_box": (box_part(3, 2, 1.2, 0.3), 0.09),
    "small_box": (box_part(4, 3, 2, 0.4), 0.1),
    "small_bracket": (bracket_part(0.25), 0.07),
}


def surface_classes():
    surfaces = [tag for _, tag in gmsh.model.getEntities(2)]
    kind = {s: gmsh.model.getType(2, s) for s in surfaces}
    cls = {}
    for s in surfaces:
        if kind[s] == "Plane":
            cls[s] = 0
            continue
        _, curves = gmsh.model.getAdjacencies(2, s)
        planes = set()
        for c in curves:
            around, _ = gmsh.model.getAdjacencies(1, c)
            planes.update(o for o in around if o != s and kind.get(o) == "Plane")
        cls[s] = 1 if len(planes) >= 2 else 2
    return surfaces, cls


def write_part(outdir, name, build, size):
    gmsh.model.add(name)
    build()
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    gmsh.option.setNumber("Mesh.MeshSizeMin", size * 0.5)
    gmsh.model.mesh.generate(2)
    surfaces, cls = surface_classes()
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(tags)}
    triangles, truth = [], []
    for s in surfaces:
        types, _, nodes = gmsh.model.mesh.getElements(2, s)
        for t, nn in zip(types, nodes):
            if t != 2:
                raise RuntimeError("gmsh made a non-triangle element")
            for k in range(0, len(nn), 3):
                triangles.append([index[int(v)] for v in nn[k:k + 3]])
                truth.append((s, cls[s]))
    used = sorted({v for tri in triangles for v in tri})
    remap = {v: i for i, v in enumerate(used)}
    with open(os.path.join(outdir, name + ".off"), "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(used), len(triangles)))
        for v in used:
            f.write("%.9g %.9g %.9g\n" % tuple(coords[3 * v:3 * v + 3]))
        for tri in triangles:
            f.write("3 %d %d %d\n" % tuple(remap[v] for v in tri))
    with open(os.path.join(outdir, name + ".gt"), "w") as f:
        for s, c in truth:
            f.write("%d %d\n" % (s, c))
    counts = [sum(1 for s in surfaces if cls[s] == c) for c in range(3)]
    print("%s: %d triangles, %d planes, %d fillets, %d node blends" % (name, len(triangles), *counts))
    gmsh.model.remove()


def main():
    outdir = sys.argv[1] if len(sys.argv) > 1 else "data"
    names = sys.argv[2:] or list(PARTS)
    os.makedirs(outdir, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for name in names:
        build, size = PARTS[name]
        write_part(outdir, name, build, size)
    gmsh.finalize()


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Makes the small CAD parts shipped in data/: B-rep solids with fillets built with
gmsh's OpenCASCADE kernel, meshed, with per-triangle ground truth.

For each part writes NAME.off and NAME.gt (one line per OFF face: '<B-rep surface id>
<class>', class 0 = plane (face patch), 1 = fillet (blend between two or more planes),
2 = node blend (any other blend), 4 = blend cut open by the mesh border).

Usage: /usr/bin/python3 scripts/make_parts.py [--coarse F] OUTDIR [NAME ...]
  --coarse F: mesh every part with F times its edge length, as NAME_coarse (the coarse
  meshes of issue 26: F = 2.5 gives one to three edges per fillet radius).
Needs Debian's gmsh and python3-gmsh."""
import math
import os
import random
import sys

import gmsh


def fillet_every_edge(volume, radius):
    """Fillets every edge with `radius`, or with the radii of a list in turn."""
    edges = [tag for _, tag in gmsh.model.getEntities(1)]
    radii = radius if isinstance(radius, list) else [radius]
    gmsh.model.occ.fillet([volume], edges, [radii[k % len(radii)] for k in range(len(edges))], removeVolume=True)
    gmsh.model.occ.synchronize()


def box_part(dx, dy, dz, radius):
    def build():
        v = gmsh.model.occ.addBox(0, 0, 0, dx, dy, dz)
        gmsh.model.occ.synchronize()
        fillet_every_edge(v, radius)
    return build


def bracket_part(radius):
    def build():
        a = gmsh.model.occ.addBox(0, 0, 0, 3, 1.1, 1.5)
        b = gmsh.model.occ.addBox(0, 0, 0, 1.1, 2.4, 1.5)
        fused, _ = gmsh.model.occ.fuse([(3, a)], [(3, b)])
        gmsh.model.occ.synchronize()
        fillet_every_edge(fused[0][1], radius)
    return build


def gable_part(radius, ridge_height=1.25):
    """A block with a shallow gable roof (its ridge at `ridge_height`, the eaves at 1): on
    the front and back faces the two roof fillets meet at about 160 degrees (at 1.25)."""
    def build():
        occ = gmsh.model.occ
        pts = [occ.addPoint(x, 0, z) for x, z in [(0, 0), (3, 0), (3, 1), (1.5, ridge_height), (0, 1)]]
        lines = [occ.addLine(pts[k], pts[(k + 1) % 5]) for k in range(5)]
        face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
        out = occ.extrude([(2, face)], 0, 2, 0)
        occ.synchronize()
        volume = [tag for dim, tag in out if dim == 3][0]
        fillet_every_edge(volume, radius)
    return build


def slot_part(radius, block=(3, 1.6, 1.4), slot=(0.9, 0.7, 1)):
    """A block (dx, dy, dz) with a slot across it: (x, z, width) of its open box."""
    def build():
        b = gmsh.model.occ.addBox(0, 0, 0, *block)
        s = gmsh.model.occ.addBox(slot[0], -1, slot[1], slot[2], block[1] + 2, 1)
        cut, _ = gmsh.model.occ.cut([(3, b)], [(3, s)])
        gmsh.model.occ.synchronize()
        fillet_every_edge(cut[0][1], radius)
    return build


def deep_slot_part(radius):
    """A longer block with a slot 0.7 deep: with r = 0.3 the slot's side walls are plane
    strips 0.1 tall, two edges at mesh size 0.05."""
    return slot_part(radius, block=(5, 3, 1.5), slot=(1, 0.8, 1.2))


def tapered_part(r0, r1):
    """A plate whose every third edge has a fillet of radius varying from r0 to r1."""
    def build():
        v = gmsh.model.occ.addBox(0, 0, 0, 4, 3, 0.8)
        gmsh.model.occ.synchronize()
        edges = [tag for _, tag in gmsh.model.getEntities(1)]
        radii = []
        for k, _ in enumerate(edges):
            radii += [r0, r1] if k % 3 == 0 else [r0, r0]
        gmsh.model.occ.fillet([v], edges, radii, removeVolume=True)
        gmsh.model.occ.synchronize()
    return build


def pocket_part(radius):
    """A plate with a pocket: its top face has a hole (two boundary loops)."""
    def build():
        plate = gmsh.model.occ.addBox(0, 0, 0, 4, 3, 0.8)
        pocket = gmsh.model.occ.addBox(1.2, 0.9, 0.3, 1.6, 1.2, 1)
        cut, _ = gmsh.model.occ.cut([(3, plate)], [(3, pocket)])
        gmsh.model.occ.synchronize()
        fillet_every_edge(cut[0][1], radius)
    return build


def sharp_box_part():
    """A box with sharp edges and no fillets."""
    def build():
        gmsh.model.occ.addBox(0, 0, 0, 4, 3, 2)
        gmsh.model.occ.synchronize()
    return build


def holed_plate_part(dx, dy, dz, hole_radius, radius):
    """A plate with a round through hole at its centre, every edge filleted: the hole's
    wall is a cylinder joined to the top and bottom faces by two blends that are closed
    loops."""
    def build():
        plate = gmsh.model.occ.addBox(0, 0, 0, dx, dy, dz)
        hole = gmsh.model.occ.addCylinder(dx / 2, dy / 2, -1, 0, 0, dz + 2, hole_radius)
        cut, _ = gmsh.model.occ.cut([(3, plate)], [(3, hole)])
        gmsh.model.occ.synchronize()
        fillet_every_edge(cut[0][1], radius)
    return build


def disc_part(radius):
    """A cylinder with filleted rims: two feature edges that are closed loops, no node."""
    def build():
        v = gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, 0.8, 1.5)
        gmsh.model.occ.synchronize()
        fillet_every_edge(v, radius)
    return build


def hip_roof_part(width, depth, eave, pitch_deg, radius):
    """A block under a hip roof whose ridge (width - depth long) is shorter than the
    fillets: the blends at its two ends nearly touch, and at each eave corner four faces
    meet at one vertex."""
    def build():
        occ = gmsh.model.occ
        body = occ.addBox(0, 0, 0, width, depth, eave + max(width, depth))
        pitch = math.radians(pitch_deg)
        cutters = []
        # each cutter: the half-space above one roof plane, turned about its eave line
        for x, y, ax, ay, angle in [(0, 0, 1, 0, pitch), (0, depth, 1, 0, -pitch),
                                    (0, 0, 0, 1, -pitch), (width, 0, 0, 1, pitch)]:
            c = occ.addBox(-20, -20, eave, 40, 40, 40)
            occ.rotate([(3, c)], x, y, eave, ax, ay, 0, angle)
            cutters.append((3, c))
        cut, _ = occ.cut([(3, body)], cutters)
        occ.synchronize()
        fillet_every_edge(cut[0][1], radius)
    return build


# name: (builder, mesh size, options); the ratio of fillet radius to mesh size is that of
# the development parts (4 to 6), the parts are small enough to keep the files small.
# Options: noise (Gaussian sigma on the vertices), open_bottom (remove the plane at the
# lowest z, leaving blends cut open by the border: class 4, no defined answer).
PARTS = {
    "demo_box": (box_part(3, 2, 1.2, 0.3), 0.09, {}),
    "small_box": (box_part(4, 3, 2, 0.4), 0.1, {}),
    "small_box_noisy": (box_part(4, 3, 2, 0.4), 0.1, {"noise": 0.008}),
    "small_bracket": (bracket_part(0.25), 0.042, {}),
    "small_slot": (slot_part(0.15), 0.033, {}),
    "small_tapered": (tapered_part(0.12, 0.35), 0.05, {}),
    "small_tray": (slot_part(0.15), 0.045, {"open_bottom": True}),
    "small_gable": (gable_part(0.2), 0.05, {}),
    # a flatter roof: the front face's fillets meet at 172 degrees, where the corner is
    # lost in the blur and the offset node splits (paper, figure 7)
    "flat_gable": (gable_part(0.4, 1.1), 0.05, {}),
    # unusual input (tests of issue 8)
    "small_pocket": (pocket_part(0.1), 0.04, {}),
    "small_sharp_box": (sharp_box_part(), 0.1, {}),
    "coarse_box": (box_part(4, 3, 2, 0.4), 0.3, {}),
    "thin_plate": (box_part(4, 3, 0.7, 0.2), 0.045, {}),
    "small_disc": (disc_part(0.15), 0.05, {}),
    # a curved wall (curvature 1/0.6, a quarter of the fillets') between the top and
    # bottom faces: far above tau, a face of its own all the same (a curved wall, see
    # detect_initial_regions()); its rims are feature edges that are closed loops
    "holed_plate": (holed_plate_part(4, 3, 0.8, 0.6, 0.15), 0.05, {}),
    # the same with noise of 7 % of an edge: the wall's curvature varies by a factor 2
    "holed_plate_noisy": (holed_plate_part(4, 3, 0.8, 0.6, 0.15), 0.05, {"noise": 0.0035}),
    "small_hip_roof": (hip_roof_part(3.2, 3.0, 1.0, 35, 0.3), 0.075, {}),
    # the same roof with a ridge 0.02 long, a quarter of an edge: its two nodes are one
    # point at the resolution of the mesh
    "short_ridge_roof": (hip_roof_part(3.02, 3.0, 1.0, 35, 0.3), 0.075, {}),
    # steeper (45 degrees): the regions at each eave corner meet at two vertices an edge
    # apart, two nodes of three regions and a tiny edge
    "steep_hip_roof": (hip_roof_part(3.3, 3.0, 1.0, 45, 0.3), 0.075, {}),
    # the slot's walls: plane strips 0.2 wide (four edges) between two fillets
    "narrow_walls": (slot_part(0.25), 0.05, {}),
    # plane strips two edges wide: no face of theirs has a blurred curvature below tau
    "thin_walls": (deep_slot_part(0.3), 0.05, {}),
    # fillets of three radii: at each corner the faces' corners lie at different places
    # along a fillet, and the node blend reaches along it to the further one
    "mixed_radii_box": (box_part(4, 3, 0.8, [0.1, 0.2, 0.15]), 0.05, {}),
    # fillets of radius 0.3 whose ends lie on fillets of 0.12, 2.5 times as curved: the
    # direction a curve follows must be taken on its own fillet, not at its ends
    "mixed_radii_bracket": (bracket_part([0.3, 0.12]), 0.08, {}),
    # noise of 8 % of an edge on fillets four edges wide: the curvature of single vertices
    # in a node blend dips below the flat threshold
    "small_slot_noisy": (slot_part(0.2), 0.05, {"noise": 0.004}),
    # noise of 9 % of an edge on fillets seven edges wide: the largest curvature along a
    # ray lies above the ridge by the noise
    "fine_noisy_box": (box_part(2.4, 1.8, 1.2, 0.3), 0.04, {"noise": 0.0035}),
    # tapered fillets from 0.1 (2.2 edges) to 0.35 on a plate 0.8 thick: the upright
    # fillets are hardly longer than the blends at their ends
    "coarse_tapered": (tapered_part(0.1, 0.35), 0.045, {}),
    # the same at the resolution of the dev part tapered_plate (radius 0.1 = 3.3 edges)
    "fine_tapered": (tapered_part(0.1, 0.35), 0.03, {}),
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


def open_bottom(coords, triangles, truth, cls):
    """Removes the faces of the lowest plane; blends it cuts open become class 4, and so
    do node blends that touch such a blend."""
    zmin = min(coords[2::3])
    keep = [not (c == 0 and all(abs(coords[3 * v + 2] - zmin) < 1e-9 for v in tri))
            for tri, (_, c) in zip(triangles, truth)]
    triangles = [t for t, k in zip(triangles, keep) if k]
    truth = [g for g, k in zip(truth, keep) if k]
    edge_faces = {}
    for i, tri in enumerate(triangles):
        for k in range(3):
            edge_faces.setdefault(tuple(sorted((tri[k], tri[(k + 1) % 3]))), []).append(i)
    cut, touch = set(), {}
    for fs in edge_faces.values():
        if len(fs) == 1 and truth[fs[0]][1] != 0:
            cut.add(truth[fs[0]][0])
        elif len(fs) == 2 and truth[fs[0]][0] != truth[fs[1]][0]:
            a, b = truth[fs[0]][0], truth[fs[1]][0]
            touch.setdefault(a, set()).add(b)
            touch.setdefault(b, set()).add(a)
    for s in list(cut):
        cut.update(t for t in touch.get(s, ()) if cls[t] == 2)
    for s in cut:
        cls[s] = 4
    return triangles, [(s, cls[s]) for s, _ in truth]


def write_part(outdir, name, build, size, options):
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
    if options.get("open_bottom"):
        triangles, truth = open_bottom(coords, triangles, truth, cls)
    used = sorted({v for tri in triangles for v in tri})
    rng = random.Random(1)
    sigma = options.get("noise", 0.0)
    remap = {v: i for i, v in enumerate(used)}
    with open(os.path.join(outdir, name + ".off"), "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(used), len(triangles)))
        for v in used:
            p = [c + (rng.gauss(0, sigma) if sigma > 0 else 0.0) for c in coords[3 * v:3 * v + 3]]
            f.write("%.7g %.7g %.7g\n" % tuple(p))
        for tri in triangles:
            f.write("3 %d %d %d\n" % tuple(remap[v] for v in tri))
    with open(os.path.join(outdir, name + ".gt"), "w") as f:
        for s, c in truth:
            f.write("%d %d\n" % (s, c))
    present = {s for s, _ in truth}
    counts = [sum(1 for s in present if cls[s] == c) for c in range(5)]
    print("%s: %d triangles, %d planes, %d fillets, %d node blends, %d cut open" %
          (name, len(triangles), counts[0], counts[1], counts[2], counts[4]))
    gmsh.model.remove()


def main():
    args = sys.argv[1:]
    coarse = None
    if args[:1] == ["--coarse"]:
        coarse = float(args[1])
        args = args[2:]
    outdir = args[0] if args else "data"
    names = args[1:] or list(PARTS)
    os.makedirs(outdir, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for name in names:
        build, size, options = PARTS[name]
        if coarse:
            write_part(outdir, name + "_coarse", build, size * coarse, options)
        else:
            write_part(outdir, name, build, size, options)
    gmsh.finalize()


if __name__ == "__main__":
    main()

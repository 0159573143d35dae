#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Makes parts with sharp edges for the development of creases, with the generator of the
shared data (cadgen.py: its builders, meshing variants and ground-truth rule, class 0 any
surface the fillet operation did not make).

Usage: /usr/bin/python3 scripts/make_sharp_parts.py CADGEN_DIR OUTDIR [NAME ...]
  CADGEN_DIR: the folder of cadgen.py (e.g. ../shared/tools). Needs Debian's gmsh,
  python3-gmsh and python3-numpy."""
import os
import sys

sys.path.insert(0, sys.argv[1])
import cadgen  # noqa: E402
import gmsh  # noqa: E402
import numpy as np  # noqa: E402

EPS = cadgen.EPS


def l_bracket_inner(r):
    """An L-bracket whose only filleted edge is the inner (concave) one along its bend."""
    v1 = gmsh.model.occ.addBox(0, 0, 0, 4, 1, 2)
    v2 = gmsh.model.occ.addBox(0, 0, 0, 1, 3, 2)
    out, _ = gmsh.model.occ.fuse([(3, v1)], [(3, v2)])
    gmsh.model.occ.synchronize()
    v = out[0][1]
    inner = cadgen.curves_where(v, lambda P: cadgen.vertical(P) and abs(P[0, 0] - 1) < EPS and abs(P[0, 1] - 1) < EPS)
    cadgen.fillet(v, inner, r)


def chamfered_plate(d):
    """A plate whose top outline is chamfered; every other edge sharp."""
    v = gmsh.model.occ.addBox(0, 0, 0, 5, 3, 0.8)
    gmsh.model.occ.synchronize()
    top = cadgen.curves_where(v, cadgen.at_z(0.8))
    ref = [int(gmsh.model.getAdjacencies(1, c)[0][0]) for c in top]
    cadgen.chamfer(v, top, ref, d)


def top_filleted_box(r):
    """A box whose top outline is filleted and whose vertical edges are sharp: at each top
    corner a vertical crease runs into the meeting of two fillets."""
    v = gmsh.model.occ.addBox(0, 0, 0, 4, 2.5, 1.5)
    gmsh.model.occ.synchronize()
    cadgen.fillet(v, cadgen.curves_where(v, cadgen.at_z(1.5)), r)


def filleted_hexagonal_prism(r):
    """A hexagonal prism whose top outline is filleted: its fillets meet at 120 degrees
    above sharp vertical edges."""
    occ = gmsh.model.occ
    points = [occ.addPoint(1.6 * np.cos(k * np.pi / 3), 1.6 * np.sin(k * np.pi / 3), 0) for k in range(6)]
    lines = [occ.addLine(points[k], points[(k + 1) % 6]) for k in range(6)]
    face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    out = occ.extrude([(2, face)], 0, 0, 1.2)
    occ.synchronize()
    v = [e for e in out if e[0] == 3][0][1]
    cadgen.fillet(v, cadgen.curves_where(v, cadgen.at_z(1.2)), r)


def step_block():
    """A block with two sharp steps: a stair profile in the x-z plane extruded along y."""
    occ = gmsh.model.occ
    profile = [(0, 0), (4, 0), (4, 1.8), (2.6, 1.8), (2.6, 1.2), (1.3, 1.2), (1.3, 0.6), (0, 0.6)]
    points = [occ.addPoint(x, 0, z) for x, z in profile]
    lines = [occ.addLine(points[k], points[(k + 1) % len(points)]) for k in range(len(points))]
    face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    occ.extrude([(2, face)], 0, 2, 0)
    occ.synchronize()


def obround_plate(length, radius, thickness, hole, r):
    """A slot-shaped plate whose half-cylinder ends run on tangentially into its flat sides,
    a hole at each end; top outline filleted, bottom outline and hole rims sharp."""
    v = cadgen.extrude_outline(cadgen.obround(0, length, 0, radius), thickness)
    v = cadgen.cut([(3, v)], [cadgen.vcyl(0, 0, -1, thickness + 1, hole), cadgen.vcyl(length, 0, -1, thickness + 1, hole)])[0][1]
    outline = lambda P: np.all(np.hypot(P[:, 0] - np.clip(P[:, 0], 0, length), P[:, 1]) > radius - EPS)
    cadgen.fillet(v, cadgen.curves_where(v, cadgen.all_of(cadgen.at_z(thickness), outline)), r)


def rounded_rectangle(a, b, R):
    """Closed outline in the plane z = 0: the rectangle [0, a] x [0, b] with its corners
    rounded by quarter circles of radius R."""
    occ = gmsh.model.occ
    P = [occ.addPoint(x, y, 0) for x, y in ((R, 0), (a - R, 0), (a, R), (a, b - R), (a - R, b), (R, b), (0, b - R), (0, R))]
    C = [occ.addPoint(x, y, 0) for x, y in ((a - R, R), (a - R, b - R), (R, b - R), (R, R))]
    return [occ.addLine(P[0], P[1]), occ.addCircleArc(P[1], C[0], P[2]), occ.addLine(P[2], P[3]), occ.addCircleArc(P[3], C[1], P[4]),
            occ.addLine(P[4], P[5]), occ.addCircleArc(P[5], C[2], P[6]), occ.addLine(P[6], P[7]), occ.addCircleArc(P[7], C[3], P[0])]


def rounded_rectangle_plate(a, b, R, t, r):
    """A plate whose outline is a rectangle with corners rounded by quarter cylinders of
    radius R (faces of the outline, tangent to the sides); top outline filleted with r,
    bottom outline sharp."""
    v = cadgen.extrude_outline(rounded_rectangle(a, b, R), t)
    cadgen.fillet(v, cadgen.curves_where(v, cadgen.at_z(t)), r)


def graded_pad_plate(r):
    """A plate with a low rectangular pad whose top outline and upright edges are filleted
    with a radius well below the mesh size; every other edge sharp. Meshed with the size
    following the curvature (see GRADED), the mesh is fine on the fillets and near them and
    coarse on the plate: the pad's walls, between a crease and a fillet, are a few faces
    high, smaller than those of the plate."""
    occ = gmsh.model.occ
    plate = occ.addBox(0, 0, 0, 5, 3, 0.6)
    pad = occ.addBox(1.5, 0.8, 0.6, 1.6, 1.2, 0.15)
    out, _ = occ.fuse([(3, plate)], [(3, pad)])
    occ.synchronize()
    v = out[0][1]
    inside = lambda P: np.all((P[:, 0] > 1.5 - EPS) & (P[:, 0] < 3.1 + EPS) & (P[:, 1] > 0.8 - EPS) & (P[:, 1] < 2.0 + EPS))
    top = cadgen.all_of(cadgen.at_z(0.75), inside)
    upright = cadgen.all_of(cadgen.vertical, inside, lambda P: np.all(P[:, 2] > 0.6 - EPS))
    cadgen.fillet(v, cadgen.curves_where(v, lambda P: top(P) or upright(P)), r)


def hinge_plate(R, r):
    """A plate 4 x 3 x 0.5 with a knuckle along its edge y = 3: a cylinder of radius R about
    the line y = 3, z = 0.25, the plate's mid-plane, over the plate's length, so that it
    turns far more than half a turn between the plate's top and bottom; the two lines where
    the plate meets it filleted with r, every other edge sharp."""
    occ = gmsh.model.occ
    plate = occ.addBox(0, 0, 0, 4, 3, 0.5)
    knuckle = occ.addCylinder(0, 3, 0.25, 4, 0, 0, R)
    out, _ = occ.fuse([(3, plate)], [(3, knuckle)])
    occ.synchronize()
    v = out[0][1]
    y = 3 - np.sqrt(R * R - 0.25 * 0.25)
    along = lambda P: np.ptp(P[:, 1]) < EPS and np.ptp(P[:, 2]) < EPS and abs(P[0, 1] - y) < 1e-4
    cadgen.fillet(v, cadgen.curves_where(v, along), r)


# the mesh size from the curvature: 16 elements per turn, down to any size
GRADED = {"Mesh.MeshSizeFromCurvature": 16, "Mesh.MeshSizeMin": 0, "Mesh.MeshSizeExtendFromBoundary": 0}

PARTS = [
    ("l_bracket_inner", lambda: l_bracket_inner(0.3), 0.05, 0.3, {}),
    ("l_bracket_inner_noisy", lambda: l_bracket_inner(0.3), 0.05, 0.3, {"variant": "noisy", "noise": 0.05 * 0.05}),
    ("chamfered_plate", lambda: chamfered_plate(0.25), 0.05, None, {}),
    ("chamfered_plate_noisy", lambda: chamfered_plate(0.25), 0.05, None, {"variant": "noisy", "noise": 0.05 * 0.05}),
    ("top_filleted_box", lambda: top_filleted_box(0.3), 0.05, 0.3, {}),
    ("top_filleted_box_noisy", lambda: top_filleted_box(0.3), 0.05, 0.3, {"variant": "noisy", "noise": 0.05 * 0.05}),
    ("top_filleted_box_coarse", lambda: top_filleted_box(0.3), 0.12, 0.3, {"variant": "coarse"}),
    ("filleted_hexagonal_prism", lambda: filleted_hexagonal_prism(0.25), 0.05, 0.25, {}),
    ("step_block", step_block, 0.06, None, {}),
    ("step_block_coarse", step_block, 0.15, None, {"variant": "coarse"}),
    ("small_obround_plate", lambda: obround_plate(2.0, 0.8, 0.5, 0.3, 0.15), 0.04, 0.15, {}),
    ("rounded_rectangle_plate", lambda: rounded_rectangle_plate(5, 3, 1.0, 0.8, 0.2), 0.05, 0.2, {}),
    ("rounded_rectangle_plate_noisy", lambda: rounded_rectangle_plate(5, 3, 1.0, 0.8, 0.2), 0.05, 0.2,
     {"variant": "noisy", "noise": 0.05 * 0.05}),
    ("rounded_rectangle_plate_coarse", lambda: rounded_rectangle_plate(5, 3, 1.0, 0.8, 0.2), 0.1, 0.2, {"variant": "coarse"}),
    ("small_rounded_rectangle_plate", lambda: rounded_rectangle_plate(3, 2, 0.6, 0.5, 0.12), 0.04, 0.12, {}),
    ("hinge_plate", lambda: hinge_plate(0.6, 0.25), 0.05, 0.25, {}),
    ("hinge_plate_noisy", lambda: hinge_plate(0.6, 0.25), 0.05, 0.25, {"variant": "noisy", "noise": 0.05 * 0.05}),
    ("hinge_plate_coarse", lambda: hinge_plate(0.6, 0.25), 0.1, 0.25, {"variant": "coarse"}),
    ("graded_pad_plate", lambda: graded_pad_plate(0.04), 0.3, 0.04, {"variant": "graded", "mesh_options": GRADED}),
]

if __name__ == "__main__":
    outdir = sys.argv[2]
    only = sys.argv[3:]
    os.makedirs(outdir, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for name, builder, h, radius, kw in PARTS:
        if only and name not in only:
            continue
        cadgen.make(outdir, name, builder, h, radius, **dict(kw))
    gmsh.finalize()

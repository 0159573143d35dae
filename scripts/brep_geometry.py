#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the geometry of the B-rep surfaces of generated CAD parts, for
benchmark/score_parts --geometry: the radii, axes and normals the fitted cells are scored
against, taken from the B-rep itself (gmsh's OpenCASCADE model), not from any mesh.

The parts are rebuilt with the builders of ../shared/tools/cadgen.py (its sets), of
scripts/make_sharp_parts.py (set 'sharp') and of scripts/make_parts.py (set 'data', the
parts of data/), classified as the script that made them does (the same surface ids as
the parts' NAME.gt), but not meshed. For each part writes NAME.brep, one line per
B-rep surface:

  <id> <class> <type> <radius> <radius at one end> <radius at the other end> <ax> <ay> <az> <half angle, degrees> [<m> <x y z r> ...]

type: plane, cylinder, cone, sphere, torus or bspline (any other surface). radius: of a
cylinder or sphere; of a torus its minor radius (the fillet's); of a B-spline surface the
median radius of its sections: the circles through the lines of its parameter across it
(the shorter way), which are the arcs a fillet is built of (its radius of curvature is
not: where the radius varies fast, the surface twists and its largest curvature lies off
the section), 0 where it is flat. The end radii: of a B-spline surface, the radii of its
first and its last section (a variable-radius fillet's two end radii); else the radius. (ax, ay, az): a plane's unit normal, the unit
axis of a cylinder, cone or torus, else 0. The half angle: of a cone, between its axis and
its lines, from its normals (they all make the angle 90 - half angle with the axis).
A B-spline surface's line ends with its radius profile: its m sections from one end to
the other, each the centre (x, y, z) and the radius r of its circle, so that a fillet cell's end radius is scored against the radius where the cell
ends, which need not be where the B-rep surface does.

Usage: /usr/bin/python3 scripts/brep_geometry.py CADGEN_DIR OUTDIR [SET [NAME ...]]
  SET: a set of cadgen.py (dev, dev2, ...), 'sharp' or 'data'; default dev2.
Needs Debian's gmsh, python3-gmsh and python3-numpy."""
import os
import sys

import numpy as np

sys.path.insert(0, sys.argv[1] if len(sys.argv) > 1 else "../shared/tools")
import gmsh  # noqa: E402
import cadgen  # noqa: E402


def parameter_grid(s, n, margin):
    """A grid of n x n parameters of surface s, `margin` (a fraction) inside its parameter bounds."""
    lo, hi = gmsh.model.getParametrizationBounds(2, s)
    a = np.linspace(margin, 1 - margin, n)
    u = lo[0] + a * (hi[0] - lo[0])
    v = lo[1] + a * (hi[1] - lo[1])
    return np.array([[x, y] for x in u for y in v])


def smallest_radius(s, uv):
    """The smallest radius of curvature at each parameter (inf where flat)."""
    kmax, kmin, _, _ = gmsh.model.getPrincipalCurvatures(s, uv.ravel().tolist())
    k = np.maximum(np.abs(np.array(kmax)), np.abs(np.array(kmin)))
    with np.errstate(divide="ignore"):
        return np.where(k > 1e-9, 1.0 / k, np.inf)


def unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def section_circle(points):
    """(centre, radius) of the circle through points of one section across a blend, by
    least squares in their plane; None where they are (nearly) on a line."""
    c = points.mean(0)
    _, sv, vt = np.linalg.svd(points - c)
    if sv[1] <= 1e-9 * max(sv[0], 1e-300):
        return None
    q = (points - c) @ vt[:2].T
    a = np.c_[2 * q, np.ones(len(q))]
    x = np.linalg.lstsq(a, (q ** 2).sum(1), rcond=None)[0]
    r2 = x[2] + x[0] ** 2 + x[1] ** 2
    # a section bending by less than a degree or so per its radius is no arc to speak of
    if r2 <= 0 or np.sqrt(r2) > 1e3 * np.linalg.norm(points[-1] - points[0]):
        return None
    return c + x[0] * vt[0] + x[1] * vt[1], float(np.sqrt(r2))


def surface_geometry(s, kind):
    """(radius, end radius 0, end radius 1, axis, half angle in degrees) of surface s."""
    n = 15
    # a B-spline blend's parameters span it exactly, its ends included; the others may be
    # trimmed within theirs
    uv = parameter_grid(s, n, 0.0 if kind == "bspline" else 0.02)
    pts = np.array(gmsh.model.getValue(2, s, uv.ravel().tolist())).reshape(-1, 3)
    normals = np.array(gmsh.model.getNormal(s, uv.ravel().tolist())).reshape(-1, 3)
    r = smallest_radius(s, uv)
    finite = r[np.isfinite(r)]
    radius = float(np.median(finite)) if len(finite) else 0.0
    axis = np.zeros(3)
    half_angle = 0.0
    ends = (radius, radius)
    profile = []
    if kind == "plane":
        axis = unit(normals[len(normals) // 2])
        radius, ends = 0.0, (0.0, 0.0)
    elif kind in ("cylinder", "cone", "torus"):
        # the axis: the normals of a cylinder are orthogonal to it, those of a cone make a
        # constant angle with it, those of a torus lie in planes through it: the direction
        # of least spread of the normals about their mean for the first two, of the tube
        # centres' circle's plane for the torus
        if kind == "torus":
            kmax, kmin, _, _ = gmsh.model.getPrincipalCurvatures(s, uv.ravel().tolist())
            centres = pts - normals * (r[:, None] * np.sign(np.where(np.abs(kmax) >= np.abs(kmin), kmax, kmin))[:, None])
            c = centres - centres.mean(0)
        else:
            c = normals - normals.mean(0)
        w, vec = np.linalg.eigh(c.T @ c)
        axis = unit(vec[:, 0])
        if kind == "cone":
            half_angle = float(np.degrees(np.arcsin(min(1.0, abs(float(np.mean(normals @ axis)))))))
            radius, ends = 0.0, (0.0, 0.0)
    elif kind == "bspline" and len(finite):
        # the parameter along the surface: the one whose lines are longer in space
        grid = pts.reshape(n, n, 3)
        along_u = np.linalg.norm(np.diff(grid, axis=0), axis=2).sum(0).mean()
        along_v = np.linalg.norm(np.diff(grid, axis=1), axis=2).sum(1).mean()
        pgrid = grid if along_u >= along_v else grid.transpose(1, 0, 2)  # rows: sections across
        circles = [section_circle(row) for row in pgrid]
        circles = [c for c in circles if c is not None]
        if circles:
            radius = float(np.median([c[1] for c in circles]))
            ends = (circles[0][1], circles[-1][1])
            profile = [(*c[0], c[1]) for c in circles]
    return radius, ends, axis, half_angle, profile


KINDS = {"Plane": "plane", "Cylinder": "cylinder", "Cone": "cone", "Sphere": "sphere", "Torus": "torus"}


def write_brep(outdir, name, surfaces):
    """surfaces: (id, class, gmsh type, tag) of every B-rep surface of the model."""
    with open(os.path.join(outdir, name + ".brep"), "w") as f:
        for sid, cls, stype, s in surfaces:
            kind = KINDS.get(stype, "bspline")
            radius, ends, axis, half_angle, profile = surface_geometry(s, kind)
            f.write("%d %d %s %.9g %.9g %.9g %.9g %.9g %.9g %.6g" % (
                sid, cls, kind, radius, ends[0], ends[1], axis[0], axis[1], axis[2], half_angle))
            if profile:
                f.write(" %d" % len(profile) + "".join(" %.7g %.7g %.7g %.7g" % p for p in profile))
            f.write("\n")
    print("%s: %d surfaces" % (name, len(surfaces)))


def cadgen_part(outdir, name, builder):
    """A part of cadgen.py or make_sharp_parts.py: ids 1..n in tag order, cadgen's classes."""
    gmsh.model.add(name)
    cadgen.reset_registry()
    builder()
    surfs, stype, cls, _ = cadgen.classify()
    cadgen.remove_primary_copies()
    write_brep(outdir, name, [(i + 1, cls[s], stype[s], s) for i, s in enumerate(surfs)])
    gmsh.model.remove()
    cadgen.reset_registry()


def make_parts_part(outdir, name, builder):
    """A part of make_parts.py (data/): ids the gmsh tags, its classes."""
    import make_parts
    gmsh.model.add(name)
    builder()
    surfaces, cls = make_parts.surface_classes()
    write_brep(outdir, name, [(s, cls[s], gmsh.model.getType(2, s), s) for s in surfaces])
    gmsh.model.remove()


def main():
    if len(sys.argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    outdir = sys.argv[2]
    which = sys.argv[3] if len(sys.argv) > 3 else "dev2"
    only = sys.argv[4:]
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, here)
    if which == "sharp":
        import make_sharp_parts
        parts = [(p[0], p[1], cadgen_part, p[4]) for p in make_sharp_parts.PARTS]
    elif which == "data":
        import make_parts
        parts = [(name, p[0], make_parts_part, p[2]) for name, p in make_parts.PARTS.items()]
    elif which in cadgen.SETS:
        parts = [(p[0], p[1], cadgen_part, p[4]) for p in cadgen.SETS[which]]
    else:
        sys.stderr.write("brep_geometry.py: no set '%s' (sets: %s, sharp, data)\n" % (which, ", ".join(cadgen.SETS)))
        return 2
    os.makedirs(outdir, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for name, builder, write, kw in parts:
        if only and name not in only:
            continue
        if kw.get("direct"):
            continue  # planar polyhedra: no curved surface to score
        write(outdir, name, builder)
    gmsh.finalize()
    return 0


if __name__ == "__main__":
    sys.exit(main())

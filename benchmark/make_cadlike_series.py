#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The slot block of the shared development parts (../shared/data/slot_block: planes,
fillets, sphere and torus node blends) tessellated as a CAD system's STL export, at
finer and finer angular deflection, for the CAD-like series of pipeline_benchmark and
score_parts:

    /usr/bin/python3 benchmark/make_cadlike_series.py CADGEN_DIR OUTDIR [ANGLES...]

CADGEN_DIR is the folder of the shared generator cadgen.py (e.g. ../shared/tools), whose
builder, CAD-like tessellation (every curve split by angle, planes and cylinders as long
triangles between their boundaries, doubly curved faces with vertices spaced by angle
times their radius) and ground truth it uses. ANGLES are deflections in degrees (default
22.5 10 4 1.5); each part is written as OUTDIR/slot_cadlike_ANGLE.off with its .gt and
.json. Needs Debian's gmsh, python3-gmsh, python3-numpy and python3-scipy."""

import os
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: make_cadlike_series.py CADGEN_DIR OUTDIR [ANGLES...]")
    sys.path.insert(0, sys.argv[1])
    import cadgen  # noqa: E402
    import gmsh  # noqa: E402
    outdir = sys.argv[2]
    angles = [float(a) for a in sys.argv[3:]] or [22.5, 10, 4, 1.5]
    os.makedirs(outdir, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    radius = 0.15  # the fillets of the development slot block
    for a in angles:
        name = "slot_cadlike_%s" % ("%g" % a).replace(".", "p")
        cadgen.make(outdir, name, lambda: cadgen.slot_block(radius), None, radius,
                    variant="cadlike", mesh_options=cadgen.cadlike(a))
    gmsh.finalize()


if __name__ == "__main__":
    main()

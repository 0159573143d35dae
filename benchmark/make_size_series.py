#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The same CAD part (the slot block: planes, fillets, sphere and torus node blends)
meshed at growing resolution, for the size series of pipeline_benchmark:

    /usr/bin/python3 benchmark/make_size_series.py OUTDIR [SIZES...]

SIZES are approximate triangle counts (default 10000 100000 500000 2000000); each part
is written as OUTDIR/slot_NNNk.off with its ground truth slot_NNNk.gt (see
scripts/make_parts.py). The 2M part takes gmsh a few minutes."""

import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import make_parts  # noqa: E402
import gmsh  # noqa: E402

# small_slot: mesh size 0.033 gives about 48k triangles; triangles grow as 1/size^2
REFERENCE_SIZE, REFERENCE_TRIANGLES = 0.033, 48280


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: make_size_series.py OUTDIR [TRIANGLES...]")
    outdir = sys.argv[1]
    targets = [int(float(x)) for x in sys.argv[2:]] or [10000, 100000, 500000, 2000000]
    os.makedirs(outdir, exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for n in targets:
        size = REFERENCE_SIZE * math.sqrt(REFERENCE_TRIANGLES / n)
        name = "slot_%dk" % (n // 1000)
        make_parts.write_part(outdir, name, make_parts.slot_part(0.15), size, {})
    gmsh.finalize()


if __name__ == "__main__":
    main()

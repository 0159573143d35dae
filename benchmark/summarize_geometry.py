#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""One markdown table of the cells' geometry against the B-rep, from the output of
`score_parts FOLDER --no-peers --geometry BREP_FOLDER` (one or more runs, concatenated):
per part, the face patches of the B-rep's surface type, the largest errors of their
normals, radii and cone angles, the median and largest fillet radius error, the largest
end radius error of variable-radius fillets, and the B-rep adjacencies found.

Usage: benchmark/summarize_geometry.py RUN.txt [RUN.txt ...]"""
import re
import sys

ROW = re.compile(r"^\| (\S+) \| patch layout \|")
GEOMETRY = re.compile(
    r"geometry: face types (\d+)/(\d+) \(errors: (\d+) plane normals ([\d.]+) deg, (\d+) cylinder and sphere radii ([\d.]+) %, "
    r"(\d+) cone angles ([\d.]+) deg\); (\d+) fillet radii median ([\d.]+) % max ([\d.]+) %; (\d+) variable fillets' end radii "
    r"max ([\d.]+) % \(median ([\d.]+) %\); adjacency (\d+)/(\d+), (\d+) extra")


def main():
    if len(sys.argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    print("| part | face patches of the B-rep's type | plane normal, max (deg) | cylinder and sphere radius, max | "
          "cone half-angle, max (deg) | fillet radius, median / max | variable fillets' end radii, max | "
          "B-rep adjacencies found, extra |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        part = None
        for line in open(path):
            m = ROW.match(line)
            if m:
                part = m.group(1)
                continue
            g = GEOMETRY.search(line)
            if not g or part is None:
                continue
            v = g.groups()
            dash = lambda n, x, unit="": ("%s%s" % (x, unit)) if int(n) else "-"
            fillets = "%s / %s %% (%s)" % (v[9], v[10], v[8]) if int(v[8]) else "-"
            ends = "%s %% (%s)" % (v[12], v[11]) if int(v[11]) else "-"
            print("| %s | %s/%s | %s | %s | %s | %s | %s | %s/%s, %s |" % (
                part, v[0], v[1], dash(v[2], v[3]), dash(v[4], v[5], " %"), dash(v[6], v[7]), fillets, ends,
                v[14], v[15], v[16]))
            part = None
    return 0


if __name__ == "__main__":
    sys.exit(main())

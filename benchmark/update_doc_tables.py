#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Puts the tables pipeline_benchmark prints into the README and the user manual, so that
both show the numbers of one benchmark run and none is copied by hand:

    pipeline_benchmark --part=DIR/slot_10k.off --part=DIR/slot_100k.off ... > run.txt
    /usr/bin/python3 benchmark/update_doc_tables.py run.txt [more.txt ...]

Each table of the outputs whose header is known (see TABLES) replaces the lines between
the markers <!-- table NAME: ... --> and <!-- end of table NAME --> in README.md and in
doc/Surface_mesh_patch_layout/Surface_mesh_patch_layout.txt; rows of later outputs
replace rows of the same part in earlier ones. A file without the markers of a table is
left as it is; a table no output has is an error, so that no stale table stays."""

import os
import re
import sys

# the name of each table and the start of its header line in pipeline_benchmark's output
TABLES = {
    "pipeline-speed": "| part | whole pipeline (us/tri) | memory / mesh |",
    "tool-wait": "| part | whole pipeline in spatial order (us/tri) | tool end to end",
    "pipeline-cores": "| part | whole pipeline in spatial order, one core",
}
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
DOCUMENTS = [os.path.join(ROOT, "README.md"),
             os.path.join(ROOT, "doc", "Surface_mesh_patch_layout", "Surface_mesh_patch_layout.txt")]


def tables_in(text):
    """{name: (header, separator, {part: row})} of the known tables in a benchmark output."""
    found = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        for name, start in TABLES.items():
            if not line.startswith(start) or i + 1 >= len(lines):
                continue
            rows = {}
            for row in lines[i + 2:]:
                if not row.startswith("| "):
                    break
                rows[row.split("|")[1].strip()] = row
            found[name] = (line, lines[i + 1], rows)
    return found


def part_order(part):
    """slot_10k before slot_100k: by the number in the name, then by the name."""
    m = re.search(r"(\d+)k", part)
    return (int(m.group(1)) if m else 0, part)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: update_doc_tables.py BENCHMARK_OUTPUT...")
    merged = {}
    for path in sys.argv[1:]:
        with open(path) as f:
            for name, (header, separator, rows) in tables_in(f.read()).items():
                if name in merged:
                    merged[name][2].update(rows)
                else:
                    merged[name] = (header, separator, dict(rows))
    for path in DOCUMENTS:
        with open(path) as f:
            text = f.read()
        for name in TABLES:
            begin = re.search(r"<!-- table %s:[^\n]*-->\n" % re.escape(name), text)
            end = re.search(r"<!-- end of table %s -->" % re.escape(name), text)
            if not begin or not end:
                continue
            if name not in merged:
                sys.exit("%s has the table %s, which no benchmark output holds" % (path, name))
            header, separator, rows = merged[name]
            table = "\n".join([header, separator] + [rows[p] for p in sorted(rows, key=part_order)]) + "\n"
            text = text[:begin.end()] + table + text[end.start():]
        with open(path, "w") as f:
            f.write(text)
        print("updated", os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()

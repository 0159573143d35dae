#!/usr/bin/python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Puts the tables pipeline_benchmark prints into the README and the user manual, so that
both show the numbers of one benchmark run and none is copied by hand:

    pipeline_benchmark --part=DIR/slot_10k.off --part=DIR/slot_100k.off ... > run.txt
    /usr/bin/python3 benchmark/update_doc_tables.py [--partial] run.txt [more.txt ...]

Each table of the outputs whose header is known (see TABLES) replaces the lines between
the markers <!-- table NAME: ... --> and <!-- end of table NAME --> in README.md and in
doc/Surface_mesh_patch_layout/Surface_mesh_patch_layout.txt; rows of later outputs
replace rows of the same part (and stage, in the per-stage table) in earlier ones. A file
without the markers of a table is left as it is; a table no output has is an error, so
that no stale table stays, unless --partial is given (for a run of some of the
benchmarks, e.g. --benchmark_filter='^t[0-9]+_|all_whole_pipeline_spatial' for the two
tables of the cores): the documents' other tables are then left as they are."""

import os
import re
import sys

# the name of each table and the start of its header line in pipeline_benchmark's output
TABLES = {
    "pipeline-speed": "| part | whole pipeline (us/tri) | memory / mesh |",
    "tool-wait": "| part | whole pipeline in spatial order (us/tri) | tool end to end",
    "pipeline-cores": "| part | whole pipeline in spatial order, one core",
    "stage-cores": "| part | stage | 1 thread (ms)",
}
# the leading columns that name a row (the others are numbers)
KEY_COLUMNS = {"stage-cores": 2}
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
                cells = [c.strip() for c in row.split("|")[1:1 + KEY_COLUMNS.get(name, 1)]]
                rows[tuple(cells)] = row
            if rows:  # a header alone (its benchmarks not run) is no table
                found[name] = (line, lines[i + 1], rows)
    return found


def part_order(key):
    """slot_10k before slot_100k: by the number in the part's name, then by the name (the
    rows of one part, e.g. its stages, keep their order)."""
    part = key[0]
    m = re.search(r"(\d+)k", part)
    return (int(m.group(1)) if m else 0, part)


def main():
    args = sys.argv[1:]
    partial = "--partial" in args
    args = [a for a in args if a != "--partial"]
    if not args:
        sys.exit("usage: update_doc_tables.py [--partial] BENCHMARK_OUTPUT...")
    merged = {}
    for path in args:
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
                if partial:
                    continue
                sys.exit("%s has the table %s, which no benchmark output holds" % (path, name))
            header, separator, rows = merged[name]
            table = "\n".join([header, separator] + [rows[p] for p in sorted(rows, key=part_order)]) + "\n"
            text = text[:begin.end()] + table + text[end.start():]
        with open(path, "w") as f:
            f.write(text)
        print("updated", os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()

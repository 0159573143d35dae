#!/usr/bin/env python3
# Copyright (c) 2026 The Surface_mesh_patch_layout authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Condenses the output of score_parts into one row per part: the B-rep surfaces each
method matched one to one (IoU > 0.8), the most in bold, and the type share of ours.

    build/benchmark/score_parts FOLDER > scores.md
    python3 benchmark/summarize_scores.py scores.md [TITLE]

The tables of the README are made this way from one run of score_parts, so that they
say what the benchmark printed."""
import sys
from collections import OrderedDict


def parse(lines):
    parts = OrderedDict()  # part -> method -> (matched, surfaces, type share)
    for line in lines:
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) < 9 or cells[0] in ('part', '---') or cells[1].startswith('most surfaces'):
            continue
        try:
            matched, surfaces = (int(x) for x in cells[6].split('/'))
        except ValueError:
            continue
        parts.setdefault(cells[0], OrderedDict())[cells[1]] = (matched, surfaces, cells[5])
    return parts


def main():
    if len(sys.argv) < 2:
        sys.exit('usage: summarize_scores.py SCORE_PARTS_OUTPUT [TITLE]')
    with open(sys.argv[1]) as f:
        parts = parse(f)
    methods = []
    for by_method in parts.values():
        for m in by_method:
            if m not in methods:
                methods.append(m)
    title = sys.argv[2] if len(sys.argv) > 2 else 'part'
    print('| ' + title + ' | type share (ours) | ' + ' | '.join(methods) + ' |')
    print('|---|---|' + '---|' * len(methods))
    totals = {m: [0, 0, 0] for m in methods}  # matched, surfaces, parts where best
    for part, by_method in parts.items():
        best = max(v[0] for v in by_method.values())
        row = []
        for m in methods:
            if m not in by_method:
                row.append('-')
                continue
            matched, surfaces, _ = by_method[m]
            totals[m][0] += matched
            totals[m][1] += surfaces
            text = '%d/%d' % (matched, surfaces)
            if matched == best:
                totals[m][2] += 1
                text = '**' + text + '**'
            row.append(text)
        share = by_method.get('patch layout', (0, 0, '-'))[2]
        print('| %s | %s | %s |' % (part, share, ' | '.join(row)))
    print('| all parts | | ' + ' | '.join('%d/%d, most on %d' % tuple(totals[m]) for m in methods) + ' |')


if __name__ == '__main__':
    main()

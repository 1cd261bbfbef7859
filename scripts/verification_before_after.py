#!/usr/bin/env python3
"""Markdown table of every [verification] record of two `ctest -V` logs: case, quantity, our
value before and after, and whether they are identical as printed.

Usage: verification_before_after.py BEFORE.log AFTER.log [--title T] > table.md
"""
import re
import sys
from collections import OrderedDict


def records(path):
    """(case, quantity) -> (ours, reference); a label printed more than once (two tests, run in
    any order under ctest -j) gets the suffixes (2), (3), ... in the order of its values."""
    lists = OrderedDict()
    for line in open(path, errors='replace'):
        line = re.sub(r'^\d+: ', '', line.rstrip('\n'))
        if not line.startswith('[verification] '):
            continue
        parts = [p.strip() for p in line[len('[verification] '):].split(' | ')]
        if len(parts) < 3 or not parts[2].startswith('ours '):
            continue
        m = re.match(r'ours (\S+), reference (.*)', parts[2])
        if not m:
            continue
        lists.setdefault((parts[0], parts[1]), []).append((m.group(1).rstrip(','), m.group(2)))
    out = OrderedDict()
    for (case, quantity), values in lists.items():
        for n, v in enumerate(sorted(values)):
            out[(case, quantity + (f' ({n + 1})' if n else ''))] = v
    return out


def main():
    before, after = records(sys.argv[1]), records(sys.argv[2])
    same = sum(1 for k in before if k in after and after[k][0] == before[k][0])
    print(f'{len(before)} verification records before, {len(after)} after; {same} identical as printed, '
          f'{sum(1 for k in before if k in after and after[k][0] != before[k][0])} different, '
          f'{sum(1 for k in before if k not in after)} only before, {sum(1 for k in after if k not in before)} only after.\n')
    print('| case | quantity | ours before | ours after | same | reference |')
    print('|---|---|---|---|---|---|')
    for k in list(before) + [k for k in after if k not in before]:
        b = before.get(k, ('-', ''))
        a = after.get(k, ('-', ''))
        ref = (b[1] or a[1]).replace('|', '/')
        print(f'| {k[0]} | {k[1].replace("|", "/")} | {b[0]} | {a[0]} | {"yes" if a[0] == b[0] else "**no**"} | {ref} |')


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""Compares the numbers two `ctest -V` logs print, test by test.

Usage: compare_test_output.py BEFORE.log AFTER.log [--show N]

Each line of a test's output is reduced to its text with the numbers taken out; lines that
carry timings (" ms", " s", "seconds", "time", "points/s") are skipped. Every other number
must be equal as printed. Prints the tests whose printed numbers differ, with the first
differing lines, and a summary: tests compared, lines and numbers compared, differences.
"""
import re
import sys
from collections import defaultdict

NUM = re.compile(r'[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?')
LAST_COLUMN_TIMED = ("DlmConvergence.CLWithBoxCount",)  # tables whose last column is a run time
TIMING = re.compile(r'(\bms\b|\d s\b|\d\.\d+ ?s\b|seconds|[Tt]ime|points/s|/s\)|wall|elapsed|Test #|Passed|sec$|MB\b|resident|threads?\b.*\d+\.\d+ s)')


def parse(path):
    names, out = {}, defaultdict(list)
    for line in open(path, errors='replace'):
        line = line.rstrip('\n')
        m = re.match(r'\s*Start\s+(\d+): (\S+)', line)
        if m:
            names[m.group(1)] = m.group(2)
            continue
        m = re.match(r'(\d+): (.*)', line)
        if m:
            text = m.group(2)
            if text.startswith(('Test command:', 'Working Directory:', 'Test timeout')):
                continue
            out[m.group(1)].append(re.sub(r'/work/[a-z]+', 'ROOT', text))
    by_name = {}
    for idx, lines in out.items():
        if idx in names:
            by_name[names[idx]] = lines
    return by_name


def numbers(lines, last_timed=False):
    rows = []
    for l in lines:
        if re.match(r'\s*"(aero|flutter|modes|total|trim|buckling|model|cantilever)": [-0-9.e]+,?$', l):
            continue  # the "seconds" object of a results JSON
        if TIMING.search(l) or '/tmp/' in l or 'Testing/Temporary' in l or ' bytes, ' in l or 'sha256=' in l:
            continue
        nums = NUM.findall(l)
        if last_timed and len(nums) > 1:
            nums = nums[:-1]
        if nums:
            rows.append((' '.join(NUM.sub('#', l).split()), nums, l))
    return rows


def main():
    before, after = parse(sys.argv[1]), parse(sys.argv[2])
    show = int(sys.argv[sys.argv.index('--show') + 1]) if '--show' in sys.argv else 3
    common = sorted(set(before) & set(after))
    n_lines = n_nums = 0
    differ = []
    for name in common:
        timed = any(t in name for t in LAST_COLUMN_TIMED)
        a, b = numbers(before[name], timed), numbers(after[name], timed)
        # align by the text of the line (the same message in the same order)
        ka = defaultdict(list)
        for t, n, l in a:
            ka[t].append((n, l))
        kb = defaultdict(list)
        for t, n, l in b:
            kb[t].append((n, l))
        bad = []
        for t in ka:
            for i, (n, l) in enumerate(ka[t]):
                if i >= len(kb.get(t, [])):
                    bad.append(('missing after', l, ''))
                    continue
                n2, l2 = kb[t][i]
                n_lines += 1
                n_nums += len(n)
                if n != n2:
                    bad.append(('differs', l, l2))
        for t in kb:
            if len(kb[t]) > len(ka.get(t, [])):
                for n2, l2 in kb[t][len(ka.get(t, [])):]:
                    bad.append(('new after', '', l2))
        if bad and sorted((t, n) for t, n, _ in a) == sorted((t, n) for t, n, _ in b):
            bad = []  # the same lines in another order (a table printed by threads)
        if bad:
            differ.append((name, bad))
    for name, bad in differ:
        print(f'== {name}: {len(bad)} lines')
        for kind, l1, l2 in bad[:show]:
            print(f'   {kind}\n     before: {l1}\n     after:  {l2}')
    only_b = sorted(set(before) - set(after))
    only_a = sorted(set(after) - set(before))
    print(f'\n{len(common)} tests compared, {n_lines} lines with {n_nums} numbers; '
          f'{len(differ)} tests differ; only before: {len(only_b)}, only after: {len(only_a)}')
    if only_b:
        print('only before:', ' '.join(only_b))
    if only_a:
        print('only after:', ' '.join(only_a))


if __name__ == '__main__':
    main()

#!/usr/bin/env python3
"""Planner on deep task hierarchies: perform one task D levels deep, D = 1, 2, ...

Two families over one part that is picked up and put down (pick needs it not held, place
needs it held), each level a task of the one below:
  binary: level-k = level-(k-1) then level-(k-1): 2^(D+1) primitive leaves;
  chain:  level-k = level-(k-1) then level-0: 2(D+1) leaves, D levels of nesting.
Writes the files into a scratch folder, runs `aipc -v plan` on each and prints D, leaves,
steps, refinements, backtracks, the planner's time and the peak memory. Usage:
  bench/planner_hierarchy.py [--aipc build/tools/aipc/aipc] [--family binary|chain]
                             [--max-depth 8] [--max-nodes 200000]
"""
import argparse
import os
import sys
import tempfile

from planbench import add_common_arguments, sweep

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def world(family, depth):
    lines = [
        'primitive pick(O? : part)',
        'primitive place(O? : part)',
        'characteristic part {',
        '  held : bool = no',
        '  on pick() { subgoals { self.held = no }  main-effects { self.held = yes } }',
        '  on place() { subgoals { self.held = yes }  main-effects { self.held = no } }',
        '}',
        'task level-0(O? : part) { a : pick(O?)  b : place(O?)  a [<, m] b }',
    ]
    for k in range(1, depth + 1):
        second = f'level-{k - 1}' if family == 'binary' else 'level-0'
        lines.append(f'task level-{k}(O? : part) {{ a : level-{k - 1}(O?)  b : {second}(O?)  a [<, m] b }}')
    lines.append('object part-1 : part')
    lines.append(f'problem deep {{ perform level-{depth}(part-1) }}')
    return '\n'.join(lines) + '\n'


def leaves(family, depth):
    return 2 ** (depth + 1) if family == 'binary' else 2 * (depth + 1)


def main():
    ap = argparse.ArgumentParser()
    add_common_arguments(ap, ROOT)
    ap.add_argument('--family', choices=['binary', 'chain'], default='binary')
    ap.add_argument('--max-depth', type=int, default=8)
    a = ap.parse_args()
    a.dir = a.dir or tempfile.mkdtemp(prefix='aip-hierarchy-')
    a.include = ROOT
    if a.family == 'binary':
        depths = range(1, a.max_depth + 1)
    else:
        depths = [d for d in (2 ** k for k in range(16)) if d <= a.max_depth]
    sweep(a, f'{"D":>4} {"leaves":>7}', ((f'{d:>4} {leaves(a.family, d):>7}', f'{a.family}-{d}.aip', world(a.family, d))
                                         for d in depths))
    return 0


if __name__ == '__main__':
    sys.exit(main())

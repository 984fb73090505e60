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

from planbench import HEADER, add_common_arguments, run_plan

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
    folder = a.dir or tempfile.mkdtemp(prefix='aip-hierarchy-')
    print(f'{"D":>4} {"leaves":>7} {HEADER}')
    depth = 1
    while depth <= a.max_depth:
        path = os.path.join(folder, f'{a.family}-{depth}.aip')
        with open(path, 'w') as f:
            f.write(world(a.family, depth))
        code, line = run_plan(a.aipc, ROOT, path, a.max_nodes, a.timeout)
        print(f'{depth:>4} {leaves(a.family, depth):>7} {line}', flush=True)
        if code != 0:
            break
        depth = depth + 1 if a.family == 'binary' else depth * 2
    return 0


if __name__ == '__main__':
    sys.exit(main())

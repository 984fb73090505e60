#!/usr/bin/env python3
"""Planner on deep task hierarchies: perform one task D levels deep, D = 1, 2, ...

Three families over one part that is picked up and put down (pick needs it not held, place
needs it held), each level a task of the one below, and one of unrelated parts:
  binary:  level-k = level-(k-1) then level-(k-1): 2^(D+1) primitive leaves;
  ternary: level-k = three level-(k-1) in sequence: 2·3^D leaves;
  chain:   level-k = level-(k-1) then level-0: 2(D+1) leaves, D levels of nesting;
  wide:    one task of D unrelated level-0 subtasks, each on a part of its own: 2D leaves;
  mixed:   D level-0 subtasks over D/8 parts (at least one), each part's share under a random
           tree of tasks of two to four subtasks, in sequence (60 %) or unrelated, the parts'
           trees unrelated (seeded by --seed): 2D leaves.
Writes the files into a scratch folder, runs `aipc -v plan` on each and prints D, leaves,
steps, refinements, backtracks, the planner's time and the peak memory. Usage:
  bench/planner_hierarchy.py [--aipc build/tools/aipc/aipc] [--family binary|ternary|chain|wide]
                             [--max-depth 8] [--depths 1000,3000] [--max-nodes 200000]
                             [--max-steps 5000] [--seed 1]
"""
import argparse
import os
import random
import sys
import tempfile

from planbench import add_common_arguments, sweep

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def world(family, depth, seed=1):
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
    if family == 'mixed':
        return mixed(lines, depth, seed)
    if family == 'wide':
        calls = '  '.join(f's{i} : level-0(part-{i})' for i in range(1, depth + 1))
        lines.append(f'task wide() {{ {calls} }}')
        lines += [f'object part-{i} : part' for i in range(1, depth + 1)]
        lines.append('problem deep { perform wide() }')
        return '\n'.join(lines) + '\n'
    for k in range(1, depth + 1):
        if family == 'ternary':
            lines.append(f'task level-{k}(O? : part) {{ a : level-{k - 1}(O?)  b : level-{k - 1}(O?)  '
                         f'c : level-{k - 1}(O?)  a [<, m] b  b [<, m] c }}')
            continue
        second = f'level-{k - 1}' if family == 'binary' else 'level-0'
        lines.append(f'task level-{k}(O? : part) {{ a : level-{k - 1}(O?)  b : {second}(O?)  a [<, m] b }}')
    lines.append('object part-1 : part')
    lines.append(f'problem deep {{ perform level-{depth}(part-1) }}')
    return '\n'.join(lines) + '\n'


def mixed(lines, level0, seed):
    rnd = random.Random(seed)
    count = [0]

    def tree(budget):
        if budget == 1:
            return 'level-0'
        k = min(rnd.randint(2, 4), budget)
        shares = [1] * k
        for _ in range(budget - k):
            shares[rnd.randrange(k)] += 1
        subs = [tree(share) for share in shares]
        count[0] += 1
        name = f'group-{count[0]}'
        body = [f's{i} : {s}(O?)' for i, s in enumerate(subs)]
        if rnd.random() < 0.6:
            body += [f's{i} [<, m] s{i + 1}' for i in range(k - 1)]
        lines.append(f'task {name}(O? : part) {{ ' + '  '.join(body) + ' }')
        return name

    parts = max(1, level0 // 8)
    tops = [tree(level0 // parts + (1 if p < level0 % parts else 0)) for p in range(parts)]
    calls = '  '.join(f'p{p} : {name}(part-{p + 1})' for p, name in enumerate(tops))
    lines.append(f'task mixed() {{ {calls} }}')
    lines += [f'object part-{p} : part' for p in range(1, parts + 1)]
    lines.append('problem deep { perform mixed() }')
    return '\n'.join(lines) + '\n'


def leaves(family, depth):
    return {'binary': 2 ** (depth + 1), 'ternary': 2 * 3 ** depth, 'chain': 2 * (depth + 1), 'wide': 2 * depth,
            'mixed': 2 * depth}[family]


def main():
    ap = argparse.ArgumentParser()
    add_common_arguments(ap, ROOT)
    ap.add_argument('--family', choices=['binary', 'ternary', 'chain', 'wide', 'mixed'], default='binary')
    ap.add_argument('--seed', type=int, default=1, help='the random trees of family mixed')
    ap.add_argument('--max-depth', type=int, default=8)
    ap.add_argument('--depths', default=None, help='comma-separated sizes to run instead of the sweep up to --max-depth')
    a = ap.parse_args()
    a.dir = a.dir or tempfile.mkdtemp(prefix='aip-hierarchy-')
    a.include = ROOT
    if a.depths:
        depths = [int(d) for d in a.depths.split(',')]
    elif a.family in ('binary', 'ternary'):
        depths = range(1, a.max_depth + 1)
    else:
        depths = [d for d in (2 ** k for k in range(16)) if d <= a.max_depth]
    sweep(a, f'{"D":>4} {"leaves":>7}', ((f'{d:>4} {leaves(a.family, d):>7}', f'{a.family}-{d}.aip', world(a.family, d, a.seed))
                                         for d in depths))
    return 0


if __name__ == '__main__':
    sys.exit(main())

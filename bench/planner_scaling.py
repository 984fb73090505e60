#!/usr/bin/env python3
"""Planner scaling: replace N boards in one powered rack (N = 1, 2, 4, ...), from a goal.

Writes one .aip file per N into a scratch folder (default: a temporary one), runs
`aipc -v plan` on each and prints N, steps, refinements, backtracks, the planner's own time
and the process's peak memory. Usage:
  bench/planner_scaling.py [--aipc build/tools/aipc/aipc] [--max 64] [--max-nodes 200000]
"""
import argparse
import os
import sys
import tempfile

from planbench import add_common_arguments, sweep

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def world(n):
    lines = ['import "stdlib/objects"', 'import "stdlib/tasks"', '']
    lines.append('object rack-front : location { coordinates = (2.00 m, 0.60 m, 1.20 m) }')
    lines.append('object spares-bag : location { coordinates = (0.80 m, 0.60 m, 1.00 m) }')
    lines.append('object trash-bag : location { coordinates = (3.20 m, 0.60 m, 1.00 m) }')
    slots = ', '.join(f'slot-{i}' for i in range(1, n + 1))
    lines.append('object rack-1 : rack { power-status = on  front = rack-front  location = rack-front')
    lines.append(f'  coordinates = (2.00 m, 0.00 m, 1.00 m)  size = 2.0 m  parts = {{{slots}, rack-1-switch}} }}')
    lines.append('object rack-1-switch : power-switch { controls = rack-1  setting = on  parent = rack-1')
    lines.append('  location = rack-front  coordinates = (2.20 m, 0.02 m, 1.60 m)  mass = 0.05 kg  size = 0.03 m  grip-width = 15 mm }')
    for i in range(1, n + 1):
        x = 1.0 + 0.01 * i
        lines.append(f'object slot-{i}-front : location {{ coordinates = ({x:.2f} m, 0.16 m, 1.20 m) }}')
        lines.append(f'object slot-{i} : slot {{ parent = rack-1  parent-object = rack-1  occupied = yes')
        lines.append(f'  coordinates = ({x:.2f} m, 0.00 m, 1.20 m)  observation-pt = ({x:.2f} m, 0.16 m, 1.20 m)  approach = slot-{i}-front }}')
        for name, attached in ((f'old-{i}', True), (f'new-{i}', False)):
            where = (f'attached-p = yes  attached-to = slot-{i}  location = slot-{i}-front  coordinates = ({x:.2f} m, 0.00 m, 1.20 m)'
                     if attached else 'attached-p = no  location = spares-bag  coordinates = (0.80 m, 0.60 m, 1.00 m)')
            lines.append(f'object {name} : pcb {{ {where}')
            lines.append('  mass = 0.5 kg  size = 0.233 m  depth = 0.16 m  grip-width = 20 mm  force-needed = 40 N  max-force = 80 N')
            lines.append(f'  part-number = "P-{i}"  spares = spares-bag  discard = trash-bag }}')
    goal = ['rack-1.power-status = on']
    for i in range(1, n + 1):
        goal += [f'new-{i}.attached-to = slot-{i}', f'old-{i}.location = trash-bag', f'old-{i}.held = no', f'new-{i}.held = no']
    lines.append('problem replace-all { goal {')
    lines += ['  ' + g for g in goal]
    lines.append('} }')
    return '\n'.join(lines) + '\n'


def main():
    ap = argparse.ArgumentParser()
    add_common_arguments(ap, ROOT)
    ap.add_argument('--max', type=int, default=64)
    a = ap.parse_args()
    a.dir = a.dir or tempfile.mkdtemp(prefix='aip-scaling-')
    a.include = ROOT
    sizes = [n for n in (2 ** k for k in range(16)) if n <= a.max]
    sweep(a, f'{"N":>4}', ((f'{n:>4}', f'replace-{n}.aip', world(n)) for n in sizes))
    return 0


if __name__ == '__main__':
    sys.exit(main())

#!/usr/bin/env python3
"""The PDDL benchmark: `aipc pddl solve` on every task of the shared IPC suite (../shared/pddl),
one at a time with a time limit each, every plan checked by `aipc pddl validate`. Prints a
Markdown table (task, status, seconds, plan length, validity) and a summary; docs/performance.md
("PDDL suite") shows a run beside the peers' figures.

    python3 bench/pddl_suite.py [--aipc build/tools/aipc/aipc] [--suite ../shared/pddl] [--timeout 10]
                                [--search auto|gbfs-ff|gbfs-add|pocl] [--weight W]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tasks(suite):
    """(domain folder, problem file) of every task, domains and problems in name order."""
    for domain in sorted(os.listdir(suite)):
        folder = os.path.join(suite, domain)
        if not os.path.isfile(os.path.join(folder, 'domain.pddl')):
            continue
        problems = [f for f in os.listdir(folder) if f.endswith('.pddl') and f != 'domain.pddl']
        for p in sorted(problems, key=lambda f: int(''.join(c for c in f if c.isdigit()) or 0)):
            yield domain, p


def run(a, domain, problem, plan_path):
    """Solves one task; returns (status, wall seconds, milliseconds inside aipc (grounding and
    search, without starting the process and reading the files) or None, plan length or None,
    validation verdict)."""
    d = os.path.join(a.suite, domain, 'domain.pddl')
    p = os.path.join(a.suite, domain, problem)
    start = time.monotonic()
    extra = ['--weight', str(a.weight)] if a.search == 'pocl' else []
    try:
        command = [a.aipc, '--timeout', str(a.timeout), 'pddl', 'solve', '--stats', '--search', a.search, *extra, d, p,
                   '-o', plan_path]
        r = subprocess.run(command, capture_output=True, text=True, timeout=a.timeout * 1.5 + 5)
        code = r.returncode
        inner = sum(float(m) for m in re.findall(r'([\d.]+) ms', r.stderr)) or None
    except subprocess.TimeoutExpired:
        code, inner = None, None
    wall = time.monotonic() - start
    status = {0: 'solved', 1: 'unsolvable', 2: 'limit', None: 'killed'}.get(code, f'rc={code}')
    if code != 0:
        return status, wall, inner, None, '-'
    with open(plan_path, encoding='utf-8') as f:
        length = sum(1 for line in f if line.startswith('('))
    v = subprocess.run([a.aipc, 'pddl', 'validate', d, p, plan_path], capture_output=True, text=True)
    return status, wall, inner, length, 'valid' if v.returncode == 0 else 'INVALID'


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--aipc', default=os.path.join(ROOT, 'build', 'tools', 'aipc', 'aipc'))
    ap.add_argument('--suite', default=os.path.join(ROOT, '..', 'shared', 'pddl'))
    ap.add_argument('--timeout', type=float, default=10)
    ap.add_argument('--search', default='auto', choices=['auto', 'gbfs-ff', 'gbfs-add', 'pocl'])
    ap.add_argument('--weight', type=int, default=1, help='pocl: the weight of h in steps + W x h')
    a = ap.parse_args()
    if not os.path.isdir(a.suite):
        print(f'no benchmark suite at {a.suite}', file=sys.stderr)
        return 2
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        plan_path = os.path.join(tmp, 'plan.txt')
        print('| task | status | seconds | in aipc ms | plan length | validate |')
        print('|---|---|---:|---:|---:|---|')
        for domain, problem in tasks(a.suite):
            if os.path.exists(plan_path):
                os.remove(plan_path)
            status, wall, inner, length, verdict = run(a, domain, problem, plan_path)
            rows.append((status, wall, verdict))
            name = f'{domain}/{problem[:-5]}'
            inner_text = f'{inner:.1f}' if inner is not None else '-'
            print(f'| {name} | {status} | {wall:.2f} | {inner_text} | {length if length is not None else "-"} '
                  f'| {verdict} |', flush=True)
    solved = [w for s, w, v in rows if s == 'solved']
    valid = sum(1 for s, w, v in rows if v == 'valid')
    median = statistics.median(solved) if solved else float('nan')
    print(f'\nsolved {len(solved)} of {len(rows)} within {a.timeout:g} s each; {valid} plans valid; '
          f'median {median:.2f} s over the solved, total {sum(w for _, w, _ in rows):.1f} s')
    return 0 if valid == len(solved) else 1


if __name__ == '__main__':
    sys.exit(main())

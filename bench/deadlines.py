#!/usr/bin/env python3
"""How close to its deadline a run stops: `aipc --timeout T` on searches that cannot finish.

Four computations that run far past any of the deadlines: the temporal consistency search of
a hard random network (the A(n, d, l) model of Nebel 1997 at the phase transition, n = 250 by
default), the planner on the rack of bench/planner_scaling.py with 64 boards (its search
takes minutes), the closure translation of bench/translate_hierarchy.py's `free` family
(9 unordered holds for one arm: 9! orderings) and the planner's expansion of a call chain of
3,000 tasks (path consistency over its 3,001 nodes takes about half a minute), each with the
other limits out of the way. For
T in 0.5, 1 and 2 s it runs each once and prints the wall-clock time of the whole process,
the time of the same command with the smallest timeout the options accept (0.001 s: reading,
analysis and everything else that is not the bounded search), and the overshoot: how far past
T the process ended, as a share of T, with that fixed part taken off. Each command runs
--repeat times and the fastest run counts (on a shared machine the others waited for a core).
For the translation it also prints the translation's own time as `aipc -v` reports it (the
plan before it gets its own T, so the wall clock overstates the translator's part). The
verdict must be unknown (exit 2). docs/performance.md has the figures. Usage:
  bench/deadlines.py [--aipc build/tools/aipc/aipc] [--timeouts 0.5,1,2] [--nodes 250] [--seed 1]
                     [--chain 3000] [--repeat 3] [--only temporal,plan,translate,expansion]
"""
import argparse
import os
import random
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'bench'))

import planner_scaling  # noqa: E402
import translate_hierarchy  # noqa: E402

BASES = ['<', '>', '=', 'm', 'mi', 'o', 'oi', 'd', 'di', 's', 'si', 'f', 'fi']


def hard_network(n, degree, labels, seed):
    """A(n, d, l) in GQR's format: each pair constrained with probability d / (n - 1), each
    base relation in a constraint with probability l / 13 (never empty)."""
    rng = random.Random(seed)
    lines = [f'{n - 1} #A({n}, {degree}, {labels}) seed {seed}']
    for i in range(n):
        for j in range(i + 1, n):
            if rng.random() >= degree / (n - 1):
                continue
            rel = [b for b in BASES if rng.random() < labels / 13]
            if not rel:
                rel = [rng.choice(BASES)]
            lines.append(f'{i} {j} ( {" ".join(rel)} )')
    lines.append('.')
    return '\n'.join(lines) + '\n'


def call_chain(tasks):
    """A task `tasks` levels deep, each level one subtask (the level below) and a primitive at
    the bottom: an expansion of tasks + 1 nodes whose network is dense once closed, so the
    time goes into path consistency over it (cubic in its size)."""
    lines = [
        'primitive touch(O? : part)',
        'characteristic part {',
        '  touched : bool = no',
        '  on touch() { main-effects { self.touched = yes } }',
        '}',
        'task level-0(O? : part) { a : touch(O?) }',
    ]
    lines += [f'task level-{k}(O? : part) {{ a : level-{k - 1}(O?) }}' for k in range(1, tasks)]
    lines.append('object part-1 : part')
    lines.append(f'problem deep {{ perform level-{tasks - 1}(part-1) }}')
    return '\n'.join(lines) + '\n'


def run(cmd, repeat):
    """The least wall-clock time of `repeat` runs (the others waited for a core longer), the
    exit code and output of that run."""
    best = None
    for _ in range(repeat):
        start = time.monotonic()
        p = subprocess.run(cmd, capture_output=True, text=True)
        took = time.monotonic() - start
        if best is None or took < best[0]:
            best = (took, p.returncode, p.stdout + p.stderr)
    return best


def own_time(out):
    """The translation's own time as `aipc -v translate` reports it, in seconds, or None."""
    m = re.search(r'^translation: .*?([0-9.]+) ms$', out, re.M)
    return float(m.group(1)) / 1000 if m else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--aipc', default=os.path.join(ROOT, 'build', 'tools', 'aipc', 'aipc'))
    ap.add_argument('--timeouts', default='0.5,1,2')
    ap.add_argument('--nodes', type=int, default=250, help='nodes of the hard temporal network')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--repeat', type=int, default=3, help='runs of each command; the fastest counts')
    ap.add_argument('--chain', type=int, default=3000, help='tasks of the call chain (at most 4998: the step limit)')
    ap.add_argument('--only', default=None, help='comma-separated searches to run (temporal,plan,translate,expansion)')
    ap.add_argument('--dir', default=None)
    a = ap.parse_args()
    d = a.dir or tempfile.mkdtemp(prefix='aip-deadlines-')
    os.makedirs(d, exist_ok=True)
    files = {
        'temporal': ('hard.csp', hard_network(a.nodes, 9.5, 6.5, a.seed)),
        'plan': ('rack-64.aip', planner_scaling.world(64)),
        'translate': ('free-9.aip', translate_hierarchy.world('free', 9, 1)),
        'expansion': ('chain.aip', call_chain(a.chain)),
    }
    for name, text in files.values():
        with open(os.path.join(d, name), 'w') as f:
            f.write(text)
    unlimited = ['--max-nodes', str(2 ** 62)]
    commands = {
        'temporal': lambda t: [a.aipc, *unlimited, '--max-network-nodes', str(max(4096, a.nodes)), '--timeout', t,
                               'temporal', 'check', os.path.join(d, 'hard.csp')],
        'plan': lambda t: [a.aipc, '-I', ROOT, *unlimited, '--timeout', t, 'plan', os.path.join(d, 'rack-64.aip')],
        'translate': lambda t: [a.aipc, '-v', '-I', ROOT, *unlimited, '--timeout', t, 'translate', os.path.join(d, 'free-9.aip'),
                                '--agent', 'puma-560', '--method', 'closure', '--max-orderings', str(2 ** 40),
                                '--max-frontier', str(2 ** 40)],
        'expansion': lambda t: [a.aipc, *unlimited, '--timeout', t, 'plan', os.path.join(d, 'chain.aip')],
    }
    print(f'{"search":<10} {"T (s)":>6} {"wall (s)":>9} {"fixed (s)":>9} {"overshoot":>9} {"own (s)":>8}  verdict')
    worst = 0.0
    for search, cmd in commands.items():
        if a.only and search not in a.only.split(','):
            continue
        fixed, _, _ = run(cmd('0.001'), a.repeat)
        for t in a.timeouts.split(','):
            wall, code, out = run(cmd(t), a.repeat)
            over = (wall - fixed - float(t)) / float(t)
            worst = max(worst, over)
            own = own_time(out)
            own_text = f'{own:>8.3f}' if own is not None else f'{"":>8}'
            if code == 2:
                verdict = 'unknown'
            elif 'time limit' in out:  # a closure stopped with orderings found: accepted, with a warning
                verdict = f'exit {code}, stopped at the time limit with orderings found'
            else:
                verdict = f'exit {code} (the search finished: not a deadline test)'
            print(f'{search:<10} {float(t):>6.1f} {wall:>9.3f} {fixed:>9.3f} {over:>+8.1%} {own_text}  {verdict}', flush=True)
    print(f'worst overshoot: {worst:+.1%}')
    return 0


if __name__ == '__main__':
    sys.exit(main())

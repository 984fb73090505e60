"""Shared by the planner benchmarks: run `aipc -v plan` on one file and read its figures."""
import os
import re
import resource
import subprocess
import time

HEADER = f'{"status":>8} {"steps":>6} {"refinements":>12} {"backtracks":>11} {"plan ms":>9} {"wall s":>7} {"peak MB":>8}'


def run_plan(aipc, include, path, max_nodes, timeout, max_steps=5000):
    """Plans `path`; returns (exit code, the figures as one line in HEADER's columns)."""
    start = time.monotonic()
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    p = subprocess.run([aipc, '-v', '-I', include, '--max-nodes', str(max_nodes), '--timeout', str(timeout),
                        '--max-steps', str(max_steps), 'plan', path], capture_output=True, text=True)
    wall = time.monotonic() - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    out = p.stdout + p.stderr
    steps = re.search(r': (\d+) steps', out)
    search = re.search(r'search: (\d+) refinements, (\d+) backtracks, ([\d.]+) ms', out)
    status = {0: 'found', 1: 'no-plan', 2: 'limit'}.get(p.returncode, f'rc={p.returncode}')
    line = (f'{status:>8} {steps.group(1) if steps else "-":>6} {search.group(1) if search else "-":>12} '
            f'{search.group(2) if search else "-":>11} {search.group(3) if search else "-":>9} {wall:>7.2f} '
            f'{max(peak, before) / 1024:>8.1f}')
    return p.returncode, line


def add_common_arguments(ap, root):
    """--aipc, --max-nodes, --timeout and --dir, shared by the planner benchmarks."""
    ap.add_argument('--aipc', default=os.path.join(root, 'build', 'tools', 'aipc', 'aipc'))
    ap.add_argument('--max-nodes', type=int, default=200000)
    ap.add_argument('--timeout', type=float, default=120)
    ap.add_argument('--dir', default=None, help='where the generated files go (default: a temporary folder)')
    ap.add_argument('--max-steps', type=int, default=5000, help="aipc's --max-steps (plans of more steps need it raised)")


def sweep(a, header, cases):
    """Plans each (row label, file name, .aip text) of `cases` in a's folder, printing a row per
    case under `header`, until one fails (the sizes after it would fail too)."""
    print(f'{header} {HEADER}')
    for label, name, text in cases:
        path = os.path.join(a.dir, name)
        with open(path, 'w') as f:
            f.write(text)
        code, line = run_plan(a.aipc, a.include, path, a.max_nodes, a.timeout, a.max_steps)
        print(f'{label} {line}', flush=True)
        if code != 0:
            break

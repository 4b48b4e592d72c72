#!/usr/bin/env python3
"""The learning curves of runs as a Markdown table: the deterministic policy's VHT on the training
day (EvalVHT) and the stochastic policy's (VHT, the batch episodes) every 10 iterations;
--eval-only leaves out the stochastic policy's column.
   /usr/bin/python3 tools/curve_table.py [--eval-only] LABEL=runs/EXP/SEED/progress.csv ..."""
import csv, sys


def fail(message):
    print(f'curve_table.py: {message}', file=sys.stderr)
    sys.exit(2)


args = sys.argv[1:]
if not args or '-h' in args or '--help' in args:
    print(__doc__.strip())
    sys.exit(0 if args else 2)
eval_only = '--eval-only' in args
runs = [a.split('=', 1) for a in args if a != '--eval-only']
for run in runs:
    if len(run) != 2 or not run[0] or not run[1]:
        fail(f"'{'='.join(run)}': expected LABEL=PATH/progress.csv")
columns = ['EvalVHT'] if eval_only else ['EvalVHT', 'VHT']
data = {}
for label, path in runs:
    try:
        with open(path) as f:
            data[label] = {int(r['Iteration']): r for r in csv.DictReader(f)}
    except (OSError, KeyError, ValueError) as e:
        fail(f'{path}: not a progress.csv with an Iteration column ({e})')
its = sorted({i for rows in data.values() for i, r in rows.items() if r.get('EvalVHT')})
its = [i for i in its if (i + 1) % 10 == 0]
print('| iteration | ' + ' | '.join(f'{l} {c}' for l, _ in runs for c in columns) + ' |')
print('|---' * (1 + len(columns) * len(runs)) + '|')
for i in its:
    cells = []
    for l, _ in runs:
        r = data[l].get(i)
        cells += [f"{float(r[c]):.0f}" if r and r.get(c) else '' for c in columns]
    print(f'| {i + 1} | ' + ' | '.join(cells) + ' |')

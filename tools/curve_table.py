#!/usr/bin/env python3
"""The learning curves of runs as a Markdown table: the deterministic policy's VHT on the training
day (EvalVHT) and the stochastic policy's (VHT, the batch episodes) every 10 iterations;
--eval-only leaves out the stochastic policy's column.
   /usr/bin/python3 tools/curve_table.py [--eval-only] LABEL=runs/EXP/SEED/progress.csv ..."""
import csv, sys

args = sys.argv[1:]
eval_only = '--eval-only' in args
runs = [a.split('=', 1) for a in args if a != '--eval-only']
columns = ['EvalVHT'] if eval_only else ['EvalVHT', 'VHT']
data = {}
for label, path in runs:
    rows = {int(r['Iteration']): r for r in csv.DictReader(open(path))}
    data[label] = rows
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

#!/usr/bin/env python3
"""The learning curves of runs as a Markdown table: the deterministic policy's VHT on the training
day (EvalVHT) and the stochastic policy's (VHT, the batch episodes) every 10 iterations.
   /usr/bin/python3 tools/curve_table.py LABEL=runs/EXP/SEED/progress.csv ..."""
import csv, sys

runs = [a.split('=', 1) for a in sys.argv[1:]]
data = {}
for label, path in runs:
    rows = {int(r['Iteration']): r for r in csv.DictReader(open(path))}
    data[label] = rows
its = sorted({i for rows in data.values() for i, r in rows.items() if r.get('EvalVHT')})
its = [i for i in its if (i + 1) % 10 == 0]
print('| iteration | ' + ' | '.join(f'{l} EvalVHT | {l} VHT' for l, _ in runs) + ' |')
print('|---' * (1 + 2 * len(runs)) + '|')
for i in its:
    cells = []
    for l, _ in runs:
        r = data[l].get(i)
        cells += [f"{float(r['EvalVHT']):.0f}" if r and r.get('EvalVHT') else '', f"{float(r['VHT']):.0f}" if r and r.get('VHT') else '']
    print(f'| {i + 1} | ' + ' | '.join(cells) + ' |')

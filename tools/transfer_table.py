#!/usr/bin/env python3
"""One Markdown table of several `lwrl compare` runs of the same approaches on different
corridors: for each corridor the paired VHT change per day against NoRM (mean +- 95 % interval)
of every approach, and its share of ALINEA's gain in brackets.
   /usr/bin/python3 tools/transfer_table.py CORRIDOR=runs/.../compare.csv ..."""
import csv, sys

cols = [a.split('=', 1) for a in sys.argv[1:]]
tables = {name: {r['approach']: r for r in csv.DictReader(open(path))} for name, path in cols}
approaches = []
for t in tables.values():
    approaches += [a for a in t if a not in approaches]
print('| approach | ' + ' | '.join(name for name, _ in cols) + ' |')
print('|---' * (1 + len(cols)) + '|')
for a in approaches:
    cells = []
    for name, _ in cols:
        r = tables[name].get(a)
        if not r:
            cells.append('')
            continue
        share = float(r['share_of_alinea_vht'])
        cells.append(f"{float(r['vht_change_paired_mean']):+.2f} +- {float(r['vht_change_paired_ci95']):.2f} % "
                     f"({100 * share:.0f} %)")
    print(f'| {a} | ' + ' | '.join(cells) + ' |')

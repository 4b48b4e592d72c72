#!/usr/bin/env python3
"""One Markdown row per `lwrl sweep` folder: the VHT and the VHT change against NoRM over the
seeds (mean +- 95 % t-interval of the per-seed means, from seeds.md), each seed's share of
ALINEA's gain, and how many seeds beat ALINEA (compare.csv).
   /usr/bin/python3 tools/sweep_table.py LABEL=runs/SWEEP_DIR/sweep ..."""
import csv, re, sys

print('| configuration | VHT over the seeds (veh.h) | VHT change vs NoRM | share of ALINEA\'s gain, per seed | seeds below ALINEA |')
print('|---|---|---|---|---|')
for arg in sys.argv[1:]:
    label, folder = arg.split('=', 1)
    text = open(folder + '/seeds.md').read()
    vht = re.search(r'VHT ([-\d.]+) \+- ([\d.]+) veh.h', text)
    chg = re.search(r'change vs NoRM ([-\d.]+) \+- ([\d.]+) %', text)
    rows = list(csv.DictReader(open(folder + '/compare.csv')))
    alinea = next(float(r['vht_mean']) for r in rows if r['approach'] == 'ALINEA')
    seeds = [r for r in rows if re.search(r' s\d+$', r['approach'])]
    shares = ', '.join(f"{100 * float(r['share_of_alinea_vht']):.0f} %" for r in seeds)
    below = sum(float(r['vht_mean']) < alinea for r in seeds)
    print(f'| {label} | {float(vht[1]):.0f} +- {float(vht[2]):.0f} | {float(chg[1]):.2f} +- {float(chg[2]):.2f} % '
          f'| {shares} | {below} of {len(seeds)} |')

#!/usr/bin/env python3
"""The tables of docs/sensitivity/README.md from the CSVs of export.sh:
per case (the paper's label beside it) and variant, each seed's label, then
the seeds' mean suspended / heap / largest spanning share; the last row counts
the paper's label over the seeds (a case whose seeds split counts half).
A variant is a case key less its gas.velocity, particles.loading and seed.
  studies/sensitivity/table.py CSV [CSV ...] [--vertical] [--map] [--wall]
--map: a row for every speed the CSVs hold (a full map), not only the paper's.
--wall: each cell ends with the seeds' mean wall seconds.
`pneumap report` draws the like from a database; this reads the CSVs kept in
docs/sensitivity/, whose databases are not kept."""
import collections, csv, os, sys
REGIMES = os.path.join(os.path.dirname(os.path.abspath(__file__)), '../../docs/reference/paper-regimes.csv')
def paper(orientation):  # the paper's labels, (speed, loading) -> regime
    return {(float(r['gas_velocity']), float(r['loading'])): r['regime']
            for r in csv.DictReader(open(REGIMES)) if r['orientation'] == orientation}
AB = {'stratified':'strat','homogeneous':'homog','unclassified':'uncl','dispersed':'disp',
      'unstable':'UNST'}
args = [a for a in sys.argv[1:] if not a.startswith('--')]
exp = paper('vertical' if '--vertical' in sys.argv else 'horizontal')
loads = [0.08,0.16,0.24,0.32]
cells = collections.defaultdict(list); variants = []
for path in args:
    for r in csv.DictReader(open(path)):
        kv = dict(p.split('=',1) for p in r['case_key'].split(';'))
        u = float(kv.pop('gas.velocity')); a = float(kv.pop('particles.loading')); kv.pop('seed', None)
        var = ';'.join(f'{k}={v}' for k,v in kv.items()) or 'base'
        if var not in variants: variants.append(var)
        cells[(var,u,a)].append(r)
speeds = sorted({u for (_,u,_) in cells} if '--map' in sys.argv else {k[0] for k in exp})
def f(r,k):
    try: return float(r[k])
    except ValueError: return float('nan')  # empty: no such statistic
print('| case (paper) | ' + ' | '.join(variants) + ' |')
print('|---|' + '---|'*len(variants))
score = collections.Counter(); ran = collections.Counter()  # cases the paper labels that the variant ran
for u in speeds:
    for a in loads:
        pl = exp.get((u,a), '-')
        row = f'| {u:g} m/s, {a:g} ({pl}) |'
        for v in variants:
            rs = cells.get((v,u,a), [])
            if not rs: row += ' |'; continue
            labs = [r['regime'] if r['status']=='done' else r['status'] for r in rs]
            if pl != '-': score[v] += sum(l == pl for l in labs)/len(labs); ran[v] += 1
            def share(k):  # the seeds' mean; nan: no heaps in a vertical pipe, no statistics from an unstable run
                mean = sum(f(r,k) for r in rs)/len(rs)
                return '-' if mean != mean else f'{mean:.2f}'
            wall = f", {sum(f(r,'wall_seconds') for r in rs)/len(rs):.0f} s" if '--wall' in sys.argv else ''
            row += ' ' + '/'.join(AB.get(l,l) for l in labs) + f" {share('suspended_share')} / {share('heap_share')} / {share('largest_spanning_share')}{wall} |"
        print(row)
print('| paper\'s label, share of seeds |' + ''.join(f' {score[v]:.1f} of {ran[v]} |' for v in variants))

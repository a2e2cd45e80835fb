#!/usr/bin/env python3
"""The compact table of docs/RESULTS.md "Tried on 20 selection seeds" from the summaries in this folder: informed
only, selection seeds 1-5 and 26-40, mean test error at trials 30 and 50 and the mean of error / shipped."""
import csv
import os
root = os.path.dirname(os.path.abspath(__file__))
P = 'penalisation.'
def cell(d, ls, cov, opts):
    rows = [r for r in csv.DictReader(open(f'{root}/{d}/summary.csv'))
            if r['strategy'] == 'informed' and r['lengthscale_sq'] == ls and r['cov'] == cov and r['options'] == opts]
    out = {}
    for t in (30, 50):
        rr = [r for r in rows if int(r['trial']) == t]
        assert len(rr) == 20, (d, ls, cov, opts, len(rr))
        v = [float(r['mean_error']) for r in rr if r['mean_error']]
        f = sum(float(r['failed']) for r in rr) / len(rr)
        out[t] = (sum(v) / len(v), f, len(v))
    return out
S2 = ('0.01', '0.0025'); S5 = ('0.01', '0.028')
def o(*kv): return ';'.join(sorted(kv))
rows = [
 ('shipped (`studio-2link` / `studio-5link`)', ('base2', *S2, ''), ('base5', *S5, '')),
 ('`cov` ½× (0.0012 / 0.014)', ('t2cov', '0.01', '0.0012', ''), ('t5cov', '0.01', '0.014', '')),
 ('`cov` 2× (0.005 / 0.056)', ('t2cov', '0.01', '0.005', ''), ('t5cov', '0.01', '0.056', '')),
 ('`initial_penalty` 0.9', ('t2ip', *S2, P+'initial_penalty=0.9'), ('t5ip', *S5, P+'initial_penalty=0.9')),
 ('`initial_penalty` 0.95', ('t2ip', *S2, P+'initial_penalty=0.95'), ('t5ip', *S5, P+'initial_penalty=0.95')),
 ('`initial_penalty` 0.999', ('t2ip', *S2, P+'initial_penalty=0.999'), ('t5ip', *S5, P+'initial_penalty=0.999')),
 ('`success_cov_scale` 0.25', ('t2scs', *S2, P+'success_cov_scale=0.25'), ('t5scs', *S5, P+'success_cov_scale=0.25')),
 ('`success_cov_scale` 1', ('t2scs', *S2, P+'success_cov_scale=1'), ('t5scs', *S5, P+'success_cov_scale=1')),
 ('**`success_cov_scale` 2**', ('t2scs', *S2, P+'success_cov_scale=2'), ('t5scs', *S5, P+'success_cov_scale=2')),
 ('`success_cov_scale` 3 / 4 / 8', [('t2scsb', *S2, P+'success_cov_scale=%s' % s) for s in ('3', '4', '8')], None),
 ('kernel σ_l² 0.003', ('t2ls', '0.003', '0.0025', ''), ('t5ls', '0.003', '0.028', '')),
 ('kernel σ_l² 0.03 / 0.1', ('t2ls', '0.03', '0.0025', ''), ('t5ls', '0.1', '0.028', '')),
 ('`uncertainty.lengthscale_sq` 0.003', ('t2uls', *S2, 'uncertainty.lengthscale_sq=0.003'), ('t5uls', *S5, 'uncertainty.lengthscale_sq=0.003')),
 ('`uncertainty.lengthscale_sq` 0.03 / 0.1', ('t2uls', *S2, 'uncertainty.lengthscale_sq=0.03'), ('t5uls', *S5, 'uncertainty.lengthscale_sq=0.1')),
 ('`goal_directed` every 5, width 0.2', ('t2gd', *S2, 'goal_directed.every=5;goal_directed.width=0.2'), ('t5gd', *S5, 'goal_directed.every=5;goal_directed.width=0.2')),
 ('`goal_directed` every 8, width 0.2', ('t2gd', *S2, 'goal_directed.every=8;goal_directed.width=0.2'), ('t5gd', *S5, 'goal_directed.every=8;goal_directed.width=0.2')),
 ('`selection=sample`', ('t2sel', *S2, 'selection=sample'), ('t5sel', *S5, 'selection=sample')),
 ('`selection_novelty` weight 0.25', ('t2nov', *S2, 'selection_novelty.reading=predicted_outcome;selection_novelty.weight=0.25'), ('t5nov', *S5, 'selection_novelty.reading=predicted_outcome;selection_novelty.weight=0.25')),
 ('`selection_novelty` weight 1', ('t2nov', *S2, 'selection_novelty.reading=predicted_outcome;selection_novelty.weight=1'), ('t5nov', *S5, 'selection_novelty.reading=predicted_outcome;selection_novelty.weight=1')),
 ('`selection_novelty` weight 0.05 / 0.1', None, [('t5nov2', *S5, 'selection_novelty.reading=predicted_outcome;selection_novelty.weight=%s' % w) for w in ('0.05', '0.1')]),
 ('`success_cov_scale` 2, `initial_penalty` 0.9 / 0.95', [('t2s2ip', *S2, P+'initial_penalty=%s;' % i + P+'success_cov_scale=2') for i in ('0.9', '0.95')], None),
 ('`success_cov_scale` 2, σ_l² 0.03', ('t2s2ls', '0.03', '0.0025', P+'success_cov_scale=2'), None),
 ('`success_cov_scale` 2, novelty weight 0.1 / 0.25', [('t2s2nov', *S2, P+'success_cov_scale=2;selection_novelty.reading=predicted_outcome;selection_novelty.weight=%s' % w) for w in ('0.1', '0.25')], None),
 ('`cov` 0.005, `success_cov_scale` 1 / 2', [('t2c5s', '0.01', '0.005', P+'success_cov_scale=%s' % s) for s in ('1', '2')], None),
 ('`cov` 0.0012, `success_cov_scale` 4 / 8', [('t2c12s', '0.01', '0.0012', P+'success_cov_scale=%s' % s) for s in ('4', '8')], None),
 ('`cov` 0.014, `success_cov_scale` 1 / 1.5', None, [('t5c14s', '0.01', '0.014', P+'success_cov_scale=1'), ('t5c14sb', '0.01', '0.014', P+'success_cov_scale=1.5')]),
 ('`cov` 0.014, `success_cov_scale` 2 / 4', None, [('t5c14s', '0.01', '0.014', P+'success_cov_scale=2'), ('t5c14sb', '0.01', '0.014', P+'success_cov_scale=4')]),
 ('`cov` 0.007, `success_cov_scale` 2 / 4', None, [('t5c7s', '0.01', '0.007', P+'success_cov_scale=%s' % s) for s in ('2', '4')]),
 ('`success_cov_scale` 1, `initial_penalty` 0.9 / 0.95', None, [('t5s1ip', *S5, P+'initial_penalty=%s;' % i + P+'success_cov_scale=1') for i in ('0.9', '0.95')]),
 ('`cov` 0.014, `initial_penalty` 0.9 / 0.95', None, [('t5c14ip', '0.01', '0.014', P+'initial_penalty=%s' % i) for i in ('0.9', '0.95')]),
 ('`cov` 0.014, `success_cov_scale` 1, `initial_penalty` 0.9 / 0.95', None, [('t5c14sip', '0.01', '0.014', P+'initial_penalty=%s;' % i + P+'success_cov_scale=1') for i in ('0.9', '0.95')]),
 ('σ_l² 0.1, `initial_penalty` 0.9 / 0.95', None, [('t5lsip', '0.1', '0.028', P+'initial_penalty=%s' % i) for i in ('0.9', '0.95')]),
]
base = {2: cell('base2', *S2, ''), 5: cell('base5', *S5, '')}
def fmt(c, t):
    m, f, n = c[t]
    s = '%.2f' % m
    extra = f - (20 - n) * 7.0   # a run with no success yet fails all 140 tests: 7.0 on the mean of 20
    if extra > 0.05: s += ', %.1f failed' % extra
    if n == 19: s += '†'
    elif n < 20: s += ' (%d of 20)' % n
    return s
lines = []
for label, a, b in rows:
    la = a if isinstance(a, list) else ([a] if a else [])
    lb = b if isinstance(b, list) else ([b] if b else [])
    k = max(len(la), len(lb))
    cols = []; ratios = []
    for i in range(k):
        ca = cell(*la[i]) if la else None
        cb = cell(*lb[i]) if lb else None
        rs = []
        if ca: rs += [ca[t][0] / base[2][t][0] for t in (30, 50)]
        if cb: rs += [cb[t][0] / base[5][t][0] for t in (30, 50)]
        cols.append((ca, cb)); ratios.append(sum(rs) / len(rs))
    def join(idx, t):
        vs = [fmt(c[idx], t) if c[idx] else '—' for c in cols]
        return ' / '.join(vs) if any(v != '—' for v in vs) else '—'
    lines.append((min(ratios), '| %s | %s | %s | %s | %s | %s |' % (label, join(0, 30), join(0, 50), join(1, 30), join(1, 50),
                                                           ' / '.join('%.3f' % r for r in ratios))))
print('| reading | reacher2 @30 | @50 | reacher5 @30 | @50 | mean ÷ shipped |')
print('|---|---|---|---|---|---|')
for r, l in sorted(lines, key=lambda x: x[0]): print(l)

#!/usr/bin/env python3
"""Outcome-density damping of studio-5link (docs/method.md "Outcome-density damping") against the shipped preset,
from the summaries in this folder (outcome-density.md): informed only, 60 trials. Per reading the mean test error
at trials 30 and 50 (a run with no success yet has no mean and is left out: `(k of n)`), the per-seed paired
difference (reading - shipped) over the seeds where both have a mean with a 95 % percentile bootstrap over those
seeds (2000 resamples, random.Random(1)), the seeds where the reading is better, the mean successes and the runs
with no success yet. First the 20 selection seeds (1-5, 26-40), then the one reading also run on 41-60 over all 40.
Last, the long run (folder l5, 300 trials, shipped as weight 0 beside weight 1, the 20 selection seeds).
`python3 outcome_density.py` prints the three Markdown tables."""
import csv
import os
from paired_stats import boot, err

root = os.path.dirname(os.path.abspath(__file__))
S20 = list(range(1, 6)) + list(range(26, 41))
S40 = S20 + list(range(41, 61))
D = 'outcome_density.'


def load(folder, opts):
    out = {}
    for r in csv.DictReader(open(f'{root}/{folder}/summary.csv')):
        if r['strategy'] == 'informed' and r['options'] == opts and r['cov'] == '0.028' and r['lengthscale_sq'] == '0.01':
            out.setdefault(int(r['seed']), {})[int(r['trial'])] = r
    return out



def o(**kv):
    return ';'.join(sorted(D + k + '=' + v for k, v in kv.items()))


def row(label, v, base, seeds):
    assert sorted(v) == seeds and sorted(base) == seeds, label
    means, diffs, better = [], [], []
    for t in (30, 50):
        m = [err(v[s][t]) for s in seeds if err(v[s][t]) is not None]
        means.append('%.2f%s' % (sum(m) / len(m), '' if len(m) == len(seeds) else ' (%d of %d)' % (len(m), len(seeds))))
        d = [err(v[s][t]) - err(base[s][t]) for s in seeds if err(v[s][t]) is not None and err(base[s][t]) is not None]
        lo, hi = boot(d)
        diffs.append('%+.2f [%+.2f, %+.2f]' % (sum(d) / len(d), lo, hi))
        better.append('%d of %d' % (sum(x < 0 for x in d), len(d)))
    succ = ' / '.join('%.1f' % (sum(int(v[s][t]['successes']) for s in seeds) / len(seeds)) for t in (30, 50))
    none = ' / '.join(str(sum(err(v[s][t]) is None for s in seeds)) for t in (30, 50))
    return '| %s | %s | %s | %s | %s | %s | %s | %s |' % (label, means[0], means[1], diffs[0], diffs[1],
                                                         ' / '.join(better), succ, none)


HEAD = ('| reading (β weight, h bandwidth cm, w width) | @30 | @50 | paired @30 [95 %] | paired @50 [95 %] | better @30 / @50 '
        '| successes @30 / @50 | runs with no success @30 / @50 |\n|---|---|---|---|---|---|---|---|')
READINGS = [  # (label, folder, options); the defaults h 3, w 0.15 are left out of the options string
    ('β 0.3, h 3, w 0.15', 'd5w', o(weight='0.3')),
    ('**β 1, h 3, w 0.15**', 'd5w', o(weight='1')),
    ('β 3, h 3, w 0.15', 'd5w', o(weight='3')),
    ('β 1, h 1.5', 'd5h15', o(weight='1', bandwidth='1.5')),
    ('β 3, h 1.5', 'd5h15', o(weight='3', bandwidth='1.5')),
    ('β 10, h 1.5', 'd5h15', o(weight='10', bandwidth='1.5')),
    ('β 0.3, h 6', 'd5h6', o(weight='0.3', bandwidth='6')),
    ('β 1, h 6', 'd5h6', o(weight='1', bandwidth='6')),
    ('β 3, h 6', 'd5h6', o(weight='3', bandwidth='6')),
    ('β 1, w 0.1', 'd5wd1', o(weight='1', width='0.1')),
    ('β 3, w 0.1', 'd5wd1', o(weight='3', width='0.1')),
    ('β 0.3, w 0.3', 'd5wd3', o(weight='0.3', width='0.3')),
    ('β 1, w 0.3', 'd5wd3', o(weight='1', width='0.3')),
    ('β 3, w 0.3', 'd5wd3', o(weight='3', width='0.3')),
]
base20 = load('base5', '')
print('20 selection seeds (1-5, 26-40); shipped `studio-5link` (base5):\n')
print(HEAD)
print(row('shipped', base20, base20, S20))
for label, folder, opts in READINGS:
    print(row(label, load(folder, opts), base20, S20))
base40 = {**base20, **load('x5base', '')}
print('\n40 selection seeds (1-5, 26-60); shipped: base5 + x5base:\n')
print(HEAD)
print(row('shipped', base40, base40, S40))
for label, opts41 in (('β 1, h 3, w 0.15', o(weight='1', bandwidth='3')),
                      ('β 1, h 1.5, w 0.15', o(weight='1', bandwidth='1.5'))):
    opts20 = o(weight='1') if 'h 3' in label else o(weight='1', bandwidth='1.5')
    folder20 = 'd5w' if 'h 3' in label else 'd5h15'
    print(row(label, {**load(folder20, opts20), **load('x5d', opts41)}, base40, S40))
base300 = load('l5', o(weight='0'))
print('\n300 trials, 20 selection seeds (l5): mean test error shipped / β 1 (h 3, w 0.15), paired difference, '
      'successes:\n')
print('| trial | shipped | β 1 | paired [95 %] | better | successes shipped / β 1 |\n|---|---|---|---|---|---|')
on300 = load('l5', o(weight='1'))
for t in (50, 100, 150, 200, 250, 300):
    ma = [err(base300[s][t]) for s in S20 if err(base300[s][t]) is not None]
    mb = [err(on300[s][t]) for s in S20 if err(on300[s][t]) is not None]
    d = [err(on300[s][t]) - err(base300[s][t]) for s in S20
         if err(on300[s][t]) is not None and err(base300[s][t]) is not None]
    lo, hi = boot(d)
    print('| %d | %.2f%s | %.2f%s | %+.2f [%+.2f, %+.2f] | %d of %d | %.1f / %.1f |' % (
        t, sum(ma) / len(ma), '' if len(ma) == 20 else '†', sum(mb) / len(mb), '' if len(mb) == 20 else '†',
        sum(d) / len(d), lo, hi, sum(x < 0 for x in d), len(d),
        sum(int(base300[s][t]['successes']) for s in S20) / 20, sum(int(on300[s][t]['successes']) for s in S20) / 20))

#!/usr/bin/env python3
"""reacher5 readings on the 40 selection seeds (1-5, 26-60) against the shipped studio-5link preset, from the
summaries in this folder (docs/results/selection-20/reacher5-40-seeds.md): mean test error at trials 30 and 50,
runs with no success yet, other failed tests per run, and the per-seed paired difference (reading - shipped) with a
95 % percentile bootstrap over the seeds (2000 resamples, random.Random(1)) and the seeds where it is better.
`python3 reacher5_40.py` prints the Markdown table; `--csv` prints the per-seed differences."""
import csv
import os
from paired_stats import boot, err
import sys

root = os.path.dirname(os.path.abspath(__file__))
P = 'penalisation.'
SEEDS = list(range(1, 6)) + list(range(26, 61))


def load(folder):
    """{(lengthscale_sq, cov, options): {seed: {trial: row}}} for the informed runs of one sweep."""
    out = {}
    for r in csv.DictReader(open(f'{root}/{folder}/summary.csv')):
        if r['strategy'] != 'informed':
            continue
        key = (r['lengthscale_sq'], r['cov'], r['options'])
        out.setdefault(key, {}).setdefault(int(r['seed']), {})[int(r['trial'])] = r
    return out


cache = {}


def runs(sources):
    """Merge one reading's runs from (folder, ls, cov, options) sources; every selection seed exactly once."""
    merged = {}
    for folder, ls, cov, opts in sources:
        if folder not in cache:
            cache[folder] = load(folder)
        part = cache[folder][(ls, cov, opts)]
        for s, v in part.items():
            assert s not in merged, (folder, s)
            merged[s] = v
    assert sorted(merged) == SEEDS, sorted(set(SEEDS) ^ set(merged))
    return merged



def o(*kv):
    return ';'.join(sorted(kv))


def scs(v):
    return P + 'success_cov_scale=' + v


S1, S2 = '1-5,26-40', '41-60'
# (label, [(folder, lengthscale_sq, cov, options)]): the first folder holds seeds 1-5/26-40, the second 41-60
R = {'shipped (cov 0.028, scs 0.5)': [('base5', '0.01', '0.028', ''), ('x5base', '0.01', '0.028', '')]}
where = {  # (cov, scs) -> (folder for seeds 1-5/26-40, folder for 41-60)
    ('0.028', '1'): ('t5scs', 'z5c28s'), ('0.028', '1.5'): ('y5c28s', 'z5c28s'), ('0.028', '2'): ('t5scs', 'z5c28s'),
    ('0.028', '3'): ('y5c28s', 'z5c28s'),
    ('0.014', '1'): ('t5c14s', 'x5c14s'), ('0.014', '1.5'): ('t5c14sb', 'x5c14s'), ('0.014', '2'): ('t5c14s', 'z5c14s'),
    ('0.014', '3'): ('y5c14s3', 'z5c14s'),
    ('0.007', '1'): ('y5c7s', 'z5c7s'), ('0.007', '1.5'): ('y5c7s', 'z5c7s'), ('0.007', '2'): ('t5c7s', 'z5c7s'),
    ('0.007', '3'): ('y5c7s', 'z5c7s'),
}
for (cov, s), (fa, fb) in where.items():
    R['cov %s, scs %s' % (cov, s)] = [(fa, '0.01', cov, scs(s)), (fb, '0.01', cov, scs(s))]
# follow-ups on the best two cells (initial_penalty 0.95 / 0.999, kernel lengthscale_sq 0.03): filled in by FOLLOW
FOLLOW = [('cov 0.014, scs %s, %s' % (s, lab), '0.014', s, extra, ls, folder)
          for s in ('1.5', '2')
          for lab, extra, ls, folder in (('initial_penalty 0.95', P + 'initial_penalty=0.95', '0.01', 'w5c14sip'),
                                         ('initial_penalty 0.999', P + 'initial_penalty=0.999', '0.01', 'w5c14sip'),
                                         ('kernel lengthscale_sq 0.03', '', '0.03', 'w5c14sls'))]
for label, cov, s, extra, ls, folder in FOLLOW:
    opts = o(scs(s), extra) if extra else scs(s)
    R[label] = [(folder, ls, cov, opts)]


def row(label, base):
    rr = runs(R[label])
    cells = []
    for t in (30, 50):
        vals = {s: err(rr[s][t]) for s in SEEDS}
        ok = [v for v in vals.values() if v is not None]
        none = len(SEEDS) - len(ok)
        other = sum(float(rr[s][t]['failed']) for s in SEEDS if vals[s] is not None) / len(SEEDS)
        d = [vals[s] - err(base[s][t]) for s in SEEDS if vals[s] is not None and err(base[s][t]) is not None]
        lo, hi = boot(d)
        better = sum(1 for x in d if x < 0)
        cells.append((sum(ok) / len(ok), none, other, sum(d) / len(d), lo, hi, better, len(d)))
    return cells


def main():
    base = runs(R['shipped (cov 0.028, scs 0.5)'])
    if '--csv' in sys.argv:
        print('reading,seed,trial,reading_error,shipped_error')
        for label in R:
            rr = runs(R[label])
            for s in SEEDS:
                for t in (30, 50):
                    print('"%s",%d,%d,%s,%s' % (label, s, t, rr[s][t]['mean_error'], base[s][t]['mean_error']))
        return
    print('| reading | @30 cm (no success; other failed) | @50 | Δ@30 cm [95 %] | better @30 | Δ@50 cm [95 %] | '
          'better @50 |')
    print('|---|---|---|---|---|---|---|')
    lines = []
    for label in R:
        c = row(label, base)

        def m(x):
            s = '%.2f' % x[0]
            bits = []
            if x[1]:
                bits.append('%d none' % x[1])
            if x[2] > 0.05:
                bits.append('%.1f failed' % x[2])
            return s + (' (%s)' % '; '.join(bits) if bits else '')

        def d(x):
            return '%+.2f [%+.2f, %+.2f]' % (x[3], x[4], x[5])
        key = (c[0][0] / row('shipped (cov 0.028, scs 0.5)', base)[0][0]
               + c[1][0] / row('shipped (cov 0.028, scs 0.5)', base)[1][0]) / 2
        lines.append((key, '| %s | %s | %s | %s | %d of %d | %s | %d of %d |' % (
            label, m(c[0]), m(c[1]), d(c[0]), c[0][6], c[0][7], d(c[1]), c[1][6], c[1][7])))
    for _, line in sorted(lines):
        print(line)


main()

"""What the selection-seed tables of this folder share: a run's mean test error from a summary row (None when the
run has no mean: every test failed) and the 95 % percentile bootstrap of a mean of paired differences (2000
resamples, random.Random(1), so every table prints the same interval for the same numbers)."""
import random


def err(r):
    return float(r['mean_error']) if r['mean_error'] not in ('', 'nan') else None


def boot(d):
    rng = random.Random(1)
    bs = sorted(sum(d[rng.randrange(len(d))] for _ in d) / len(d) for _ in range(2000))
    return bs[50], bs[1949]

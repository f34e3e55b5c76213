#!/usr/bin/env python3
"""How closely a simulator identical to the reference could agree with it (docs/fidelity.md).

usage: tools/fidelity_noise_floor.py REFERENCE.csv [SEEDS_HERE] [REPETITIONS] [RANDOM_SEED]

REFERENCE.csv has the columns task,id,seed,score (what `automode fidelity` reads). For every
repetition, a "perfect" simulator's scores are drawn with replacement from the reference's own
scores of each pair (SEEDS_HERE of them, default: as many as the reference has), and another draw
stands for a fresh reference set. The two sets of medians are compared as `automode fidelity`
compares them: the share of pairs within 15 % (SPC: within 0.05 x its range of 20.625), and the
Spearman correlation of the medians per task. The spread of those figures is what the seeds alone
make of a simulator that has nothing left to fix.
"""
import collections
import csv
import math
import random
import statistics
import sys


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1  # ties at average ranks, as R's cor(method = "spearman")
        i = j + 1
    return r


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ma, mb = statistics.fmean(ra), statistics.fmean(rb)
    num = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    den = math.sqrt(sum((x - ma) ** 2 for x in ra) * sum((y - mb) ** 2 for y in rb))
    return num / den if den else float("nan")


def within(task, here, ref):
    if task.upper() == "SPC":
        return abs(here - ref) <= 0.05 * 20.625
    return abs(here - ref) <= 0.15 * abs(ref) if ref else here == 0


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    scores = collections.defaultdict(list)
    with open(sys.argv[1], newline="") as f:
        for row in csv.DictReader(f):
            scores[(row["task"], row["id"])].append(float(row["score"]))
    seeds_here = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    repetitions = int(sys.argv[3]) if len(sys.argv) > 3 else 300
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 1)
    tasks = sorted({t for t, _ in scores})
    shares, rhos = [], collections.defaultdict(list)
    for _ in range(repetitions):
        inside = 0
        for task in tasks:
            ids = sorted(i for t, i in scores if t == task)
            here, ref = [], []
            for i in ids:
                v = scores[(task, i)]
                here.append(statistics.median(rng.choices(v, k=seeds_here or len(v))))
                ref.append(statistics.median(rng.choices(v, k=len(v))))
            inside += sum(within(task, h, r) for h, r in zip(here, ref))
            rhos[task].append(spearman(here, ref))
        shares.append(inside / len(scores))
    shares.sort()
    pct = lambda xs, q: xs[min(len(xs) - 1, int(q * len(xs)))]
    print(f"a simulator identical to the reference, {seeds_here or 'as many'} seeds here, {repetitions} draws")
    print(f"pairs within: mean {statistics.fmean(shares):.0%}, 5-95 % {pct(shares, 0.05):.0%}-{pct(shares, 0.95):.0%}")
    for task in tasks:
        r = sorted(x for x in rhos[task] if not math.isnan(x))
        print(f"{task}: Spearman median {pct(r, 0.5):.3f}, 5 % {pct(r, 0.05):.3f}, "
              f"share >= 0.95 {sum(x >= 0.95 for x in r) / len(r):.0%}, share >= 0.90 {sum(x >= 0.90 for x in r) / len(r):.0%}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Share of robot-ticks by motion mode in two sets of per-tick pose logs (docs/fidelity.md).

usage: tools/motion_modes.py 'REFERENCE_GLOB' 'HERE_GLOB' [DISC_X DISC_Y DISC_R]

Each file is a CSV (optionally .gz) with columns t,robot,x,y,theta, as `automode record` writes and
as the ARGoS reference set's trajectories are. The disc defaults to AAC's black disc.
"""
import collections
import csv
import glob
import gzip
import math
import sys


def load(path):
    opener = gzip.open if path.endswith(".gz") else open
    ticks = collections.defaultdict(dict)
    with opener(path, "rt") as f:
        for r in csv.DictReader(f):
            ticks[round(float(r["t"]), 1)][int(r["robot"])] = (float(r["x"]), float(r["y"]), float(r["theta"]))
    return [ticks[t] for t in sorted(ticks)]


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def mode(d, turn):
    if d < 1e-4 and turn < 1e-3:
        return "still"
    if d < 1e-3 and turn > 0.2:
        return "turning in place"
    if d < 3e-3:
        return "creeping (0.1-3 mm)"
    return "slow (3-10 mm)" if d < 0.010 else "full speed (>= 10 mm)"


def shares(files, disc):
    count, n = collections.Counter(), 0
    for path in files:
        ticks = load(path)
        for before, after in zip(ticks, ticks[1:]):
            for i, (x, y, theta) in after.items():
                x0, y0, theta0 = before[i]
                m = mode(math.hypot(x - x0, y - y0), abs(wrap(theta - theta0)))
                near = min(math.hypot(p[0] - x, p[1] - y) for j, p in after.items() if j != i)
                on_disc = math.hypot(x - disc[0], y - disc[1]) < disc[2]
                n += 1
                count[m] += 1
                count["in contact (< 7.5 cm)"] += near < 0.075
                if on_disc:
                    count["on the disc and " + m] += 1
    return {k: v / n for k, v in count.items()}, n


def main():
    if len(sys.argv) not in (3, 6):
        sys.exit(__doc__)
    disc = tuple(map(float, sys.argv[3:6])) if len(sys.argv) == 6 else (0.0, 0.6, 0.3)
    sets = []
    for pattern in sys.argv[1:3]:
        files = sorted(glob.glob(pattern))
        if not files:
            sys.exit(f"no file matches {pattern}")
        sets.append(shares(files, disc))
    (a, na), (b, nb) = sets
    print(f"{'share of robot-ticks':40s} {'reference':>10s} {'here':>10s}   ({na} and {nb} robot-ticks)")
    for k in sorted(set(a) | set(b)):
        print(f"{k:40s} {100 * a.get(k, 0):9.1f}% {100 * b.get(k, 0):9.1f}%")


if __name__ == "__main__":
    main()

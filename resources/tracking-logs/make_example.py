#!/usr/bin/env python3
"""Turns a run recorded by `automode record` into a hand-made tracking log, as a tracking camera
would write it: no state column, positions in the camera's pixels (4 decimals), headings in the
camera frame, a few samples lost. The camera -> arena transform goes into the metadata file.

  automode record --task aac --fsm "$F4" --seed 5 -o /tmp/aac-f4-seed5.csv
  python3 make_example.py /tmp/aac-f4-seed5.csv aac-f4-seed5.csv

(F4 = core/fsm/reference_fsms.h kF4Fsm.) The metadata aac-f4-seed5.json is written by hand with the
transform below.
"""
import csv
import math
import sys

# camera -> arena: p_arena = SCALE * R(ROTATION) * p_camera + (TX, TY); theta_arena = theta_camera + ROTATION
SCALE = 0.0025  # m per pixel
ROTATION = 0.3  # rad
CENTRE_PX = (640.0, 512.0)  # the pixel where the arena centre lies
c, s = math.cos(ROTATION), math.sin(ROTATION)
TX = -SCALE * (c * CENTRE_PX[0] - s * CENTRE_PX[1])
TY = -SCALE * (s * CENTRE_PX[0] + c * CENTRE_PX[1])

# (robot, first t, last t) of the samples the "tracker" lost: gaps of 1 to 5 samples (all interpolated),
# the very first sample of robot 1 and the last two of robot 20 (held from the nearest sample)
DROPS = [(3, 10.0, 10.4), (7, 55.5, 55.5), (12, 80.0, 80.2), (16, 30.3, 30.6), (1, 0.1, 0.1), (20, 119.9, 120.0)]


def dropped(robot, t):
    return any(r == robot and lo - 1e-9 <= t <= hi + 1e-9 for r, lo, hi in DROPS)


def to_camera(x, y, theta):
    dx, dy = x - TX, y - TY
    # R(-ROTATION) / SCALE
    u = (c * dx + s * dy) / SCALE
    v = (-s * dx + c * dy) / SCALE
    return u, v, math.atan2(math.sin(theta - ROTATION), math.cos(theta - ROTATION))


def main(src, dst):
    with open(src) as f, open(dst, "w", newline="") as out:
        out.write("t,robot,x,y,theta\n")
        for row in csv.DictReader(f):
            t, robot = float(row["t"]), int(row["robot"])
            if dropped(robot, t):
                continue
            u, v, th = to_camera(float(row["x"]), float(row["y"]), float(row["theta"]))
            out.write(f"{row['t']},{robot},{u:.4f},{v:.4f},{th:.6f}\n")
    print(f"transform: scale {SCALE!r}, rotation {ROTATION!r}, tx {TX!r}, ty {TY!r}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

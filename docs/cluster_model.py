#!/usr/bin/env python3
"""Expected efficiency of `automode design --mpi` on P ranks, from a finished design's own files.

Inputs (all in DESIGN_DIR, as `automode design` writes them):
  evaluations.csv   every run with its wall_ms, in the order the runs finished; a batch's rows are
                    contiguous (a batch ends before the next starts)
  mpi_batches.csv   (an --mpi design) the runs of every batch and the optimiser's gap before it;
                    otherwise the batches are read from log.jsonl (the race's runs_used per step)
  mpi_messages.csv  (an --mpi design with workers) the ping-pong round trip of its message sizes

Model, batch by batch: the batch's runs go in dispatch order (race: instance by instance, candidate
by candidate) to whichever of the P slots is free first (what the dispatcher does); a worker's
first run of a batch waits one one-way message, and the batch ends one one-way message after its
last run (queued runs hide the hand-over in between). Rank 0 handles results one at a time, so a
batch lasts at least runs x dispatch cost, and the dispatcher's share of rank 0's core slows
rank 0's own simulating thread. Between batches every slot waits for the optimiser (its measured
gaps). Efficiency = simulation time / (P x wall time).

Only the Python 3 standard library: python3 docs/cluster_model.py DIR [--ranks 2,16,64,256].
--batches 5120,100,30 --repeat 43 replaces the design's batches by that sequence (its run times are
taken from the design's runs in turn, the optimiser's gap is the design's mean gap per batch): a
design too long to run here, described by its batch sizes.
"""
import argparse
import csv
import heapq
import json
import os
import sys


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def batches_from_log(path):
    """Batch sizes from log.jsonl: a race dispatches its first tests' instances as one batch, then
    one instance per step; runs_used counts the race's runs after each step."""
    sizes, last = [], 0
    with open(path) as f:
        for line in f:
            e = json.loads(line)
            if e.get("event") == "iteration":
                last = 0
            elif e.get("event") == "race_step":
                if e["runs_used"] > last:
                    sizes.append(e["runs_used"] - last)
                    last = e["runs_used"]
            elif e.get("event") in ("generation", "post_evaluation"):
                if e["runs_used"] > last:
                    sizes.append(e["runs_used"] - last)
                    last = e["runs_used"]
    return sizes


def load_design(design_dir, speed):
    runs = read_csv(os.path.join(design_dir, "evaluations.csv"))
    batches_path = os.path.join(design_dir, "mpi_batches.csv")
    gaps = None
    dispatch_s = None
    slots_measured = None
    if os.path.exists(batches_path):
        rows = [r for r in read_csv(batches_path) if r["session"] == "1"]
        sizes = [int(r["runs"]) for r in rows]
        waits = read_csv(os.path.join(design_dir, "mpi_waits.csv"))
        slots_measured = int(waits[0]["slots"]) if waits else None
        if slots_measured:
            gaps = [float(r["optimiser_wait_s"]) / slots_measured for r in rows]
        total_runs = sum(sizes)
        dispatch_s = sum(float(r["dispatcher_cpu_s"]) for r in rows) / max(1, total_runs)
    else:
        sizes = batches_from_log(os.path.join(design_dir, "log.jsonl"))
    if sum(sizes) != len(runs):
        sys.exit(f"{design_dir}: the batches hold {sum(sizes)} runs, evaluations.csv {len(runs)}: "
                 "use a design that ran in one session")
    batches, pos = [], 0
    for n in sizes:
        rows = runs[pos:pos + n]
        pos += n
        if rows and rows[0]["phase"] == "race":
            rows.sort(key=lambda r: (int(r["task"]), int(r["candidate"])))  # the dispatch order
        batches.append([float(r["wall_ms"]) / 1000.0 / speed for r in rows])
    if gaps is None:
        gaps = [0.0003] * len(batches)  # the optimiser's gap per batch measured in --mpi designs
    rtt_s = None
    messages_path = os.path.join(design_dir, "mpi_messages.csv")
    if os.path.exists(messages_path):
        m = read_csv(messages_path)
        if m:
            rtt_s = max(float(r["rtt_median_us"]) for r in m) / 1e6
    return batches, gaps, rtt_s, dispatch_s, slots_measured


def simulate(batches, gaps, ranks, one_way_s, dispatch_s):
    work = sum(sum(b) for b in batches)
    mean_run = work / sum(len(b) for b in batches)
    wall, peak = 0.0, 0.0
    for runs, gap in zip(batches, gaps):
        # rank 0's core also runs the dispatcher, busy in proportion to the workers the batch keeps
        # going: rank 0's own thread gets what it leaves
        load = min(0.95, dispatch_s * min(ranks - 1, len(runs)) / mean_run)
        peak = max(peak, load)
        # slot 0 is rank 0's thread (no message), slots 1.. are workers (first run: one message)
        free = [(0.0, 0)] + [(one_way_s, s) for s in range(1, ranks)]
        heapq.heapify(free)
        end = 0.0
        for w in runs:
            t, s = heapq.heappop(free)
            t += w / (1 - load) if s == 0 else w
            end = max(end, t + (one_way_s if s else 0.0))
            heapq.heappush(free, (t, s))
        wall += gap + max(end, len(runs) * dispatch_s)
    return work, wall, peak


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("design_dir")
    ap.add_argument("--ranks", default="2,16,64,256")
    ap.add_argument("--rtt-us", type=float, help="message round trip (default: the design's ping-pong, else 20)")
    ap.add_argument("--dispatch-us", type=float,
                    help="rank 0's CPU per result (default: the design's dispatcher CPU per run, else 30)")
    ap.add_argument("--speed", type=float, default=1.0, help="divide every run time by this (a faster simulator)")
    ap.add_argument("--batches", help="batch sizes to model instead of the design's, e.g. 5120,100,30")
    ap.add_argument("--repeat", type=int, default=1, help="times the --batches sequence repeats")
    a = ap.parse_args()
    batches, gaps, rtt_s, dispatch_s, slots = load_design(a.design_dir, a.speed)
    if a.batches:
        times = [w for b in batches for w in b]
        gap = sum(gaps) / len(gaps)
        sizes = [int(x) for x in a.batches.split(",")] * a.repeat
        batches, k = [], 0
        for n in sizes:
            batches.append([times[(k + i) % len(times)] for i in range(n)])
            k += n
        gaps = [gap] * len(batches)
    if a.rtt_us is not None:
        rtt_s = a.rtt_us / 1e6
    if rtt_s is None:
        rtt_s = 20e-6
    if a.dispatch_us is not None:
        dispatch_s = a.dispatch_us / 1e6
    if dispatch_s is None:
        dispatch_s = 30e-6
    sizes = sorted(len(b) for b in batches)
    n = sum(sizes)
    print(f"{a.design_dir}: {n} runs in {len(batches)} batches (min {sizes[0]}, median {sizes[len(sizes) // 2]}, "
          f"max {sizes[-1]}; {100 * sum(s for s in sizes if s >= 256) / n:.0f} % of the runs in batches of >= 256), "
          f"mean run {1000 * sum(map(sum, batches)) / n:.1f} ms, optimiser gaps {sum(gaps):.2f} s, "
          f"round trip {1e6 * rtt_s:.1f} us, dispatch {1e6 * dispatch_s:.1f} us/run"
          + (f", measured on {slots} slots" if slots else ""))
    print("ranks,efficiency,speedup,wall_s,rank0_dispatcher_load")
    for p in (int(x) for x in a.ranks.split(",")):
        work, wall, rank0_load = simulate(batches, gaps, p, rtt_s / 2, dispatch_s)
        print(f"{p},{work / (p * wall):.3f},{work / wall:.1f},{wall:.1f},{rank0_load:.3f}")


if __name__ == "__main__":
    main()

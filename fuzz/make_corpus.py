#!/usr/bin/env python3
"""Writes fuzz/corpus/<target>/: seed inputs for each fuzz target from resources/ and small
outputs of the CLI (build/bin/automode). Run from the project root; the result is kept in the repo."""
import os, subprocess, shutil, sys, json

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
AUTOMODE = os.path.join(ROOT, "build", "bin", "automode")
OUT = os.path.join(ROOT, "fuzz", "corpus")

FIG2 = "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 --n1x1 0 --c1x1 1 --p1x1 1"
F4 = ("--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
      "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
      "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5")
FSMS = {
    "fig2": FIG2,
    "f4": F4,
    "paper-fig2": FIG2.replace("--n0x0 0", "--n0x0 1"),  # pre-2017 absolute target
    "named": "--nstates 2 --s0 exploration --tau0 50 --n0 1 --n0x0 1 --c0x0 neighbor-count --xi0x0 4 --eta0x0 10.5 --s1 stop",
    "one-state": "--nstates 1 --s0 0 --rwm0 20",
    "repulsion": "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 5 --rep1 2.5 --n1 1 --n1x0 0 --c1x0 2 --p1x0 0.5",
}


def put(target, name, content):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(content if isinstance(content, bytes) else content.encode())


def read(path, lines=None):
    with open(os.path.join(ROOT, path), "rb") as f:
        data = f.read()
    if lines is not None:
        data = b"".join(data.splitlines(keepends=True)[:lines])
    return data


def cli(*args):
    return subprocess.run([AUTOMODE, *args], check=True, capture_output=True).stdout


def main():
    # inputs that once broke a reader (crash-*) stay; the rest is made again
    for d, _, files in os.walk(OUT):
        for f in files:
            if not f.startswith("crash-"):
                os.remove(os.path.join(d, f))
    for name, fsm in FSMS.items():
        put("fsm_string", name, fsm)
    for f in sorted(os.listdir(os.path.join(ROOT, "resources", "tasks"))):
        put("task_file", f, read(f"resources/tasks/{f}"))
    for f in sorted(os.listdir(os.path.join(ROOT, "resources", "studies"))):
        if f.endswith(".json"):
            put("study_file", f, read(f"resources/studies/{f}"))
    put("pseudo_reality", "default.json", read("resources/pseudo-reality/default.json"))
    meta = read("resources/tracking-logs/aac-f4-seed5.json")
    put("tracking_metadata", "aac-f4-seed5.json", meta)
    log = read("resources/tracking-logs/aac-f4-seed5.csv", 61)
    put("tracking_log", "aac-f4-seed5", log + b"\0" + meta)
    put("tracking_log", "no-metadata", log)
    tmp = os.path.join(ROOT, "build", "fuzz-corpus-work")
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    cli("record", "--task", "smoke", "--fsm", F4, "--seed", "3", "-o", tmp + "/poses.csv")
    put("trajectory_csv", "smoke-f4", read(tmp + "/poses.csv", 121))
    # design files: the first byte picks .fsm, .jsonl, design.json or text (fuzz/design_file_fuzzer.cpp)
    fsm_file = {"format": "automode-studio-fsm/1", "fsm": FIG2, "layout": [[0, 0], [120, 40]]}
    put("design_file", "fsm-file", b"\x00" + json.dumps(fsm_file).encode())
    put("design_file", "session", b"\x01" + read("resources/studies/designs/c-human-aac.jsonl", 12))
    put("design_file", "text", b"\x03" + F4.encode())
    put("fsm_file", "fig2", json.dumps(fsm_file))
    put("fsm_file", "no-layout", json.dumps({"format": "automode-studio-fsm/1", "fsm": F4}))
    put("fsm_file", "text", F4 + "\n")
    for f in sorted(os.listdir(os.path.join(ROOT, "resources", "studies", "designs"))):
        if f.endswith(".jsonl"):
            put("session_record", f, read(f"resources/studies/designs/{f}"))
    cli("design", "--method", "vanilla", "--task", "smoke", "--budget", "300", "--seed", "1", "--quiet", "--out", tmp + "/design")
    put("design_file", "design-json", b"\x02" + read(tmp + "/design/design.json"))
    put("run_ledger", "vanilla-smoke", read(tmp + "/design/evaluations.csv", 40))
    cli("study", "run", os.path.join(ROOT, "fuzz", "seed-study.json"), "--out", tmp + "/study", "--jobs", "2")
    put("runs_csv", "seed-study", read(tmp + "/study/runs.csv", 40))
    put("study_snapshot", "seed-study", read(tmp + "/study/study.json"))
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

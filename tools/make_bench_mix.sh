#!/usr/bin/env bash
# Regenerates resources/bench/mix.csv and mix.json, the PFSM sample of `automode bench --mix`:
# 200 uniform samples of the PFSM space (the sampler of Chocolate's first iteration, seed 1) and
# 200 distinct candidates of the last iterations of real Chocolate designs, 100 from each task.
#
# usage: tools/make_bench_mix.sh AUTOMODE [WORKDIR]
#   AUTOMODE  the automode binary (build/bin/automode)
#   WORKDIR   where the designs are written (default: a temporary directory, removed at the end)
# environment: BUDGET (default 8000 simulations per design), JOBS (default 1), SEED (default 1),
#              TASKS (default "aac lcn"), OUT (default resources/bench beside this script)
# The designs take about 3 minutes each on one core. The sample depends on the engine version
# (mix.json records it with every design's settings); the resource is kept fixed across engine
# changes so that throughput figures stay comparable, and regenerated only on purpose.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  sed -n '6,10p' "$0" >&2
  exit 2
fi
bin=$1
work=${2:-}
budget=${BUDGET:-8000}
jobs=${JOBS:-1}
seed=${SEED:-1}
read -r -a tasks <<<"${TASKS:-aac lcn}"
out=${OUT:-$(cd "$(dirname "$0")/.." && pwd)/resources/bench}
if [[ -z $work ]]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

ledgers=()
for task in "${tasks[@]}"; do
  dir=$work/chocolate-$task
  if [[ ! -f $dir/design.json ]]; then
    # a design interrupted earlier resumes with the result an uninterrupted one gives
    if [[ -d $dir ]]; then
      "$bin" design --resume "$dir" --jobs "$jobs"
    else
      "$bin" design --method chocolate --task "$task" --budget "$budget" --seed "$seed" --jobs "$jobs" --out "$dir"
    fi
  fi
  ledgers+=(--mix-ledger "$dir/evaluations.csv")
done
"$bin" bench --mix-generate "$out" --mix-seed "$seed" --mix-sampled 200 --mix-designed 200 "${ledgers[@]}"

#!/usr/bin/env bash
# The `automode bench --mix` figures from a binary older than --mix: each PFSM of
# resources/bench/mix.csv run once on seed 1 with `automode bench --fsm F --runs 1 --json` (one
# process per PFSM; the start-up is outside the measured run). Prints per task the mean and median
# ms per evaluation and 1000 / mean = evaluations per second per core, as --mix --runs 400 --jobs 1.
#
# usage: tools/mix_with_bench.sh AUTOMODE [TASKS...]   (default: sca lcn cfa spc aac aggregation foraging)
set -euo pipefail
[[ $# -ge 1 ]] || { sed -n '7p' "$0" >&2; exit 2; }
bin=$1
shift
tasks=("$@")
[[ ${#tasks[@]} -gt 0 ]] || tasks=(sca lcn cfa spc aac aggregation foraging)
mix=$(dirname "$0")/../resources/bench/mix.csv

for task in "${tasks[@]}"; do
  # the FSM is the last field; FSM strings hold no commas
  tail -n +2 "$mix" | awk -F, '{ print $NF }' | while IFS= read -r fsm; do
    "$bin" bench --task "$task" --fsm "$fsm" --runs 1 --jobs 1 --json 2>/dev/null |
      awk -F': ' '/"median"/ { gsub(/[ ,]/, "", $2); print $2; exit }'
  done | sort -g | awk -v t="$task" '{ v[NR] = $1; s += $1 }
    END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
          printf "%-12s %4d runs  %6.1f eval/s per core  ms/eval median %6.2f mean %6.2f\n", t, NR, 1000 * NR / s, m, s / NR }'
done

#!/usr/bin/env bash
# Per-run scores of FSMs x tasks from any automode binary that has `evaluate --format csv`, in the
# format of `automode bench --scores` (task,fsm_id,seed,score), so a binary older than --scores can
# give the "before" half of `automode bench --compare BEFORE.csv AFTER.csv` (docs/performance.md).
#
# usage: tools/scores_with_evaluate.sh AUTOMODE OUT.csv [RUNS] [JOBS] [FSM_LIST.csv] [TASKS...]
#   RUNS      seeds 1..RUNS per (task, FSM), default 100 (the same seeds as bench --scores)
#   JOBS      evaluate --jobs, default 1 (scores do not depend on it)
#   FSM_LIST  CSV with the id first and the FSM string last (id,source,fsm), default the bench
#             suite resources/bench/scores-suite.csv; FSM strings hold no commas
#   TASKS     default: sca lcn cfa spc aac aggregation foraging
# OUT.csv is written atomically (a temporary file beside it, renamed once complete), with OUT.json
# beside it recording the binary's version, the seeds, the tasks and the FSM list.
set -euo pipefail

if [[ $# -lt 2 ]]; then
  sed -n '6,12p' "$0" >&2
  exit 2
fi
bin=$1
out=$2
runs=${3:-100}
jobs=${4:-1}
list=${5:-$(dirname "$0")/../resources/bench/scores-suite.csv}
shift $(($# < 5 ? $# : 5))
tasks=("$@")
[[ ${#tasks[@]} -gt 0 ]] || tasks=(sca lcn cfa spc aac aggregation foraging)

[[ -r $list ]] || { echo "scores_with_evaluate: cannot read FSM list '$list'" >&2; exit 2; }
tmp=$(mktemp "$out.XXXXXX")
trap 'rm -f "$tmp"' EXIT

echo "task,fsm_id,seed,score" >"$tmp"
for task in "${tasks[@]}"; do
  line_no=0
  while IFS= read -r line || [[ -n $line ]]; do
    line_no=$((line_no + 1))
    line=${line%$'\r'}
    [[ $line_no -eq 1 || -z $line ]] && continue  # header, blank lines
    id=${line%%,*}
    fsm=${line##*,}
    [[ $fsm == --nstates* ]] || { echo "$list:$line_no: last field is not an FSM string: '$fsm'" >&2; exit 2; }
    echo "scores_with_evaluate: $task $id" >&2
    # evaluate --format csv prints "seed,score,flags"; keep seed and score
    "$bin" evaluate --task "$task" --fsm "$fsm" --runs "$runs" --seed 1 --jobs "$jobs" --format csv 2>/dev/null |
      awk -F, -v t="$task" -v id="$id" 'NR > 1 && NF >= 2 { print t "," id "," $1 "," $2 }' >>"$tmp"
  done <"$list"
done
mv "$tmp" "$out"
trap - EXIT

json_list() { printf '"%s",' "$@" | sed 's/,$//'; }
version=$("$bin" --version | awk '{print $NF}')
cat >"${out%.csv}.json.tmp" <<EOF
{
  "version": "$version",
  "made_by": "tools/scores_with_evaluate.sh (automode evaluate --format csv)",
  "binary": "$bin",
  "first_seed": 1,
  "runs": $runs,
  "tasks": [$(json_list "${tasks[@]}")],
  "fsm_list": "$list"
}
EOF
mv "${out%.csv}.json.tmp" "${out%.csv}.json"

#!/usr/bin/env bash
# The main job of asm: sets up, plans the goal (plan figures, results/plan.svg), then runs the
# whole loop headless (simulator, planner node, executive) with a fault schedule that exercises
# every automatic recovery level, printing a progress line per step and a summary, and writes
# results/run.svg (the run's top view), results/timeline.svg, results/run.json and results/run.bag.
# Usage: ./launch_scripts/demo.sh [--scenario NAME | --goal FILE] [--faults FILE|none] [--rviz]
#        [--seed N] [--sim-config FILE] [plan options...]
# --sim-config: simulator overrides (default launch_scripts/config/sim_default.yaml).
set -euo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/setup.sh"
# shellcheck disable=SC1091
set +u
source "$root/build/devel/setup.bash"
set -u
export ROS_HOSTNAME=localhost

goal="$root/asm_planner/scenarios/four_square_lattice.yaml"
faults="$root/launch_scripts/faults/default.yaml"
run_args=()
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario)
      goal="$root/asm_planner/scenarios/${2:?--scenario needs a name}.yaml"
      [ -f "$goal" ] || { echo "demo: no scenario '$2' ($goal); the scenarios are:" \
        "$(cd "$root/asm_planner/scenarios" && ls ./*.yaml | sed 's|^\./||; s|\.yaml$||' | tr '\n' ' ')" >&2; exit 2; }
      shift 2 ;;
    --goal) goal="${2:?--goal needs a file}"; shift 2 ;;
    --faults) faults="${2:?--faults needs a file or none}"; shift 2 ;;
    --rviz) run_args+=(--rviz); shift ;;
    --seed) run_args+=(--seed "${2:?--seed needs a number}"); shift 2 ;;
    --sim-config)
      [ -f "${2:?--sim-config needs a file}" ] || { echo "demo: no such simulator config: $2" >&2; exit 2; }
      run_args+=(--sim-config "$2"); shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
[ -f "$goal" ] || { echo "demo: no such goal file: $goal" >&2; exit 2; }
if [ "$faults" != "none" ] && [ ! -f "$faults" ]; then
  echo "demo: no such fault schedule: $faults" >&2
  exit 2
fi
mkdir -p "$root/results"
echo "demo: planning $(basename "$goal")"
# The loop's planner settings (assemble.launch). The loop runs this plan file (run_assembly
# --plan) with the search's evaluations beside it (plan.evaluations), so that planner_node's
# repairs and re-plans know what they would know had it searched itself. Plan options that change
# the motion evaluator (e.g. --clearance-weight) make planner_node refuse those evaluations.
rm -f "$root/results/plan.yaml" "$root/results/plan.evaluations"
if ! rosrun asm_planner plan "$goal" --count --cost motion --weight 2 --threads 2 --drive-margin \
  --clearance-weight 5 --time-limit 240 --out "$root/results/plan.yaml" \
  --evaluations-out "$root/results/plan.evaluations" --svg "$root/results/plan.svg" "${extra[@]}"; then
  echo "demo: the plan CLI failed (see above); the loop plans itself"
fi
plan_args=()
[ -f "$root/results/plan.yaml" ] && plan_args=(--plan "$root/results/plan.yaml")

echo "demo: running the whole loop on $(basename "$goal"), faults: $faults"
set +e
rosrun asm_test run_assembly --goal "$goal" --faults "$faults" "${plan_args[@]}" \
  --log "$root/results/run.json" --svg-dir "$root/results" --bag "$root/results/run.bag" \
  --launch-log "$root/results/launch.log" "${run_args[@]}"
status=$?
set -e
echo "demo: results in $root/results (plan.svg, run.svg, timeline.svg, run.json, run.bag)"
exit $status

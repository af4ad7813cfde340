#!/usr/bin/env bash
# The main job of asm. For now: plans the four-square lattice and prints the plan and the graph
# figures. Usage: ./launch_scripts/demo.sh [--scenario NAME | --goal FILE] [plan options...]
set -euo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch_scripts/setup.sh"
# shellcheck disable=SC1091
set +u
source "$root/build/devel/setup.bash"
set -u

goal="$root/asm_planner/scenarios/four_square_lattice.yaml"
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) goal="$root/asm_planner/scenarios/$2.yaml"; shift 2 ;;
    --goal) goal="$2"; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
mkdir -p "$root/results"
echo "demo: planning $(basename "$goal")"
rosrun asm_planner plan "$goal" --count --out "$root/results/plan.yaml" --svg "$root/results/plan.svg" "${extra[@]}"

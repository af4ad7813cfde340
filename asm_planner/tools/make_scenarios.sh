#!/usr/bin/env bash
# Regenerates asm_planner/scenarios/{single_square,two_squares,four_square_lattice}.yaml from the
# lattice generator, adding hand-placed obstacles and a crane workspace over the assembly area.
# Usage (after setup.sh, with build/devel sourced): asm_planner/tools/make_scenarios.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
make_one() {  # name W H title crane obstacle-lines...
  local name=$1 w=$2 h=$3 title=$4 crane=$5
  shift 5
  local obstacles=""
  for o in "$@"; do obstacles+="    - ${o}"$'\n'; done
  rosrun asm_planner lattice "$w" "$h" --margin 2 --name "$name" |
    OBSTACLES="$obstacles" CRANE="$crane" TITLE="$title" /usr/bin/python3 -c '
import os, sys
text = sys.stdin.read()
lines = text.splitlines()
out = ["# " + os.environ["TITLE"],
       "# Made by asm_planner/tools/make_scenarios.sh from `lattice W H --margin 2`: the room fits",
       "# the structure with 2 m of floor around it (tight for a 1.0 x 0.8 m robot standing 1 m",
       "# from a component) and a storage area along the south wall whose rows each have a picking",
       "# aisle north of them; obstacles placed by hand; the crane spans the assembly area.",
       "# Schema: asm_planner/README.md. Units: metres, radians."]
for l in lines:
    if l.startswith("# "):
        continue
    if l.strip() == "obstacles: []":
        out.append("  obstacles:")
        out.extend(os.environ["OBSTACLES"].rstrip("\n").split("\n"))
        continue
    if l.strip().startswith("workspace:"):
        out.append("    workspace: " + os.environ["CRANE"])
        continue
    out.append(l)
print("\n".join(out))
' > "$here/scenarios/$name.yaml"
  rosrun asm_planner plan "$here/scenarios/$name.yaml" --cost proxy > /dev/null
}
make_one single_square 1 1 "Single square: 4 nodes and 4 beams (8 components), the paper's scenario 1." \
  "{min: [0.3, 6.6], max: [6, 12.3]}" \
  "{id: crate, center: [0.6, 12], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: pillar, center: [6, 7.6], size: [0.3, 0.3], yaw: 0, height: 2}"
make_one two_squares 2 1 "Two squares: 6 nodes and 7 beams (13 components), the paper's scenario 2." \
  "{min: [0.3, 8.7], max: [8, 14.4]}" \
  "{id: crate, center: [0.6, 14.1], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: pillar, center: [8, 9.7], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: cabinet, center: [4.15, 14.45], size: [1, 0.4], yaw: 0, height: 1.8}"
make_one four_square_lattice 2 2 "Four-square lattice: 9 nodes and 12 beams (21 components), the paper's scenario 3." \
  "{min: [0.3, 10.8], max: [8, 18.5]}" \
  "{id: crate, center: [0.6, 18.2], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: pillar, center: [8, 11.8], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: pallet, center: [7.6, 18.3], size: [1, 0.6], yaw: 0, height: 0.3}" \
  "{id: cabinet, center: [0.35, 11.7], size: [0.4, 1], yaw: 0, height: 1.8}"
make_one tight_four_square 2 2 "Tight four-square lattice: the four-square lattice with pillars on four outer approach poses, so those beams must be installed from inside their cells before the cells close; the cheapest symbolic order fails and the base-graph method needs several iterations." \
  "{min: [0.3, 10.8], max: [8, 18.5]}" \
  "{id: pillar_s, center: [3.15, 11.65], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: pillar_n, center: [5.15, 17.65], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: pillar_w, center: [1.15, 15.65], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: pillar_e, center: [7.15, 13.65], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: crate, center: [0.6, 18.2], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: cabinet, center: [0.35, 11.7], size: [0.4, 1], yaw: 0, height: 1.8}"
echo "scenarios written to $here/scenarios"
# Unreachable: single_square with a partition just north of the storage aisles and the robot
# start on the structure's side of it: no pick pose can be reached (plan exits 1, INFEASIBLE).
/usr/bin/python3 - "$here/scenarios/single_square.yaml" "$here/scenarios/unreachable_storage.yaml" <<'PY'
import sys
text = open(sys.argv[1]).read()
lines = text.splitlines()
out = ["# Unreachable storage: the single square with a partition wall between the storage area and",
       "# the rest of the room, the robot on the far side. Every RetrieveComponent is impassable:",
       "# `plan --cost motion` exits 1 with INFEASIBLE naming the component and the sub-task.",
       "# Made by asm_planner/tools/make_scenarios.sh."]
for l in lines:
    if l.startswith("#"):
        continue
    if l.startswith("name:"):
        l = "name: unreachable_storage"
    if l.strip().startswith("start:"):
        l = "    start: {x: 3.15, y: 7.7, yaw: 0}"
    out.append(l)
    if l.strip() == "obstacles:":
        out.append("    - {id: partition, center: [3.15, 7.05], size: [6.3, 0.2], yaw: 0, height: 2}")
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
open_check=$(rosrun asm_planner plan "$here/scenarios/unreachable_storage.yaml" --cost proxy >/dev/null 2>&1; echo $?)
[ "$open_check" = 0 ] || { echo "unreachable_storage.yaml should be a valid goal" >&2; exit 1; }

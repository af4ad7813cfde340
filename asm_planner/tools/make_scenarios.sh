#!/usr/bin/env bash
# Regenerates asm_planner/scenarios/{single_square,two_squares,four_square_lattice}.yaml from the
# lattice generator, adding hand-placed obstacles and a crane workspace over the assembly area,
# and lattice_6x6.yaml as generated.
# Usage (after setup.sh, with build/devel sourced): asm_planner/tools/make_scenarios.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
make_one() {  # name W H title old-placement-y crane obstacle-lines...
  # Obstacle and crane y coordinates are written for a structure placed at old-placement-y and
  # move with the placement the generator chooses (they are placed relative to the structure).
  local name=$1 w=$2 h=$3 title=$4 oldy=$5 crane=$6
  shift 6
  local obstacles=""
  for o in "$@"; do obstacles+="    - ${o}"$'\n'; done
  rosrun asm_planner lattice "$w" "$h" --margin 2 --name "$name" |
    OBSTACLES="$obstacles" CRANE="$crane" TITLE="$title" OLDY="$oldy" /usr/bin/python3 -c '
import os, re, sys
text = sys.stdin.read()
lines = text.splitlines()
newy = float(re.search(r"^placement: \{x: [-0-9.]+, y: ([-0-9.]+)", text, re.M).group(1))
dy = newy - float(os.environ["OLDY"])
def shift(spec, key):
    # Moves the y of "center: [x, y]" or of "min: [x, y], max: [x, y]" by dy.
    def move(m):
        return "%s[%s, %s]" % (m.group(1), m.group(2), ("%.4f" % (float(m.group(3)) + dy)).rstrip("0").rstrip("."))
    return re.sub(r"((?:%s): )\[([-0-9.]+), ([-0-9.]+)\]" % key, move, spec)
os.environ["OBSTACLES"] = shift(os.environ["OBSTACLES"], "center")
os.environ["CRANE"] = shift(os.environ["CRANE"], "min|max")
out = ["# " + os.environ["TITLE"],
       "# Made by asm_planner/tools/make_scenarios.sh from `lattice W H --margin 2`: the room fits",
       "# the structure with 2 m of floor around it (tight for a 1.0 x 0.8 m robot standing 1 m",
       "# from a component) and a storage area along the south wall: columns of slots facing lanes",
       "# wide enough to back out and turn round with a beam; obstacles placed by hand; the crane",
       "# spans the assembly area.",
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
make_one single_square 1 1 "Single square: 4 nodes and 4 beams (8 components), the paper's scenario 1." 8.45 \
  "{min: [0.3, 6.6], max: [6, 12.3]}" \
  "{id: crate, center: [0.6, 12], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: pillar, center: [6, 7.6], size: [0.3, 0.3], yaw: 0, height: 2}"
make_one two_squares 2 1 "Two squares: 6 nodes and 7 beams (13 components), the paper's scenario 2." 10.55 \
  "{min: [0.3, 8.7], max: [8, 14.4]}" \
  "{id: crate, center: [0.6, 14.1], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: pillar, center: [8, 9.7], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: cabinet, center: [4.15, 14.45], size: [1, 0.4], yaw: 0, height: 1.8}"
make_one four_square_lattice 2 2 "Four-square lattice: 9 nodes and 12 beams (21 components), the paper's scenario 3." 12.65 \
  "{min: [0.3, 10.8], max: [8, 18.5]}" \
  "{id: crate, center: [0.6, 18.2], size: [0.8, 0.6], yaw: 0, height: 0.8}" \
  "{id: pillar, center: [8, 11.8], size: [0.3, 0.3], yaw: 0, height: 2}" \
  "{id: pallet, center: [7.6, 18.3], size: [1, 0.6], yaw: 0, height: 0.3}" \
  "{id: cabinet, center: [0.35, 11.7], size: [0.4, 1], yaw: 0, height: 1.8}"
make_one tight_four_square 2 2 "Tight four-square lattice: the four-square lattice with pillars on four outer approach poses, so those beams must be installed from inside their cells before the cells close; the cheapest symbolic order fails and the base-graph method needs several iterations." 12.65 \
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
import re, sys
text = open(sys.argv[1]).read()
lines = text.splitlines()
area_top = float(re.search(r"area: \{min: \[0, 0\], max: \[[-0-9.]+, ([-0-9.]+)\]", text).group(1))
def fmt(v):
    return ("%.4f" % v).rstrip("0").rstrip(".")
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
        l = "    start: {x: 3.15, y: %s, yaw: 0}" % fmt(area_top + 1.4)
    out.append(l)
    if l.strip() == "obstacles:":
        out.append("    - {id: partition, center: [3.15, %s], size: [6.3, 0.2], yaw: 0, height: 2}"
                   % fmt(area_top + 0.75))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
open_check=$(rosrun asm_planner plan "$here/scenarios/unreachable_storage.yaml" --cost proxy >/dev/null 2>&1; echo $?)
[ "$open_check" = 0 ] || { echo "unreachable_storage.yaml should be a valid goal" >&2; exit 1; }
# 6 x 6 (133 components), the seed's unreached 100+: as generated, with the beams carried lifted
# over the structure (a beam held low cannot be carried between two rows of nodes).
rosrun asm_planner lattice 6 6 --carry-height 0.8 --name lattice_6x6 > "$here/scenarios/lattice_6x6.yaml"
rosrun asm_planner plan "$here/scenarios/lattice_6x6.yaml" --cost proxy --weight 1.5 > /dev/null

#!/usr/bin/env bash
# CLI contract of `repair` and `replan` on the single square with motion-evaluated edges.
# Prints PASS/FAIL lines and "cli-done" last.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
pkg="$(cd "$here/../.." && pwd)"
goal="$pkg/scenarios/single_square.yaml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1${2:+: $2}"; }
json_field() { /usr/bin/python3 -c 'import json,sys; d=json.loads(sys.stdin.read().strip().splitlines()[-1]); print(d[sys.argv[1]])' "$1"; }

if ! rosrun asm_planner plan "$goal" --cost motion --out "$tmp/plan.yaml" >/dev/null 2>"$tmp/err"; then
  fail "motion plan of the single square" "$(cat "$tmp/err")"
  echo cli-done
  exit 0
fi
pass "motion plan of the single square"

# An obstacle on some step's retrieve drive, at least 1 m from every pose the plan stands at.
read -r k ox oy < <(/usr/bin/python3 -c '
import math, yaml, sys
steps = yaml.safe_load(open(sys.argv[1]))["steps"]
poses = []
for s in steps:
    poses.append(s["install"]["approach_pose"]); poses.append(s["robot_from"])
    if s["retrieve"]["goto"]: poses.append(s["retrieve"]["goto"][-1])
for i, s in enumerate(steps):
    p = s["retrieve"]["goto"]
    for j in range(len(p) - 1):
        for t in range(1, 10):
            x = p[j][0] + (p[j+1][0] - p[j][0]) * t / 10; y = p[j][1] + (p[j+1][1] - p[j][1]) * t / 10
            if all(math.hypot(q[0] - x, q[1] - y) > 1.0 for q in poses):
                print(i + 1, x, y); sys.exit(0)
print(0, 0, 0)' "$tmp/plan.yaml")
out=$(rosrun asm_planner repair "$goal" "$tmp/plan.yaml" --step "$k" --obstacle "$ox $oy 0.4 0.4" --cost motion --json --out "$tmp/repaired.yaml" 2>"$tmp/err"); rc=$?
if [ $rc -eq 0 ] && [ "$(echo "$out" | json_field status)" = SUCCESS ] && [ -s "$tmp/repaired.yaml" ] &&
   [ "$(echo "$out" | json_field plan_steps)" = 8 ]; then
  pass "repair around an observed obstacle"
else
  fail "repair around an observed obstacle" "rc=$rc $(tail -n 1 <<<"$out") $(cat "$tmp/err")"
fi
out=$(rosrun asm_planner repair "$goal" "$tmp/plan.yaml" --step 3 --subtask InstallComponent --behaviour Manipulate --progress 0.9 --json 2>/dev/null); rc=$?
[ $rc -eq 1 ] && [ "$(echo "$out" | json_field status)" = NO_REPAIR ] && pass "repair too late is NO_REPAIR (exit 1)" \
  || fail "repair too late" "rc=$rc $(tail -n 1 <<<"$out")"

out=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --step 4 --carrying --cost motion --json --out "$tmp/replanned.yaml" 2>"$tmp/err"); rc=$?
if [ $rc -eq 0 ] && [ "$(echo "$out" | json_field status)" = SUCCESS ] && [ "$(echo "$out" | json_field setup_tasks)" -ge 1 ] &&
   [ "$(echo "$out" | json_field plan_steps)" = 5 ] && [ "$(echo "$out" | json_field edges_reused)" -gt 0 ]; then
  pass "replan from step 4 carrying: setup task, 5 steps, evaluations reused"
else
  fail "replan carrying" "rc=$rc $(tail -n 1 <<<"$out") $(cat "$tmp/err")"
fi

# The last step's edge is the only way on: impassable, the re-plan is INFEASIBLE; allowed again
# (--allow-failed, the executive's second try), it plans that one step.
last=$(/usr/bin/python3 -c 'import yaml,sys; print(len(yaml.safe_load(open(sys.argv[1]))["steps"]))' "$tmp/plan.yaml")
out=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --step "$last" --cost motion --json 2>"$tmp/err"); rc=$?
out2=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --step "$last" --allow-failed --cost motion --json 2>"$tmp/err2"); rc2=$?
if [ $rc -eq 1 ] && [ "$(echo "$out" | json_field status)" = INFEASIBLE ] &&
   [ $rc2 -eq 0 ] && [ "$(echo "$out2" | json_field status)" = SUCCESS ] && [ "$(echo "$out2" | json_field plan_steps)" = 1 ]; then
  pass "replan of the last step: INFEASIBLE with its edge impassable, 1 step with --allow-failed"
else
  fail "replan --allow-failed" "rc=$rc $(tail -n 1 <<<"$out") rc2=$rc2 $(tail -n 1 <<<"$out2") $(cat "$tmp/err2")"
fi

# The plan file with its search's evaluations: the re-plan's warm-up search evaluates nothing and
# the answer is the same; a plan naming evaluations of another option set is refused.
if rosrun asm_planner plan "$goal" --cost motion --out "$tmp/with.yaml" --evaluations-out "$tmp/with.evaluations" >/dev/null 2>"$tmp/err" &&
   grep -q '^evaluations: with.evaluations' "$tmp/with.yaml"; then
  out=$(rosrun asm_planner replan "$goal" "$tmp/with.yaml" --step 4 --carrying --cost motion --json 2>"$tmp/err"); rc=$?
  if [ $rc -eq 0 ] && [ "$(echo "$out" | json_field warmup_edges_evaluated)" = 0 ] &&
     /usr/bin/python3 -c 'import json,yaml,sys; a=json.loads(sys.argv[1].strip().splitlines()[-1])["plan_cost"]; b=yaml.safe_load(open(sys.argv[2]))["cost"]; sys.exit(abs(a-b)>1e-6)' "$out" "$tmp/replanned.yaml"; then
    pass "replan from a plan file with evaluations: nothing evaluated to warm up, the same plan"
  else
    fail "replan with evaluations" "rc=$rc $(tail -n 1 <<<"$out") $(cat "$tmp/err")"
  fi
  out=$(rosrun asm_planner replan "$goal" "$tmp/with.yaml" --step 4 --cost motion --drive-margin --json 2>"$tmp/err"); rc=$?
  [ $rc -eq 2 ] && grep -q "with.evaluations: made for another goal or other motion options" "$tmp/err" &&
    pass "evaluations of other options exit 2 naming the file" || fail "evaluations of other options" "rc=$rc $(cat "$tmp/err")"
  out=$(rosrun asm_planner replan "$goal" "$tmp/with.yaml" --step 4 --json 2>"$tmp/err"); rc=$?
  [ $rc -eq 2 ] && grep -q "only the motion cost model" "$tmp/err" &&
    pass "evaluations with proxy costs exit 2" || fail "evaluations with proxy costs" "rc=$rc $(cat "$tmp/err")"
else
  fail "plan --evaluations-out" "$(cat "$tmp/err")"
fi
out=$(rosrun asm_planner plan "$goal" --evaluations-out "$tmp/x.evaluations" 2>"$tmp/err"); rc=$?
[ $rc -eq 2 ] && grep -q "needs --out" "$tmp/err" && pass "--evaluations-out without --out exits 2" \
  || fail "--evaluations-out without --out" "rc=$rc $(cat "$tmp/err")"

out=$(rosrun asm_planner repair "$goal" "$tmp/plan.yaml" --step 9 --json 2>/dev/null); rc=$?
[ $rc -eq 2 ] && [ "$(echo "$out" | json_field status)" = INVALID_REQUEST ] && pass "repair of step 9 of 8 exits 2" \
  || fail "repair bad step" "rc=$rc"
echo "steps: [oops" > "$tmp/bad_plan.yaml"
out=$(rosrun asm_planner replan "$goal" "$tmp/bad_plan.yaml" --step 1 --json 2>"$tmp/err"); rc=$?
[ $rc -eq 2 ] && grep -q bad_plan.yaml "$tmp/err" && pass "malformed plan file exits 2 naming it" \
  || fail "malformed plan file" "rc=$rc $(cat "$tmp/err")"
out=$(rosrun asm_planner repair "$goal" "$tmp/plan.yaml" --step 1 --obstacle "1 2 -3 4" 2>/dev/null); rc=$?
[ $rc -eq 2 ] && pass "negative obstacle size exits 2" || fail "negative obstacle size" "rc=$rc"
out=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --step 1 --lattice-fallback 1000 --json 2>/dev/null); rc=$?
[ $rc -eq 2 ] && echo "$out" | tail -1 | grep -q 'needs --cost motion' \
  && pass "replan --lattice-fallback with the proxy exits 2" || fail "--lattice-fallback proxy" "rc=$rc $out"
out=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --step 1 --lattice-fallback -5 --json 2>/dev/null); rc=$?
[ $rc -eq 2 ] && pass "replan --lattice-fallback -5 exits 2" || fail "--lattice-fallback -5" "rc=$rc"
out=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --step 1 --cost motion --lattice-anywhere --json 2>/dev/null); rc=$?
[ $rc -eq 2 ] && echo "$out" | tail -1 | grep -q 'need --lattice-fallback' \
  && pass "replan --lattice-anywhere without --lattice-fallback exits 2" || fail "--lattice-anywhere alone" "rc=$rc $out"
out=$(rosrun asm_planner replan "$goal" "$tmp/plan.yaml" --json --step 1 --cost motion --lattice-fallback 1000 --lattice-evaluations -1 2>/dev/null); rc=$?
[ $rc -eq 2 ] && echo "$out" | tail -1 | grep -q 'lattice-evaluations takes' \
  && pass "replan --lattice-evaluations -1 exits 2" || fail "--lattice-evaluations -1" "rc=$rc $out"
echo cli-done

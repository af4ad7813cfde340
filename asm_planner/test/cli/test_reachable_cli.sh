#!/usr/bin/env bash
# CLI contract of `reachable`: exit codes, the JSON line, the reasons, bad input.
# Prints PASS/FAIL lines and "cli-done" last.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
pkg="$(cd "$here/../.." && pwd)"
goal="$pkg/scenarios/single_square.yaml"
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1${2:+: $2}"; }
json_field() { /usr/bin/python3 -c 'import json,sys; d=json.loads(sys.stdin.read().strip().splitlines()[-1]); print(d[sys.argv[1]])' "$1"; }

out=$(rosrun asm_planner reachable "$goal" --json 2>&1); rc=$?
if [ $rc -eq 0 ] && [ "$(echo "$out" | json_field status)" = SUCCESS ] &&
   [ "$(echo "$out" | json_field components_checked)" = 8 ] &&
   [ "$(echo "$out" | json_field impossible)" = "[]" ]; then
  pass "reachable: every component of the single square possible"
else
  fail "reachable: every component of the single square possible" "rc $rc: $out"
fi

# A wall across the room between the storage and the structure, a 0.5 m gap: nothing passes.
out=$(rosrun asm_planner reachable "$goal" --installed n0_0 --resolution 0.1 --yaw-steps 72 \
  --obstacle "1.45 7.2 2.9 0.2" --obstacle "4.85 7.2 2.9 0.2" --json 2>&1); rc=$?
if [ $rc -eq 1 ] && [ "$(echo "$out" | json_field status)" = INFEASIBLE ] &&
   [ "$(echo "$out" | json_field components_checked)" = 7 ] &&
   echo "$out" | grep -q '^no plan can install n1_0: carrying it from its pick pose'; then
  pass "reachable: a wall with a gap narrower than the base proves everything impossible"
else
  fail "reachable: a wall with a gap narrower than the base proves everything impossible" "rc $rc: $out"
fi

# The skid-steer lattice prints its path.
out=$(rosrun asm_planner reachable "$goal" --model skid-steer --paths 2>&1); rc=$?
if [ $rc -eq 0 ] && echo "$out" | grep -q '^bx0_0: ('; then
  pass "reachable --model skid-steer --paths"
else
  fail "reachable --model skid-steer --paths" "rc $rc: $out"
fi

for bad in "--obstacle '1 2 0 1'" "--installed nope" "--model wheels" "--resolution 0" "--frobnicate"; do
  out=$(eval rosrun asm_planner reachable "$goal" --json "$bad" 2>/dev/null); rc=$?
  if [ $rc -eq 2 ] && [ "$(echo "$out" | json_field status)" = INVALID_REQUEST ]; then
    pass "reachable refuses $bad"
  else
    fail "reachable refuses $bad" "rc $rc: $out"
  fi
done
out=$(rosrun asm_planner reachable /nonexistent.yaml --json 2>&1); rc=$?
if [ $rc -eq 2 ] && echo "$out" | grep -q nonexistent; then
  pass "reachable: a missing goal file names it"
else
  fail "reachable: a missing goal file names it" "rc $rc: $out"
fi
echo cli-done

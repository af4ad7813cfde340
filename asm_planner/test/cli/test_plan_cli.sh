#!/usr/bin/env bash
# CLI contract of `plan` and `lattice`: exit codes, JSON last line, figures, --out atomicity.
# Prints PASS/FAIL lines and "cli-done" last. Needs build/devel sourced (rosrun on PATH).
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
pkg="$(cd "$here/../.." && pwd)"
scen="$pkg/scenarios"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1${2:+: $2}"; }
json_field() { /usr/bin/python3 -c 'import json,sys; d=json.loads(sys.stdin.read().strip().splitlines()[-1]); print(d[sys.argv[1]])' "$1"; }

# 1. A plan for every scenario: exit 0, SUCCESS, one step per component.
for s in single_square:8 two_squares:13 four_square_lattice:21; do
  name=${s%%:*}; n=${s##*:}
  out=$(rosrun asm_planner plan "$scen/$name.yaml" --json 2>"$tmp/err"); rc=$?
  if [ $rc -eq 0 ] && [ "$(echo "$out" | json_field status)" = SUCCESS ] &&
     [ "$(echo "$out" | json_field plan_steps)" = "$n" ] && [ "$(echo "$out" | json_field components)" = "$n" ]; then
    pass "plan $name"
  else
    fail "plan $name" "rc=$rc $(tail -n 1 <<<"$out") $(cat "$tmp/err")"
  fi
done

# 2. --count figures of the single square are the paper's.
out=$(rosrun asm_planner plan "$scen/single_square.yaml" --count --json 2>/dev/null)
if [ "$(echo "$out" | json_field vertices)" = 58 ] && [ "$(echo "$out" | json_field edges)" = 112 ] &&
   [ "$(echo "$out" | json_field traces)" = 512 ]; then
  pass "count single square 58/112/512"
else
  fail "count single square" "$(tail -n 1 <<<"$out")"
fi
out=$(rosrun asm_planner plan "$scen/four_square_lattice.yaml" --count --graph base --json 2>/dev/null)
[ "$(echo "$out" | json_field vertices)" = 19944 ] && [ "$(echo "$out" | json_field graph)" = base ] \
  && pass "count four squares, base graph" || fail "count four squares" "$(tail -n 1 <<<"$out")"

# 3. --out writes a YAML plan; the same seed gives the same file.
rosrun asm_planner plan "$scen/two_squares.yaml" --seed 3 --out "$tmp/a.yaml" >/dev/null 2>&1
rosrun asm_planner plan "$scen/two_squares.yaml" --seed 3 --out "$tmp/b.yaml" >/dev/null 2>&1
if [ -s "$tmp/a.yaml" ] && cmp -s "$tmp/a.yaml" "$tmp/b.yaml" &&
   /usr/bin/python3 -c 'import yaml,sys; d=yaml.safe_load(open(sys.argv[1])); assert len(d["steps"])==13' "$tmp/a.yaml"; then
  pass "plan --out deterministic YAML"
else
  fail "plan --out deterministic YAML"
fi

# 4. Invalid input: exit 2, message names the file, no output file, JSON status INVALID_GOAL.
bad="$pkg/test/data/invalid"
n_bad=0; n_ok=0
for f in "$bad"/*.yaml; do
  n_bad=$((n_bad + 1))
  out=$(rosrun asm_planner plan "$f" --json --out "$tmp/never.yaml" 2>"$tmp/err"); rc=$?
  if [ $rc -eq 2 ] && [ ! -e "$tmp/never.yaml" ] && grep -qF "$f" "$tmp/err" &&
     [ "$(echo "$out" | json_field status)" = INVALID_GOAL ]; then
    n_ok=$((n_ok + 1))
  else
    fail "invalid $(basename "$f")" "rc=$rc"
  fi
done
[ "$n_bad" -ge 25 ] && [ "$n_ok" -eq "$n_bad" ] && pass "plan rejects all $n_bad invalid goals with exit 2" \
  || fail "invalid corpus" "$n_ok of $n_bad"
rosrun asm_planner plan "$tmp/does_not_exist.yaml" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "does_not_exist.yaml" "$tmp/err" && pass "missing goal file exits 2" \
  || fail "missing goal file" "rc=$rc"
rosrun asm_planner plan "$scen/single_square.yaml" --graph sideways >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && pass "bad --graph exits 2" || fail "bad --graph" "rc=$rc"
rosrun asm_planner plan "$scen/single_square.yaml" --base-fallback-after 1.5 >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--base-fallback-after takes a number" "$tmp/err" \
  && pass "bad --base-fallback-after exits 2" || fail "bad --base-fallback-after" "rc=$rc"
rosrun asm_planner plan "$scen/single_square.yaml" --cost motion --sweep-tolerance -1 >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--sweep-tolerance takes a number of metres" "$tmp/err" \
  && pass "bad --sweep-tolerance exits 2" || fail "bad --sweep-tolerance" "rc=$rc"
# A fallback that is not needed changes nothing: the same plan as without it.
rosrun asm_planner plan "$scen/two_squares.yaml" --seed 3 --base-fallback-after 0.5 --out "$tmp/c.yaml" >/dev/null 2>&1
cmp -s "$tmp/a.yaml" "$tmp/c.yaml" && pass "--base-fallback-after unneeded: same plan" \
  || fail "--base-fallback-after unneeded changes the plan"

# 5. No plan: every approach pose outside the room -> exit 1, INFEASIBLE naming the sub-task.
sed 's/approach_standoff: .*/approach_standoff: 40.0/' "$scen/single_square.yaml" > "$tmp/blocked.yaml"
out=$(rosrun asm_planner plan "$tmp/blocked.yaml" --json 2>"$tmp/err"); rc=$?
if [ $rc -eq 1 ] && [ "$(echo "$out" | json_field status)" = INFEASIBLE ] && grep -q InstallComponent "$tmp/err"; then
  pass "infeasible goal exits 1"
else
  fail "infeasible goal" "rc=$rc $(cat "$tmp/err")"
fi

# 5b. Storage walled off, motion-evaluated: exit 1, INFEASIBLE naming RetrieveComponent.
out=$(rosrun asm_planner plan "$scen/unreachable_storage.yaml" --cost motion --json 2>"$tmp/err"); rc=$?
if [ $rc -eq 1 ] && [ "$(echo "$out" | json_field status)" = INFEASIBLE ] && grep -q "RetrieveComponent: no path" "$tmp/err"; then
  pass "walled-off storage exits 1 naming RetrieveComponent"
else
  fail "walled-off storage" "rc=$rc $(cat "$tmp/err")"
fi

# 6. lattice: component counts, its output plans, bad arguments exit 2 with nothing on stdout.
for s in 1:1:8 2:1:13 2:2:21 10:10:341; do
  IFS=: read -r w h n <<<"$s"
  rosrun asm_planner lattice "$w" "$h" > "$tmp/l.yaml" 2>"$tmp/err"; rc=$?
  got=$(/usr/bin/python3 -c 'import yaml,sys; d=yaml.safe_load(open(sys.argv[1]))["structure"]; print(len(d["nodes"])+len(d["beams"]))' "$tmp/l.yaml" 2>/dev/null)
  [ $rc -eq 0 ] && [ "$got" = "$n" ] && pass "lattice $w $h has $n components" || fail "lattice $w $h" "rc=$rc got=$got"
done
rosrun asm_planner lattice 3 2 --obstacles 3 --seed 5 > "$tmp/l.yaml" 2>/dev/null
out=$(rosrun asm_planner plan "$tmp/l.yaml" --json 2>/dev/null); rc=$?
[ $rc -eq 0 ] && [ "$(echo "$out" | json_field plan_steps)" = 29 ] && pass "lattice 3x2 output plans" \
  || fail "lattice 3x2 output plans" "rc=$rc"
out=$(rosrun asm_planner lattice 0 2 2>/dev/null); rc=$?
[ $rc -eq 2 ] && [ -z "$out" ] && pass "lattice 0 2 exits 2, prints nothing" || fail "lattice 0 2" "rc=$rc"
out=$(rosrun asm_planner lattice two 2 2>/dev/null); rc=$?
[ $rc -eq 2 ] && [ -z "$out" ] && pass "lattice two 2 exits 2" || fail "lattice two 2" "rc=$rc"

# 7. --max-evaluations: the deterministic limit answers TIMEOUT naming the budget (the time limit
#    is far off); a bad value exits 2 naming the flag.
out=$(rosrun asm_planner plan "$scen/four_square_lattice.yaml" --max-evaluations 50 --time-limit 600 --json 2>"$tmp/err"); rc=$?
if [ $rc -eq 1 ] && [ "$(echo "$out" | json_field status)" = TIMEOUT ] &&
   grep -q "budget of 50 edge evaluations" <<<"$out $(cat "$tmp/err")"; then
  pass "--max-evaluations 50 times out on its budget"
else
  fail "--max-evaluations 50" "rc=$rc $(tail -n 1 <<<"$out") $(cat "$tmp/err")"
fi
out=$(rosrun asm_planner plan "$scen/single_square.yaml" --max-evaluations -1 --json 2>"$tmp/err"); rc=$?
[ $rc -eq 2 ] && grep -q -- "--max-evaluations" "$tmp/err" && pass "--max-evaluations -1 exits 2" \
  || fail "--max-evaluations -1" "rc=$rc $(cat "$tmp/err")"
echo cli-done

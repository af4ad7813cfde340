#!/usr/bin/env bash
# Runs every test of the stack: gtest units and rostests (through catkin), then the CLI tests.
# Calls setup.sh first. Exits non-zero on any failure; the last line is "N passed, N failed".
set -uo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

"$root/launch_scripts/setup.sh" || { echo "test: setup failed"; echo "0 passed, 1 failed"; exit 1; }
# shellcheck disable=SC1091
set +u
source "$root/build/devel/setup.bash"
set -u
export ROS_HOSTNAME=localhost

rm -rf build/test_results
echo "test: building and running unit tests and rostests"
if ! make -C build -j"$(nproc)" tests > build/tests_build.log 2>&1; then
  grep -E -B2 -A8 'error' build/tests_build.log | head -n 60
  echo "test: building the tests failed (log: build/tests_build.log)"
  echo "0 passed, 1 failed"
  exit 1
fi
make -C build run_tests > build/run_tests.log 2>&1
# run_tests exits 0 even when tests fail: judge by the result files.
catkin_test_results build/test_results > build/test_results.txt 2>&1
unit_status=$?
read -r unit_passed unit_failed < <(/usr/bin/python3 "$root/launch_scripts/count_results.py" build/test_results)
if [ "$unit_status" -ne 0 ]; then
  grep -v '^Skipping' build/test_results.txt | head -n 60
  /usr/bin/python3 "$root/launch_scripts/count_results.py" --failures build/test_results | head -n 150
  grep -E -A12 '\[  FAILED  \]|Failure' build/run_tests.log | head -n 80
fi
echo "test: unit/rostest: ${unit_passed} passed, ${unit_failed} failed"

cli_passed=0
cli_failed=0
for t in "$root"/asm_planner/test/cli/test_*.sh; do
  [ -e "$t" ] || continue
  out=$(bash "$t" 2>&1)
  echo "$out" | grep -E '^(PASS|FAIL)' | sed 's/^/  /'
  p=$(echo "$out" | grep -c '^PASS')
  f=$(echo "$out" | grep -c '^FAIL')
  cli_passed=$((cli_passed + p))
  cli_failed=$((cli_failed + f))
  if ! echo "$out" | tail -n 1 | grep -q '^cli-done'; then
    echo "  FAIL $(basename "$t") did not finish"
    cli_failed=$((cli_failed + 1))
  fi
done
echo "test: cli: ${cli_passed} passed, ${cli_failed} failed"

passed=$((unit_passed + cli_passed))
failed=$((unit_failed + cli_failed))
if [ "$unit_status" -ne 0 ] && [ "$unit_failed" -eq 0 ]; then
  failed=$((failed + 1))  # a test binary that crashed or wrote no result
fi
echo "${passed} passed, ${failed} failed"
[ "$failed" -eq 0 ]

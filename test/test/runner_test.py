#!/usr/bin/env python3
"""asm_test.runner.stop_process, which run_assembly stops its stack with: a process group whose
leader ends on SIGINT ends with nothing left; a member that ignores SIGINT and outlives the
leader (a node that outlived its roslaunch) is killed and counted."""
import os
import signal
import subprocess
import sys
import time
import unittest

import rostest

from asm_test import runner

STUBBORN = 'import signal, time; signal.signal(signal.SIGINT, signal.SIG_IGN); time.sleep(600)'
LEADER = ('import subprocess, sys, time; subprocess.Popen([sys.executable, "-c", %r]); '
          'time.sleep(600)' % STUBBORN)


def kill_group(pgid):
    """What a failed test leaves behind."""
    try:
        os.killpg(pgid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def start_group(test, code, members):
    """`python3 -c code` as the leader of a new session, once `members` processes run in it
    (killed after `test` whatever happens)."""
    proc = subprocess.Popen([sys.executable, '-c', code], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    test.addCleanup(kill_group, proc.pid)
    deadline = time.monotonic() + 20.0
    while len(runner.group_members(proc.pid)) < members and time.monotonic() < deadline:
        time.sleep(0.05)
    return proc


class StopProcess(unittest.TestCase):
    def test_a_group_that_ends_with_its_leader(self):
        proc = start_group(self, 'import time; time.sleep(600)', 1)
        self.assertEqual(len(runner.group_members(proc.pid)), 1)
        self.assertEqual(runner.stop_process(proc, timeout=10.0, linger=1.0), 0)
        self.assertIsNotNone(proc.poll())
        self.assertEqual(runner.group_members(proc.pid), [])

    def test_kills_what_outlives_the_leader(self):
        proc = start_group(self, LEADER, 2)
        self.assertEqual(len(runner.group_members(proc.pid)), 2)
        self.assertEqual(runner.stop_process(proc, timeout=10.0, linger=1.0), 1)
        deadline = time.monotonic() + 5.0
        while runner.group_members(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertEqual(runner.group_members(proc.pid), [])


if __name__ == '__main__':
    rostest.rosrun('asm_test', 'runner_cleanup', StopProcess)

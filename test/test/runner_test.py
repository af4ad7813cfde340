#!/usr/bin/env python3
"""asm_test.runner.stop_process, which run_assembly stops its stack with: a process group whose
leader ends on SIGINT ends with nothing left; a member that ignores SIGINT and outlives the
leader (a node that outlived its roslaunch) is killed and counted."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rostest

from asm_test import runner

# The member says when it ignores SIGINT (a file), so that the test does not interrupt it while
# the interpreter is still starting (the clean-clone run of session 30 did, and nothing outlived
# the leader).
STUBBORN = ('import signal, sys, time; signal.signal(signal.SIGINT, signal.SIG_IGN); '
            'open(sys.argv[1], "w").close(); time.sleep(600)')


def leader(ready):
    """A leader that starts a STUBBORN member, which creates `ready` once it ignores SIGINT."""
    return ('import subprocess, sys, time; subprocess.Popen([sys.executable, "-c", %r, %r]); '
            'time.sleep(600)' % (STUBBORN, ready))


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
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder, True)
        ready = os.path.join(folder, 'ready')
        proc = start_group(self, leader(ready), 2)
        deadline = time.monotonic() + 20.0
        while not os.path.exists(ready) and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(os.path.exists(ready), 'the member never ignored SIGINT')
        self.assertEqual(len(runner.group_members(proc.pid)), 2)
        self.assertEqual(runner.stop_process(proc, timeout=10.0, linger=1.0), 1)
        deadline = time.monotonic() + 5.0
        while runner.group_members(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertEqual(runner.group_members(proc.pid), [])


if __name__ == '__main__':
    rostest.rosrun('asm_test', 'runner_cleanup', StopProcess)

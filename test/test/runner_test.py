#!/usr/bin/env python3
"""asm_test.runner.stop_process, which run_assembly stops its stack with: a process group whose
leader ends on SIGINT ends with nothing left; a member that ignores SIGINT and outlives the
leader (a node that outlived its roslaunch) is killed and counted. And launch_arg_overrides,
behind run_assembly / campaign --launch-arg: arguments of assemble.launch pass, anything else
is refused by name."""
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


class LaunchArgs(unittest.TestCase):
    """asm_test.runner.launch_arg_overrides, behind run_assembly / campaign --launch-arg."""

    def setUp(self):
        import rospkg
        self.launch = os.path.join(os.path.dirname(rospkg.RosPack().get_path('asm_test')),
                                   'launch_scripts', 'assemble.launch')

    def test_arguments_of_the_launch_file_pass(self):
        self.assertEqual(runner.launch_arg_overrides(
            self.launch, ['replan_lattice_anywhere:=true', 'replan_max_evaluations:=30000']),
            {'replan_lattice_anywhere': 'true', 'replan_max_evaluations': '30000'})
        self.assertEqual(runner.launch_arg_overrides(self.launch, None), {})

    def test_bad_items_are_refused_by_name(self):
        for item, words in (('replan_lattice_anywhere', 'expected NAME:=VALUE'),
                            (':=true', 'expected NAME:=VALUE'),
                            ('no_such_arg:=1', "has no argument 'no_such_arg'"),
                            ('seed:=3', "'seed' is set by run_assembly's own options")):
            with self.assertRaises(ValueError) as caught:
                runner.launch_arg_overrides(self.launch, [item])
            self.assertIn(words, str(caught.exception))
            self.assertIn(item, str(caught.exception))


class Runner(StopProcess, LaunchArgs):
    """Both, for rostest.rosrun (which takes one test case class)."""


if __name__ == '__main__':
    rostest.rosrun('asm_test', 'runner_cleanup', Runner)

#!/usr/bin/env python3
"""rostest: a run repeats itself. `rosrun asm_test run_assembly` (each run on its own master)
runs the same scenario, fault schedule and seed twice; with the simulator in lockstep with the
executive, both records must describe the same run step for step (asm_test.repeat): the same
behaviours sent at the same simulated times with the same outcomes, the same faults firing at
the same moments, the same recoveries and every component ending at the same pose.

Parameters (private): args (run_assembly's arguments, without --log)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import rospy

from asm_test import repeat


class Repeat(unittest.TestCase):
    """Two runs, one record."""

    def _run(self, args, log):
        p = subprocess.run(['rosrun', 'asm_test', 'run_assembly'] + args + ['--log', log,
                                                                            '--quiet'],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
        sys.stdout.write(p.stdout)
        self.assertEqual(p.returncode, 0, p.stdout)
        with open(log) as f:
            return json.load(f)

    def test_same_run_twice(self):
        args = rospy.get_param('~args').split()
        with tempfile.TemporaryDirectory() as d:
            a = self._run(args, os.path.join(d, 'a.json'))
            b = self._run(args, os.path.join(d, 'b.json'))
        # Something to compare: faults took effect and were recovered from.
        self.assertGreater(len(a['behaviours']), 20)
        self.assertTrue(all(f['applied'] for f in a['faults']), a['faults'])
        self.assertGreater(a['recoveries']['contingency'], 0)
        self.assertEqual(repeat.differences(a, b), [],
                         'the second run parted from the first (first | second)')


if __name__ == '__main__':
    import rostest
    rospy.init_node('repeat_test')
    rostest.rosrun('asm_test', 'lockstep_repeat', Repeat)

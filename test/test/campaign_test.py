#!/usr/bin/env python3
"""rostest wrapper of `rosrun asm_test campaign` (a few seeded runs): it must exit 0, i.e. every
recoverable run completed, no component was lost and no run hung. Its --out folder keeps every
run's record, schedule and the nodes' logs."""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospy


class Campaign(unittest.TestCase):
    """A short random campaign."""

    def test_campaign(self):
        args = rospy.get_param('~args', '--runs 3 --seed 7 --scenario single_square').split()
        out = tempfile.mkdtemp(prefix='asm_campaign_test_')
        self.addCleanup(shutil.rmtree, out, True)
        p = subprocess.run(['rosrun', 'asm_test', 'campaign'] + args + ['--out', out],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
        sys.stdout.write(p.stdout)
        self.assertEqual(p.returncode, 0, p.stdout)
        records = sorted(glob.glob(os.path.join(out, 'run[0-9][0-9][0-9].json')))
        self.assertTrue(records, os.listdir(out))
        for path in records:
            with open(path) as f:
                rec = json.load(f)
            self.assertTrue(os.path.isfile(path[:-len('.json')] + '_faults.yaml'), path)
            # What planner_node printed, kept beside the record: its start and its first plan.
            logs = glob.glob(path[:-len('.json')] + '_logs/planner_node*.log')
            self.assertEqual(len(logs), 1, path)
            with open(logs[0]) as f:
                text = f.read()
            self.assertIn('planner_node: ready', text)
            self.assertIn('plan_1', text)
            # The record names the run's own ROS log folder (roslaunch's run id), the logs' source.
            self.assertTrue(os.path.basename(rec['ros_log_dir'].rstrip('/')), rec['ros_log_dir'])
            self.assertTrue(os.path.isfile(os.path.join(rec['ros_log_dir'],
                                                         os.path.basename(logs[0]))),
                            rec['ros_log_dir'])


if __name__ == '__main__':
    import rostest
    rospy.init_node('campaign_test')
    rostest.rosrun('asm_test', 'e2e_campaign', Campaign)

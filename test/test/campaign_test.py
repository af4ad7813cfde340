#!/usr/bin/env python3
"""rostest wrapper of `rosrun asm_test campaign` (a few seeded runs): it must exit 0, i.e. every
recoverable run completed, no component was lost and no run hung."""
import subprocess
import sys
import unittest

import rospy


class Campaign(unittest.TestCase):
    """A short random campaign."""

    def test_campaign(self):
        args = rospy.get_param('~args', '--runs 3 --seed 7 --scenario single_square').split()
        p = subprocess.run(['rosrun', 'asm_test', 'campaign'] + args, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        sys.stdout.write(p.stdout)
        self.assertEqual(p.returncode, 0, p.stdout)


if __name__ == '__main__':
    import rostest
    rospy.init_node('campaign_test')
    rostest.rosrun('asm_test', 'e2e_campaign', Campaign)

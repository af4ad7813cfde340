#!/usr/bin/env python3
"""End-to-end rostest: the launch file (test/*.test) starts assemble.launch (simulator, planner,
executive, faults); this node sends one AssembleStructure goal, drives the run (optionally
killing nodes mid-run, answering an operator request) and checks the real outcome.

Parameters (private): goal_file; expect_level (contingency | repair | replan | operator_requests | any | none:
that level, and no later one unless `allow_higher`, must have happened; every: each automatic
level, and no operator request); expect_place (a component was put back in its slot: a
re-plan's ReturnComponent setup task); restart_executive_after,
kill_planner_after (components installed before the kill); kill_delay (simulated s from that
install to the kill); kill_on (install | carrying: the delay starts once the robot holds a
component | installing: the kill lands in an install the simulator runs, which the respawned
executive must learn of from the gripper); kill_hard (SIGKILL, not a shutdown request);
operator_retry (answer operator requests with RETRY after CLEAR_ESTOP); timeout (wall s); plan_time_limit (wall s of the first
plan, default 60); expect_applied (every fault must also have taken effect, not only fired); log
(write the run record there)."""
import json
import subprocess
import sys
import threading
import time
import unittest

import rospy

import asm_msgs.msg as am
from asm_test import goal as goalcheck
from asm_test import runner

LEVEL_ORDER = ['contingency', 'repair', 'replan', 'operator_requests']


class EndToEnd(unittest.TestCase):
    """One run of the whole loop."""

    def test_run(self):
        goal = goalcheck.load_goal(rospy.get_param('~goal_file'))
        expect = rospy.get_param('~expect_level', 'none')
        allow_higher = rospy.get_param('~allow_higher', False)
        timeout = rospy.get_param('~timeout', 120.0)
        operator_retry = rospy.get_param('~operator_retry', False)
        monitor = runner.RunMonitor(progress=sys.stdout)
        monitor.wait_for_system(timeout=60.0)
        monitor.wait_for_faults(rospy.get_param('/send_faults/schedule', ''))
        if operator_retry:
            threading.Thread(target=self._answer_operator, args=(monitor,), daemon=True).start()
        rec = runner.drive(
            monitor, goal, timeout=timeout,
            time_limit=rospy.get_param('~plan_time_limit', 60.0),
            restart_executive_after=rospy.get_param('~restart_executive_after', None),
            kill_planner_after=rospy.get_param('~kill_planner_after', None),
            kill_delay=rospy.get_param('~kill_delay', 0.0),
            kill_on=rospy.get_param('~kill_on', 'install'),
            kill_hard=rospy.get_param('~kill_hard', False),
            operator_allowance=1 if operator_retry else 0)
        log = rospy.get_param('~log', '')
        if log:
            with open(log, 'w') as f:
                json.dump(rec, f)
        summary = '\n'.join(runner_summary(rec))
        self.assertFalse(rec['timed_out'], 'no result within %.0f s (a hang):\n%s'
                         % (timeout, summary))
        self.assertIsNone(rec['stopped'], summary)
        self.assertEqual(rec['result']['name'], 'SUCCESS', summary)
        self.assertTrue(rec['structure_ok'], summary)
        self.assertEqual(rec['lost'], [], summary)
        self.assertEqual(rec['running_at_end'], [], summary)
        rc = rec['recoveries']
        if expect == 'any':
            pass
        elif expect == 'none':
            self.assertEqual(sum(rc[k] for k in LEVEL_ORDER), 0, summary)
        elif expect == 'every':
            for k in LEVEL_ORDER[:-1]:
                self.assertGreater(rc[k], 0, 'expected level %s:\n%s' % (k, summary))
            self.assertEqual(rc['operator_requests'], 0, summary)
        else:
            self.assertGreater(rc[expect], 0, 'expected level %s:\n%s' % (expect, summary))
            if not allow_higher:
                for k in LEVEL_ORDER[LEVEL_ORDER.index(expect) + 1:]:
                    self.assertEqual(rc[k], 0, 'level %s beyond %s:\n%s' % (k, expect, summary))
        if rospy.get_param('~expect_place', False):
            places = [b for b in rec['behaviours'] if b.get('operation') == 'PLACE']
            self.assertTrue(places, 'no component put back in its slot:\n%s' % summary)
        for f in rec['faults']:
            self.assertTrue(f['fired'], 'fault %d %s never fired:\n%s' % (f['id'], f['type'],
                                                                         summary))
            if rospy.get_param('~expect_applied', False):
                self.assertTrue(f['applied'], 'fault %d %s fired but never took effect:\n%s'
                                % (f['id'], f['type'], summary))
        for e in rec['events']:
            self.assertTrue(e['ok'], '%s failed' % e['event'])
            if rospy.get_param('~kill_on', 'install') in ('carrying', 'installing'):
                self.assertIsNotNone(e['carried'], '%s while the robot held nothing:\n%s'
                                     % (e['event'], summary))
        if rospy.get_param('~kill_on', 'install') == 'installing':
            # The install that finished unheard counts as installed: nothing is put back into
            # storage from an empty gripper (what a resume without the record did).
            places = [b for b in rec['behaviours'] if b.get('operation') == 'PLACE']
            self.assertEqual(places, [], summary)
        expected_kills = sum(1 for k in ('~restart_executive_after', '~kill_planner_after')
                             if rospy.get_param(k, None) is not None)
        self.assertEqual(len(rec['events']), expected_kills, summary)

    def _answer_operator(self, monitor):
        """Operator: clears the estop over LCM, then answers the first request RETRY (a second
        request ends the run: see runner.drive's operator_allowance)."""
        pub = rospy.Publisher('/executive/operator_decision', am.OperatorDecision,
                              queue_size=1, latch=True)
        answered = 0
        while not rospy.is_shutdown():
            if answered == 0 and monitor.operator_requests:
                answered += 1
                subprocess.call(['rosrun', 'asm_sim', 'inject_fault', 'CLEAR_ESTOP', '--channel',
                                 rospy.get_param('~fault_channel', 'ASM_FAULT'),
                                 '--wait-status'])
                pub.publish(am.OperatorDecision(request_id=0,
                                                decision=am.OperatorDecision.RETRY))
            time.sleep(0.2)


def runner_summary(rec):
    """The summary lines plus the failed behaviours (what a failing test prints)."""
    from asm_test.monitor import summary_lines
    lines = summary_lines(rec)
    failed = [b for b in rec['behaviours'] if b['code'] not in ('SUCCESS', None)]
    for b in failed[:12]:
        lines.append('  failed %s %s %s at %s: %s' % (
            b['kind'], b.get('operation', ''), b.get('component', ''), b.get('pose_start'),
            b['message'][:160]))
    if rec.get('stopped'):
        lines.append('stopped: ' + rec['stopped'])
    return lines


if __name__ == '__main__':
    import rostest
    rospy.init_node('e2e_test')
    rostest.rosrun('asm_test', 'e2e_' + rospy.get_param('~case', 'run'), EndToEnd)

#!/usr/bin/python3
"""rostest driver: sends one AssembleStructure goal to the executive and checks the result.

~case selects the expectations: nominal (no failures), transient (level 1 only), repair
(level 2, no re-plan) or replan (NO_REPAIR, then level 3); in these the assembly must end
SUCCESS with the goal's components installed, both in the result and in the fake world.
cancel_resume: the goal is cancelled after 3 installs (PREEMPTED, safe state, progress saved),
then a second goal resumes from ~progress_file by re-planning. operator: an ESTOP goes to the
operator, who answers RETRY. no_planner: without planner_node the goal ends PLANNER_UNAVAILABLE.
planner_restart: this test runs planner_node itself, kills it in the middle of the assembly and
starts it again; the executive waits for it, finds its plan forgotten, re-plans, and finishes.
late_servers: simulated time runs 20 times faster than the wall clock and the behaviour servers
start 1.5 wall s late; the executive waits for them in wall time and finishes as nominal.
The waits for the executive are in wall time, as simulated time may run fast.
"""
import os
import signal
import subprocess
import sys
import time
import unittest

import actionlib
import rospy
import rostest
from asm_msgs.msg import AssembleStructureAction, AssembleStructureGoal, AssembleStructureResult
from asm_msgs.msg import OperatorDecision, OperatorRequest, TaskNode, TaskTree
from asm_msgs.srv import GetGraphStats


class TestExecutive(unittest.TestCase):
    def setUp(self):
        self.trees = []
        self.feedback = []
        rospy.Subscriber('executive/task_tree', TaskTree, self.trees.append)

    @staticmethod
    def wait_wall(done, seconds):
        """Polls `done()` until it holds or `seconds` of wall time pass; its last value."""
        deadline = time.monotonic() + seconds
        while not done() and time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.01)
        return done()

    def client(self):
        client = actionlib.SimpleActionClient('executive/assemble', AssembleStructureAction)
        self.assertTrue(self.wait_wall(lambda: client.wait_for_server(rospy.Duration(0.05)), 20),
                        'no executive/assemble')
        return client

    def run_assembly(self, ignore_progress=True):
        client = self.client()
        goal = AssembleStructureGoal(time_limit=20.0, ignore_progress=ignore_progress)
        client.send_goal(goal, feedback_cb=self.feedback.append)
        # wait_for_result, not get_state: the status topic may say SUCCEEDED before the result
        # has arrived.
        self.assertTrue(self.wait_wall(lambda: client.wait_for_result(rospy.Duration(0.05)), 45),
                        'the assembly timed out')
        return client.get_result()

    def cancel_after_installs(self, count):
        """Sends a goal, cancels it once `count` components are installed; the result."""
        client = self.client()
        client.send_goal(AssembleStructureGoal(time_limit=20.0, ignore_progress=True),
                         feedback_cb=self.feedback.append)
        deadline = rospy.Time.now() + rospy.Duration(30)
        while rospy.Time.now() < deadline and not (
                self.feedback and self.feedback[-1].installed_count >= count):
            rospy.sleep(0.01)
        self.assertTrue(self.feedback and self.feedback[-1].installed_count >= count)
        client.cancel_goal()
        self.assertTrue(client.wait_for_result(rospy.Duration(10)), 'cancel not answered')
        return client.get_result()

    def start_planner(self):
        goal_file = rospy.get_param('~goal_file')
        proc = subprocess.Popen(['rosrun', 'asm_planner', 'planner_node', '__name:=planner_node',
                                 '_goal_file:=' + goal_file, '_cost_model:=proxy'],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        rospy.wait_for_service('planner_node/plan', 20)
        return proc

    def stop_planner(self, proc):
        if proc.poll() is not None:
            return
        try:
            os.killpg(proc.pid, signal.SIGINT)
        except ProcessLookupError:
            return
        proc.wait(10)

    def run_with_planner_restart(self):
        planner = self.start_planner()
        try:
            client = self.client()
            client.send_goal(AssembleStructureGoal(time_limit=20.0, ignore_progress=True),
                             feedback_cb=self.feedback.append)
            deadline = rospy.Time.now() + rospy.Duration(30)
            while rospy.Time.now() < deadline and not (
                    self.feedback and self.feedback[-1].installed_count >= 2):
                rospy.sleep(0.01)
            self.assertTrue(self.feedback and self.feedback[-1].installed_count >= 2)
            self.stop_planner(planner)
            rospy.sleep(1.0)
            planner = self.start_planner()
            self.assertTrue(client.wait_for_result(rospy.Duration(60)), 'the assembly timed out')
            return client.get_result()
        finally:
            self.stop_planner(planner)

    def goal_ids(self):
        if rospy.get_param('~case', '') == 'planner_restart':
            planner = self.start_planner()
            try:
                stats = rospy.ServiceProxy('planner_node/graph_stats', GetGraphStats)(plan_id='')
                return sorted(c.id for c in stats.components)
            finally:
                self.stop_planner(planner)
        rospy.wait_for_service('planner_node/graph_stats', 10)
        stats = rospy.ServiceProxy('planner_node/graph_stats', GetGraphStats)(plan_id='')
        return sorted(c.id for c in stats.components)

    def test_assembly(self):
        case = rospy.get_param('~case', 'nominal')
        if case == 'no_planner':
            result = self.run_assembly()
            self.assertEqual(result.code, AssembleStructureResult.PLANNER_UNAVAILABLE,
                             '%s: %s' % (result.name, result.message))
            self.assertIn('planner unavailable', result.message)
            return
        operator_requests = []
        if case == 'operator':
            decisions = rospy.Publisher('executive/operator_decision', OperatorDecision,
                                        queue_size=5)

            def answer(req):
                if not req.withdrawn:
                    operator_requests.append(req)
                    decisions.publish(OperatorDecision(request_id=req.request_id,
                                                       decision=OperatorDecision.RETRY))
            rospy.Subscriber('executive/operator_request', OperatorRequest, answer)
        if case == 'planner_restart':
            result = self.run_with_planner_restart()
        elif case == 'cancel_resume':
            progress_file = rospy.get_param('executive/progress_file')
            if os.path.exists(progress_file):
                os.remove(progress_file)
            result = self.cancel_after_installs(3)
            self.assertEqual(result.code, AssembleStructureResult.PREEMPTED, result.message)
            self.assertTrue(result.safe_state.endswith('nothing running'), result.safe_state)
            self.assertGreaterEqual(len(result.installed), 3)
            rospy.sleep(0.3)
            self.assertTrue(os.path.exists(progress_file), 'no progress file after the cancel')
            with open(progress_file) as f:
                self.assertIn('asm_executive_progress', f.read())
            self.feedback = []
            result = self.run_assembly(ignore_progress=False)
            self.assertFalse(os.path.exists(progress_file), 'progress file kept after SUCCESS')
        elif case != 'planner_restart':
            result = self.run_assembly()
        msg = '%s: %s (%s)' % (result.name, result.message, result.recoveries)
        self.assertEqual(result.code, AssembleStructureResult.SUCCESS, msg)
        goal = self.goal_ids()
        self.assertEqual(len(goal), 8)
        self.assertEqual(sorted(result.installed), goal, msg)
        self.assertEqual(sorted(rospy.get_param('sim/installed')), goal, 'fake world')
        self.assertEqual(rospy.get_param('sim/carried'), '')
        self.assertEqual(result.safe_state, 'robot free; crane free; nothing running')
        rec = result.recoveries
        log = rospy.get_param('sim/log')
        if case in ('nominal', 'late_servers'):
            self.assertEqual((rec.contingency, rec.repair, rec.replan, rec.operator_requests),
                             (0, 0, 0, 0), msg)
            self.assertFalse([e for e in log if 'OK' not in e], log)
        elif case == 'transient':
            self.assertGreaterEqual(rec.contingency, 1, msg)
            self.assertEqual((rec.repair, rec.replan), (0, 0), msg)
        elif case == 'repair':
            self.assertGreaterEqual(rec.contingency, 2, msg)
            self.assertGreaterEqual(rec.repair_succeeded, 1, msg)
            self.assertEqual(rec.replan, 0, msg)
        elif case == 'cancel_resume':
            self.assertGreaterEqual(rec.replan_succeeded, 1, msg)  # the resume re-planned
            installs = [e for e in log if 'INSTALL' in e]
            self.assertEqual(len(installs), 8, log)  # nothing installed twice
        elif case == 'operator':
            self.assertEqual(len(operator_requests), 1, msg)
            self.assertEqual(operator_requests[0].failure, 'ESTOP')
            self.assertEqual(rec.operator_requests, 1, msg)
            self.assertEqual((rec.repair, rec.replan), (0, 0), msg)
        elif case == 'planner_restart':
            # Its plan forgotten by the restarted planner, the repair became a re-plan.
            self.assertGreaterEqual(rec.replan_succeeded, 1, msg)
            installs = [e for e in log if 'INSTALL' in e]
            self.assertEqual(len(installs), 8, log)
        elif case == 'replan':
            self.assertGreaterEqual(rec.repair, 1, msg)
            self.assertEqual(rec.repair_succeeded, 0, msg)
            self.assertGreaterEqual(rec.replan_succeeded, 1, msg)
            self.assertTrue([e for e in log if 'PLACE' in e], 'ReturnComponent ran: %s' % log)
        else:
            self.fail('unknown ~case ' + case)
        # The tree was published, and its last state is the finished assembly.
        rospy.sleep(0.7)
        self.assertTrue(self.trees, 'no executive/task_tree message')
        last = self.trees[-1]
        self.assertEqual(last.nodes[0].name, 'AssembleStructure')
        self.assertEqual(last.nodes[0].state, TaskNode.SUCCEEDED)
        self.assertEqual(sorted(last.installed), goal)
        self.assertFalse([n for n in last.nodes if n.state == TaskNode.RUNNING])
        self.assertTrue(self.feedback, 'no feedback')


if __name__ == '__main__':
    rospy.init_node('test_executive')
    rostest.rosrun('asm_executive', 'test_executive', TestExecutive, sys.argv)

#!/usr/bin/python3
"""rostest driver for sim_node on single_square (~case: actions, faults or pause).

actions: every action server answers (Goto, Align, Manipulate GRASP / INSTALL / PLACE, Brace,
         Reposition, release), cancel and cross-server preemption, /sim/state, /clock and tf.
faults:  faults sent over LCM with `rosrun asm_sim inject_fault` make the next behaviour fail with
         the right code (TRANSIENT_OBSTACLE -> BLOCKED, then the same Goto succeeds once it is
         gone; GRASP_FAILURE -> GRASP_FAILED; MARKERS_OCCLUDED -> MARKERS_NOT_VISIBLE;
         ESTOP -> ESTOP until CLEAR_ESTOP); bad faults, arguments and goal files are refused.
pause:   ~pause_while_planning: the clock stands still while a live publisher of
         ~planner_busy_topic says true and no behaviour runs; a behaviour still runs; a
         publisher that goes away (a planner that died busy) no longer holds it.
"""
import math
import os
import subprocess
import sys
import time
import unittest

import actionlib
import yaml
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from asm_msgs.msg import (AlignAction, AlignGoal, BehaviourOutcome, BraceAction, BraceGoal,
                          GotoAction, GotoGoal, ManipulateAction, ManipulateGoal,
                          RepositionAction, RepositionGoal, SimComponentState, SimFaultStatus,
                          SimState)
from geometry_msgs.msg import Pose2D
from std_msgs.msg import Bool

PKG = 'asm_sim'
NODES = ['n0_0', 'n1_0', 'n0_1', 'n1_1']


def pose(p):
    return Pose2D(x=p[0], y=p[1], theta=p[2])


def ahead(p, d):
    """The pose `d` m ahead of `p` (behind when d < 0), with the same yaw."""
    return (p[0] + d * math.cos(p[2]), p[1] + d * math.sin(p[2]), p[2])


class Layout:
    """The poses the cases drive to, from the goal file sim_node runs (~goal_file), with the
    conventions of asm_planner::AssemblyModel: the pick pose stands `approach_standoff` from the
    slot along the slot's +y axis, facing it; node approach k stands `approach_standoff` from the
    node at bearing yaw + pi/4 + 2 pi k / K, facing it."""

    def __init__(self, goal_file):
        with open(goal_file) as f:
            g = yaml.safe_load(f)
        m = g['robots']['manipulator']
        s = m['start']
        self.start = (s['x'], s['y'], s.get('yaw', 0.0))
        standoff = m.get('approach_standoff', 1.0)
        k_count = m.get('approach_positions', 2)
        pl = g['placement']
        self.placement = (pl['x'], pl['y'], pl.get('yaw', 0.0))
        self.local = {n['id']: n['position'] for n in g['structure']['nodes']}
        self.pick = {}
        for slot in g['environment']['storage']['slots']:
            p = slot['pose']
            side = p.get('yaw', 0.0) + math.pi / 2
            self.pick[slot['component']] = (p['x'] + standoff * math.cos(side),
                                            p['y'] + standoff * math.sin(side),
                                            math.remainder(side + math.pi, 2 * math.pi))
        c, s_ = math.cos(self.placement[2]), math.sin(self.placement[2])
        self.center = {i: (self.placement[0] + c * q[0] - s_ * q[1],
                           self.placement[1] + s_ * q[0] + c * q[1]) for i, q in self.local.items()}
        self.approaches = {}
        for i, (x, y) in self.center.items():
            self.approaches[i] = []
            for k in range(k_count):
                th = self.placement[2] + math.pi / 4 + 2 * math.pi * k / k_count
                self.approaches[i].append((x + standoff * math.cos(th), y + standoff * math.sin(th),
                                           math.remainder(th + math.pi, 2 * math.pi)))
        # Facing the stored nodes from 1.05 m behind their mean pick pose: sees their +y markers
        # (the faces towards the pick side).
        picks = [self.pick[n] for n in NODES]
        mean = (sum(p[0] for p in picks) / len(picks), sum(p[1] for p in picks) / len(picks),
                picks[0][2])
        self.view = ahead(mean, -1.05)
        self.pick_n1_0 = self.pick['n1_0']
        self.back_out = ahead(self.pick_n1_0, -0.75)  # backing out of the slot's lane
        self.approach_n1_0 = self.approaches['n1_0'][1]
        self.free = ahead(self.start, 1.35)  # straight ahead of the start, on free floor
        # a long drive on free floor (cancelled / preempted before it ends)
        self.far = (self.start[0] - 1.65, self.start[1] + 3.7, math.pi / 2)


class SimNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_sim_node')
        cls.state = None
        cls.faults = None
        rospy.Subscriber('/sim/state', SimState, cls.on_state)
        rospy.Subscriber('/sim/faults', SimFaultStatus, cls.on_faults)
        cls.clients = {}
        for name, action in (('goto', GotoAction), ('align', AlignAction),
                             ('manipulate', ManipulateAction), ('brace', BraceAction),
                             ('reposition', RepositionAction)):
            c = actionlib.SimpleActionClient('/sim/' + name, action)
            if not c.wait_for_server(rospy.Duration(30.0)):
                raise RuntimeError('no action server /sim/' + name)
            cls.clients[name] = c
        end = time.time() + 20
        while cls.state is None and time.time() < end:
            time.sleep(0.05)
        if cls.state is None:
            raise RuntimeError('no /sim/state')
        cls.index = {c.id: c.index for c in cls.state.components}
        cls.at = Layout(rospy.get_param('/sim/goal_file'))

    @classmethod
    def on_state(cls, msg):
        cls.state = msg

    @classmethod
    def on_faults(cls, msg):
        cls.faults = msg

    # --- helpers -------------------------------------------------------------------------
    def run_goal(self, kind, goal, expect_code, expect_state=None):
        c = self.clients[kind]
        c.send_goal(goal)
        self.assertTrue(c.wait_for_result(rospy.Duration(600.0)), kind + ': no result')
        r = c.get_result()
        self.assertIsNotNone(r, kind + ': empty result')
        state = c.get_state()
        msg = '%s: %s (%d) %s, state %d' % (kind, r.outcome.name, r.outcome.code,
                                            r.outcome.message, state)
        self.assertEqual(r.outcome.code, expect_code, msg)
        if expect_state is None:
            expect_state = (GoalStatus.SUCCEEDED if expect_code == BehaviourOutcome.SUCCESS
                            else GoalStatus.ABORTED)
        self.assertEqual(state, expect_state, msg)
        self.wait_state()
        return r

    def wait_state(self):
        """Waits for a /sim/state newer than now (sim time) that shows no behaviour running.

        The result, /clock and /sim/state come over separate connections, so this process's
        clock may still lag the step that ended the goal: a state stamped after it can be one
        from mid-motion. The state published with the result says the behaviour ended."""
        t = rospy.Time.now()
        end = time.time() + 10
        while time.time() < end and (self.state is None or self.state.header.stamp <= t or
                                     self.state.behaviour_status == 'RUNNING'):
            time.sleep(0.02)
        return self.state

    def wait_until(self, predicate, timeout=10.0):
        """Polls `predicate` (on the latest /sim/state etc.) until it holds or `timeout` wall s."""
        end = time.time() + timeout
        while time.time() < end:
            if self.state is not None and predicate():
                return True
            time.sleep(0.02)
        return False

    def goto(self, waypoints, expect=BehaviourOutcome.SUCCESS, carrying=False, cid=''):
        r = self.run_goal('goto', GotoGoal(waypoints=[pose(w) for w in waypoints],
                                           carrying=carrying, component_id=cid), expect)
        if expect == BehaviourOutcome.SUCCESS:
            end = waypoints[-1]
            self.assertLess(math.hypot(r.final_pose.x - end[0], r.final_pose.y - end[1]), 0.1)
        return r

    def manipulate(self, cid, op, expect, **kw):
        g = ManipulateGoal(component_id=cid, component=self.index[cid], operation=op, **kw)
        return self.run_goal('manipulate', g, expect)

    def align(self, expect):
        marks = [4 * self.index[n] + 1 for n in NODES]
        return self.run_goal('align', AlignGoal(markers=marks, component_id='n1_0'), expect)

    def component(self, cid):
        return [c for c in self.state.components if c.id == cid][0]

    def inject(self, *args, expect_rc=0):
        channel = rospy.get_param('/sim/fault_channel')
        cmd = ['rosrun', PKG, 'inject_fault'] + list(args) + ['--channel', channel]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=30)
        self.assertEqual(p.returncode, expect_rc, '%s: %s %s' % (cmd, p.stdout, p.stderr))
        return p

    # --- cases ---------------------------------------------------------------------------
    def test_actions(self):
        if rospy.get_param('~case') != 'actions':
            return
        self.assertGreater(rospy.get_time(), 0.0, '/clock is not published')
        at = self.at
        self.goto([at.view])
        self.align(BehaviourOutcome.SUCCESS)
        self.goto([at.pick_n1_0])
        self.manipulate('n1_0', ManipulateGoal.GRASP, BehaviourOutcome.SUCCESS)
        self.assertEqual(self.state.carried, 'n1_0')
        self.assertEqual(self.component('n1_0').location, SimComponentState.CARRIED)
        self.goto([at.back_out, at.approach_n1_0], carrying=True, cid='n1_0')
        g = ManipulateGoal(component_id='n1_0', component=self.index['n1_0'],
                           operation=ManipulateGoal.INSTALL)
        local = at.local['n1_0']  # the install pose in the structure frame
        g.install_pose.position.x, g.install_pose.position.y = local[0], local[1]
        g.install_pose.position.z = local[2]
        g.install_pose.orientation.w = 1.0
        self.run_goal('manipulate', g, BehaviourOutcome.SUCCESS)
        self.assertEqual(self.component('n1_0').location, SimComponentState.INSTALLED)
        self.assertEqual(self.state.carried, '')
        # the crane
        self.run_goal('brace', BraceGoal(component_id='n1_0', component=self.index['n1_0']),
                      BehaviourOutcome.SUCCESS)
        self.assertEqual(self.state.braced, 'n1_0')
        r = self.run_goal('reposition', RepositionGoal(component_id='n1_0', dx=0.2, dy=0.0),
                          BehaviourOutcome.SUCCESS)
        self.assertAlmostEqual(self.state.structure.x, at.placement[0] + 0.2, places=6)
        hook_x = at.center['n1_0'][0] + 0.2
        self.assertAlmostEqual(r.final_pose.x, hook_x, places=6)  # the hook: the braced node
        self.assertAlmostEqual(self.component('n1_0').pose.position.x, hook_x, places=6)
        self.run_goal('brace', BraceGoal(component_id='n1_0', component=self.index['n1_0'],
                                         release=True), BehaviourOutcome.SUCCESS)
        self.assertEqual(self.state.braced, '')
        self.run_goal('reposition', RepositionGoal(dx=0.1), BehaviourOutcome.REPOSITION_FAILED)
        self.run_goal('brace', BraceGoal(component_id='n0_0', component=self.index['n0_0']),
                      BehaviourOutcome.BRACE_FAILED)  # n0_0 is in storage
        # PLACE (return to the slot) of what is not held; an unknown component is refused
        self.manipulate('n0_0', ManipulateGoal.PLACE, BehaviourOutcome.GRASP_FAILED)
        self.run_goal('manipulate', ManipulateGoal(component_id='zz', component=99),
                      BehaviourOutcome.GRASP_FAILED)
        # tf: belief, truth, the moved structure
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        for child in ('base_link', 'sim/base_link', 'sim/structure', 'odom'):
            t = buf.lookup_transform('world', child, rospy.Time(0), rospy.Duration(10.0))
            if child == 'sim/structure':
                self.assertAlmostEqual(t.transform.translation.x, at.placement[0] + 0.2,
                                       places=6)
        # cancel: a long Goto ends PREEMPTED
        c = self.clients['goto']
        c.send_goal(GotoGoal(waypoints=[pose(at.far)]))
        end = time.time() + 10
        while c.get_state() != GoalStatus.ACTIVE and time.time() < end:
            time.sleep(0.01)
        c.cancel_goal()
        self.assertTrue(c.wait_for_result(rospy.Duration(60.0)))
        self.assertEqual(c.get_state(), GoalStatus.PREEMPTED)
        self.assertEqual(c.get_result().outcome.code, BehaviourOutcome.PREEMPTED)
        # another behaviour preempts the running one: that Goto ends ABORTED with PREEMPTED
        c.send_goal(GotoGoal(waypoints=[pose(at.far)]))
        end = time.time() + 10
        while c.get_state() != GoalStatus.ACTIVE and time.time() < end:
            time.sleep(0.01)
        a = self.clients['align']
        a.send_goal(AlignGoal(markers=[1, 5]))
        self.assertTrue(c.wait_for_result(rospy.Duration(60.0)))
        self.assertEqual(c.get_state(), GoalStatus.ABORTED)
        self.assertEqual(c.get_result().outcome.code, BehaviourOutcome.PREEMPTED)
        self.assertTrue(a.wait_for_result(rospy.Duration(60.0)))

    def test_faults(self):
        if rospy.get_param('~case') != 'faults':
            return
        at = self.at
        # TRANSIENT_OBSTACLE: BLOCKED with the obstacle reported, then gone: the Goto succeeds.
        self.inject('TRANSIENT_OBSTACLE', '--next', 'goto', '--duration', '3', '--wait-status')
        r = self.goto([at.free], expect=BehaviourOutcome.BLOCKED)
        self.assertEqual(len(r.obstacles), 1, r)
        self.assertTrue(r.obstacles[0].id.startswith('fault'), r.obstacles[0].id)
        end = time.time() + 30
        while time.time() < end and not (self.faults and self.faults.faults[0].expired):
            time.sleep(0.05)
        self.assertTrue(self.faults.faults[0].expired, self.faults)
        self.goto([at.free])
        # GRASP_FAILURE on the next manipulate
        self.inject('GRASP_FAILURE', '--next', 'manipulate', '--target', 'n1_0', '--wait-status')
        self.goto([at.view])
        self.goto([at.pick_n1_0])
        self.manipulate('n1_0', ManipulateGoal.GRASP, BehaviourOutcome.GRASP_FAILED)
        # MARKERS_OCCLUDED on the next Align
        self.goto([at.view])
        self.inject('MARKERS_OCCLUDED', '--next', 'align', '--duration', '5', '--wait-status')
        self.align(BehaviourOutcome.MARKERS_NOT_VISIBLE)
        # ESTOP now: every behaviour fails until CLEAR_ESTOP
        self.inject('ESTOP', '--wait-status')
        # The answer on LCM can overtake the next /sim/state: wait for a state that shows it.
        self.assertTrue(self.wait_until(lambda: self.state.estop), 'no /sim/state with estop')
        self.goto([at.free], expect=BehaviourOutcome.ESTOP)
        self.run_goal('align', AlignGoal(markers=[1, 5]), BehaviourOutcome.ESTOP)
        self.inject('CLEAR_ESTOP', '--wait-status')
        self.goto([at.free])
        # bad faults are refused by the node (exit 1), bad arguments by inject_fault (exit 2)
        p = self.inject('GRASP_FAILURE', '--target', 'nope', '--wait-status', expect_rc=1)
        self.assertIn("target: no component 'nope'", p.stderr)
        p = self.inject('FIRE', expect_rc=2)
        self.assertIn("unknown fault type 'FIRE'", p.stderr)
        p = self.inject('ESTOP', '--param', 'distance=1', expect_rc=2)
        self.assertIn('params.distance', p.stderr)
        # a schedule: every entry accepted
        sched = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config',
                             'faults_example.yaml')
        p = self.inject('--schedule', sched, '--wait-status')
        self.assertEqual(p.stdout.count('accepted'), 6, p.stdout)
        # a bad goal file: sim_node exits non-zero naming the file
        p = subprocess.run(['rosrun', PKG, 'sim_node', '__name:=sim_bad_goal',
                            '_goal_file:=/nonexistent/goal.yaml'], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True, timeout=30)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn('/nonexistent/goal.yaml', p.stdout)

    def clock_advance(self, wall=1.0):
        """Simulated seconds that pass in `wall` seconds of wall time."""
        t0 = rospy.get_time()
        time.sleep(wall)
        return rospy.get_time() - t0

    def test_pause(self):
        if rospy.get_param('~case') != 'pause':
            return
        topic = rospy.get_param('/sim/planner_busy_topic')
        busy = rospy.Publisher(topic, Bool, queue_size=1, latch=True)
        end = time.time() + 10
        while busy.get_num_connections() == 0 and time.time() < end:
            time.sleep(0.05)
        self.assertGreater(busy.get_num_connections(), 0, 'sim_node did not subscribe ' + topic)
        busy.publish(Bool(data=False))
        self.assertGreater(self.clock_advance(), 0.3, 'idle clock stands still while not busy')
        busy.publish(Bool(data=True))
        time.sleep(0.3)
        self.assertLess(self.clock_advance(), 0.05, 'the clock ran while the planner was busy')
        # A behaviour runs whatever the planner does, and takes simulated time.
        t0 = rospy.get_time()
        self.goto([self.at.view])
        self.assertGreater(rospy.get_time(), t0)
        time.sleep(0.3)
        self.assertLess(self.clock_advance(), 0.05, 'the clock ran after the Goto, still busy')
        busy.publish(Bool(data=False))
        self.assertGreater(self.clock_advance(), 0.3)
        # A planner that dies busy: its last word is true, but with no publisher it holds nothing.
        busy.publish(Bool(data=True))
        time.sleep(0.3)
        self.assertLess(self.clock_advance(), 0.05)
        busy.unregister()
        time.sleep(0.5)
        self.assertGreater(self.clock_advance(), 0.3, 'a dead publisher still holds the clock')


if __name__ == '__main__':
    rostest.rosrun(PKG, 'test_sim_node', SimNodeTest, sys.argv)

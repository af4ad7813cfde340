#!/usr/bin/python3
"""Scripted fake behaviour servers for the executive's rostests.

Serves sim/goto, sim/align, sim/manipulate, sim/brace and sim/reposition (asm_msgs actions).
Every goal runs ~duration seconds (with feedback) and succeeds, unless the script ~failures
names it: a list of "kind:n:TYPE[:progress]" entries, e.g. "goto:2:BLOCKED" = the 2nd Goto goal
ends ABORTED with BehaviourOutcome BLOCKED (progress default 0.3). Kinds: goto, align,
manipulate, brace, reposition. It keeps a toy world (installed ids, carried, braced) and writes
it, with a log of every goal, to the parameters ~installed, ~carried, ~braced and ~log.
~clock_rate > 0 publishes /clock at that many simulated seconds per wall second (for
/use_sim_time tests); ~start_after (wall s) delays the servers, as a slow or restarted simulator.
"""
import threading
import time

import actionlib
import rospy
from asm_msgs.msg import (AlignAction, AlignFeedback, AlignResult, BehaviourOutcome, BraceAction,
                          BraceFeedback, BraceResult, GotoAction, GotoFeedback, GotoResult,
                          ManipulateAction, ManipulateFeedback, ManipulateGoal, ManipulateResult,
                          RepositionAction, RepositionFeedback, RepositionResult)
from geometry_msgs.msg import Pose2D
from rosgraph_msgs.msg import Clock

KINDS = {
    'goto': (GotoAction, GotoFeedback, GotoResult),
    'align': (AlignAction, AlignFeedback, AlignResult),
    'manipulate': (ManipulateAction, ManipulateFeedback, ManipulateResult),
    'brace': (BraceAction, BraceFeedback, BraceResult),
    'reposition': (RepositionAction, RepositionFeedback, RepositionResult),
}


def parse_failures(entries):
    """{(kind, n): (TYPE, progress)} from "kind:n:TYPE[:progress]" strings."""
    out = {}
    if isinstance(entries, str):
        entries = [e for e in entries.replace(',', ' ').split() if e]
    for e in entries:
        parts = e.split(':')
        if len(parts) not in (3, 4) or parts[0] not in KINDS:
            raise ValueError('~failures: bad entry %r (kind:n:TYPE[:progress])' % e)
        code_name = parts[2].upper()
        if not hasattr(BehaviourOutcome, code_name):
            raise ValueError('~failures: unknown code %r' % parts[2])
        progress = float(parts[3]) if len(parts) == 4 else 0.3
        out[(parts[0], int(parts[1]))] = (code_name, progress)
    return out


class FakeBehaviours(object):
    def __init__(self):
        self.duration = rospy.get_param('~duration', 0.05)
        self.failures = parse_failures(rospy.get_param('~failures', []))
        self.lock = threading.Lock()
        self.counts = {}
        self.installed = []
        self.carried = ''
        self.braced = ''
        self.pose = Pose2D()
        self.log = []
        self.publish_state()
        self.servers = {}
        start_after = rospy.get_param('~start_after', 0.0)
        if start_after > 0:
            rospy.loginfo('fake_behaviours: servers start in %.1f wall s', start_after)
            time.sleep(start_after)
        for kind, (action, _, _) in KINDS.items():
            name = rospy.get_param('~actions/' + kind, 'sim/' + kind)
            server = actionlib.SimpleActionServer(
                name, action, execute_cb=lambda goal, k=kind: self.execute(k, goal),
                auto_start=False)
            self.servers[kind] = server
            server.start()
        rospy.loginfo('fake_behaviours: serving %s; failures %s', sorted(KINDS), self.failures)

    def publish_state(self):
        rospy.set_param('~installed', list(self.installed))
        rospy.set_param('~carried', self.carried)
        rospy.set_param('~braced', self.braced)
        rospy.set_param('~log', list(self.log))

    def apply(self, kind, goal):
        """The toy world's effect of a successful goal."""
        if kind == 'goto' and goal.waypoints:
            self.pose = goal.waypoints[-1]
        elif kind == 'manipulate':
            if goal.operation == ManipulateGoal.GRASP:
                self.carried = goal.component_id
            elif goal.operation == ManipulateGoal.INSTALL:
                if goal.component_id not in self.installed:
                    self.installed.append(goal.component_id)
                self.carried = ''
            elif goal.operation == ManipulateGoal.PLACE:
                self.carried = ''
        elif kind == 'brace':
            self.braced = '' if goal.release else goal.component_id

    def execute(self, kind, goal):
        server = self.servers[kind]
        _, feedback_type, result_type = KINDS[kind]
        with self.lock:
            n = self.counts.get(kind, 0) + 1
            self.counts[kind] = n
            failure = self.failures.get((kind, n))
        end_progress = failure[1] if failure else 1.0
        result = result_type()
        ticks = 5
        for i in range(ticks):
            if server.is_preempt_requested() or rospy.is_shutdown():
                result.outcome.code = BehaviourOutcome.PREEMPTED
                result.outcome.name = 'PREEMPTED'
                result.final_pose = self.pose
                with self.lock:
                    self.log.append('%s:%d:CANCELLED' % (kind, n))
                    self.publish_state()
                server.set_preempted(result, 'cancelled')
                return
            fb = feedback_type()
            fb.progress = end_progress * (i + 1) / ticks
            fb.robot_pose = self.pose
            server.publish_feedback(fb)
            rospy.sleep(self.duration / ticks)
        result.progress = end_progress
        with self.lock:
            if failure:
                result.outcome.code = getattr(BehaviourOutcome, failure[0])
                result.outcome.name = failure[0]
                result.outcome.message = 'scripted failure %s #%d' % (kind, n)
                self.log.append('%s:%d:%s' % (kind, n, failure[0]))
            else:
                self.apply(kind, goal)
                result.outcome.code = BehaviourOutcome.SUCCESS
                result.outcome.name = 'SUCCESS'
                detail = getattr(goal, 'component_id', '')
                if kind == 'manipulate':
                    detail = '%s:%s' % (('GRASP', 'INSTALL', 'PLACE')[goal.operation], detail)
                self.log.append('%s:%d:OK:%s' % (kind, n, detail))
            result.final_pose = self.pose
            self.publish_state()
        if failure:
            server.set_aborted(result, result.outcome.message)
        else:
            server.set_succeeded(result)


def publish_clock(rate):
    """Simulated time running `rate` times faster than the wall clock, from 1 s."""
    pub = rospy.Publisher('/clock', Clock, queue_size=10)
    start = time.monotonic()
    while not rospy.is_shutdown():
        pub.publish(Clock(clock=rospy.Time.from_sec(1.0 + rate * (time.monotonic() - start))))
        time.sleep(0.005)


if __name__ == '__main__':
    rospy.init_node('fake_behaviours')
    clock_rate = rospy.get_param('~clock_rate', 0.0)
    if clock_rate > 0:
        threading.Thread(target=publish_clock, args=(clock_rate,), daemon=True).start()
    FakeBehaviours()
    rospy.spin()

"""RunMonitor: sends one AssembleStructure goal to the executive and records the run as plain
data (a dict that json can write): every behaviour goal and result on /sim/*, the robot's true
trace, the faults, the task tree's steps and recoveries, the result, and the final world checked
against the goal."""
import math
import sys
import threading
import time

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus

import asm_msgs.msg as am
from asm_test import goal as goalcheck

BEHAVIOURS = {
    'goto': (am.GotoActionGoal, am.GotoActionResult),
    'align': (am.AlignActionGoal, am.AlignActionResult),
    'manipulate': (am.ManipulateActionGoal, am.ManipulateActionResult),
    'brace': (am.BraceActionGoal, am.BraceActionResult),
    'reposition': (am.RepositionActionGoal, am.RepositionActionResult),
}
MANIPULATE_OPS = {0: 'GRASP', 1: 'INSTALL', 2: 'PLACE'}
LEVELS = ('contingency', 'repair', 'repair_succeeded', 'replan', 'replan_succeeded',
          'operator_requests')


def counts_dict(r):
    """RecoveryCounts -> dict."""
    return {k: getattr(r, k) for k in LEVELS}


def _pose(p):
    return [round(p.x, 4), round(p.y, 4), round(p.theta, 4)]


class RunMonitor(object):
    """Watches one run on the current ROS master. Create it after rospy.init_node."""

    def __init__(self, executive='/executive', progress=None):
        """`progress`: a file object that gets one line per step and per recovery (None: quiet)."""
        self.executive = executive
        self.out = progress
        self.lock = threading.Lock()
        self.wall0 = time.monotonic()
        self.behaviours = []
        self.by_goal_id = {}
        self.trace = []
        self.faults = {}
        self.recovery_events = []
        self.step_events = []
        self.state = None
        self.tree = None
        self.tree_stamp = None
        self.feedback = None
        self.operator_requests = []
        self._last_counts = None
        self._step_states = {}
        # Results heard before their goals: the goal and result topics are separate
        # connections, and a behaviour that ends at once (an install, an Align) can have its
        # result delivered first. Kept by goal id until the goal arrives.
        self._early_results = {}
        self._subs = []
        for kind, (goal_t, result_t) in BEHAVIOURS.items():
            self._subs.append(rospy.Subscriber('/sim/%s/goal' % kind, goal_t, self._on_goal,
                                               callback_args=kind, queue_size=50))
            self._subs.append(rospy.Subscriber('/sim/%s/result' % kind, result_t,
                                               self._on_result, callback_args=kind,
                                               queue_size=50))
        self._subs.append(rospy.Subscriber('/sim/state', am.SimState, self._on_state,
                                           queue_size=2000))
        self._subs.append(rospy.Subscriber('/sim/faults', am.SimFaultStatus, self._on_faults,
                                           queue_size=20))
        self._subs.append(rospy.Subscriber(executive + '/task_tree', am.TaskTree, self._on_tree,
                                           queue_size=20))
        self._subs.append(rospy.Subscriber(executive + '/operator_request', am.OperatorRequest,
                                           self._on_operator, queue_size=10))
        self.client = actionlib.SimpleActionClient(executive + '/assemble',
                                                   am.AssembleStructureAction)

    # --- callbacks ------------------------------------------------------------------------
    def _now(self):
        return rospy.get_time()

    def _say(self, line):
        if self.out is not None:
            self.out.write('[%7.1f s sim | %6.1f s wall] %s\n'
                           % (self._now(), time.monotonic() - self.wall0, line))
            self.out.flush()

    def _on_goal(self, msg, kind):
        g = msg.goal
        entry = {'kind': kind, 'start': msg.header.stamp.to_sec() or self._now(),
                 'end': None, 'code': None, 'message': '', 'goal_id': msg.goal_id.id}
        if kind == 'goto':
            entry['waypoints'] = [_pose(w) for w in g.waypoints]
            entry['carrying'] = g.carrying
            entry['component'] = g.component_id
        elif kind == 'align':
            entry['markers'] = list(g.markers)
        elif kind == 'manipulate':
            entry['operation'] = MANIPULATE_OPS.get(g.operation, str(g.operation))
            entry['component'] = g.component_id
        elif kind == 'brace':
            entry['component'] = g.component_id
            entry['release'] = g.release
        elif kind == 'reposition':
            entry['d'] = [g.dx, g.dy]
        with self.lock:
            if self.state is not None:
                entry['pose_start'] = _pose(self.state.true_pose)
            self.behaviours.append(entry)
            self.by_goal_id[msg.goal_id.id] = entry
            early = self._early_results.pop(msg.goal_id.id, None)
        if early is not None:
            self._on_result(early, kind)

    def _on_result(self, msg, kind):
        with self.lock:
            entry = self.by_goal_id.get(msg.status.goal_id.id)
            if entry is None:
                self._early_results[msg.status.goal_id.id] = msg
                return
            entry['end'] = msg.header.stamp.to_sec() or self._now()
            entry['code'] = msg.result.outcome.name or GoalStatus.to_string(msg.status.status)
            entry['message'] = msg.result.outcome.message
            entry['final_pose'] = _pose(msg.result.final_pose)
        if entry['code'] != 'SUCCESS':
            self._say('  %s %s: %s' % (kind, entry['code'], entry['message']))

    def _on_state(self, msg):
        with self.lock:
            self.state = msg
            t = msg.header.stamp.to_sec()
            p = msg.true_pose
            if (not self.trace or math.hypot(p.x - self.trace[-1][1], p.y - self.trace[-1][2])
                    > 0.02 or abs(p.theta - self.trace[-1][3]) > 0.05):
                o = msg.odom_pose
                self.trace.append([round(t, 3), round(p.x, 4), round(p.y, 4), round(p.theta, 4),
                                   msg.carried, round(o.x, 4), round(o.y, 4), round(o.theta, 4)])

    def _on_faults(self, msg):
        with self.lock:
            for f in msg.faults:
                rec = self.faults.setdefault(f.id, {'id': f.id, 'type': f.type})
                rec.update({'target': f.target, 'trigger': f.trigger, 'fired': f.fired,
                            'applied': f.applied, 'expired': f.expired, 'effect': f.effect,
                            'fire_time': f.fire_time})
                if f.fired and 'pose' not in rec and self.state is not None:
                    rec['pose'] = _pose(self.state.true_pose)
                    self._say('fault %d %s fired: %s' % (f.id, f.type, f.effect))

    def _on_tree(self, msg):
        t = msg.header.stamp.to_sec() or self._now()
        counts = counts_dict(msg.recoveries)
        with self.lock:
            self.tree = msg
            self.tree_stamp = t
            prev = self._last_counts
            self._last_counts = counts
        if prev is not None:
            for k in LEVELS:
                if counts[k] > prev[k]:
                    failure = msg.recoveries.last_failure
                    self.recovery_events.append({'time': t, 'level': k, 'count': counts[k],
                                                 'failure': failure[:300]})
                    if not k.endswith('succeeded'):
                        self._say('recovery %s #%d: %s' % (k, counts[k], failure[:160]))
        # Steps: AssembleComponent / setup tasks (children of the root) that started or ended.
        for n in msg.nodes:
            if n.depth != 1:
                continue
            key = (msg.plan_id, n.index)
            state = n.state_name
            with self.lock:
                last = self._step_states.get(key)
                if last == state:
                    continue
                self._step_states[key] = state
                self.step_events.append({'time': t, 'plan': msg.plan_id, 'index': n.index,
                                         'name': n.name, 'params': n.params, 'state': state})
            if state in ('RUNNING', 'SUCCEEDED') and last != 'SUCCEEDED':
                if state == 'RUNNING' or last is None or last == 'PENDING':
                    self._say('%s %s %s (%d installed)' % (
                        'start' if state == 'RUNNING' else 'done ', n.name, n.params[:70],
                        len(msg.installed)))
                elif state == 'SUCCEEDED':
                    self._say('done  %s %s (%d installed)' % (n.name, n.params[:70],
                                                             len(msg.installed)))

    def _on_operator(self, msg):
        if msg.withdrawn:
            return
        with self.lock:
            self.operator_requests.append({'time': self._now(), 'reason': msg.reason,
                                           'failure': getattr(msg.failure, 'message', '')})
        self._say('OPERATOR REQUEST: %s' % msg.reason)

    # --- running ----------------------------------------------------------------------------
    def wait_for_system(self, timeout=60.0):
        """Waits (wall time) for the executive's action server and the simulator's state."""
        deadline = time.monotonic() + timeout
        while not self.client.wait_for_server(rospy.Duration(0.5)):
            if time.monotonic() > deadline or rospy.is_shutdown():
                raise RuntimeError('the executive action server %s/assemble did not appear '
                                   'within %.0f s' % (self.executive, timeout))
        while self.state is None:
            if time.monotonic() > deadline or rospy.is_shutdown():
                raise RuntimeError('no /sim/state within %.0f s' % timeout)
            time.sleep(0.05)

    def wait_for_faults(self, schedule, timeout=60.0):
        """Waits (wall time) until the simulator holds every fault of the schedule file
        `schedule` ('': none). send_faults sends them after /sim/state appears, from a process
        that takes a moment to start; a goal sent before then lets a fault triggered by 'the next'
        behaviour arm at whichever one runs by then (a clean checkout's fault_markers_occluded
        once hit an optional Align 3 simulated s late, and nothing was retried)."""
        if not schedule:
            return
        import yaml
        with open(schedule) as f:
            expected = len((yaml.safe_load(f) or {}).get('faults') or [])
        deadline = time.monotonic() + timeout
        while len(self.faults) < expected:
            if time.monotonic() > deadline or rospy.is_shutdown():
                raise RuntimeError('the simulator holds %d of the %d faults of %s after %.0f s'
                                   % (len(self.faults), expected, schedule, timeout))
            time.sleep(0.02)

    def send(self, time_limit=60.0, ignore_progress=True, goal_file='', plan_file=''):
        """Sends the AssembleStructure goal (`plan_file`: run that plan instead of planning)."""
        g = am.AssembleStructureGoal(goal_file=goal_file, time_limit=time_limit,
                                     ignore_progress=ignore_progress, plan_file=plan_file)
        self.client.send_goal(g, feedback_cb=self._on_feedback)

    def _on_feedback(self, fb):
        self.feedback = fb

    def wait(self, timeout, until=None):
        """Waits (wall time) for the result; `until()` returning True stops early (None on
        timeout or early stop, else the result)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if self.client.wait_for_result(rospy.Duration(0.02)) or \
                    self.client.get_state() in (GoalStatus.ABORTED, GoalStatus.SUCCEEDED,
                                                GoalStatus.PREEMPTED, GoalStatus.REJECTED):
                return self.client.get_result()
            if until is not None and until():
                return None
        return None

    def carried(self):
        """The id of the component the robot holds now, or None."""
        with self.lock:
            if self.state is None:
                return None
            return next((c.id for c in self.state.components if c.location == goalcheck.CARRIED),
                        None)

    def installing(self):
        """True while the simulator runs an install (a Manipulate INSTALL goal without result)."""
        with self.lock:
            last = next((b for b in reversed(self.behaviours) if b['kind'] == 'manipulate'), None)
            return (last is not None and last.get('operation') == 'INSTALL' and last['end'] is None
                    and self.state is not None and self.state.behaviour_status == 'RUNNING')

    def installed_count(self):
        """Components installed in the simulated world now."""
        with self.lock:
            if self.state is None:
                return 0
            return sum(1 for c in self.state.components if c.location == goalcheck.INSTALLED)

    def executive_installed_count(self):
        """Components installed as the executive knows it (its latest feedback): once it says
        K, its progress file says K too (it saves before it publishes feedback)."""
        fb = self.feedback
        return fb.installed_count if fb is not None else 0

    def settle(self, timeout=3.0):
        """Waits until /sim/state reports no running behaviour and the task tree's root is no
        longer RUNNING (or timeout). The executive publishes its last tree before it sends the
        result, but on another connection: the result can arrive first, and the tree then still
        showed the last Manipulate running (a nominal four-square rostest)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.lock:
                sim_idle = self.state is not None and self.state.behaviour_status != 'RUNNING'
                root = self.tree.nodes[0] if self.tree is not None and self.tree.nodes else None
                tree_done = root is None or root.state_name != 'RUNNING'
            if sim_idle and tree_done:
                return True
            time.sleep(0.05)
        return False

    def record(self, goal, result, wall_time, timed_out):
        """The run as a dict: result, counters, checks and every recording."""
        with self.lock:
            state, tree = self.state, self.tree
            ok, problems, lost = (goalcheck.check_structure(goal, state) if state is not None
                                  else (False, ['no /sim/state'], []))
            running = [n.name for n in tree.nodes if n.state_name == 'RUNNING'] if tree else []
            rec = {
                'scenario': goal.get('name', ''),
                'result': None if result is None else {
                    'code': result.code, 'name': result.name, 'message': result.message,
                    'failure': result.failure, 'plan_id': result.plan_id,
                    'installed': list(result.installed), 'safe_state': result.safe_state},
                'recoveries': counts_dict(result.recoveries) if result is not None else
                (dict(self._last_counts) if self._last_counts else {k: 0 for k in LEVELS}),
                'timed_out': timed_out,
                'structure_ok': ok, 'structure_problems': problems, 'lost': lost,
                'running_at_end': running if result is not None else [],
                'sim_time': state.header.stamp.to_sec() if state is not None else 0.0,
                'wall_time': wall_time,
                'behaviours': self.behaviours, 'trace': self.trace,
                'faults': sorted(self.faults.values(), key=lambda f: f['id']),
                'recovery_events': self.recovery_events, 'step_events': self.step_events,
                'operator_requests': self.operator_requests,
                'steps_run': sum(1 for b in self.behaviours if b['kind'] == 'manipulate' and
                                 b.get('operation') == 'INSTALL' and b['code'] == 'SUCCESS'),
                'final_components': [{'id': c.id, 'location': c.location_name,
                                      'pose': [c.pose.position.x, c.pose.position.y]}
                                     for c in state.components] if state is not None else [],
            }
        return rec


def summary_lines(rec):
    """The human summary of a run record."""
    r = rec['result']
    rc = rec['recoveries']
    out = ['result: %s' % ('TIMEOUT (no result)' if r is None else
                           '%s: %s' % (r['name'], r['message'][:200]))]
    out.append('components installed by the robot: %d; behaviours run: %d' % (rec['steps_run'],
                                                           len(rec['behaviours'])))
    out.append('recoveries: level 1 retries %d | level 2 repairs %d (%d succeeded) | level 3 '
               're-plans %d (%d succeeded) | level 4 operator requests %d'
               % (rc['contingency'], rc['repair'], rc['repair_succeeded'], rc['replan'],
                  rc['replan_succeeded'], rc['operator_requests']))
    fired = [f for f in rec['faults'] if f.get('fired')]
    out.append('faults: %d injected, %d fired' % (len(rec['faults']), len(fired)))
    out.append('time: %.1f s simulated, %.1f s wall' % (rec['sim_time'], rec['wall_time']))
    if rec['structure_ok']:
        out.append('structure: equals the goal (every component at its pose within %.0f mm / '
                   '%.2f rad)' % (goalcheck.POSITION_TOLERANCE * 1000, goalcheck.YAW_TOLERANCE))
    else:
        out.append('structure: DIFFERS from the goal: ' + '; '.join(rec['structure_problems'][:8]))
    out.append('components lost: %s' % (', '.join(rec['lost']) or 'none'))
    return out


def print_summary(rec, out=sys.stdout):
    """Prints summary_lines."""
    for line in summary_lines(rec):
        out.write(line + '\n')

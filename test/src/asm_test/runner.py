"""Driving one run: send the goal, kill and restart nodes mid-run when asked, stop on an operator
request, then record. Used by `rosrun asm_test run_assembly` (which also starts the stack) and by
the rostests (where rostest starts it)."""
import os
import shutil
import signal
import socket
import subprocess
import time
from xmlrpc.client import ServerProxy

import rosgraph
import rosnode
import rospy

from asm_test.monitor import RunMonitor


def free_port():
    """A TCP port that is free now (for a private ROS master)."""
    s = socket.socket()
    s.bind(('localhost', 0))
    port = s.getsockname()[1]
    s.close()
    return port


def wait_for_master(uri, timeout=20.0):
    """Waits (wall) until the master at `uri` answers."""
    deadline = time.monotonic() + timeout
    m = rosgraph.Master('/run_assembly', master_uri=uri)
    while time.monotonic() < deadline:
        try:
            m.getPid()
            # roslaunch sets /use_sim_time before it starts nodes; rospy reads it at init.
            if m.hasParam('/use_sim_time'):
                return True
        except Exception:  # noqa: BLE001 (not up yet)
            pass
        time.sleep(0.2)
    return False


def kill_node(name, hard=False):
    """Shuts a node down through its XML-RPC API (what `rosnode kill` does, in this process: a
    `rosnode` child takes a few tenths of a wall second, tens of seconds of simulated time), or
    with `hard` sends it SIGKILL (a crash: no shutdown, no last save). True when it was done."""
    if hard:
        try:
            uri = rosgraph.Master('/run_assembly').lookupNode(name)
            code, _, pid = ServerProxy(uri).getPid('/run_assembly')
            if code != 1:
                return False
            os.kill(pid, signal.SIGKILL)
            return True
        except (OSError, rosgraph.MasterException):
            return False
    try:
        killed, _ = rosnode.kill_nodes([name])
    except rosnode.ROSNodeIOException:
        return False
    return name in killed


def _node_uri(name):
    """The XML-RPC URI `name` is registered with, or None."""
    try:
        return rosgraph.Master('/run_assembly').lookupNode(name)
    except Exception:  # noqa: BLE001 (not registered)
        return None


def drive(monitor, goal, timeout=300.0, time_limit=60.0, restart_executive_after=None,
          kill_planner_after=None, stop_on_operator=True, operator_allowance=0, kill_delay=0.0,
          kill_on='install', kill_hard=False, plan_file=''):
    """Runs one assembly with `monitor` (a RunMonitor whose system is up) and returns its record.

    `restart_executive_after=K`: once the executive knows of K installed components (its
    feedback; the simulator shows the K-th a moment earlier), kill the executive (it must be
    respawned by its launch file) and send the goal again (the executive resumes from its
    progress file). `kill_planner_after=K`: once K are installed, kill planner_node (respawned).
    `kill_delay`: seconds of simulated time between the K-th install and the kill (to land it
    in the middle of the next step: a drive, a grasp, a carrying drive). `kill_on='carrying'`:
    the delay starts once, after the K-th install, the robot holds a component (the kill lands
    in a carrying drive, with the component in the gripper). `kill_on='installing'`: the kill
    lands in the next install the simulator runs (no delay), which finishes without the
    executive. `kill_hard`: SIGKILL, not a shutdown request.
    `stop_on_operator`: an operator request beyond the first `operator_allowance` (answered by
    someone else) ends the run (cancelled; recorded as such)."""
    wall0 = time.monotonic()
    deadline = wall0 + timeout
    monitor.send(time_limit=time_limit, ignore_progress=True, plan_file=plan_file)
    events = []
    pending = {'executive': restart_executive_after, 'planner': kill_planner_after}
    due = {}  # node -> sim time of its kill, once its K-th install happened

    def kill_due(node):
        k = pending[node]
        count = (monitor.executive_installed_count() if node == 'executive'
                 else monitor.installed_count())
        if k is None or count < k:
            return False
        if kill_on == 'installing':
            # In the middle of an install the simulator runs: sent by the executive, not yet
            # answered (the simulator finishes it alone, and the respawned executive must learn
            # of it from the gripper).
            return monitor.installing()
        if kill_on == 'carrying' and node not in due and not monitor.carried():
            return False
        if node not in due:
            due[node] = rospy.get_time() + max(0.0, kill_delay)
        if rospy.get_time() < due[node]:
            return False
        if kill_on == 'carrying' and not monitor.carried():
            # The carry ended before the delay ran out (the simulator runs many times faster
            # than this process polls): wait for the next one.
            del due[node]
            return False
        return True

    result = None
    stopped = None
    while time.monotonic() < deadline and not rospy.is_shutdown():
        def until():
            if stop_on_operator and len(monitor.operator_requests) > operator_allowance:
                return True
            return any(kill_due(node) for node in pending)
        result = monitor.wait(deadline - time.monotonic(), until)
        if result is not None:
            break
        if stop_on_operator and len(monitor.operator_requests) > operator_allowance:
            stopped = 'operator request: ' + monitor.operator_requests[-1]['reason']
            monitor.client.cancel_all_goals()
            result = monitor.wait(10.0)
            break
        n = monitor.installed_count()
        if kill_due('planner'):
            pending['planner'] = None
            ok = kill_node('/planner_node', kill_hard)
            events.append({'time': rospy.get_time(), 'event': 'planner killed', 'ok': ok,
                           'carried': monitor.carried(), 'hard': kill_hard})
            monitor._say('killed planner_node (%d installed)' % n)
        if kill_due('executive'):
            pending['executive'] = None
            old_uri = _node_uri('/executive')
            ok = kill_node('/executive', kill_hard)
            events.append({'time': rospy.get_time(), 'event': 'executive killed', 'ok': ok,
                           'carried': monitor.carried(), 'hard': kill_hard})
            monitor._say('killed the executive (%d installed); waiting for its respawn' % n)
            # The respawned process registers under the same name with a new URI (a killed
            # one stays registered until then: the master cannot know it died).
            t = time.monotonic()
            while _node_uri('/executive') in (None, old_uri) and time.monotonic() - t < 20:
                time.sleep(0.1)
            monitor.wait_for_system(timeout=max(5.0, deadline - time.monotonic()))
            time.sleep(0.5)  # the respawned server's status topic connects after the server
            monitor.send(time_limit=time_limit, ignore_progress=False, plan_file=plan_file)
            monitor._say('goal sent again to the respawned executive')
    monitor.settle()
    time.sleep(0.3)  # the last /sim/state and task tree after the result
    rec = monitor.record(goal, result, time.monotonic() - wall0, result is None and not stopped)
    rec['events'] = events
    rec['stopped'] = stopped
    return rec


def completed(rec):
    """True when the run ended SUCCESS and the built structure equals the goal."""
    r = rec['result']
    return r is not None and r['name'] == 'SUCCESS' and rec['structure_ok']


def assemble_launch():
    """The path of launch_scripts/assemble.launch (beside the asm_test package)."""
    import rospkg
    return os.path.join(os.path.dirname(rospkg.RosPack().get_path('asm_test')), 'launch_scripts',
                        'assemble.launch')


# The assemble.launch arguments run_assembly sets from its own options (--launch-arg may not).
STACK_ARGS = ('scenario', 'goal_file', 'faults', 'seed', 'weight', 'cost_model', 'fault_channel',
              'rviz', 'real_time_factor', 'respawn', 'progress_file', 'lockstep', 'sim_config')


def launch_arg_overrides(launch_file, items, reserved=STACK_ARGS):
    """{name: value} of `items` ("NAME:=VALUE" each, as on roslaunch's command line), each name
    a top-level <arg> of `launch_file` and none of `reserved`. Raises ValueError naming the item
    and the problem."""
    import xml.etree.ElementTree as ET
    try:
        names = {e.get('name') for e in ET.parse(launch_file).getroot().findall('arg')}
    except (OSError, ET.ParseError) as e:
        raise ValueError('%s: %s' % (launch_file, e))
    out = {}
    for item in items or []:
        name, sep, value = item.partition(':=')
        if not sep or not name:
            raise ValueError("--launch-arg '%s': expected NAME:=VALUE" % item)
        if name not in names:
            raise ValueError("--launch-arg '%s': %s has no argument '%s' (its arguments: %s)" % (
                item, os.path.basename(launch_file), name, ', '.join(sorted(names))))
        if name in reserved:
            raise ValueError("--launch-arg '%s': '%s' is set by run_assembly's own options" % (
                item, name))
        out[name] = value
    return out


def launch_stack(launch_file, port, args, log_path=None):
    """Starts `roslaunch -p PORT launch_file args...` (its own master) in a new process group.
    Returns (Popen, master uri)."""
    uri = 'http://localhost:%d' % port
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_HOSTNAME='localhost')
    out = open(log_path, 'w') if log_path else subprocess.DEVNULL
    cmd = ['roslaunch', '-p', str(port), '--no-summary', launch_file]
    cmd += ['%s:=%s' % kv for kv in args.items()]
    proc = subprocess.Popen(cmd, env=env, stdout=out, stderr=subprocess.STDOUT,
                            start_new_session=True)
    return proc, uri


def copy_node_logs(ros_log_dir, dest):
    """Copies the *.log files of a run's ROS log folder (each node's output, roslaunch's own)
    into `dest`, created if needed. Returns how many; 0 when the folder is missing (the run's
    master never started one)."""
    if not os.path.isdir(ros_log_dir):
        return 0
    os.makedirs(dest, exist_ok=True)
    n = 0
    for name in sorted(os.listdir(ros_log_dir)):
        src = os.path.join(ros_log_dir, name)
        if name.endswith('.log') and os.path.isfile(src):
            shutil.copyfile(src, os.path.join(dest, name))
            n += 1
    return n


def group_members(pgid):
    """Pids of the live (not zombie) processes in process group `pgid` (from /proc)."""
    pids = []
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            with open('/proc/%s/stat' % entry) as f:
                stat = f.read()
        except OSError:
            continue  # gone meanwhile
        # pid (comm) state ppid pgrp ...: comm may hold spaces and parentheses.
        fields = stat[stat.rindex(')') + 2:].split()
        if len(fields) > 2 and int(fields[2]) == pgid and fields[0] != 'Z':
            pids.append(int(entry))
    return pids


def stop_process(proc, timeout=15.0, linger=5.0):
    """SIGINT to the process group of `proc` (started by us in a new session, its leader), then
    SIGKILL to the group after `timeout`. Processes of the group that outlive the leader (a node
    that ignored its roslaunch's shutdown) get `linger` seconds, then SIGKILL. Returns how many
    had to be killed so (0 when the group ended with its leader)."""
    if proc is None:
        return 0
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        except ProcessLookupError:
            pass
    deadline = time.monotonic() + linger
    left = group_members(proc.pid)
    while left and time.monotonic() < deadline:
        time.sleep(0.1)
        left = group_members(proc.pid)
    if left:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return len(left)


__all__ = ['RunMonitor', 'drive', 'completed', 'launch_stack', 'stop_process', 'group_members',
           'free_port', 'wait_for_master', 'kill_node']

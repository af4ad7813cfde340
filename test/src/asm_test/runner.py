"""Driving one run: send the goal, kill and restart nodes mid-run when asked, stop on an operator
request, then record. Used by `rosrun asm_test run_assembly` (which also starts the stack) and by
the rostests (where rostest starts it)."""
import os
import socket
import subprocess
import time

import rosgraph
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


def kill_node(name):
    """Shuts a node down through its XML-RPC API (`rosnode kill`); True when it answered."""
    return subprocess.call(['rosnode', 'kill', name], stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL) == 0


def _node_up(name):
    try:
        return rosgraph.Master('/run_assembly').lookupNode(name) is not None
    except Exception:  # noqa: BLE001 (not registered)
        return False


def drive(monitor, goal, timeout=300.0, time_limit=60.0, restart_executive_after=None,
          kill_planner_after=None, stop_on_operator=True, operator_allowance=0):
    """Runs one assembly with `monitor` (a RunMonitor whose system is up) and returns its record.

    `restart_executive_after=K`: once K components are installed, kill the executive (it must be
    respawned by its launch file) and send the goal again (the executive resumes from its
    progress file). `kill_planner_after=K`: once K are installed, kill planner_node (respawned).
    `stop_on_operator`: an operator request beyond the first `operator_allowance` (answered by
    someone else) ends the run (cancelled; recorded as such)."""
    wall0 = time.monotonic()
    deadline = wall0 + timeout
    monitor.send(time_limit=time_limit, ignore_progress=True)
    events = []
    pending = {'executive': restart_executive_after, 'planner': kill_planner_after}
    result = None
    stopped = None
    while time.monotonic() < deadline and not rospy.is_shutdown():
        def until():
            if stop_on_operator and len(monitor.operator_requests) > operator_allowance:
                return True
            n = monitor.installed_count()
            return any(k is not None and n >= k for k in pending.values())
        result = monitor.wait(deadline - time.monotonic(), until)
        if result is not None:
            break
        if stop_on_operator and len(monitor.operator_requests) > operator_allowance:
            stopped = 'operator request: ' + monitor.operator_requests[-1]['reason']
            monitor.client.cancel_all_goals()
            result = monitor.wait(10.0)
            break
        n = monitor.installed_count()
        if pending['planner'] is not None and n >= pending['planner']:
            pending['planner'] = None
            ok = kill_node('/planner_node')
            events.append({'time': rospy.get_time(), 'event': 'planner killed', 'ok': ok})
            monitor._say('killed planner_node (%d installed)' % n)
        if pending['executive'] is not None and n >= pending['executive']:
            pending['executive'] = None
            ok = kill_node('/executive')
            events.append({'time': rospy.get_time(), 'event': 'executive killed', 'ok': ok})
            monitor._say('killed the executive (%d installed); waiting for its respawn' % n)
            t = time.monotonic()
            while _node_up('/executive') and time.monotonic() - t < 10:
                time.sleep(0.1)
            monitor.wait_for_system(timeout=max(5.0, deadline - time.monotonic()))
            time.sleep(0.5)  # the respawned server's status topic connects after the server
            monitor.send(time_limit=time_limit, ignore_progress=False)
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


def stop_process(proc, timeout=15.0):
    """SIGINT to the process group of `proc` (started by us), then SIGKILL after `timeout`."""
    import signal
    if proc is None or proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass


__all__ = ['RunMonitor', 'drive', 'completed', 'launch_stack', 'stop_process', 'free_port',
           'wait_for_master', 'kill_node']

"""Goal files (the planner's YAML schema) seen from the outside: the components, their poses in
the `structure` frame, and the check that a simulated world (asm_msgs/SimState) built the goal."""
import math

import yaml

#: Install tolerances of the simulator (asm_sim/README.md: install_tolerance, install_yaw_tolerance).
POSITION_TOLERANCE = 0.03
YAW_TOLERANCE = 0.05

#: SimComponentState locations.
STORED, CARRIED, INSTALLED, MISPLACED, DROPPED = range(5)
LOCATION_NAMES = ['STORED', 'CARRIED', 'INSTALLED', 'MISPLACED', 'DROPPED']


class GoalError(Exception):
    """A goal file that cannot be read; the message names the file and the problem."""


def load_goal(path):
    """Reads a goal YAML file into a dict; raises GoalError naming the file."""
    try:
        with open(path) as f:
            goal = yaml.safe_load(f)
    except OSError as e:
        raise GoalError('%s: cannot read the goal file (%s)' % (path, e.strerror))
    except yaml.YAMLError as e:
        raise GoalError('%s: not YAML (%s)' % (path, e))
    if not isinstance(goal, dict) or 'structure' not in goal:
        raise GoalError('%s: not a goal file (no "structure")' % path)
    return goal


def structure_poses(goal):
    """{component id: (x, y, z, yaw, symmetry)} in the `structure` frame: nodes at their
    positions (quarter-turn symmetric), beams at the middle of their nodes along their axis
    (half-turn symmetric)."""
    s = goal['structure']
    nodes = {n['id']: n['position'] for n in s.get('nodes', [])}
    poses = {}
    for nid, p in nodes.items():
        poses[nid] = (p[0], p[1], p[2], 0.0, math.pi / 2)
    for b in s.get('beams', []):
        a, c = nodes[b['nodes'][0]], nodes[b['nodes'][1]]
        yaw = math.atan2(c[1] - a[1], c[0] - a[0])
        poses[b['id']] = ((a[0] + c[0]) / 2, (a[1] + c[1]) / 2, (a[2] + c[2]) / 2, yaw, math.pi)
    return poses


def footprints(goal):
    """{component id: (x, y, yaw, length, width)}: each component's footprint where it is
    installed, in the world (nodes node_size square, beams between their nodes' faces)."""
    s = goal['structure']
    place = goal.get('placement', {})
    px, py, pyaw = place.get('x', 0.0), place.get('y', 0.0), place.get('yaw', 0.0)
    node = s.get('node_size', [0.3, 0.3, 0.3])
    section = s.get('beam_section', [0.1, 0.1])
    nodes = {n['id']: n['position'] for n in s.get('nodes', [])}
    out = {}
    for cid, (x, y, _z, yaw, _sym) in structure_poses(goal).items():
        wx = px + x * math.cos(pyaw) - y * math.sin(pyaw)
        wy = py + x * math.sin(pyaw) + y * math.cos(pyaw)
        if cid in nodes:
            out[cid] = (wx, wy, pyaw, node[0], node[1])
        else:
            b = next(b for b in s['beams'] if b['id'] == cid)
            a, c = nodes[b['nodes'][0]], nodes[b['nodes'][1]]
            length = max(0.0, math.hypot(c[0] - a[0], c[1] - a[1]) - node[0])
            out[cid] = (wx, wy, pyaw + yaw, length, section[0])
    return out


def component_under(goal, x, y, radius):
    """The id of a component whose installed footprint the disc of `radius` round (x, y)
    overlaps (the first in id order), or None."""
    for cid, (cx, cy, yaw, length, width) in sorted(footprints(goal).items()):
        # The disc's centre in the footprint's frame, clamped to the rectangle.
        dx, dy = x - cx, y - cy
        u = dx * math.cos(yaw) + dy * math.sin(yaw)
        v = -dx * math.sin(yaw) + dy * math.cos(yaw)
        qu = max(-length / 2, min(length / 2, u))
        qv = max(-width / 2, min(width / 2, v))
        if math.hypot(u - qu, v - qv) < radius:
            return cid
    return None


def yaw_of(q):
    """Yaw of a geometry_msgs/Quaternion."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def _angle_mod(a, period):
    a = math.fmod(a, period)
    if a < 0:
        a += period
    return min(a, period - a)


def check_structure(goal, state):
    """Compares a SimState with the goal. Returns (ok, problems, lost): every goal component must
    be INSTALLED at its pose (in the simulator's current `structure` frame, which repositions
    move) within the install tolerances; `lost` lists components neither installed nor stored."""
    expected = structure_poses(goal)
    sx, sy, syaw = state.structure.x, state.structure.y, state.structure.theta
    c, s = math.cos(syaw), math.sin(syaw)
    by_id = {comp.id: comp for comp in state.components}
    problems = []
    lost = []
    for cid, (x, y, z, yaw, sym) in sorted(expected.items()):
        comp = by_id.get(cid)
        if comp is None:
            problems.append('%s: not in the simulated world' % cid)
            continue
        if comp.location not in (INSTALLED, STORED):
            lost.append(cid)
        if comp.location != INSTALLED:
            problems.append('%s: %s, not installed' % (cid, LOCATION_NAMES[comp.location]))
            continue
        wx, wy = sx + c * x - s * y, sy + s * x + c * y
        p = comp.pose.position
        d = math.sqrt((p.x - wx) ** 2 + (p.y - wy) ** 2 + (p.z - z) ** 2)
        dyaw = _angle_mod(yaw_of(comp.pose.orientation) - (yaw + syaw), sym)
        if d > POSITION_TOLERANCE or dyaw > YAW_TOLERANCE:
            problems.append('%s: %.3f m / %.3f rad from its goal pose' % (cid, d, dyaw))
    for comp in state.components:
        if comp.id not in expected:
            problems.append('%s: not a goal component' % comp.id)
    return not problems, problems, lost

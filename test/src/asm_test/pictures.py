"""SVG pictures of a run record (see monitor.RunMonitor.record): the run's top view (room,
storage, goal structure, the commanded Goto paths against the robot's true trace, where faults
fired, final component states) and a timeline of behaviours, steps, recoveries and faults."""
import math
import os

from asm_test import goal as goalcheck

OUTCOME_COLOURS = {'SUCCESS': '#2e9e44', None: '#999999'}
LEVEL_COLOURS = {'contingency': '#f0a020', 'repair': '#d05050', 'replan': '#8040c0',
                 'operator_requests': '#202020'}
LOCATION_COLOURS = {'STORED': '#bbbbbb', 'CARRIED': '#e0c020', 'INSTALLED': '#2e9e44',
                    'MISPLACED': '#ff8c00', 'DROPPED': '#d02020'}


def _esc(s):
    return str(s).replace('&', '&amp;').replace('<', '&lt;').replace('>', '&gt;')


class _Svg(object):
    def __init__(self, width, height):
        self.w, self.h = width, height
        self.items = []

    def add(self, s):
        self.items.append(s)

    def text(self, x, y, s, size=11, anchor='start', colour='#222'):
        self.add('<text x="%.1f" y="%.1f" font-size="%d" text-anchor="%s" fill="%s" '
                 'font-family="sans-serif">%s</text>' % (x, y, size, anchor, colour, _esc(s)))

    def write(self, path):
        with open(path, 'w') as f:
            f.write('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
                    'viewBox="0 0 %d %d">\n<rect width="100%%" height="100%%" fill="white"/>\n'
                    % (self.w, self.h, self.w, self.h))
            f.write('\n'.join(self.items))
            f.write('\n</svg>\n')


def _box(cx, cy, sx, sy, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2)):
        pts.append((cx + c * dx - s * dy, cy + s * dx + c * dy))
    return pts


def top_view(rec, goal, path):
    """The run's top view: commanded paths (dashed; red when the Goto failed), the true trace
    (solid), faults (red crosses), components coloured by their final location."""
    env = goal['environment']
    (x0, y0), (x1, y1) = env['bounds']['min'], env['bounds']['max']
    scale = min(900.0 / (x1 - x0), 900.0 / (y1 - y0))
    margin = 30
    legend_h = 90
    svg = _Svg(int((x1 - x0) * scale + 2 * margin), int((y1 - y0) * scale + 2 * margin + legend_h))

    def px(x, y):
        return margin + (x - x0) * scale, margin + (y1 - y) * scale

    def poly(pts, style, closed=True):
        s = ' '.join('%.1f,%.1f' % px(*p) for p in pts)
        svg.add('<%s points="%s" %s/>' % ('polygon' if closed else 'polyline', s, style))

    poly([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], 'fill="#fafafa" stroke="#333" stroke-width="2"')
    if 'storage' in env and 'area' in env['storage']:
        a = env['storage']['area']
        poly([(a['min'][0], a['min'][1]), (a['max'][0], a['min'][1]), (a['max'][0], a['max'][1]),
              (a['min'][0], a['max'][1])], 'fill="#eef3ff" stroke="none"')
    crane = goal.get('robots', {}).get('crane', {}).get('workspace')
    if crane:
        poly([(crane['min'][0], crane['min'][1]), (crane['max'][0], crane['min'][1]),
              (crane['max'][0], crane['max'][1]), (crane['min'][0], crane['max'][1])],
             'fill="none" stroke="#8080ff" stroke-dasharray="2,4"')
    for o in env.get('obstacles', []):
        poly(_box(o['center'][0], o['center'][1], o['size'][0], o['size'][1], o.get('yaw', 0)),
             'fill="#666" stroke="none"')
        svg.text(*px(o['center'][0], o['center'][1]), s=o['id'], size=9, anchor='middle',
                 colour='#fff')
    # The goal structure (outline at its placement).
    pl = goal.get('placement', {'x': 0, 'y': 0, 'yaw': 0})
    c, s = math.cos(pl.get('yaw', 0)), math.sin(pl.get('yaw', 0))
    ns = goal['structure'].get('node_size', [0.3, 0.3, 0.3])
    for cid, (x, y, _z, yaw, sym) in goalcheck.structure_poses(goal).items():
        wx, wy = pl['x'] + c * x - s * y, pl['y'] + s * x + c * y
        size = (ns[0], ns[1]) if sym < 3 else (1.0, 0.1)
        if sym > 3:  # beam: its length between the node faces
            size = (max(0.1, _beam_length(goal, cid) - ns[0]), goal['structure'].get(
                'beam_section', [0.1, 0.1])[0])
        poly(_box(wx, wy, size[0], size[1], yaw + pl.get('yaw', 0)),
             'fill="none" stroke="#2e9e44" stroke-dasharray="3,2"')
    # Final component states.
    for comp in rec.get('final_components', []):
        x, y = comp['pose']
        svg.add('<circle cx="%.1f" cy="%.1f" r="4" fill="%s" stroke="#333" stroke-width="0.5">'
                '<title>%s %s</title></circle>' % (px(x, y) + (
                    LOCATION_COLOURS.get(comp['location'], '#000'), comp['id'],
                    comp['location'])))
    # Planned (commanded) paths.
    for b in rec['behaviours']:
        if b['kind'] != 'goto' or len(b.get('waypoints', [])) < 2:
            continue
        ok = b['code'] == 'SUCCESS'
        poly([(w[0], w[1]) for w in b['waypoints']],
             'fill="none" stroke="%s" stroke-width="1.2" stroke-dasharray="6,4" opacity="0.8"'
             % ('#3060d0' if ok else '#d02020'), closed=False)
    # The true trace.
    tr = rec.get('trace', [])
    if len(tr) > 1:
        poly([(t[1], t[2]) for t in tr], 'fill="none" stroke="#111" stroke-width="1.5"',
             closed=False)
        sx, sy = px(tr[0][1], tr[0][2])
        svg.add('<circle cx="%.1f" cy="%.1f" r="5" fill="#111"/>' % (sx, sy))
    # Faults and failed behaviours.
    for f in rec.get('faults', []):
        if f.get('fired') and 'pose' in f:
            x, y = px(f['pose'][0], f['pose'][1])
            svg.add('<path d="M%.1f %.1f l10 10 m0 -10 l-10 10" stroke="#d02020" '
                    'stroke-width="3"/>' % (x - 5, y - 5))
            svg.text(x + 8, y - 6, '%s' % f['type'], size=10, colour='#d02020')
    for b in rec['behaviours']:
        if b['code'] not in (None, 'SUCCESS') and 'pose_start' in b:
            x, y = px(b.get('final_pose', b['pose_start'])[0], b.get('final_pose',
                                                                        b['pose_start'])[1])
            svg.add('<circle cx="%.1f" cy="%.1f" r="3" fill="none" stroke="#d02020">'
                    '<title>%s %s: %s</title></circle>' % (x, y, b['kind'], b['code'],
                                                           _esc(b['message'])))
    ly = svg.h - legend_h + 15
    svg.text(margin, ly, '%s: %s' % (rec.get('scenario', ''), _result_text(rec)), size=12)
    svg.text(margin, ly + 18, 'solid black: true trace of the robot; dashed blue: commanded '
             'Goto paths (red: the Goto failed); red X: fault fired; dashed green: goal', size=10)
    svg.text(margin, ly + 34, 'dots: final components (grey stored, green installed, yellow '
             'carried, orange misplaced, red dropped); light blue: storage; blue dots: crane',
             size=10)
    svg.write(path)
    return path


def _beam_length(goal, cid):
    s = goal['structure']
    nodes = {n['id']: n['position'] for n in s.get('nodes', [])}
    for b in s.get('beams', []):
        if b['id'] == cid:
            a, c = nodes[b['nodes'][0]], nodes[b['nodes'][1]]
            return math.hypot(c[0] - a[0], c[1] - a[1])
    return 1.0


def _result_text(rec):
    r = rec.get('result')
    if r is None:
        return 'no result (timeout)'
    return '%s%s' % (r['name'], '' if rec.get('structure_ok') else ' (structure differs)')


def timeline(rec, path):
    """Rows: steps (the task tree's AssembleComponent / setup tasks), each behaviour kind (bars
    coloured by outcome), recoveries by level; faults as red vertical lines."""
    rows = ['steps', 'goto', 'align', 'manipulate', 'brace', 'reposition', 'recoveries']
    t_end = max([rec.get('sim_time', 0.0)] + [b['end'] or b['start'] for b in rec['behaviours']]
                + [1.0])
    left, right, top, row_h = 110, 20, 40, 34
    width = 1200
    svg = _Svg(width, top + row_h * len(rows) + 70)
    scale = (width - left - right) / t_end

    def tx(t):
        return left + t * scale

    for i, r in enumerate(rows):
        y = top + i * row_h
        svg.add('<rect x="%d" y="%d" width="%d" height="%d" fill="%s"/>'
                % (left, y, width - left - right, row_h - 4, '#f4f4f4' if i % 2 else '#fbfbfb'))
        svg.text(8, y + row_h / 2 + 3, r, size=12)
    step = 10 ** math.floor(math.log10(max(t_end / 8, 1e-3)))
    t = 0.0
    while t <= t_end:
        svg.add('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>'
                % (tx(t), top, tx(t), top + row_h * len(rows)))
        svg.text(tx(t), top + row_h * len(rows) + 14, '%g s' % t, size=9, anchor='middle')
        t += step * (2 if t_end / step > 16 else 1)
    for b in rec['behaviours']:
        i = rows.index(b['kind'])
        y = top + i * row_h + 4
        end = b['end'] if b['end'] is not None else t_end
        colour = OUTCOME_COLOURS.get(b['code'], '#d02020')
        label = b.get('operation', '') or b.get('component', '')
        svg.add('<rect x="%.1f" y="%d" width="%.1f" height="%d" fill="%s"><title>%s %s %s: '
                '%s</title></rect>' % (tx(b['start']), y, max(1.0, (end - b['start']) * scale),
                                       row_h - 12, colour, b['kind'], _esc(label), b['code'],
                                       _esc(b['message'])))
    # Steps: from RUNNING to SUCCEEDED / FAILED / HALTED.
    open_steps = {}
    y = top + 4
    for e in rec.get('step_events', []):
        key = (e['plan'], e['index'])
        if e['state'] == 'RUNNING':
            open_steps[key] = e
        elif key in open_steps:
            s = open_steps.pop(key)
            colour = '#5080d0' if e['state'] == 'SUCCEEDED' else '#d02020'
            if s['name'] != 'AssembleComponent':
                colour = '#a070d0' if e['state'] == 'SUCCEEDED' else '#d02020'
            label = s['params'].split(':')[1].split('(')[0].strip() if ':' in s['params'] else \
                s['name']
            svg.add('<rect x="%.1f" y="%d" width="%.1f" height="%d" fill="%s" stroke="#fff">'
                    '<title>%s %s: %s</title></rect>' % (
                        tx(s['time']), y, max(1.0, (e['time'] - s['time']) * scale),
                        row_h - 12, colour, s['name'], _esc(s['params']), e['state']))
            if (e['time'] - s['time']) * scale > 30:
                svg.text(tx(s['time']) + 2, y + row_h - 18, label[:12], size=9, colour='#fff')
    y = top + rows.index('recoveries') * row_h + row_h / 2
    for e in rec.get('recovery_events', []):
        if e['level'].endswith('succeeded'):
            continue
        svg.add('<circle cx="%.1f" cy="%.1f" r="5" fill="%s"><title>%s: %s</title></circle>'
                % (tx(e['time']), y, LEVEL_COLOURS[e['level']], e['level'], _esc(e['failure'])))
    for f in rec.get('faults', []):
        if f.get('fired'):
            x = tx(f['fire_time'])
            svg.add('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#d02020" '
                    'stroke-width="1.5" stroke-dasharray="4,2"/>'
                    % (x, top - 6, x, top + row_h * len(rows)))
            svg.text(x + 2, top - 8, f['type'], size=9, colour='#d02020')
    ly = top + row_h * len(rows) + 36
    svg.text(left, ly, '%s: %s; %.1f s simulated, %.1f s wall' % (
        rec.get('scenario', ''), _result_text(rec), rec.get('sim_time', 0), rec['wall_time']),
        size=12)
    svg.text(left, ly + 18, 'bars: green succeeded, red failed; steps blue (setup tasks purple); '
             'recoveries: orange retry, red repair, purple re-plan, black operator; red lines: '
             'faults', size=10)
    svg.write(path)
    return path


def write_run_pictures(rec, goal, directory):
    """Writes run.svg and timeline.svg into `directory`; returns their paths."""
    return [top_view(rec, goal, os.path.join(directory, 'run.svg')),
            timeline(rec, os.path.join(directory, 'timeline.svg'))]

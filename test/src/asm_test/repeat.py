"""Whether two run records describe the same run: what the simulator and the executive did,
step for step, with times counted from the first behaviour (the assembly goal itself arrives
at a wall-clock moment). Sampled quantities of the record (the trace, the poses the monitor
read when a fault fired, the ends it saw, the times at which it saw a recovery counted in the
task tree, whose messages it may drop) are left out: they are the monitor's, not the run's."""
import re

_GOAL_NUMBER = re.compile(r'-(\d+)-[0-9.]+$')


def _goal_order(b):
    m = _GOAL_NUMBER.search(b.get('goal_id', ''))
    return (b['start'], int(m.group(1)) if m else 0)


def signature(rec):
    """The run's facts in a comparable form: behaviours in the order they were sent (kind,
    start, code, message, component), faults (type, when they fired, what they did), recovery
    events in order (level and failure), the final components and the result."""
    behaviours = sorted(rec.get('behaviours', []), key=_goal_order)
    t0 = behaviours[0]['start'] if behaviours else 0.0

    def t(v):
        return round(v - t0, 4)

    return {
        'behaviours': [(b['kind'], t(b['start']), b['code'], b['message'], b.get('component'))
                       for b in behaviours],
        'faults': [(f['id'], f['type'], f['fired'], f['applied'], f['expired'], f.get('effect'),
                    t(f['fire_time']) if f.get('fired') else None)
                   for f in rec.get('faults', [])],
        'recovery_events': [(e['level'], e['failure']) for e in rec.get('recovery_events', [])],
        'final_components': [(c['id'], c['location'], [round(v, 4) for v in c['pose']])
                             for c in rec.get('final_components', [])],
        'result': (rec.get('result') or {}).get('name'),
    }


def differences(a, b, limit=5):
    """Where records `a` and `b` part (at most `limit` lines; [] when they describe the same
    run)."""
    sa, sb = signature(a), signature(b)
    out = []
    for key in sa:
        x, y = sa[key], sb[key]
        if x == y:
            continue
        if isinstance(x, list):
            for i in range(max(len(x), len(y))):
                xi = x[i] if i < len(x) else '(none)'
                yi = y[i] if i < len(y) else '(none)'
                if xi != yi:
                    out.append('%s[%d]: %s | %s' % (key, i, xi, yi))
                    break
            if len(x) != len(y):
                out.append('%s: %d | %d entries' % (key, len(x), len(y)))
        else:
            out.append('%s: %s | %s' % (key, x, y))
        if len(out) >= limit:
            break
    return out[:limit]

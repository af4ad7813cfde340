"""What a run record (RunMonitor's dict, run_assembly --log) says about the world at a moment of
the run, for the campaign's after-the-fact classification of its boxes."""


def stored_state(rec, t):
    """(installed, away) at simulated time t: the components installed, and those out of their
    slots and not installed (grasped and not put back in their slots by a ReturnComponent's
    PLACE since: carried or dropped). Only manipulations that succeeded and ended by t count."""
    installed, away = set(), set()
    done = [b for b in rec.get('behaviours', [])
            if b.get('kind') == 'manipulate' and b.get('code') == 'SUCCESS' and
            b.get('end') is not None and b['end'] <= t]
    for b in sorted(done, key=lambda b: b['end']):
        c, op = b.get('component'), b.get('operation')
        if op == 'INSTALL':
            installed.add(c)
            away.discard(c)
        elif op == 'GRASP':
            away.add(c)
        elif op == 'PLACE':
            away.discard(c)
    return installed, away

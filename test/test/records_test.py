#!/usr/bin/env python3
"""asm_test.records.stored_state, which the campaign's box check asks what stood in storage
when a box fell: a component grasped and put back in its slot (a ReturnComponent) is in storage
again; one still held, or dropped, is away; an installed one is installed."""
import unittest

import rostest

from asm_test import records


def manipulation(component, operation, end, code='SUCCESS'):
    return {'kind': 'manipulate', 'component': component, 'operation': operation,
            'code': code, 'start': end - 1.0, 'end': end}


class StoredState(unittest.TestCase):

    def test_returned_component_is_stored_again(self):
        rec = {'behaviours': [
            manipulation('n2_0', 'GRASP', 10.0), manipulation('n2_0', 'INSTALL', 20.0),
            manipulation('by2_0', 'GRASP', 30.0, code='GRASP_FAILED'),
            manipulation('by2_0', 'GRASP', 35.0),
            manipulation('by2_0', 'PLACE', 50.0),
            manipulation('bx1_0', 'GRASP', 60.0),
            {'kind': 'goto', 'component': 'bx1_0', 'code': 'SUCCESS', 'start': 61.0, 'end': 70.0},
        ]}
        self.assertEqual(records.stored_state(rec, 5.0), (set(), set()))
        self.assertEqual(records.stored_state(rec, 40.0), ({'n2_0'}, {'by2_0'}))
        self.assertEqual(records.stored_state(rec, 55.0), ({'n2_0'}, set()))
        self.assertEqual(records.stored_state(rec, 80.0), ({'n2_0'}, {'bx1_0'}))

    def test_unfinished_and_failed_manipulations_do_not_count(self):
        rec = {'behaviours': [
            manipulation('n0_0', 'GRASP', 10.0),
            {'kind': 'manipulate', 'component': 'n0_0', 'operation': 'INSTALL',
             'code': None, 'start': 20.0, 'end': None},
            manipulation('n1_0', 'GRASP', 30.0, code='GRASP_FAILED'),
        ]}
        self.assertEqual(records.stored_state(rec, 100.0), (set(), {'n0_0'}))

    def test_order_is_by_end_time(self):
        rec = {'behaviours': [manipulation('n0_0', 'PLACE', 20.0),
                              manipulation('n0_0', 'GRASP', 10.0)]}
        self.assertEqual(records.stored_state(rec, 30.0), (set(), set()))


if __name__ == '__main__':
    rostest.rosrun('asm_test', 'records', StoredState)

#!/usr/bin/python3
"""dynamic_reconfigure of elevation_mapper_node: the server starts from the parameter server
(thresholds) and the chain in force (filter parameters); a threshold change re-publishes
traversability from the same sweep (its stamp, no new cloud: the test sends one) with the cells it
changes; a filter change does the same; bad values are refused and the old configuration stays.
(~reload_config's re-run on the same path: elevation_mapper.test.)"""
import array
import math
import struct
import unittest

import dynamic_reconfigure.client
import genpy
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from wait_for import wait_for

BOX_M = 0.08  # above the shipped max_step_m (0.05), below the tuned one (0.10)
BOUND_S = 60.0  # guards against a hang only
NODE = 'elevation_mapper'


class Cloud(genpy.Message):
    """A sensor_msgs/PointCloud2 serialized by hand: Debian's ROS has no Python sensor_msgs
    installed here (python3-sensor-msgs is not in scripts/setup)."""
    __slots__ = ['stamp', 'data']
    _type = 'sensor_msgs/PointCloud2'
    _md5sum = '1158d486dd51d683ce2f1be655c3c181'
    _full_text = ''
    _has_header = False

    def __init__(self, stamp, points):
        self.stamp = stamp
        self.data = points

    def serialize(self, buff):
        def string(s):
            return struct.pack('<I', len(s)) + s.encode()
        n = len(self.data) // 3
        out = struct.pack('<III', 0, self.stamp.secs, self.stamp.nsecs) + string('odom')
        out += struct.pack('<III', 1, n, 3)  # height, width, fields
        for k, name in enumerate('xyz'):
            out += string(name) + struct.pack('<IBI', 4 * k, 7, 1)  # offset, FLOAT32, count
        out += struct.pack('<BII', 0, 12, 12 * n)  # little endian, point_step, row_step
        payload = self.data.tobytes()
        buff.write(out + struct.pack('<I', len(payload)) + payload + struct.pack('<B', 1))  # is_dense


def box_cloud(stamp):
    """Floor over [0.5, 2.5] x [-1, 1] every 5 mm, a box of BOX_M over [1.3, 1.7] x [-0.2, 0.2]."""
    pts = array.array('f')
    for i in range(400):
        x = 0.5025 + 0.005 * i
        for j in range(400):
            y = -0.9975 + 0.005 * j
            pts.extend((x, y, BOX_M if 1.3 < x < 1.7 and -0.2 < y < 0.2 else 0.0))
    return Cloud(stamp, pts)


def cell(g, x, y):
    cx = int(math.floor((x - g.info.origin.position.x) / g.info.resolution))
    cy = int(math.floor((y - g.info.origin.position.y) / g.info.resolution))
    return g.data[cy * g.info.width + cx]


def chain_param(filter_name, key):
    for f in rospy.get_param(NODE + '/elevation_filters'):
        if f['name'] == filter_name:
            return f.get('params', {}).get(key)
    return None


class Reconfigure(unittest.TestCase):
    def test_thresholds_and_filters_rerun_the_last_sweep(self):
        rospy.init_node('elevation_reconfigure_test')
        grids = []
        rospy.Subscriber('traversability', OccupancyGrid, grids.append, queue_size=20)
        clouds = rospy.Publisher('sweep_cloud', Cloud, queue_size=1)
        client = dynamic_reconfigure.client.Client(NODE, timeout=BOUND_S)
        start = client.get_configuration(timeout=BOUND_S)
        # The server's initial values: the vehicle file's thresholds, the chain's filter values.
        self.assertAlmostEqual(start['max_step_m'], 0.05)
        self.assertAlmostEqual(start['ceiling_window_m'], 0.15)
        self.assertAlmostEqual(start['along_lines_max_gap_m'], 0.04)  # the cfg's default is 0.15
        self.assertEqual(start['cas_min_count'], 3)

        wait_for(lambda: clouds.get_num_connections() > 0, 'the mapper does not subscribe sweep_cloud',
                 BOUND_S)
        sweep = box_cloud(rospy.Time.now())
        clouds.publish(sweep)  # the only sweep of this test
        wait_for(lambda: grids, 'no traversability for the sweep', BOUND_S)
        first = grids[-1]
        self.assertEqual(first.header.stamp, sweep.stamp)
        self.assertEqual(cell(first, 1.5, 0.0), 100)  # the box's top: a plateau above the step
        self.assertEqual(cell(first, 1.4, 0.0), 100)
        self.assertEqual(cell(first, 1.302, 0.0), 100)  # the rim: a step above max_step_m
        self.assertEqual(cell(first, 2.2, 0.6), 0)    # floor

        def rerun(changes):
            before = len(grids)
            answer = client.update_configuration(changes)
            for key, value in changes.items():
                self.assertEqual(answer[key], value)
            wait_for(lambda: len(grids) > before, 'no traversability after reconfiguring %s' % changes,
                     BOUND_S)
            g = grids[-1]
            self.assertEqual(g.header.stamp, sweep.stamp, 'not the same sweep')
            self.assertEqual(g.info.map_load_time, sweep.stamp)
            return g

        # A higher step threshold makes the box climbable: its top is no longer lethal, and its rim
        # becomes a climbable step's edge (issue 23's rule: costly, not lethal); the floor stays free.
        tuned = rerun({'max_step_m': 0.10})
        self.assertLess(cell(tuned, 1.5, 0.0), 100)
        self.assertLess(cell(tuned, 1.4, 0.0), 100)
        self.assertLess(cell(tuned, 1.302, 0.0), 100)
        self.assertGreater(cell(tuned, 1.302, 0.0), 50)
        self.assertEqual(cell(tuned, 2.2, 0.6), 0)
        self.assertAlmostEqual(rospy.get_param(NODE + '/max_step_m'), 0.10)

        # Bad values, one core check each (no clamping by dynamic_reconfigure): refused, the
        # configuration in force stays and is what the server reports and stores.
        for bad, key, kept in (({'max_step_m': -0.01}, 'max_step_m', 0.10),
                               ({'spikes_ratio': 5.0}, 'spikes_ratio', 0.5),
                               ({'bounded_cost': 100}, 'bounded_cost', 30)):
            answer = client.update_configuration(bad)
            self.assertAlmostEqual(answer[key], kept, msg='%s not refused' % bad)
            self.assertAlmostEqual(client.get_configuration(timeout=BOUND_S)[key], kept)
            self.assertAlmostEqual(rospy.get_param(NODE + '/' + key), kept)
        self.assertAlmostEqual(chain_param('spikes', 'ratio'), 0.5)

        # A filter parameter: the chain is rebuilt, the sweep re-run under the step threshold
        # still in force, the chain on the parameter server follows.
        filtered = rerun({'gaps_max_gap_m': 0.10})
        self.assertLess(cell(filtered, 1.5, 0.0), 100)
        self.assertAlmostEqual(chain_param('gaps', 'max_gap_m'), 0.10)



if __name__ == '__main__':
    rostest.rosrun('rover_turn_assist', 'elevation_reconfigure', Reconfigure)

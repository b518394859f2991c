#!/usr/bin/python3
"""dynamic_reconfigure of ackermann_path_customiser_node: the server starts from the parameter
server; a method change re-plans the last goal (no new goal sent) and publishes its preview; a bad
method or cusp penalty is refused and the old configuration stays in force; a cusp penalty
change re-plans too."""
import math
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid

from rover_turn_assist.msg import Maneuver
from wait_for import wait_for

RES = 0.05
SIZE = 160  # cells: 8 m x 8 m of free ground around the rover at the origin
BOUND_S = 90.0  # guards against a hang only
NODE = 'customiser'
GOAL = (1.5, 0.4)


def free_grid():
    msg = OccupancyGrid()
    msg.header.frame_id = 'odom'
    msg.header.stamp = rospy.Time.now()
    msg.info.resolution = RES
    msg.info.width = msg.info.height = SIZE
    msg.info.origin.position.x = msg.info.origin.position.y = -4.0
    msg.info.origin.orientation.w = 1.0
    msg.data = [0] * (SIZE * SIZE)
    return msg


class Reconfigure(unittest.TestCase):
    def test_method_and_cusp_penalty_replan_the_last_goal(self):
        rospy.init_node('customiser_reconfigure_test')
        previews = []
        rospy.Subscriber('maneuver_preview', Maneuver, previews.append, queue_size=20)
        grid_pub = rospy.Publisher('traversability', OccupancyGrid, queue_size=1, latch=True)
        goal_pub = rospy.Publisher('move_base_simple/goal', PoseStamped, queue_size=1)
        grid_pub.publish(free_grid())
        client = dynamic_reconfigure.client.Client(NODE, timeout=BOUND_S)
        start = client.get_configuration(timeout=BOUND_S)
        self.assertEqual(start['default_method'], 'seven_atomic')  # from the .test file
        self.assertAlmostEqual(start['cusp_penalty_m'], 1.0)       # from the vehicle file

        wait_for(lambda: goal_pub.get_num_connections() > 0, 'nobody subscribes the goal topic', BOUND_S)
        g = PoseStamped()
        g.header.frame_id = 'map'
        g.header.stamp = rospy.Time.now()
        g.pose.position.x, g.pose.position.y = GOAL
        g.pose.orientation.w = 1.0
        goal_pub.publish(g)  # the only goal of this test
        wait_for(lambda: previews, 'no preview for the goal', BOUND_S)
        self.assertEqual(previews[-1].method, 'seven_atomic')

        def replan(changes):
            before = previews[-1].id
            answer = client.update_configuration(changes)
            for key, value in changes.items():
                self.assertEqual(answer[key], value)
            wait_for(lambda: previews[-1].id > before, 'no new preview after reconfiguring %s' % changes,
                     BOUND_S)
            p = previews[-1]
            self.assertEqual(p.id, before + 1)
            self.assertAlmostEqual(p.goal.x, GOAL[0], places=6)  # the same goal, re-planned
            self.assertAlmostEqual(p.goal.y, GOAL[1], places=6)
            return p

        self.assertEqual(replan({'default_method': 'reeds_shepp'}).method, 'reeds_shepp')

        # Refused: the method is checked as at start-up, the penalty by the vehicle limits.
        for bad, key, kept in (({'default_method': 'bogus'}, 'default_method', 'reeds_shepp'),
                               ({'cusp_penalty_m': -1.0}, 'cusp_penalty_m', 1.0)):
            answer = client.update_configuration(bad)
            self.assertEqual(answer[key], kept, '%s not refused' % bad)
            self.assertEqual(client.get_configuration(timeout=BOUND_S)[key], kept)
            self.assertEqual(rospy.get_param(NODE + '/' + key), kept)

        # A good change afterwards re-plans once (the refusals planned nothing) with the method
        # still in force.
        p = replan({'cusp_penalty_m': 3.0})
        self.assertEqual(p.method, 'reeds_shepp')
        self.assertTrue(math.isfinite(p.metrics.length_m) and p.metrics.length_m > 0.0)


if __name__ == '__main__':
    rostest.rosrun('rover_turn_assist', 'customiser_reconfigure', Reconfigure)

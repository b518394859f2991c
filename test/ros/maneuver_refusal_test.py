#!/usr/bin/python3
"""Every goal gets an answer: ackermann_path_customiser_node refuses a goal on unknown ground, in an
obstacle and one no passage leads to, each with its code, the part that refused and a reason in
plain words, withdraws the previous preview and marks the goal in red; operator_script fails at
once with that reason. With ~operator_ns the test stands behind the delay relay (operator.launch
delay_s:=5): goals go up through it and every answer comes back through it."""
import math
import subprocess
import sys
import unittest

import roslib.packages
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path

from rover_turn_assist.msg import Maneuver, ManeuverRefusal
from rover_turn_assist.srv import PlanManeuverResponse as Codes
from wait_for import wait_for

RES = 0.05
ORIGIN = (-2.0, -4.0)
SIZE = 160  # cells: 8 m x 8 m
BOUND_S = 90.0  # guards against a hang only; what is checked is the answer


def fill(data, x0, x1, y0, y1, value):
    """Sets the cells whose centres lie in [x0, x1) x [y0, y1) [m]."""
    def idx(v, o):
        return int(round((v - o) / RES))
    for cy in range(idx(y0, ORIGIN[1]), idx(y1, ORIGIN[1])):
        for cx in range(idx(x0, ORIGIN[0]), idx(x1, ORIGIN[0])):
            data[cy * SIZE + cx] = value


def test_grid():
    """Free ground around the rover (at the origin), never seen beyond x = 3 m, an obstacle block
    and a free room walled in on every side."""
    g = [0] * (SIZE * SIZE)
    fill(g, 3.0, 6.0, -4.0, 4.0, -1)
    fill(g, 1.0, 2.6, 1.2, 2.8, 100)
    fill(g, -0.8, 2.4, -3.8, -1.2, 100)
    fill(g, -0.6, 2.2, -3.6, -1.4, 0)
    msg = OccupancyGrid()
    msg.header.frame_id = 'odom'
    msg.header.stamp = rospy.Time.now()
    msg.info.resolution = RES
    msg.info.width = SIZE
    msg.info.height = SIZE
    msg.info.origin.position.x, msg.info.origin.position.y = ORIGIN
    msg.info.origin.orientation.w = 1.0
    msg.data = g
    return msg


def goal(x, y, yaw):
    g = PoseStamped()
    g.header.frame_id = 'map'
    g.header.stamp = rospy.Time.now()
    g.pose.position.x, g.pose.position.y = x, y
    g.pose.orientation.z, g.pose.orientation.w = math.sin(yaw / 2.0), math.cos(yaw / 2.0)
    return g


class Refusals(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('maneuver_refusal_test')
        cls.ns = rospy.get_param('~operator_ns', '')
        cls.refusals, cls.previews, cls.markers, cls.paths = [], [], [], []
        # The rover side publishes the map; the operator side sees only what crossed the link.
        cls.grid_pub = rospy.Publisher('/traversability', OccupancyGrid, queue_size=1, latch=True)
        cls.goal_pub = rospy.Publisher(cls.topic('move_base_simple/goal'), PoseStamped, queue_size=5)
        rospy.Subscriber(cls.topic('maneuver_refusal'), ManeuverRefusal, cls.refusals.append)
        rospy.Subscriber(cls.topic('maneuver_preview'), Maneuver, cls.previews.append)
        # Debian ships no Python visualization_msgs: the marker arrays are read as their serialized
        # bytes, in which every namespace and text appears verbatim.
        rospy.Subscriber(cls.topic('maneuver_markers'), rospy.AnyMsg, lambda m: cls.markers.append(bytes(m._buff)))
        rospy.Subscriber(cls.topic('ackermann_path'), Path, cls.paths.append)
        cls.grid_pub.publish(test_grid())
        cls.wait(lambda: cls.goal_pub.get_num_connections() > 0, 'nobody subscribes the goal topic')

    @classmethod
    def topic(cls, name):
        return '/' + cls.ns + '/' + name if cls.ns else '/' + name

    @staticmethod
    def wait(pred, what):
        wait_for(pred, what, BOUND_S)

    def answer(self, g):
        """Sends the goal; returns ('preview', Maneuver) or ('refusal', ManeuverRefusal)."""
        previews = len(self.previews)
        self.goal_pub.publish(g)
        mine = lambda: [r for r in self.refusals if r.goal.header.stamp == g.header.stamp]
        self.wait(lambda: mine() or len(self.previews) > previews, 'no answer to the goal')
        return ('refusal', mine()[0]) if mine() else ('preview', self.previews[-1])

    def expect_refusal(self, g, code, part, words):
        kind, r = self.answer(g)
        self.assertEqual(kind, 'refusal', 'a preview for a goal that should be refused')
        self.assertEqual(r.error_code, code, r.reason + ' / ' + r.detail)
        self.assertEqual(r.refused_by, part, r.reason)
        self.assertIn(words, r.reason)
        self.assertEqual(r.goal.pose.position.x, g.pose.position.x)
        self.assertTrue(math.isfinite(r.planning_time_s) and r.planning_time_s > 0.0)
        # The marker at the goal says why (its red is checked on screen by rviz_goal_refusal.test);
        # nothing of an earlier preview is left in the same array.
        # (The marker breaks the reason into lines: compare without spaces and line breaks.)
        flat = lambda b: b.replace(b' ', b'').replace(b'\n', b'')
        text = flat(('refused: ' + r.reason).encode())
        self.wait(lambda: any(text in flat(a) for a in self.markers), 'no refusal marker with the reason')
        array = [a for a in self.markers if text in flat(a)][-1]
        self.assertIn(b'refusal_footprint', array)
        for preview_ns in (b'path_forward', b'path_reverse', b'footprint_goal', b'footprints', b'summary'):
            self.assertNotIn(preview_ns, array)
        return r

    def test_1_preview_then_unknown_ground_withdraws_it(self):
        kind, m = self.answer(goal(1.5, 0.0, 0.0))
        self.assertEqual(kind, 'preview')
        self.wait(lambda: self.paths and self.paths[-1].poses, 'no ackermann_path of the preview')
        self.expect_refusal(goal(4.5, 0.0, 0.0), Codes.GOAL_UNKNOWN, ManeuverRefusal.GOAL_FOOTPRINT,
                            'not seen yet: request a sweep')
        self.wait(lambda: not self.paths[-1].poses, 'the previous preview\'s path is still shown')

    def test_2_obstacle(self):
        self.expect_refusal(goal(1.8, 2.0, 0.0), Codes.GOAL_IN_OBSTACLE, ManeuverRefusal.GOAL_FOOTPRINT, 'obstacle')

    def test_3_walled_in_room_is_unreachable(self):
        r = self.expect_refusal(goal(0.8, -2.5, 0.0), Codes.NO_PATH, ManeuverRefusal.HOLONOMIC_PLANNER,
                                'no drivable way')
        self.assertIn('plan_holonomic', r.detail)

    def test_4_operator_script_fails_with_the_reason(self):
        script = roslib.packages.find_node('rover_turn_assist', 'operator_script')[0]
        args = [script, '--no-sweep', '--no-execute', '--goal', '4.5,0,0', '--stage-timeout-s', '600',
                '__name:=refused_script']
        if self.ns:
            args.append('__ns:=/' + self.ns)
        # The 600 s stage timeout shows that the failure came from the refusal, not from waiting.
        result = subprocess.run(args, capture_output=True, text=True, timeout=BOUND_S)
        self.assertNotEqual(result.returncode, 0, result.stdout)
        self.assertIn('goal refused by goal_footprint (GOAL_UNKNOWN): goal is on ground the rover has not seen yet',
                      result.stdout)


if __name__ == '__main__':
    rostest.rosrun('rover_turn_assist', 'maneuver_refusal', Refusals, sys.argv)

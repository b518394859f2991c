#!/usr/bin/python3
"""cell_decomposition_planner_node refuses bad parameters with one fatal line and a non-zero exit."""
import subprocess
import unittest

import roslib.packages
import rosunit


def run_node(name, *args):
    # As roslaunch finds it (this workspace first); rosrun would also search nested workspaces.
    node = roslib.packages.find_node('rover_turn_assist', 'cell_decomposition_planner_node')[0]
    # A fresh node name per case: private parameters stay on the master after a node exits.
    return subprocess.run([node, '__name:=' + name] + list(args), capture_output=True, text=True, timeout=30)


class BadConfig(unittest.TestCase):
    def expect_refused(self, needle, *args):
        result = run_node('bad_planner_' + self.id().split('.')[-1], *args)
        self.assertNotEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn(needle, result.stdout + result.stderr)

    def test_negative_margin(self):
        self.expect_refused('radius_margin_m', '_radius_margin_m:=-0.1')

    def test_threshold_out_of_range(self):
        self.expect_refused('lethal_threshold', '_lethal_threshold:=0')

    def test_unknown_key(self):
        self.expect_refused('unknown parameter', '_robot_radius_m:=0.3')

    def test_missing_robot_description(self):
        self.expect_refused('robot_description', 'robot_description:=/no_such_param')


if __name__ == '__main__':
    rosunit.unitrun('rover_turn_assist', 'planner_bad_config', BadConfig)

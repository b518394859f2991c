#!/usr/bin/python3
"""urg_tilt_scan_node refuses bad parameters with one fatal line and a non-zero exit, before it
touches the port (the port given does not exist, so a node that got that far would keep retrying
and be killed by the timeout)."""
import subprocess
import unittest

import roslib.packages
import rosunit


def run_node(name, *args):
    node = roslib.packages.find_node('rover_turn_assist', 'urg_tilt_scan_node')[0]
    # A fresh node name per case: private parameters stay on the master after a node exits.
    return subprocess.run([node, '__name:=' + name, '_port:=/tmp/rta_no_such_urg'] + list(args),
                          capture_output=True, text=True, timeout=30)


class BadConfig(unittest.TestCase):
    def expect_refused(self, needle, *args):
        result = run_node('bad_urg_' + self.id().split('.')[-1], *args)
        output = result.stdout + result.stderr
        self.assertEqual(result.returncode, 1, output)
        self.assertIn(needle, output)
        self.assertEqual(output.count('FATAL'), 1, output)

    def test_cluster_out_of_range(self):
        self.expect_refused('~cluster', '_cluster:=0')

    def test_unsupported_baud(self):
        self.expect_refused('~baud', '_baud:=38400')

    def test_angles_reversed(self):
        self.expect_refused('~angle_min', '_angle_min:=1.0', '_angle_max:=-1.0')

    def test_wrong_type(self):
        self.expect_refused('wrong type', '_range_gain:=fast')

    def test_gain_out_of_range(self):
        self.expect_refused('~range_gain', '_range_gain:=0.1')

    def test_tilt_beyond_urdf_limits(self):
        self.expect_refused('tilt_joint limits', '_tilt/enabled:=true', '_tilt/max_angle:=1.5')

    def test_tilt_step_not_positive(self):
        self.expect_refused('~tilt/step', '_tilt/enabled:=true', '_tilt/step:=0.0')

    def test_tilt_mode_unknown(self):
        self.expect_refused('stop_and_scan or continuous', '_tilt/enabled:=true', '_tilt/mode:=nodding')

    def test_tilt_rate_not_positive(self):
        self.expect_refused('~tilt/rate_rad_s', '_tilt/enabled:=true', '_tilt/mode:=continuous',
                            '_tilt/rate_rad_s:=-0.1')

    def test_spacing_finer_than_the_rate_delivers(self):
        # 0.1 rad/s at 10 scans/s puts lines 0.01 rad apart: 0.005 rad cannot be delivered.
        self.expect_refused('finer than the sensor delivers', '_tilt/enabled:=true', '_tilt/mode:=continuous',
                            '_tilt/rate_rad_s:=0.1', '_tilt/step:=0.005')


if __name__ == '__main__':
    rosunit.unitrun('rover_turn_assist', 'urg_bad_config', BadConfig)

#!/usr/bin/python3
"""elevation_mapper_node, ackermann_path_customiser_node and c167_bridge_node refuse a bad parameter
with exactly one FATAL line naming it and exit 1 (the FATAL is lost if rosconsole shuts down
before main's catch prints it)."""
import subprocess
import unittest

import roslib.packages
import rosunit


def run_node(executable, name, *args):
    # As roslaunch finds it (this workspace first).
    node = roslib.packages.find_node('rover_turn_assist', executable)[0]
    # A fresh node name per case: private parameters stay on the master after a node exits.
    return subprocess.run([node, '__name:=' + name] + list(args), capture_output=True, text=True, timeout=30)


class BadConfig(unittest.TestCase):
    def expect_refused(self, executable, needle, *args):
        result = run_node(executable, 'bad_' + self.id().split('.')[-1], *args)
        output = result.stdout + result.stderr
        self.assertEqual(result.returncode, 1, output)
        self.assertEqual(output.count('FATAL'), 1, output)
        self.assertIn(needle, output)

    def test_elevation_mapper_mesh_stride(self):
        self.expect_refused('elevation_mapper_node', '~mesh_cell_stride', '_mesh_cell_stride:=0')

    def test_elevation_mapper_tf_cache(self):
        self.expect_refused('elevation_mapper_node', '~tf_cache_time_s', '_tf_cache_time_s:=0.0')

    def test_elevation_mapper_layers_wrong_type(self):
        self.expect_refused('elevation_mapper_node', 'map_layers', '_map_layers:=5')

    def test_customiser_core_limit(self):
        # Checked by the embedded ManeuverPlannerConfig, in its own wording.
        self.expect_refused('ackermann_path_customiser_node', 'lethal_threshold', '_lethal_threshold:=0')

    def test_customiser_marker_step(self):
        self.expect_refused('ackermann_path_customiser_node', '~marker_step_m', '_marker_step_m:=10.0')

    def test_c167_bridge_heartbeat(self):
        # The port does not exist: a bridge that got past its parameters would retry until the timeout.
        self.expect_refused('c167_bridge_node', '~heartbeat_period_s', '_heartbeat_period_s:=0.3',
                            '_port:=/tmp/rta_no_such_c167')

    def test_c167_bridge_telemetry_timeout_at_its_lower_bound(self):
        # (0.05, 10] s: the bound itself is refused.
        self.expect_refused('c167_bridge_node', '~telemetry_timeout_s', '_telemetry_timeout_s:=0.05',
                            '_port:=/tmp/rta_no_such_c167')


if __name__ == '__main__':
    rosunit.unitrun('rover_turn_assist', 'node_bad_config', BadConfig)

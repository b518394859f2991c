#!/usr/bin/python3
"""Waits for the first traversability grid (latched) and writes it to a JSON file.

Used by scripts/checks/bag_replay to compare a live grid with the grids of replays.
Usage: grid_snapshot.py OUT.json [TIMEOUT_S]"""
import json
import sys

import rospy
from nav_msgs.msg import OccupancyGrid


def main():
    out = sys.argv[1]
    timeout_s = float(sys.argv[2]) if len(sys.argv) > 2 else 120.0
    rospy.init_node("grid_snapshot", anonymous=True)
    try:
        grid = rospy.wait_for_message("traversability", OccupancyGrid, timeout=timeout_s)
    except rospy.ROSException as e:
        print("grid_snapshot: no traversability within %.0f s: %s" % (timeout_s, e), file=sys.stderr)
        return 1
    info = grid.info
    with open(out, "w") as f:
        json.dump({"frame_id": grid.header.frame_id, "width": info.width, "height": info.height,
                   "resolution": info.resolution, "origin": [info.origin.position.x, info.origin.position.y],
                   "data": list(grid.data)}, f)
    known = sum(1 for v in grid.data if v >= 0)
    print("grid_snapshot: %d x %d, %d known cells -> %s" % (info.width, info.height, known, out))
    return 0


if __name__ == "__main__":
    sys.exit(main())

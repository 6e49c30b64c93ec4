#!/usr/bin/env python3
"""Publishes a small hall as map_processing would (latched nav_msgs/OccupancyGrid on /map): 10 x 8 m from
(-2, -2) at 0.05 m, a rack at x 2.5-2.8 m from the lower wall up to y = 2 m, and its clearance margin (99)
0.4 m round it; 0 elsewhere. For vehicle_rostest's move_base goals."""
import rospy
from nav_msgs.msg import OccupancyGrid

RESOLUTION = 0.05
WIDTH, HEIGHT = 200, 160
ORIGIN = (-2.0, -2.0)
RACK = (2.5, -2.0, 2.8, 2.0)
MARGIN = 0.4


def value(x, y):
    x0, y0, x1, y1 = RACK
    if x0 <= x < x1 and y0 <= y < y1:
        return 100
    if x0 - MARGIN <= x < x1 + MARGIN and y0 - MARGIN <= y < y1 + MARGIN:
        return 99
    return 0


def main():
    rospy.init_node("grid_publisher")
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.info.resolution = RESOLUTION
    grid.info.width, grid.info.height = WIDTH, HEIGHT
    grid.info.origin.position.x, grid.info.origin.position.y = ORIGIN
    grid.info.origin.orientation.w = 1.0
    grid.data = [value(ORIGIN[0] + (i + 0.5) * RESOLUTION, ORIGIN[1] + (j + 0.5) * RESOLUTION)
                 for j in range(HEIGHT) for i in range(WIDTH)]
    pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
    pub.publish(grid)
    rospy.spin()


if __name__ == "__main__":
    main()

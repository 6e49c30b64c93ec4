#!/usr/bin/env python3
"""check_layering.py fails on a ROS include in a ROS-free library, through headers too, and passes otherwise.

Run by tools/run_tests.sh (check "layering_test"); `python3 tools/check_layering_test.py` alone.
"""
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_layering.py")


def write(root, path, text):
    full = os.path.join(root, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(text)


def run(src):
    out = subprocess.run([sys.executable, SCRIPT, src], capture_output=True, text=True)
    return out.returncode, out.stdout


class CheckLayeringTest(unittest.TestCase):
    def workspace(self, header_include, core_links="${map_processing_LIBRARIES}"):
        root = tempfile.mkdtemp(prefix="layering_")
        write(root, "demo/CMakeLists.txt",
              "project(demo)\n# add_library(${PROJECT_NAME}_core src/commented_out.cpp)\n"
              "add_library(${PROJECT_NAME}_core\n  src/core.cpp)\n"
              "target_link_libraries(${PROJECT_NAME}_core %s)\n"
              "add_executable(${PROJECT_NAME}_node src/node.cpp)\n"
              "target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})\n" % core_links)
        write(root, "demo/src/core.cpp", '#include "demo/core.h"\n\n#include <vector>\n')
        write(root, "demo/include/demo/core.h", "#pragma once\n#include <%s>\n" % header_include)
        write(root, "demo/src/node.cpp", "#include <ros/ros.h>\n#include <std_msgs/String.h>\n")
        return root

    def test_a_ros_header_reached_through_a_core_header_fails_naming_file_line_and_chain(self):
        code, out = run(self.workspace("geometry_msgs/Pose.h"))
        self.assertEqual(code, 1, out)
        self.assertIn("demo/include/demo/core.h:2: demo_core, a ROS-free library, includes the ROS header "
                      "<geometry_msgs/Pose.h> (via demo/src/core.cpp -> demo/include/demo/core.h)", out)
        self.assertNotIn("node.cpp", out, "the node may include ROS")

    def test_ros_itself_fails(self):
        code, out = run(self.workspace("ros/time.h"))
        self.assertEqual(code, 1, out)
        self.assertIn("<ros/time.h>", out)

    def test_a_core_without_ros_passes(self):
        code, out = run(self.workspace("cmath"))
        self.assertEqual(code, 0, out)
        self.assertIn("1 ROS-free libraries", out)

    def test_a_core_linking_every_catkin_library_fails(self):
        code, out = run(self.workspace("cmath", "${map_processing_LIBRARIES}\n  ${catkin_LIBRARIES}"))
        self.assertEqual(code, 1, out)
        self.assertIn("demo/CMakeLists.txt: demo_core, a ROS-free library, links ${catkin_LIBRARIES}", out)
        self.assertEqual(out.count("links ${catkin_LIBRARIES}"), 1, "the node may link ROS")

    def test_the_workspace_keeps_its_layering(self):
        code, out = run(os.path.join(os.path.dirname(SCRIPT), "..", "catkin_ws", "src"))
        self.assertEqual(code, 0, out)


if __name__ == "__main__":
    unittest.main()

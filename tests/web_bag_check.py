#!/usr/bin/env python3
"""The operator's page beside a bag played back: its state is the recorded run's, its actions are refused (503)
with the reason, since no planner is there. Parameters (private): timeout_s (wall)."""
import json
import time
import unittest
import urllib.error
import urllib.request

import rospy
import rostest


class WebBagCheck(unittest.TestCase):
    def post(self, url, body):
        try:
            urllib.request.urlopen(urllib.request.Request(url, data=body.encode(), method="POST"))
        except urllib.error.HTTPError as e:
            return e.code, json.load(e)
        self.fail("%s was accepted without a planner" % url)

    def test_the_page_shows_the_recorded_run(self):
        deadline = time.time() + rospy.get_param("~timeout_s", 120.0)
        url = ""
        while not url and time.time() < deadline:
            url = rospy.get_param("/warehouse_web/url", "")
            time.sleep(0.2)
        self.assertTrue(url, "no page address")
        state = {}
        while time.time() < deadline:
            state = json.load(urllib.request.urlopen(url + "api/state"))
            if state["metrics"].get("complete"):
                break
            time.sleep(0.5)
        self.assertTrue(state["metrics"].get("complete"), state.get("metrics"))
        self.assertEqual(state["metrics"]["pallets"], 12)
        self.assertEqual(sorted(v["name"] for v in state["vehicles"]), ["agv_1", "agv_2", "agv_3", "agv_4"])
        self.assertEqual(sum(t["loaded"] for t in state["trucks"]), 12)
        self.assertEqual({t["name"]: t["next"] for t in state["trucks"]}, {"Truck-1": [], "Truck-2": []})
        page_map = json.load(urllib.request.urlopen(url + "api/map"))
        self.assertEqual(page_map["map_name"], "vmac2011")
        self.assertGreater(len(page_map["arcs"]), 10)
        self.assertGreater(len(page_map["floor"]["runs"]), 10)
        status, body = self.post(url + "api/order", '<truckOrder truck="Truck-1"/>')
        self.assertEqual(status, 503)
        self.assertIn("no mission planner", body["error"])
        status, body = self.post(url + "api/vehicles/agv_1/service", '{"in_service": false}')
        self.assertEqual(status, 503)


if __name__ == "__main__":
    rospy.init_node("web_bag_check")
    rostest.rosrun("warehouse_bringup", "web_bag", WebBagCheck)

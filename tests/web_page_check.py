#!/usr/bin/env python3
"""The operator's page in a real browser (headless Chromium, driven over its DevTools protocol) on a running DES
warehouse: the vehicles and trucks appear and move, an order submitted through the form is delivered, a bad one
shows its reason and changes nothing, a vehicle is taken out of service and back, and a screenshot is saved.

Parameters (private): timeout_s (wall), pallets (S1's plus the order's), screenshot (where the PNG goes).
"""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
import unittest
import urllib.request

import rospy
import rostest
import websocket
from warehouse_msgs.msg import Metrics

GOOD = '<truckOrder truck="Truck-2"><stop id="1"><pallet type="A" quantity="1"/></stop></truckOrder>'
BAD = '<truckOrder truck="Truck-9"><stop id="1"><pallet type="A" quantity="1"/></stop></truckOrder>'


class Browser:
    """Chromium without a display, and one page of it over the DevTools WebSocket."""

    def __init__(self, deadline):
        self.profile = tempfile.mkdtemp(prefix="warehouse_web_chromium_")
        self.process = subprocess.Popen(
            ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--remote-debugging-port=0", "--remote-allow-origins=*", "--window-size=1400,900",
             "--user-data-dir=" + self.profile, "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        while not os.path.exists(port_file) or not open(port_file).read().strip():
            if time.time() > deadline or self.process.poll() is not None:
                raise RuntimeError("chromium did not start its DevTools server")
            time.sleep(0.1)
        port = open(port_file).read().split()[0]
        targets = json.load(urllib.request.urlopen("http://127.0.0.1:%s/json/list" % port))
        page = next(t for t in targets if t["type"] == "page")
        self.socket = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=30)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError("%s: %s" % (method, message["error"]))
                return message["result"]

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise RuntimeError("%s: %s" % (expression, result["exceptionDetails"]))
        return result["result"].get("value")

    def close(self):
        self.socket.close()
        self.process.terminate()
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


class WebPageTest(unittest.TestCase):
    def wait_for(self, what, check, deadline):
        while time.time() < deadline:
            value = check()
            if value:
                return value
            time.sleep(0.2)
        self.fail("timed out waiting for " + what)

    def screenshot(self, browser):
        """The page mid-run (vehicles on their routes), as docs/web.png shows it."""
        path = rospy.get_param("~screenshot", "")
        if path:
            shot = browser.call("Page.captureScreenshot", format="png")
            with open(path, "wb") as out:
                out.write(base64.b64decode(shot["data"]))
            rospy.loginfo("web_page_check: screenshot in %s", path)

    def state(self):
        return json.load(urllib.request.urlopen(self.url + "api/state" + self.query))

    def test_the_page_shows_the_run_and_takes_orders(self):
        deadline = time.time() + rospy.get_param("~timeout_s", 200.0)
        metrics = []
        rospy.Subscriber("metrics", Metrics, metrics.append)
        url = self.wait_for("the page's address", lambda: rospy.get_param("/warehouse_web/url", ""), deadline)
        self.url, _, query = url.partition("?")
        self.query = "?" + query if query else ""
        browser = Browser(deadline)
        try:
            browser.call("Page.enable")
            browser.call("Page.navigate", url=url)
            count = "document.querySelectorAll('%s').length"
            self.wait_for("four vehicles and two trucks on the page", lambda: browser.evaluate(
                "(%s == 4 && %s == 2 && +document.body.dataset.frames > 2)" % (
                    count % "#vehicles tr[data-name]", count % "#trucks [data-truck]")), deadline)
            self.assertEqual(browser.evaluate("document.body.dataset.connected"), "true")
            positions = ("JSON.stringify([...document.querySelectorAll('#vehicles tr[data-name]')]"
                         ".map(r => [r.dataset.name, r.dataset.x, r.dataset.y]))")
            first = browser.evaluate(positions)
            self.wait_for("the vehicles to move on the page", lambda: browser.evaluate(positions) != first, deadline)
            frames = int(browser.evaluate("document.body.dataset.frames"))
            self.wait_for("more frames", lambda: int(browser.evaluate("document.body.dataset.frames")) > frames + 3,
                          deadline)

            # A bad order: its reason on the page, nothing added.
            ordered = self.state()["metrics"]["pallets_ordered"]
            submit = ("(() => { document.querySelector('#order-xml').value = %s;"
                      " document.querySelector('#order-submit').click(); return true; })()")
            result = ("(() => { const r = document.querySelector('#order-result');"
                      " return r && (r.classList.contains('accepted') || r.classList.contains('refused'))"
                      " ? [r.className, r.textContent] : null; })()")
            browser.evaluate(submit % json.dumps(BAD))
            answer = self.wait_for("the refusal", lambda: browser.evaluate(result), deadline)
            self.assertIn("refused", answer[0])
            self.assertIn("Truck-9", answer[1])
            self.assertEqual(self.state()["metrics"]["pallets_ordered"], ordered)
            alarms = self.state()["alarms"]
            self.assertTrue(any(a["kind"] == "refused" for a in alarms), alarms)

            # A good one: accepted on the page, then delivered with the rest.
            browser.evaluate("document.querySelector('#order-result').className = ''")
            browser.evaluate(submit % json.dumps(GOOD))
            answer = self.wait_for("the acceptance", lambda: browser.evaluate(result), deadline)
            self.assertIn("accepted", answer[0], answer[1])

            # agv_4 out of service from its button, then back.
            toggle = "document.querySelector('#vehicles tr[data-name=\"agv_4\"] .service-toggle').click()"
            in_service = lambda: next(v["in_service"] for v in self.state()["vehicles"] if v["name"] == "agv_4")
            browser.evaluate(toggle)
            self.wait_for("agv_4 out of service", lambda: not in_service(), deadline)
            self.wait_for("agv_4's button to say so", lambda: browser.evaluate(
                "document.querySelector('#vehicles tr[data-name=\"agv_4\"] .service-toggle').textContent"
                ".includes('Back')"), deadline)
            browser.evaluate(toggle)
            self.wait_for("agv_4 back in service", in_service, deadline)
            self.wait_for("a few pallets loaded (for the screenshot)", lambda: self.state()["metrics"]["pallets"] >= 3,
                          deadline)
            self.screenshot(browser)

            pallets = rospy.get_param("~pallets", 13)
            self.wait_for("every pallet delivered", lambda: metrics and metrics[-1].complete, deadline)
            final = metrics[-1]
            self.assertEqual(final.pallets, pallets)
            self.assertEqual((final.collisions, final.deadlocks, final.order_violations), (0, 0, 0))
            self.wait_for("the page to show them", lambda: browser.evaluate(
                "[...document.querySelectorAll('#trucks [data-truck]')].reduce((n, t) => n + +t.dataset.loaded, 0)"
                " == %d" % pallets), deadline)
        finally:
            browser.close()


if __name__ == "__main__":
    rospy.init_node("web_page_test")
    rostest.rosrun("warehouse_bringup", "web_page", WebPageTest)

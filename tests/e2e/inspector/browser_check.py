#!/usr/bin/env python3
"""Drives Debian's chromium, headless, against a running indigologd inspector
(issue 14), with the DevTools protocol over --remote-debugging-pipe (fd 3:
commands, fd 4: replies, each a JSON text ended by NUL): standard library
only, no npm, no pip.

Usage: browser_check.py CHROMIUM HTTP_PORT SCREENSHOT.png

Loads the page, posts an event and sees the agent's action appear without a
reload, sends one through the page's own event box (and a refused one),
clicks Pause and sees the status change, picks a timeline row and sees the
changed fluent highlighted, and saves a screenshot. Exit 0 when all held.
"""
import base64
import fcntl
import json
import os
import select
import subprocess
import sys
import tempfile
import time
import urllib.request


class Browser:
    def __init__(self, chromium, profile):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        # Out of the way of 3 and 4, so that the child's dup2 cannot clobber.
        keep_r = fcntl.fcntl(to_child_r, fcntl.F_DUPFD, 10)
        keep_w = fcntl.fcntl(from_child_w, fcntl.F_DUPFD, 10)
        os.close(to_child_r)
        os.close(from_child_w)

        def child_fds():
            os.dup2(keep_r, 3)
            os.dup2(keep_w, 4)

        args = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--remote-debugging-pipe", f"--user-data-dir={profile}", "--no-first-run",
                "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--hide-scrollbars",
                "--window-size=1280,860", "about:blank"]
        self.process = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds,
                                        stdout=subprocess.DEVNULL, stderr=open(os.path.join(profile, "chromium.log"), "w"))
        os.close(keep_r)
        os.close(keep_w)
        self.next_id = 0
        self.buffer = b""
        self.session = None

    def call(self, method, params=None, timeout=20, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self.next_id:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply.get("result", {})
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"no reply to {method}")
            ready, _, _ = select.select([self.from_child], [], [], left)
            if ready:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self.buffer += chunk

    def open(self, url):
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True},
                                 session=False)["sessionId"]
        self.call("Page.enable")
        self.call("Runtime.enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": 1280, "height": 860, "deviceScaleFactor": 1, "mobile": False})
        self.call("Page.navigate", {"url": url})

    def eval(self, expression):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        if "exceptionDetails" in result:
            raise RuntimeError(f"page error in {expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def until(self, expression, what, timeout=10):
        deadline = time.monotonic() + timeout
        value = None
        while time.monotonic() < deadline:
            value = self.eval(expression)
            if value:
                return value
            time.sleep(0.1)
        raise AssertionError(f"{what}: not seen within {timeout} s (last: {value!r})")

    def click(self, selector):
        """A real mouse click at the element's centre (not element.click())."""
        box = self.eval(f"(() => {{ const e = document.querySelector({json.dumps(selector)});"
                        " e.scrollIntoView({block: 'center'}); const r = e.getBoundingClientRect();"
                        " return [r.x + r.width / 2, r.y + r.height / 2]; })()")
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent",
                      {"type": kind, "x": box[0], "y": box[1], "button": "left", "clickCount": 1})

    def type(self, text):
        self.call("Input.insertText", {"text": text})

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        with open(path, "wb") as out:
            out.write(base64.b64decode(data))

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=5)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


def post(port, path, body):
    request = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=body.encode(), method="POST")
    with urllib.request.urlopen(request, timeout=20) as reply:
        return reply.read().decode().strip()


def rows(term):
    return (f"[...document.querySelectorAll('#timeline li .term')]"
            f".some(e => e.textContent.startsWith({json.dumps(term)}))")


def main():
    chromium, port, screenshot = sys.argv[1], sys.argv[2], sys.argv[3]
    with tempfile.TemporaryDirectory(prefix="inspector-chromium.") as profile:
        browser = Browser(chromium, profile)
        try:
            browser.open(f"http://127.0.0.1:{port}/")
            browser.until("document.readyState === 'complete' && document.getElementById('status').textContent === 'waiting'",
                          "the page shows the agent waiting")
            browser.until(rows("start"), "the history loaded (start record)")
            assert not browser.eval(rows("switch_on(hall)")), "an action before any event"
            browser.eval("window.__same_page = 42")  # gone if the page reloads

            # An event from outside: the action shows up live.
            assert post(port, "/api/exog", "press(hall)") == "ok press(hall)"
            browser.until(rows("switch_on(hall)"), "the action switch_on(hall) in the timeline")
            assert browser.eval("window.__same_page") == 42, "the page was reloaded"
            browser.until("[...document.querySelectorAll('#fluents tr.changed td:first-child')]"
                          ".some(e => e.textContent === 'switched')", "the changed fluent highlighted")
            print("browser: switch_on(hall) appeared live, fluents highlighted")

            # The page's own event box, an accepted event and a refused one.
            browser.click("#exog-input")
            browser.type("press(kitchen)")
            browser.click("#exog-form button")
            browser.until("document.getElementById('exog-reply').textContent === 'ok press(kitchen)'",
                          "the box's reply ok press(kitchen)")
            browser.until(rows("switch_on(kitchen)"), "the action switch_on(kitchen)")
            browser.eval("document.getElementById('exog-input').value = ''")
            browser.click("#exog-input")
            browser.type("fly(me)")
            browser.click("#exog-form button")
            browser.until("document.getElementById('exog-reply').textContent.startsWith('error ')",
                          "the refusal of fly(me)")
            print("browser: event box:", browser.eval("document.getElementById('exog-reply').textContent"))

            # Pause: a click, and the status changes.
            browser.click("#btn-pause")
            browser.until("document.getElementById('status').textContent === 'paused'", "status paused")
            print("browser: clicked Pause, status is paused")

            # A step picked in the timeline: its fluents, the change marked.
            browser.click("#timeline li.k-action")
            browser.until("document.getElementById('fluents-caption').textContent.startsWith('after record')",
                          "the fluents of the picked step")
            browser.until("[...document.querySelectorAll('#fluents tr.changed td:first-child')]"
                          ".some(e => e.textContent === 'light(hall)')", "light(hall) marked changed at that step")
            browser.eval("document.getElementById('exog-input').value = 'press(hall)'")
            browser.screenshot(screenshot)
            print(f"browser: screenshot {screenshot}")
        finally:
            browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())

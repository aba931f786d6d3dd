#!/usr/bin/env python3
"""Checks a gallery page (DIR/gallery/index.html) in a real browser.

Headless Chromium is driven over its DevTools protocol on
--remote-debugging-pipe: the browser reads commands from fd 3 and writes
replies and events to fd 4, each a JSON message ended by a NUL byte. Python's
standard library is all it takes (no websocket, no driver package).

Checks, each failure one line on stderr:
  - the page loads from file:// with no console error, no uncaught exception
    and no request that is not a file: or data: URL (no network);
  - every video the page references (its members' and the overview's) is a
    file that exists and reaches readyState >= 2 in the browser;
  - every recorded member is an SVG link (<a href> with a <title>) of a figure,
    and a click on the middle of its marker reaches it (no marker covers it);
  - a mouse click on one member's point plays that member's video, then Tab
    focus and Enter on another member's point plays that one's: the playing
    video changes, and the chosen member's details are the ones shown.
--screenshot PNG writes the whole page as it then is.

Exit status: 0 all passed, 1 a check failed, 77 no Chromium (a skip: ctest's
SKIP_RETURN_CODE), 2 bad arguments.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

SKIP = 77


def find_chromium(given):
    if given:
        return given if shutil.which(given) or os.path.exists(given) else None
    env = os.environ.get("MICRO3D_CHROMIUM")
    if env:
        return env
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """One headless Chromium and one page, over the pipe."""

    def __init__(self, executable, profile):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def arrange_fds():
            # os.pipe() descriptors are close-on-exec; dup2 onto 3 and 4
            # makes inheritable copies (dup first: either may already be 3 or 4).
            a, b = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.proc = subprocess.Popen(
            [executable, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--no-default-browser-check", "--mute-audio", "--hide-scrollbars",
             "--autoplay-policy=no-user-gesture-required", "--remote-debugging-pipe",
             "--user-data-dir=" + profile, "about:blank"],
            preexec_fn=arrange_fds, close_fds=False, stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        self.session = None

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no reply from Chromium")
            chunk = os.read(self._from_browser, 1 << 16)
            if not chunk:
                raise RuntimeError("Chromium closed its DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=True, timeout=60):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_event(self, method, timeout=60):
        deadline = time.monotonic() + timeout
        for k, e in enumerate(self.events):
            if e["method"] == method:
                return self.events.pop(k)
        while True:
            e = self._read_message(deadline)
            if e.get("method") == method:
                return e
            if "method" in e:
                self.events.append(e)

    def open_page(self):
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)
        attached = self.call("Target.attachToTarget",
                             {"targetId": target["targetId"], "flatten": True}, session=False)
        self.session = attached["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(domain + ".enable")

    def evaluate(self, expression, timeout=60):
        """The value of a JavaScript expression (awaited if a promise)."""
        result = self.call("Runtime.evaluate",
                           {"expression": expression, "awaitPromise": True,
                            "returnByValue": True}, timeout=timeout)
        if "exceptionDetails" in result:
            raise RuntimeError("page script failed: " +
                               json.dumps(result["exceptionDetails"])[:400])
        return result["result"].get("value")

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


# Loads `src` in a fresh <video> of the page and resolves with its readyState
# once it has data (or with an error text).
LOAD_VIDEO_JS = """
new Promise(function (resolve) {
  var v = document.createElement('video');
  v.muted = true; v.preload = 'auto';
  var done = false;
  function finish(value) { if (!done) { done = true; resolve(value); } }
  v.addEventListener('loadeddata', function () { finish({ready: v.readyState}); });
  v.addEventListener('error', function () {
    finish({ready: v.readyState, error: v.error ? v.error.code + ' ' + v.error.message : 'error'});
  });
  setTimeout(function () { finish({ready: v.readyState, error: 'timeout'}); }, 30000);
  v.src = %s;
  v.load();
})
"""

# Resolves once the player has data for `src` and plays (currentTime moves).
PLAYING_JS = """
new Promise(function (resolve) {
  var p = document.getElementById('player');
  var t0 = null, start = Date.now();
  (function poll() {
    var ok = p.readyState >= 2 && p.currentSrc === new URL(%s, document.baseURI).href;
    if (ok && t0 === null) t0 = p.currentTime;
    if (ok && p.currentTime > t0 && !p.paused)
      return resolve({src: p.getAttribute('src'), ready: p.readyState, playing: true});
    if (Date.now() - start > 20000)
      return resolve({src: p.getAttribute('src'), ready: p.readyState, playing: !p.paused,
                      error: p.error ? p.error.message : null});
    setTimeout(poll, 50);
  })();
})
"""


def path_of(url):
    return urllib.request.url2pathname(urllib.parse.urlparse(url).path)


def click(browser, x, y):
    for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
        browser.call("Input.dispatchMouseEvent",
                     {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})


def press_enter(browser):
    for kind in ("keyDown", "keyUp"):
        browser.call("Input.dispatchKeyEvent",
                     {"type": kind, "key": "Enter", "code": "Enter",
                      "windowsVirtualKeyCode": 13, "text": "\r" if kind == "keyDown" else ""})


def press_tab(browser):
    for kind in ("keyDown", "keyUp"):
        browser.call("Input.dispatchKeyEvent",
                     {"type": kind, "key": "Tab", "code": "Tab", "windowsVirtualKeyCode": 9})


def console_errors(events):
    errors = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            errors.append("console." + p["type"] + ": " +
                          " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
        elif m == "Runtime.exceptionThrown":
            errors.append("uncaught: " + p["exceptionDetails"].get("text", "") + " " +
                          str(p["exceptionDetails"].get("exception", {}).get("description", "")))
        elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
            errors.append("log: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
        elif m == "Network.requestWillBeSent":
            url = p["request"]["url"]
            if not url.startswith(("file:", "data:", "blob:")):
                errors.append("network request: " + url)
    return errors


def check(browser, page, screenshot, width):
    failures = []
    browser.call("Emulation.setDeviceMetricsOverride",
                 {"width": width, "height": 1000, "deviceScaleFactor": 1, "mobile": False})
    url = "file://" + urllib.request.pathname2url(os.path.abspath(page))
    browser.call("Page.navigate", {"url": url})
    browser.wait_event("Page.loadEventFired")

    data = browser.evaluate("JSON.parse(document.getElementById('gallery-data').textContent)")
    members = data["members"]
    overview = browser.evaluate(
        "Array.from(document.querySelectorAll('video[src]')).map(v => v.getAttribute('src'))")
    sources = []
    for m in members.values():
        sources += [v["src"] for v in m["videos"]]
    sources += overview
    sources = sorted(set(sources))
    if not sources:
        failures.append("the page references no video")
    for src in sources:
        absolute = browser.evaluate(f"new URL({json.dumps(src)}, document.baseURI).href")
        if not os.path.isfile(path_of(absolute)):
            failures.append(f"video {src}: no such file {path_of(absolute)}")
            continue
        state = browser.evaluate(LOAD_VIDEO_JS % json.dumps(src), timeout=45)
        if state.get("error") or state.get("ready", 0) < 2:
            failures.append(f"video {src}: readyState {state.get('ready')} ({state.get('error')})")

    links = browser.evaluate("""Array.from(document.querySelectorAll('svg a.member')).map(a => ({
        key: a.getAttribute('data-member'), href: a.getAttribute('href'),
        title: (a.querySelector('title') || {}).textContent || '',
        focusable: a.tabIndex >= 0}))""")
    drawn = {l["key"] for l in links}
    for key in members:
        if key not in drawn:
            failures.append(f"member {key} is no point of any figure")
    for l in links:
        if l["href"] != "#" + l["key"] or not l["title"] or not l["focusable"]:
            failures.append(f"point {l['key']}: not a focusable link with a title: {l}")
    # Every point can be clicked: nothing covers the middle of its marker.
    hidden = browser.evaluate("""Array.from(document.querySelectorAll('svg a.member')).filter(a => {
        var dot = a.querySelector('.dot');
        dot.scrollIntoView({block: 'center'});
        var r = dot.getBoundingClientRect();
        var hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        var link = hit && hit.closest ? hit.closest('a.member') : null;
        return link !== a;
    }).map(a => a.getAttribute('data-member'))""")
    for key in hidden:
        failures.append(f"member {key}'s point is covered: a click on it reaches something else")

    # Two members whose first videos differ: click the first, Tab+Enter the second.
    with_video = [k for k, m in members.items() if m["videos"]]
    pair = None
    for a in with_video:
        for b in with_video:
            if members[a]["videos"][0]["src"] != members[b]["videos"][0]["src"]:
                pair = (a, b)
                break
        if pair:
            break
    if not pair:
        failures.append("no two members with different videos to choose between")
    else:
        a, b = pair
        box = browser.evaluate(f"""(function () {{
            var dot = document.querySelector('svg a.member[data-member="{a}"] .dot');
            dot.scrollIntoView({{block: 'center'}});
            var r = dot.getBoundingClientRect();
            return {{x: r.left + r.width / 2, y: r.top + r.height / 2}};
        }})()""")
        click(browser, box["x"], box["y"])
        state = browser.evaluate(PLAYING_JS % json.dumps(members[a]["videos"][0]["src"]))
        if not state.get("playing") or state.get("src") != members[a]["videos"][0]["src"]:
            failures.append(f"clicking member {a}'s point did not play its video: {state}")
        # Keyboard: focus the point before b's, then Tab onto b and press Enter.
        browser.evaluate(f"""(function () {{
            var points = Array.from(document.querySelectorAll('a[href]'));
            var b = document.querySelector('svg a.member[data-member="{b}"]');
            var k = points.indexOf(b);
            (k > 0 ? points[k - 1] : document.body).focus();
        }})()""")
        press_tab(browser)
        focused = browser.evaluate("document.activeElement && document.activeElement.getAttribute('data-member')")
        if focused != b:
            failures.append(f"Tab did not reach member {b}'s point (focus on {focused})")
            browser.evaluate(f"document.querySelector('svg a.member[data-member=\"{b}\"]').focus()")
        press_enter(browser)
        state = browser.evaluate(PLAYING_JS % json.dumps(members[b]["videos"][0]["src"]))
        if not state.get("playing") or state.get("src") != members[b]["videos"][0]["src"]:
            failures.append(f"Enter on member {b}'s point did not play its video: {state}")
        shown = browser.evaluate("""Array.from(document.querySelectorAll('.member-details'))
            .filter(s => !s.hidden).map(s => s.getAttribute('data-member'))""")
        if shown != [b]:
            failures.append(f"after choosing {b} the details shown are {shown}")

    if screenshot:
        browser.evaluate("window.scrollTo(0, 0)")
        height = browser.evaluate("Math.ceil(document.documentElement.scrollHeight)")
        browser.call("Emulation.setDeviceMetricsOverride",
                     {"width": width, "height": min(int(height), 6000), "deviceScaleFactor": 1,
                      "mobile": False})
        time.sleep(1.0)  # a frame of the playing video
        shot = browser.call("Page.captureScreenshot", {"format": "png"})
        import base64
        with open(screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))

    failures += console_errors(browser.events)
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("page", help="the gallery's index.html")
    parser.add_argument("--screenshot", help="write a PNG of the whole page here")
    parser.add_argument("--chromium", help="the browser (default: chromium on PATH)")
    parser.add_argument("--width", type=int, default=1440, help="viewport width in CSS pixels")
    args = parser.parse_args()
    if not os.path.isfile(args.page):
        print(f"gallery_check: {args.page}: no such file", file=sys.stderr)
        return 2
    executable = find_chromium(args.chromium)
    if not executable:
        print("gallery_check: no Chromium (chromium on PATH or MICRO3D_CHROMIUM): skipped",
              file=sys.stderr)
        return SKIP
    with tempfile.TemporaryDirectory(prefix="gallery-check-") as profile:
        browser = Browser(executable, profile)
        try:
            browser.open_page()
            failures = check(browser, args.page, args.screenshot, args.width)
        finally:
            browser.close()
    for f in failures:
        print("gallery_check: " + f, file=sys.stderr)
    if not failures:
        print(f"gallery_check: {args.page}: all checks passed", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

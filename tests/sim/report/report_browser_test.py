#!/usr/bin/env python3
"""A results folder's report.html in a real browser: Debian's headless Chromium opens it
from disk and the page is read back over the DevTools protocol (a pipe, no network).

Checked for every <video>: its metadata loaded, its duration is within one frame of the
clip's length (data-frames / data-fps, the run's own count) and of the file's (ffprobe),
its width and height are those the run encoded (the width/height attributes) and the
file's; its poster loaded. Every <img> loaded (naturalWidth > 0). A screenshot with the
first clip in view is not blank, nor is the clip's area in it.

    report_browser_test.py --results DIR           # check DIR/report.html
    report_browser_test.py --collide BIN           # make DIR with BIN --scenario I --render
                                                   # (small clips, SMALL_RUN), check it, then
                                                   # check that broken copies fail

With --collide the test also proves it can fail: copies of the folder with a clip removed,
a clip of the wrong size, a clip cut short, a still removed and a blank page must each be
refused with the matching complaint. Exit status 0 when everything holds, 1 otherwise.
Needs chromium, ffmpeg and ffprobe on PATH.
"""

import argparse
import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# what this machine needs for a headless Chromium that does not stall on a closed network
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--mute-audio", "--hide-scrollbars", "--remote-debugging-pipe",
]
# the folder the self-test makes: scenario I with small clips at a low frame rate (~20 frames
# of 640x240 each instead of 66 of 1280x480), no explanation section: seconds of CPU, and
# the page has every kind of element a full run's has (clips, posters, plots)
SMALL_RUN = ["--scenario", "I", "--render", "--clip-size", "640x240", "--fps", "10", "--explain", "none", "--quiet"]
WINDOW = (1280, 900)         # CSS px of the page's viewport
LOAD_TIMEOUT_S = 30.0        # page load and every video's metadata (seconds, wall clock)
BLANK_STDDEV = 8.0           # grey-level standard deviation below which an image is "blank"


class DevTools:
    """Chromium's DevTools protocol over --remote-debugging-pipe (fd 3 in, fd 4 out)."""

    def __init__(self, chromium, user_data_dir):
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()
        # the child sees our pipe ends as its fds 3 and 4; moved above 10 first, so that
        # neither dup2 overwrites the other end
        def child_fds():
            high_r = fcntl.fcntl(to_chrome_r, fcntl.F_DUPFD, 10)
            high_w = fcntl.fcntl(from_chrome_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)
        self._proc = subprocess.Popen(
            [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={user_data_dir}", "about:blank"],
            preexec_fn=child_fds, pass_fds=(3, 4),
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        self.session = None

    def close(self):
        try:
            self.call("Browser.close", timeout_s=5.0, session=False)
        except Exception:  # noqa: BLE001 - closing a browser that already died
            pass
        try:
            self._proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()
        os.close(self._to_chrome)
        os.close(self._from_chrome)

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from Chromium")
            ready, _, _ = select.select([self._from_chrome], [], [], 0.5)
            if ready:
                chunk = os.read(self._from_chrome, 1 << 20)
                if not chunk:
                    err = self._proc.stderr.read().decode(errors="replace")[-2000:]
                    raise RuntimeError("Chromium closed the DevTools pipe: " + err)
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, timeout_s=LOAD_TIMEOUT_S, session=True):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout_s
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, timeout_s=LOAD_TIMEOUT_S):
        deadline = time.monotonic() + timeout_s
        while True:
            for i, event in enumerate(self.events):
                if event.get("method") == method:
                    return self.events.pop(i)
            self.events.append(self._read_message(deadline))

    def open_page(self):
        targets = self.call("Target.getTargets", session=False)["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", {"targetId": page["targetId"], "flatten": True},
                                 session=False)["sessionId"]
        self.call("Page.enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": WINDOW[0], "height": WINDOW[1], "deviceScaleFactor": 1, "mobile": False})


# Waits for every <video>'s metadata (or its error) and every image, then reports them.
PAGE_FACTS_JS = """
(async () => {
  const limit_ms = %d;
  const settle = (video) => new Promise((resolve) => {
    if (video.readyState >= 1) return resolve('loaded');
    const timer = setTimeout(() => resolve('timeout'), limit_ms);
    const done = (state) => { clearTimeout(timer); resolve(state); };
    video.addEventListener('loadedmetadata', () => done('loaded'), {once: true});
    video.addEventListener('error', () => done('error'), {once: true});
    // a missing file fails on its <source>, not on the <video>
    for (const s of video.querySelectorAll('source'))
      s.addEventListener('error', () => done('error'), {once: true});
    if (video.networkState === HTMLMediaElement.NETWORK_NO_SOURCE) done('error');
  });
  const image = (src) => new Promise((resolve) => {
    const i = new Image();
    i.onload = () => resolve(i.naturalWidth);
    i.onerror = () => resolve(0);
    i.src = src;
  });
  const videos = [...document.querySelectorAll('video')];
  const states = await Promise.all(videos.map(settle));
  const posters = await Promise.all(videos.map((v) => v.poster ? image(v.poster) : Promise.resolve(-1)));
  const imgs = [...document.images];
  await Promise.all(imgs.map((i) => i.complete ? null : new Promise((r) => { i.onload = i.onerror = r; })));
  return {
    videos: videos.map((v, k) => ({
      src: (v.querySelector('source') || v).getAttribute('src'), state: states[k],
      duration_s: v.duration, width: v.videoWidth, height: v.videoHeight,
      attr_width: Number(v.getAttribute('width')), attr_height: Number(v.getAttribute('height')),
      frames: Number(v.dataset.frames), fps: Number(v.dataset.fps),
      poster: v.getAttribute('poster'), poster_width: posters[k],
      preload: v.getAttribute('preload'), controls: v.controls, muted: v.muted,
      playsinline: v.hasAttribute('playsinline')})),
    images: imgs.map((i) => ({src: i.getAttribute('src'), natural_width: i.naturalWidth})),
  };
})()
""" % int(LOAD_TIMEOUT_S * 1000)


def ffprobe(clip):
    """Width, height, frame count and rate of clip's video stream, decoded by ffprobe."""
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                          "stream=width,height,nb_read_frames,r_frame_rate", "-of", "json", str(clip)],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return None
    s = json.loads(out.stdout)["streams"][0]
    num, den = s["r_frame_rate"].split("/")
    return {"width": s["width"], "height": s["height"], "frames": int(s["nb_read_frames"]),
            "fps": float(num) / float(den)}


def grey_stddev(png, crop=None):
    """Standard deviation of the grey levels of png (optionally of crop = x, y, w, h), by ffmpeg."""
    vf = "format=gray" if crop is None else "crop=%d:%d:%d:%d,format=gray" % (crop[2], crop[3], crop[0], crop[1])
    out = subprocess.run(["ffmpeg", "-v", "error", "-i", str(png), "-vf", vf, "-f", "rawvideo", "-"],
                         capture_output=True)
    pixels = out.stdout
    if out.returncode != 0 or not pixels:
        return 0.0
    n = len(pixels)
    mean = sum(pixels) / n
    return (sum((p - mean) ** 2 for p in pixels[::7]) / len(pixels[::7])) ** 0.5


def check_page(tools, folder, screenshot=None):
    """Problems found with folder/report.html (empty: it plays). Writes the screenshot if asked."""
    problems = []
    page = folder / "report.html"
    tools.call("Page.navigate", {"url": page.resolve().as_uri()})
    tools.wait_event("Page.loadEventFired")
    facts = tools.call("Runtime.evaluate", {"expression": PAGE_FACTS_JS, "awaitPromise": True,
                                            "returnByValue": True}, timeout_s=LOAD_TIMEOUT_S + 10)
    if "exceptionDetails" in facts:
        return [f"the page's facts could not be read: {facts['exceptionDetails']}"]
    facts = facts["result"]["value"]
    if not facts["videos"]:
        problems.append("no <video> on the page")
    for v in facts["videos"]:
        name = v["src"]
        if not (v["controls"] and v["muted"] and v["playsinline"] and v["preload"] == "metadata"):
            problems.append(f"{name}: expected controls muted playsinline preload=metadata")
        if v["state"] != "loaded":
            problems.append(f"{name}: metadata not loaded ({v['state']})")
            continue
        probe = ffprobe(folder / name)
        if probe is None:
            problems.append(f"{name}: ffprobe cannot read it")
            continue
        frame_s = 1.0 / v["fps"] if v["fps"] > 0 else float("nan")
        if not v["frames"] > 0 or not v["fps"] > 0:
            problems.append(f"{name}: no data-frames/data-fps on the <video>")
        elif abs(v["duration_s"] - v["frames"] / v["fps"]) > frame_s:
            problems.append(f"{name}: duration {v['duration_s']:.3f} s in the browser, the clip's length is "
                            f"{v['frames']} frames / {v['fps']:g} fps = {v['frames'] / v['fps']:.3f} s")
        if abs(v["duration_s"] - probe["frames"] / probe["fps"]) > 1.0 / probe["fps"]:
            problems.append(f"{name}: duration {v['duration_s']:.3f} s in the browser, "
                            f"{probe['frames']} frames at {probe['fps']:g} fps in the file")
        if (v["width"], v["height"]) != (v["attr_width"], v["attr_height"]):
            problems.append(f"{name}: size {v['width']}x{v['height']} in the browser, the run encoded "
                            f"{v['attr_width']}x{v['attr_height']}")
        if (v["width"], v["height"]) != (probe["width"], probe["height"]):
            problems.append(f"{name}: size {v['width']}x{v['height']} in the browser, "
                            f"{probe['width']}x{probe['height']} in the file")
        if not v["poster"] or v["poster_width"] <= 0:
            problems.append(f"{name}: poster {v['poster']!r} did not load")
    for i in facts["images"]:
        if i["natural_width"] <= 0:
            problems.append(f"image {i['src']}: did not load")

    # the first clip in view, then a screenshot of the viewport
    rect = tools.call("Runtime.evaluate", {"expression": """
        (() => { const v = document.querySelector('video');
                 if (!v) return null;
                 v.scrollIntoView({block: 'center'});
                 const r = v.getBoundingClientRect();
                 return [r.x, r.y, r.width, r.height]; })()""", "returnByValue": True})["result"].get("value")
    shot = tools.call("Page.captureScreenshot", {"format": "png"})
    png = Path(screenshot) if screenshot else folder / ".browser_screenshot.png"
    png.write_bytes(base64.b64decode(shot["data"]))
    if grey_stddev(png) < BLANK_STDDEV:
        problems.append("the screenshot of the page is blank")
    if rect:
        x, y, w, h = (max(0, int(round(c))) for c in rect)
        w = min(w, WINDOW[0] - x)
        h = min(h, WINDOW[1] - y)
        if w > 8 and h > 8 and grey_stddev(png, (x, y, w, h)) < BLANK_STDDEV:
            problems.append("the first clip's area of the screenshot is blank")
    if not screenshot:
        png.unlink()
    return problems


def broken_copies(good, scratch):
    """Copies of the good folder, each broken in one way, with the complaint it must raise."""
    clips = sorted((good / "clips").glob("*.mp4"))
    stills = sorted((good / "stills").glob("*.png"))
    cases = []

    def copy(name):
        target = scratch / name
        shutil.copytree(good, target)
        return target

    d = copy("missing_clip")
    (d / "clips" / clips[-1].name).unlink()
    cases.append((d, f"clips/{clips[-1].name}: metadata not loaded"))

    d = copy("wrong_size")
    small = d / "clips" / clips[0].name
    small.unlink()
    subprocess.run(["ffmpeg", "-v", "error", "-f", "lavfi", "-i", "testsrc=size=320x240:rate=30", "-frames:v",
                    str(ffprobe(clips[0])["frames"]), "-pix_fmt", "yuv420p", "-c:v", "libx264", str(small)],
                   check=True)
    cases.append((d, f"clips/{clips[0].name}: size 320x240 in the browser, the run encoded"))

    d = copy("cut_short")
    short = d / "clips" / clips[0].name
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", str(clips[0]), "-frames:v", "10", "-c", "copy",
                    str(d / "short.mp4")], check=True)
    (d / "short.mp4").replace(short)
    cases.append((d, f"clips/{clips[0].name}: duration"))

    d = copy("missing_still")
    (d / "stills" / stills[0].name).unlink()
    cases.append((d, f"stills/{stills[0].name}"))

    d = copy("blank_page")
    (d / "report.html").write_text("<!DOCTYPE html><html><body style=\"background:#fff\"></body></html>\n")
    cases.append((d, "the screenshot of the page is blank"))
    return cases


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--results", type=Path, help="a results folder with report.html")
    source.add_argument("--collide", help="collide binary: make a small folder with --scenario I --render and self-test")
    parser.add_argument("--screenshot", help="keep the screenshot of the good page here (PNG)")
    parser.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    args = parser.parse_args()
    for tool in (args.chromium, "ffmpeg", "ffprobe"):
        if not shutil.which(tool):
            print(f"report_browser_test: error: '{tool}' not found on PATH (Debian packages chromium, ffmpeg)")
            return 1

    scratch = Path(tempfile.mkdtemp(prefix="mrms-report-browser-"))
    failures = []
    try:
        if args.results:
            folder = args.results
        else:
            folder = scratch / "run"
            run = subprocess.run([args.collide, *SMALL_RUN, "--out", str(folder)], capture_output=True, text=True)
            if run.returncode != 0:
                print(f"report_browser_test: collide failed ({run.returncode}): {run.stderr}")
                return 1
        tools = DevTools(args.chromium, scratch / "profile")
        try:
            tools.open_page()
            started = time.monotonic()
            problems = check_page(tools, folder, args.screenshot)
            print(f"{folder / 'report.html'}: {'plays' if not problems else 'BROKEN'} "
                  f"({time.monotonic() - started:.1f} s)")
            for p in problems:
                print(f"  {p}")
            failures += problems
            if args.collide:
                # the checks must be able to fail: every broken copy is refused for its reason
                for broken, expected in broken_copies(folder, scratch):
                    found = check_page(tools, broken)
                    caught = any(expected in p for p in found)
                    print(f"{broken.name}: {'refused' if caught else 'NOT REFUSED'} ({'; '.join(found) or 'no problem found'})")
                    if not caught:
                        failures.append(f"{broken.name}: expected a complaint containing '{expected}'")
        finally:
            tools.close()
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    verdict = ("the report plays" + (" and every broken copy was refused" if args.collide else "")
               if not failures else f"{len(failures)} problem(s)")
    print("report_browser_test: " + verdict)
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())

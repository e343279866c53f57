#!/usr/bin/env python3
"""The studio's benchmark figures, through its HTTP API and event stream (no browser):
  1. on scenes/demo-edit.pbrt, a gain change (PUT /api/edits) to the first preview frame of the
     changed scene (its "frame" event, then the PNG fetched), 320 px wide: median and max over 20;
  2. a pushpins mask on a 512x512 matgen SVBRDF from its strokes (bendrt matgen draws them from the
     true mask), with the stages as the job reports them.
The browser's own figure (slider drag to the image shown) is printed by tests/studio/browser_test.mjs.
  BENDRT_EXECUTABLE=build/bendrt python3 bench/studio_bench.py
"""
import json
import os
import queue
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "studio"))
os.environ.setdefault("BENDRT_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
os.environ.setdefault("BENDRT_EXECUTABLE", os.path.join(os.environ["BENDRT_SOURCE_DIR"], "build", "bendrt"))
import studio_process  # noqa: E402

studio_process.BENDRT = os.environ["BENDRT_EXECUTABLE"]
studio_process.SOURCE = os.environ["BENDRT_SOURCE_DIR"]


def events(studio):
    """A queue of (arrival time, event, data) from the studio's event stream."""
    q = queue.Queue()

    def read():
        with urllib.request.urlopen(studio.base + "/api/events?token=" + studio.token, timeout=600) as s:
            name = None
            for raw in s:
                line = raw.decode()
                if line.startswith("event: "):
                    name = line[7:].strip()
                elif line.startswith("data: "):
                    q.put((time.perf_counter(), name, json.loads(line[6:])))

    threading.Thread(target=read, daemon=True).start()
    return q


def wait_for(q, pred, timeout=120):
    end = time.perf_counter() + timeout
    while time.perf_counter() < end:
        t, name, data = q.get(timeout=timeout)
        if pred(name, data):
            return t, data
    raise TimeoutError


def bend(gain):
    return [{"op": "bend", "enabled": True, "params": [{"type": "string", "name": "band", "values": ["roughen"]},
                                                       {"type": "float", "name": "gain", "values": [gain]}]}]


def latency(work):
    s = studio_process.Studio(work, reduced=False)
    try:
        q = events(s)
        wait_for(q, lambda n, d: n == "frame")
        figures = []
        for i in range(20):
            t0 = time.perf_counter()
            status, r = s.json("PUT", "/api/edits", {"edits": bend(2.0 + 0.1 * (i % 7))}, params={"texture": "leather-roughened"})
            assert status == 200, r
            t1, f = wait_for(q, lambda n, d: n == "frame" and d["generation"] >= r["generation"])
            s.request("GET", "/api/frame.png")
            t2 = time.perf_counter()
            figures.append((t1 - t0, t2 - t0, f["spp"], f["width"]))
            wait_for(q, lambda n, d: n == "frame" and d["generation"] >= r["generation"] and d["spp"] >= d["target"])
        edit = sorted(x[0] for x in figures)
        png = sorted(x[1] for x in figures)
        print("gain change -> first frame event (%d px, %d spp): median %.0f ms, max %.0f ms; with its PNG: median %.0f ms, max %.0f ms"
              % (figures[0][3], figures[0][2], 1e3 * edit[10], 1e3 * edit[-1], 1e3 * png[10], 1e3 * png[-1]))
    finally:
        s.close()


def pushpins(work):
    subprocess.run([studio_process.BENDRT, "matgen", "mesh", "--size", "512", "-o", os.path.join(work, "mesh512.exr"), "--quiet"],
                   check=True)
    scene = studio_process.one_texture_scene(
        "mesh", "mesh512.exr", 'Shape "bilinearmesh" "point3 P" [ -1 -1 0  1 -1 0  -1 1 0  1 1 0 ] "point2 uv" [ 0 0 1 0 0 1 1 1 ]',
        spp=4, resolution=(320, 240))
    s = studio_process.Studio(work, scene="mesh512.pbrt", scene_text=scene)
    try:
        q = events(s)
        png = open(os.path.join(work, "mesh512.strokes.png"), "rb").read()
        t0 = time.perf_counter()
        status, r = s.json("POST", "/api/mask", png, content_type="image/png",
                           params={"texture": "mesh", "method": "pushpins", "name": "threads"})
        assert status == 200, r
        while True:
            t, data = wait_for(q, lambda n, d: n == "job" and d["id"] == r["job"], timeout=600)
            print("  %6.2f s  %s" % (t - t0, data["stage"]))
            if data["state"] != "running":
                break
        assert data["state"] == "done", data
        print("pushpins mask on a 512x512 SVBRDF from strokes: %.2f s (%s)" % (t - t0, "; ".join(data["result"]["warnings"]) or "no warnings"))
    finally:
        s.close()


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as a:
        latency(a)
    with tempfile.TemporaryDirectory() as b:
        pushpins(b)

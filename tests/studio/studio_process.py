"""A `bendrt studio` process for the studio's tests and benchmark: started on a free port in a
directory of its own (a copy of the scene), its URL and token read from the line it prints."""
import json
import os
import re
import signal
import subprocess
import time
import urllib.error
import urllib.parse
import urllib.request

BENDRT = os.environ.get("BENDRT_EXECUTABLE", "")
SOURCE = os.environ.get("BENDRT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


class Studio:
    def __init__(self, workdir, scene="demo-edit.pbrt", args=(), scene_text=None, reduced=True):
        self.dir = str(workdir)
        self.scene = os.path.join(self.dir, scene)
        if scene_text is None:
            # By default the project's scene at a quarter of its pixels and 4 spp: the full-size
            # render and the judge stay quick (under AddressSanitizer too).
            with open(os.path.join(SOURCE, "scenes", scene)) as f:
                text = f.read()
            if reduced:
                text = text.replace('"integer pixelsamples" [ 32 ]', '"integer pixelsamples" [ 4 ]')
                text = text.replace('"integer xresolution" [ 480 ] "integer yresolution" [ 270 ]',
                                    '"integer xresolution" [ 240 ] "integer yresolution" [ 136 ]')
            with open(self.scene, "w") as f:
                f.write(text)
        else:
            with open(self.scene, "w") as f:
                f.write(scene_text)
        self.output = os.path.join(self.dir, "out")
        # A mask cache of its own: a first mask is computed, not read from an earlier run's.
        env = dict(os.environ, BENDRT_CACHE_DIR=os.path.join(self.dir, "cache"))
        self.proc = subprocess.Popen([BENDRT, "studio", self.scene, "--port", "0", "--output", self.output] + list(args),
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        line = self.proc.stdout.readline()
        m = re.search(r"(http://127\.0\.0\.1:(\d+))/\?token=([0-9a-f]+)", line)
        if not m:
            self.proc.kill()
            raise RuntimeError("bendrt studio printed %r; stderr: %s" % (line, self.proc.stderr.read()))
        self.base, self.port, self.token = m.group(1), int(m.group(2)), m.group(3)
        self.url = m.group(0)

    def request(self, method, path, body=None, token=True, content_type="application/json", params=None):
        """(status, bytes) of one request; body: bytes or a JSON-able value."""
        q = dict(params or {})
        if token is True:
            q["token"] = self.token
        elif token:
            q["token"] = token
        url = self.base + path + ("?" + urllib.parse.urlencode(q) if q else "")
        data = None
        if body is not None:
            data = body if isinstance(body, bytes) else json.dumps(body).encode()
        req = urllib.request.Request(url, data=data, method=method, headers={"Content-Type": content_type})
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                return r.status, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.read()

    def json(self, method, path, body=None, **kw):
        status, data = self.request(method, path, body, **kw)
        return status, json.loads(data) if data else None

    def wait_job(self, job, timeout=120):
        end = time.time() + timeout
        while time.time() < end:
            _, jobs = self.json("GET", "/api/jobs")
            for j in jobs:
                if j["id"] == job and j["state"] != "running":
                    return j
            time.sleep(0.1)
        raise TimeoutError("job %d still running" % job)

    def rss_kb(self):
        with open("/proc/%d/status" % self.proc.pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        return 0

    def interrupt(self, timeout=30):
        self.proc.send_signal(signal.SIGINT)
        return self.proc.wait(timeout=timeout)

    def close(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        for s in (self.proc.stdout, self.proc.stderr):
            s.close()


def one_texture_scene(texture, filename, shape, spp, resolution):
    """A scene with one svbrdf texture (NAME, FILE) as the material of one shape, under a white sky."""
    return """LookAt 0 0 -4  0 0 0  0 1 0
Camera "perspective" "float fov" [ 40 ]
Sampler "zsobol" "integer pixelsamples" [ %d ]
Film "rgb" "integer xresolution" [ %d ] "integer yresolution" [ %d ]
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
Texture "%s" "spectrum" "svbrdf" "string filename" "%s"
Material "svbrdf" "texture svbrdf" "%s"
%s
""" % (spp, resolution[0], resolution[1], texture, filename, texture, shape)


def strokes_png(w, h, fg_rows, bg_rows):
    """An RGBA PNG: red (foreground) across the left half of rows fg_rows, blue (background)
    across the right half of bg_rows, transparent elsewhere."""
    import struct
    import zlib
    rows = []
    for y in range(h):
        r = bytearray(b"\x00")
        for x in range(w):
            if y in fg_rows and x < w // 2:
                r += bytes([255, 0, 0, 255])
            elif y in bg_rows and x >= w // 2:
                r += bytes([0, 0, 255, 255])
            else:
                r += bytes([0, 0, 0, 0])
        rows.append(bytes(r))

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(b"".join(rows))) + chunk(b"IEND", b""))

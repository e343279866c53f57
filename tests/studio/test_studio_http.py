"""bendrt studio's server, over HTTP (pytest; CTest `Studio.test_studio_http`): the token, the
confinement of file names, errors as the CLI words them, edits serialised, a bounded flood,
masks from strokes, the judge, save = what `bendrt render` of the saved file gives, Ctrl-C."""
import json
import os
import subprocess
import sys
import threading
import time

import pytest

sys.path.insert(0, os.path.dirname(__file__))
from studio_process import BENDRT, Studio, one_texture_scene, strokes_png  # noqa: E402

GAIN = {"type": "float", "name": "gain", "values": [2.0]}
BAND = {"type": "string", "name": "band", "values": ["roughen"]}


def bend(gain, band="roughen"):
    return {"op": "bend", "enabled": True,
            "params": [{"type": "string", "name": "band", "values": [band]},
                       {"type": "float", "name": "gain", "values": [gain]}]}


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    s = Studio(tmp_path_factory.mktemp("studio"), args=["--preview-width", "96", "--preview-spp", "4"])
    yield s
    s.close()


def test_every_request_needs_the_token(studio):
    for path in ("/", "/studio.js", "/api/state", "/api/frame.png", "/api/events", "/api/jobs"):
        assert studio.request("GET", path, token=False)[0] == 403, path
        assert studio.request("GET", path, token="0" * 32)[0] == 403, path
        assert studio.request("GET", path, token=studio.token[:-1])[0] == 403, path
        assert studio.request("GET", path, token=studio.token + "0")[0] == 403, path
    assert studio.request("PUT", "/api/edits", {"edits": []}, token=False, params={"texture": "leather"})[0] == 403
    assert studio.request("POST", "/api/save", {"path": "x.pbrt"}, token=False)[0] == 403
    assert not os.path.exists(os.path.join(studio.dir, "x.pbrt"))
    status, page = studio.request("GET", "/")
    assert status == 200 and b"<title>bendrt studio</title>" in page
    # The header works as well as the query parameter.
    import urllib.request
    req = urllib.request.Request(studio.base + "/api/jobs", headers={"X-Bendrt-Token": studio.token})
    assert urllib.request.urlopen(req).status == 200


def test_a_port_in_use_is_an_error(studio):
    p = subprocess.run([BENDRT, "studio", studio.scene, "--port", str(studio.port)], capture_output=True, text=True, timeout=60)
    assert p.returncode == 1
    assert "cannot listen on 127.0.0.1:%d" % studio.port in p.stderr
    assert studio.request("GET", "/api/jobs")[0] == 200


def test_state_lists_textures_and_the_operators_rows(studio):
    status, st = studio.json("GET", "/api/state")
    assert status == 200
    names = [t["name"] for t in st["textures"]]
    assert names == ["leather", "leather-roughened"]
    rough = st["textures"][1]
    assert rough["edits"][0]["op"] == "bend"
    assert {"type": "float", "name": "gain", "values": [2.5]} in rough["edits"][0]["params"]
    # How the edit resolves on this texture, as `bendrt edit --explain` prints it.
    explain = rough["edits"][0]["explain"]
    assert explain.startswith("operator: bend (linear)\ngroup: Y (40 planes of 64x64)") and "cycles/texel" in explain, explain
    bend_row = next(o for o in st["operators"] if o["name"] == "bend")
    gain = next(p for p in bend_row["params"] if p["name"] == "gain")
    assert gain["type"] == "float" and gain["min"] == 0 and gain["max"] > 0
    assert "undulate" in next(p for p in bend_row["params"] if p["name"] == "band")["choices"]
    assert [p["name"] for p in st["common_params"]] == ["group", "range", "mask"]
    assert st["mask_methods"] == ["pushpins", "svm", "appprop"]


def test_bad_parameters_get_the_clis_error_text(studio, tmp_path):
    status, err = studio.json("PUT", "/api/edits", {"edits": [bend(2), bend(-1)]}, params={"texture": "leather"})
    assert status == 400
    assert err["parameter"] == "gain" and err["edit"] == 1
    # The same edit in a scene file, through the CLI: the same text after the location.
    text = open(os.path.join(studio.dir, "demo-edit.pbrt")).read()
    bad = tmp_path / "bad.pbrt"
    bad.write_text(text + '\nEdit "leather" "bend" "string band" "roughen" "float gain" -1\n')
    cli = subprocess.run([BENDRT, "render", str(bad), "-o", str(tmp_path / "x.exr"), "--quiet"], capture_output=True, text=True)
    assert cli.returncode == 1
    cli_text = cli.stderr.strip().splitlines()[-1].split(": ", 2)[-1]
    assert err["error"] == 'edit 2 of "leather": ' + cli_text, (err, cli.stderr)
    # Unknown operators, parameters and types, and bad JSON, are 400 too; nothing changed.
    for edits in ([{"op": "blend", "params": []}], [{"op": "bend", "params": [{"type": "float", "name": "gian", "values": [1]}]}],
                  [{"op": "bend", "params": [{"type": "colour", "name": "gain", "values": [1]}]}], "x"):
        status, err = studio.json("PUT", "/api/edits", {"edits": edits}, params={"texture": "leather"})
        assert status == 400, edits
        assert err["error"]
    assert studio.request("PUT", "/api/edits", b"{not json", params={"texture": "leather"})[0] == 400
    assert studio.json("PUT", "/api/edits", {"edits": []}, params={"texture": "nosuch"})[0] == 404
    _, st = studio.json("GET", "/api/state")
    assert st["textures"][0]["edits"] == []


def test_files_stay_inside_the_scene_and_output_directories(studio, tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    os.symlink(outside, os.path.join(studio.dir, "link"))
    os.makedirs(studio.output, exist_ok=True)
    os.symlink(outside, os.path.join(studio.output, "link"))
    (outside / "secret.png").write_bytes(b"\x89PNG not really")
    for name in ("../x.pbrt", "/tmp/x.pbrt", "sub/../x.pbrt", "./x.pbrt", "link/x.pbrt", "x.txt", "a\\b.pbrt", ""):
        status, err = studio.json("POST", "/api/save", {"path": name})
        assert status == 400, name
        assert err["parameter"] == "path"
    assert os.listdir(outside) == ["secret.png"]
    for path in ("../demo-edit.pbrt", "/etc/passwd", "link/secret.png", "full.exr"):
        assert studio.request("GET", "/api/file", params={"path": path})[0] == 400, path
    assert studio.request("GET", "/api/file", params={"path": "none.png"})[0] == 404


def test_edits_are_serialised(studio):
    results = []

    def put(g):
        results.append(studio.json("PUT", "/api/edits", {"edits": [bend(g)]}, params={"texture": "leather"}))

    threads = [threading.Thread(target=put, args=(0.5 + i * 0.25,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(s == 200 for s, _ in results)
    generations = sorted(r["generation"] for _, r in results)
    assert len(set(generations)) == 8  # each change its own
    last = max(results, key=lambda r: r[1]["generation"])[1]
    _, st = studio.json("GET", "/api/state")
    assert st["textures"][0]["edits"] == last["edits"]


def test_a_flood_neither_crashes_it_nor_grows_its_memory(studio):
    def burst(n):
        for i in range(n):
            kind = i % 4
            if kind == 0:
                studio.request("GET", "/api/jobs")
            elif kind == 1:
                studio.request("GET", "/api/state", token=False)
            elif kind == 2:
                studio.request("PUT", "/api/edits", b"{", params={"texture": "leather"})
            else:
                studio.request("GET", "/api/frame.png")

    burst(200)  # warm: allocator pools, thread stacks
    before = studio.rss_kb()
    threads = [threading.Thread(target=burst, args=(250,)) for _ in range(16)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    after = studio.rss_kb()
    assert studio.proc.poll() is None
    assert studio.request("GET", "/api/jobs")[0] == 200
    print("RSS before %d kB, after 4000 requests %d kB" % (before, after))
    if "ASAN_OPTIONS" not in os.environ:  # AddressSanitizer keeps freed memory in quarantine
        assert after - before < 16 * 1024


def test_open_pages_are_limited_and_leave_threads_for_requests(studio):
    import urllib.request
    streams = [urllib.request.urlopen(studio.base + "/api/events?token=" + studio.token, timeout=30) for _ in range(4)]
    try:
        assert studio.request("GET", "/api/events")[0] == 503  # a fifth page
        t0 = time.time()
        for _ in range(20):
            assert studio.request("GET", "/api/jobs")[0] == 200
        assert time.time() - t0 < 10
    finally:
        for s in streams:
            s.close()
    # Closed streams are noticed (the keep-alive write fails) and their places freed.
    import urllib.error
    end = time.time() + 10
    while True:
        try:
            urllib.request.urlopen(studio.base + "/api/events?token=" + studio.token, timeout=30).close()
            break
        except urllib.error.HTTPError as e:
            assert e.code == 503
            assert time.time() < end, "closed event streams were not freed"
            time.sleep(0.2)


def test_frames_follow_a_change(studio):
    import urllib.request
    status, r = studio.json("PUT", "/api/edits", {"edits": [bend(3.0)]}, params={"texture": "leather"})
    assert status == 200
    with urllib.request.urlopen(studio.base + "/api/events?token=" + studio.token, timeout=30) as events:
        end = time.time() + 30
        event = None
        while time.time() < end:
            line = events.readline().decode()
            if line.startswith("event: "):
                event = line[7:].strip()
            elif line.startswith("data: ") and event == "frame":
                f = json.loads(line[6:])
                if f["generation"] >= r["generation"]:
                    assert f["width"] == 96 and f["spp"] >= 1
                    break
        else:
            pytest.fail("no frame of the new generation")
    status, png = studio.request("GET", "/api/frame.png")
    assert status == 200 and png[:8] == b"\x89PNG\r\n\x1a\n"


def test_mask_from_strokes_is_set_live(studio):
    _, st = studio.json("GET", "/api/state")
    w, h = st["textures"][0]["size"]
    png = strokes_png(w, h, fg_rows=range(10, 14), bg_rows=range(40, 44))
    assert studio.json("POST", "/api/mask", png, content_type="image/png",
                       params={"texture": "leather", "method": "nosuch", "name": "m"})[0] == 400
    assert studio.json("POST", "/api/mask", b"not a png", content_type="image/png",
                       params={"texture": "leather", "method": "svm", "name": "m"})[0] == 400
    assert studio.json("POST", "/api/mask", png, content_type="image/png",
                       params={"texture": "leather", "method": "svm", "name": "bad name"})[0] == 400
    status, r = studio.json("POST", "/api/mask", png, content_type="image/png",
                            params={"texture": "leather", "method": "svm", "name": "cells"})
    assert status == 200
    job = studio.wait_job(r["job"])
    assert job["state"] == "done", job
    assert job["result"]["width"] == w and "svm" in job["stage"] and not job["result"]["cached"]
    again = studio.wait_job(studio.json("POST", "/api/mask", png, content_type="image/png",
                                        params={"texture": "leather", "method": "svm", "name": "cells"})[1]["job"])
    assert again["result"]["cached"] and again["stage"] == "read from the mask cache"
    status, mask = studio.request("GET", "/api/mask.png", params={"name": "cells"})
    assert status == 200 and mask[:8] == b"\x89PNG\r\n\x1a\n"
    _, st = studio.json("GET", "/api/state")
    assert "cells" in st["masks"]
    assert studio.json("POST", "/api/mask", png, content_type="image/png",
                       params={"texture": "leather", "method": "svm", "name": "m", "fallback": "appprop"})[0] == 400
    masked = bend(2.0)
    masked["params"].append({"type": "string", "name": "mask", "values": ["cells"]})
    assert studio.json("PUT", "/api/edits", {"edits": [masked]}, params={"texture": "leather"})[0] == 200


def test_no_lattice_fails_the_mask_unless_the_svm_fallback_is_asked_for(tmp_path):
    # Steel (matgen): R_d zero, R_s constant, so its lightness holds no pattern for pushpins.
    scene = one_texture_scene("steel", "assets/steel.exr", 'Shape "sphere"', spp=2, resolution=(64, 48))
    s = Studio(tmp_path, scene="steel.pbrt", scene_text=scene)
    try:
        assets = os.path.join(os.path.dirname(BENDRT), "scenes", "assets")
        png = open(os.path.join(assets, "steel.strokes.png"), "rb").read()
        q = {"texture": "steel", "method": "pushpins", "name": "pins"}
        job = s.wait_job(s.json("POST", "/api/mask", png, content_type="image/png", params=q)[1]["job"])
        assert job["state"] == "failed", job
        assert "pushpins could not build a tile mask: no repetition found" in job["error"] and "fall back to svm" in job["error"]
        assert "pins" not in s.json("GET", "/api/state")[1]["masks"]
        job = s.wait_job(s.json("POST", "/api/mask", png, content_type="image/png", params=dict(q, fallback="svm"))[1]["job"])
        assert job["state"] == "done", job
        assert "the mask is the SVM classification" in " ".join(job["result"]["warnings"])
        assert not job["result"]["cached"]  # and it was not cached: asked again, it is computed again
        job = s.wait_job(s.json("POST", "/api/mask", png, content_type="image/png", params=dict(q, fallback="svm"))[1]["job"])
        assert not job["result"]["cached"]
        assert "pins" in s.json("GET", "/api/state")[1]["masks"]
    finally:
        s.close()


def test_judge_compares_and_turns(studio):
    status, r = studio.json("POST", "/api/judge", {"texture": "leather-roughened"})
    assert status == 200
    assert studio.json("POST", "/api/judge", {"texture": "leather-roughened"})[0] == 409  # one at a time
    job = studio.wait_job(r["job"], timeout=300)
    assert job["state"] == "done", job
    res = job["result"]
    assert res["edit"].startswith('bend "string band"')
    assert 0 < res["all"]["ssim"] < 1 and res["all"]["pixels"] > 1000
    assert len(res["frames"]) == 8
    for f in [res["a"], res["b"], res["c"], res["ssim"]] + res["frames"]:
        status, png = studio.request("GET", "/api/file", params={"path": f})
        assert status == 200 and png[:4] == b"\x89PNG", f
    assert not [f for f in os.listdir(studio.dir) if f.startswith(".bendrt-studio")]  # hidden scene removed


def test_saved_scene_renders_the_studios_image_and_ctrl_c_stops_cleanly(tmp_path):
    s = Studio(tmp_path, args=["--preview-width", "64", "--preview-spp", "2"])
    try:
        assert s.json("PUT", "/api/edits", {"edits": [bend(1.5, "thicken"), bend(2.0)]}, params={"texture": "leather"})[0] == 200
        rough = bend(0.5)
        rough["enabled"] = False
        assert s.json("PUT", "/api/edits", {"edits": [bend(3.0), rough]}, params={"texture": "leather-roughened"})[0] == 200
        # A/B: showing a texture unedited does not change what is saved.
        assert s.json("PUT", "/api/unedited", {"unedited": True}, params={"texture": "leather"})[0] == 200
        status, saved = s.json("POST", "/api/save", {"path": "saved.pbrt"})
        assert status == 200, saved
        assert s.json("PUT", "/api/unedited", {"unedited": False}, params={"texture": "leather"})[0] == 200
        _, r = s.json("POST", "/api/render", b"")
        job = s.wait_job(r["job"], timeout=300)
        assert job["state"] == "done", job
        text = open(os.path.join(s.dir, "saved.pbrt")).read()
        assert text.count('Edit "leather" "bend"') == 2 and text.count('Edit "leather-roughened"') == 1
        out = tmp_path / "cli.exr"
        cli = subprocess.run([BENDRT, "render", os.path.join(s.dir, "saved.pbrt"), "-o", str(out), "--quiet"],
                             capture_output=True, text=True)
        assert cli.returncode == 0, cli.stderr
        assert (tmp_path / "cli.png").read_bytes() == open(os.path.join(s.output, "full.png"), "rb").read()
        # Ctrl-C while a render job runs: a clean exit, the saved scene whole.
        s.json("POST", "/api/render", b"")
        assert s.interrupt() == 0
        assert "stopped" in s.proc.stderr.read()
        assert open(os.path.join(s.dir, "saved.pbrt")).read() == text
    finally:
        s.close()

"""The Python module against the CLI and against properties it must have: renders equal
`bendrt render` bit for bit, Python edits equal Edit directives, the planes are bendrt's own
memory, errors are exceptions naming the parameter, Ctrl-C stops a render, 100 edit/render
cycles do not grow the process. Run by CTest (Python.test_live_scene) with PYTHONPATH set."""
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import bendrt

SOURCE = os.environ.get("BENDRT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
ASSETS = os.environ.get("BENDRT_ASSET_DIR", "")
DEMO = os.path.join(SOURCE, "scenes", "demo-edit.pbrt")

# A small SVBRDF scene: the matgen leather on a quad under a distant light and a sky.
SVBRDF_SCENE = """
LookAt 0 0 3  0 0 0  0 1 0
Camera "perspective" "float fov" 40
Sampler "zsobol" "integer pixelsamples" 4
Film "rgb" "integer xresolution" 64 "integer yresolution" 48 "string filename" "q.exr"
WorldBegin
LightSource "distant" "point3 from" [1 2 3] "point3 to" [0 0 0] "rgb L" [3 3 3]
Texture "maps" "spectrum" "svbrdf" "string filename" "%s/leather.exr"
%s
Material "svbrdf" "texture svbrdf" "maps"
Shape "bilinearmesh" "point3 P" [-1 -1 0 1 -1 0 -1 1 0 1 1 0] "point2 uv" [0 0 1 0 0 1 1 1]
"""


def svbrdf_scene(edit=""):
    return SVBRDF_SCENE % (ASSETS, edit)


@pytest.fixture(scope="module")
def demo():
    return bendrt.load(DEMO)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_render_equals_the_cli_bit_for_bit(demo, tmp_path):
    out = tmp_path / "cli.exr"
    subprocess.run([bendrt._executable(), "render", DEMO, "--spp", "2", "--seed", "3", "-o", str(out), "--quiet"],
                   check=True)
    cli = bendrt.read_image(str(out))[..., :3]
    py = demo.render(spp=2, seed=3)
    assert py.shape == (270, 480, 3) and py.dtype == np.float32
    assert np.array_equal(py, cli)
    # write() writes what the CLI writes: the same pixels (and a PNG beside the EXR).
    demo.write(tmp_path / "py.exr")
    assert np.array_equal(bendrt.read_image(str(tmp_path / "py.exr"))[..., :3], cli)
    assert (tmp_path / "py.png").exists()
    # A crop is the same pixels as the same crop of the CLI.
    crop = demo.render(spp=2, seed=3, crop=(0.25, 0.5, 0.5, 1.0))
    assert np.array_equal(crop, cli[135:270, 120:240])


def test_a_python_edit_equals_the_edit_directive():
    directive = bendrt.loads(svbrdf_scene('Edit "maps" "bend" "string band" "undulate" "float gain" 2'))
    live = bendrt.loads(svbrdf_scene())
    unedited = live.render(seed=1)
    live.textures["maps"].edit("bend", band="undulate", gain=2)  # an int: read as the float the operator asks for
    a, b = directive.render(seed=1), live.render(seed=1)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, unedited)
    for x, y in zip(directive.textures["maps"].planes("Rd"), live.textures["maps"].planes("Rd")):
        assert np.array_equal(x, y)
    # The directive's edit is on the stack as Python sees it.
    assert directive.textures["maps"].edits[0] == bendrt.Edit("bend", band="undulate", gain=2)


def test_planes_are_views_of_bendrts_data_and_see_an_edit(demo):
    tex = demo.textures["leather"]
    assert tex.kind == "BTF" and tex.groups["Y"] == 40
    y = tex.planes("Y")
    assert y[0].shape == (tex.size[1], tex.size[0]) and not y[0].flags.writeable
    assert y[0].__array_interface__["data"][0] == demo._live.data_address("leather", "Y")  # no copy
    base = np.stack([p.astype(np.float64) for p in y])
    # bend is linear in its gain on the stored (log) domain: x + IFFT((G - 1) F), G = 1 + (g - 1) w.
    tex.edit("bend", band="roughen", gain=2.0)
    d2 = np.stack([p.astype(np.float64) for p in tex.planes("Y")]) - base
    tex.edits[0] = tex.edits[0].replace(gain=3.0)
    d3 = np.stack([p.astype(np.float64) for p in tex.planes("Y")]) - base
    assert np.abs(d2).max() > 1e-3
    half_ulp = np.abs(base).max() * 2.0 ** -10  # the planes are float16
    assert np.abs(d3 - 2 * d2).max() <= 3 * half_ulp
    # The unedited data is untouched (copy-on-write), and clearing the stack returns to it.
    assert np.array_equal(np.stack(tex.planes("Y", edited=False)).astype(np.float64), base)
    tex.edits.clear()
    assert np.array_equal(np.stack(tex.planes("Y")).astype(np.float64), base)
    assert tex.planes("Y")[0].__array_interface__["data"][0] == y[0].__array_interface__["data"][0]


def test_the_stack_changes_and_renders_follow():
    scene = bendrt.loads(svbrdf_scene())
    tex = scene.textures["maps"]
    plain = scene.render(seed=2)
    tex.edit("bend", band="undulate", gain=0.5)
    tex.edit("bend", band="thicken", gain=2.0, group="Rs")
    both = scene.render(seed=2)
    del tex.edits[0]
    only_second = scene.render(seed=2)
    reference = bendrt.loads(svbrdf_scene('Edit "maps" "bend" "string band" "thicken" "float gain" 2 "string group" "Rs"'))
    assert np.array_equal(only_second, reference.render(seed=2))
    assert not np.array_equal(both, only_second)
    tex.edits.insert(0, bendrt.Edit("bend", band="undulate", gain=0.5))
    assert np.array_equal(scene.render(seed=2), both)
    tex.edits = []
    assert np.array_equal(scene.render(seed=2), plain)


def test_masks_blend_the_edit():
    scene = bendrt.loads(svbrdf_scene())
    tex = scene.textures["maps"]
    w, h = tex.size
    plain = scene.render(seed=4)
    tex.edit("bend", band="undulate", gain=2, mask=np.zeros((h, w)))
    assert np.array_equal(scene.render(seed=4), plain)  # alpha 0 keeps the stored values bit for bit
    tex.edits[0] = tex.edits[0].replace(mask=np.ones((h, w)))
    full = bendrt.loads(svbrdf_scene('Edit "maps" "bend" "string band" "undulate" "float gain" 2'))
    assert np.array_equal(scene.render(seed=4), full.render(seed=4))
    scene.set_mask("half", np.tile((np.arange(w) < w // 2).astype(np.float32), (h, 1)))
    tex.edits[0] = tex.edits[0].replace(mask="half")
    half = tex.planes("Rd")[0]
    edited_full = full.textures["maps"].planes("Rd")[0]
    base = tex.planes("Rd", edited=False)[0]
    assert np.array_equal(half[:, : w // 2], edited_full[:, : w // 2])
    assert np.array_equal(half[:, w // 2:], base[:, w // 2:])
    with pytest.raises(bendrt.Error) as e:
        tex.edits[0] = tex.edits[0].replace(mask=np.ones((3, 3)))
    assert "3x3" in str(e.value) and e.value.parameter == "mask"


def test_errors_are_exceptions_that_name_the_parameter():
    scene = bendrt.loads(svbrdf_scene())
    tex = scene.textures["maps"]
    with pytest.raises(bendrt.Error) as e:
        tex.edit("bend", band="undulate", gain="two")
    assert e.value.parameter == "gain" and '"gain": parameter has type "string"' in str(e.value)
    with pytest.raises(bendrt.Error) as e:
        tex.edit("bend", band="undulate", gian=2)
    assert e.value.parameter == "gian" and "gian" in str(e.value)
    with pytest.raises(bendrt.Error) as e:
        tex.edit("blend", gain=2)
    assert "unknown" in str(e.value) and "bend" in str(e.value)
    with pytest.raises(bendrt.Error) as e:
        tex.edit("bend", band="undulate", gain=2, group="Q")
    assert e.value.parameter == "group" and "Rd" in str(e.value)
    with pytest.raises(bendrt.Error):
        tex.edit("bend", band="undulate", gain=2, mask="nowhere")
    assert len(tex.edits) == 0  # a failed change leaves the stack as it was
    with pytest.raises(KeyError):
        scene.textures["nope"]
    with pytest.raises(bendrt.Error) as e:
        bendrt.load("/nonexistent/scene.pbrt")
    assert "/nonexistent/scene.pbrt" in str(e.value)
    with pytest.raises(bendrt.Error):
        scene.render(spp=0)


def test_docstrings_come_from_the_registries():
    doc = bendrt.Texture.edit.__doc__
    for name in bendrt.operators:
        assert "### edit `%s`" % name in doc
    assert "string group" in doc
    assert "### edit `bend`" in bendrt.help("edits")


def test_images_display_in_jupyter(demo):
    png = demo.render(spp=1, seed=0, crop=(0, 0.1, 0, 0.1))._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_ctrl_c_stops_a_render_and_leaves_the_scene_usable(demo):
    expected = demo.render(spp=1, seed=5, crop=(0, 0.25, 0, 0.25))
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        demo.render(spp=4096, seed=5)  # minutes, were it not stopped
    assert time.monotonic() - t0 < 20
    timer.join()
    assert np.array_equal(demo.render(spp=1, seed=5, crop=(0, 0.25, 0, 0.25)), expected)


def test_no_leak_over_100_edit_render_cycles():
    scene = bendrt.loads(svbrdf_scene())
    tex = scene.textures["maps"]

    def cycle(i):
        tex.edits = [bendrt.Edit("bend", band="undulate", gain=1.5 + 0.01 * i)]
        scene.render(spp=1, seed=i)

    for i in range(20):
        cycle(i)
    before = rss_bytes()
    for i in range(20, 120):
        cycle(i)
    grown = rss_bytes() - before
    assert grown < 8 << 20, "resident memory grew by %.1f MB over 100 cycles" % (grown / 2**20)


def test_the_clis_mask_and_compare_as_functions(demo):
    alpha = bendrt.mask("svm", os.path.join(ASSETS, "leather.exr"), os.path.join(ASSETS, "leather.strokes.png"))
    truth = bendrt.read_image(os.path.join(ASSETS, "leather.mask.png"))
    truth = truth if truth.ndim == 2 else truth[..., 0]
    assert alpha.shape == truth.shape
    inter = np.logical_and(alpha >= 0.5, truth > 0.5).sum()
    union = np.logical_or(alpha >= 0.5, truth > 0.5).sum()
    assert inter / union > 0.8
    # Where pushpins finds no lattice (steel: no pattern in its lightness) it raises, unless the
    # SVM fallback is asked for, which then warns and gives the SVM's mask.
    steel, steel_strokes = os.path.join(ASSETS, "steel.exr"), os.path.join(ASSETS, "steel.strokes.png")
    with pytest.raises(bendrt.Error, match='no repetition found.*fallback="svm"'):
        bendrt.mask("pushpins", steel, steel_strokes)
    with pytest.warns(bendrt.Warning, match="the mask is the SVM classification"):
        fallen = bendrt.mask("pushpins", steel, steel_strokes, fallback="svm")
    assert np.array_equal(fallen, bendrt.mask("svm", steel, steel_strokes))
    # The pattern plane: a name the material lacks is an error listing those it has.
    with pytest.raises(bendrt.Error, match=r'pattern "nope": no such plane \(auto, lightness, Rd.R'):
        bendrt.mask("pushpins", steel, steel_strokes, pattern="nope")
    with pytest.raises(bendrt.Error, match='no repetition found in the plane "lightness"'):
        bendrt.mask("pushpins", steel, steel_strokes, pattern="lightness")
    r = bendrt.compare(DEMO, "leather", 'bend "string band" "roughen" "float gain" 2.5', spp=1, seed=0)
    assert r["a"].shape == r["b"].shape == r["c"].shape
    assert 0 < r["all"]["ssim"] <= 1 and r["all"]["pixels"] > 0


def test_material_parameters_change_live():
    text = """LookAt 0 0 4  0 0 0  0 1 0
Camera "perspective" "float fov" 50
Film "rgb" "integer xresolution" 40 "integer yresolution" 30
WorldBegin
LightSource "distant" "point3 from" [1 2 3] "point3 to" [0 0 0] "rgb L" [3 3 3]
MakeNamedMaterial "m" "string type" "conductor" "float roughness" %s
NamedMaterial "m"
Shape "sphere"
"""
    scene = bendrt.loads(text % "0.1")
    m = scene.materials["m"]
    assert m.type == "conductor" and m.params["roughness"] == pytest.approx(0.1)
    m.set(roughness=0.4)
    assert np.array_equal(scene.render(seed=1), bendrt.loads(text % "0.4").render(seed=1))
    with pytest.raises(bendrt.Error) as e:
        m.set(roughnes=0.2)
    assert e.value.parameter == "roughnes"
    assert "roughnes" not in m.params


def test_threads_share_a_scene_without_deadlock():
    scene = bendrt.loads(svbrdf_scene())
    tex = scene.textures["maps"]
    errors = []

    def renders():
        try:
            for i in range(15):
                scene.render(spp=1, seed=i)
                tex.planes("Rd")
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    def edits():
        try:
            for i in range(15):
                tex.edits = [bendrt.Edit("bend", band="undulate", gain=1 + 0.1 * i)]
        except Exception as e:  # pragma: no cover
            errors.append(e)

    threads = [threading.Thread(target=renders), threading.Thread(target=edits)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in threads), "deadlock"
    assert not errors
    # The last edit won, and render() without spp is the scene file's spp again.
    reference = bendrt.loads(svbrdf_scene('Edit "maps" "bend" "string band" "undulate" "float gain" %r' % (1 + 0.1 * 14)))
    assert np.array_equal(scene.render(seed=3), reference.render(seed=3))


def test_save_writes_a_scene_that_renders_the_same(tmp_path):
    scene_file = tmp_path / "scene.pbrt"
    scene_file.write_text(svbrdf_scene('Edit "maps" "bend" "string band" "undulate" "float gain" 2'))
    scene = bendrt.load(scene_file)
    tex = scene.textures["maps"]
    w, h = tex.size
    tex.edits[0] = tex.edits[0].replace(gain=3)
    tex.edit("bend", band="thicken", gain=0.5, group="Rs", mask=np.linspace(0, 1, w * h).reshape(h, w))
    expected = scene.render(seed=6)
    written = scene.save(tmp_path / "saved.pbrt")
    assert len(written) == 2 and all(os.path.exists(f) for f in written)
    subprocess.run([bendrt._executable(), "render", str(tmp_path / "saved.pbrt"), "--seed", "6", "-o",
                    str(tmp_path / "saved.exr"), "--quiet"], check=True)
    assert np.array_equal(bendrt.read_image(str(tmp_path / "saved.exr"))[..., :3], expected)
    with pytest.raises(bendrt.Error):
        scene.save(tmp_path / "scene.pbrt")


def test_turntable_and_cortex_learn_run_the_cli(tmp_path):
    frames = bendrt.turntable(DEMO, tmp_path / "tt", frames=2, spp=1, seed=0, rotate="environment")
    assert len(frames) == 2 and frames[0].shape == (270, 480, 3)
    # Frame 0 is the plain render (angle 0 returns the description untouched).
    assert np.array_equal(frames[0], bendrt.load(DEMO).render(spp=1, seed=0))
    assert not np.array_equal(frames[0], frames[1])
    rng = np.random.default_rng(1)
    train = tmp_path / "train.png"
    bendrt.Image(rng.random((64, 64, 3))).write_png(train)
    op = bendrt.cortex.learn("identity", tmp_path / "id.json", "--train", train, "--size", "64")
    assert os.path.exists(op)
    scene = bendrt.loads(svbrdf_scene())
    scene.textures["maps"].edit("cortex", operator=str(op), strength=1)  # an operator file from Python
    with pytest.raises(bendrt.Error) as e:
        bendrt.cortex.learn("sharpen", tmp_path / "x.json", "--train", train)
    assert "sharpen" in str(e.value)


def test_turntable_and_compare_of_the_live_scene(tmp_path):
    scene_file = tmp_path / "scene.pbrt"
    scene_file.write_text(svbrdf_scene())
    scene = bendrt.load(scene_file)
    scene.textures["maps"].edit("bend", band="undulate", gain=2.5, mask=np.full((256, 256), 0.5))
    frames = scene.turntable(tmp_path / "tt", frames=2, spp=1, seed=0)
    assert np.array_equal(frames[0], scene.render(spp=1, seed=0))  # the live edit is in the turntable
    r = scene.compare("maps", 'bend "string band" "thicken" "float gain" 2 "string group" "Rs"', spp=1, seed=0)
    assert np.array_equal(r["a"], scene.render(spp=1, seed=0))
    assert sorted(os.listdir(tmp_path)) == ["scene.pbrt", "tt"]  # the hidden saved files are gone

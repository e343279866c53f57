"""bendrt from Python: load a scene once, edit its measured materials, render again.

    import bendrt
    scene = bendrt.load("scenes/demo-edit.pbrt")
    leather = scene.textures["leather"]
    leather.edit("bend", band="roughen", gain=2.0)     # the Edit directive's parameters
    image = scene.render(spp=4, seed=0)                # H x W x 3 float32 (linear RGB)
    leather.edits[0] = leather.edits[0].replace(gain=3.0)
    image3 = scene.render(spp=4, seed=0)               # only the edit and the render run again

A scene is a live bendrt scene: parsed, its textures loaded and its BVH built once. Changing an
edit re-applies that texture's edits from the changed one on, re-creates the materials that
read the texture and renders; nothing else is done again. Errors are bendrt.Error (a
ValueError) with the same text as the scene parser's; an edit's error names its parameter
(Error.parameter). Warnings of the renderer (clamped texels, ignored parameters) are Python
warnings of class bendrt.Warning.
"""
import contextlib
import itertools
import os
import subprocess
import tempfile
from collections.abc import Mapping, MutableSequence

import numpy as np

from . import _paths

# What `bendrt` finds beside its executable, the module finds through the build's paths (an
# environment that sets these already wins).
os.environ.setdefault("BENDRT_HEAVY_LIBRARY", _paths.BENDRT_HEAVY_LIBRARY)
os.environ["BENDRT_ASSET_PATH"] = os.pathsep.join(
    p for p in (os.environ.get("BENDRT_ASSET_PATH", ""), _paths.BENDRT_SCENES_DIR) if p)

from . import _bendrt  # noqa: E402
from ._bendrt import Error, read_image  # noqa: E402

Warning = _bendrt.Warning
__version__ = _bendrt.version
__all__ = ["load", "loads", "Scene", "Texture", "Material", "Edit", "EditStack", "Image", "Error", "Warning",
           "read_image", "mask", "compare", "turntable", "cortex", "help", "operators"]

# name -> markdown documentation, from the edit-operator registry (as `bendrt help edits`).
operators = {name: doc for name, doc, _linear in _bendrt.operators()}


def help(topic=""):
    """The reference of `bendrt help TOPIC` (materials, textures, shapes, lights, edits, masks)."""
    return _bendrt.help(topic)


class Image(np.ndarray):
    """An H x W x 3 float32 array of linear RGB that Jupyter shows (sRGB, clamped, as the PNGs)."""

    def __new__(cls, array):
        return np.ascontiguousarray(array, dtype=np.float32).view(cls)

    def _repr_png_(self):
        if self.ndim != 3 or self.shape[2] != 3:
            return None
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "image.png")
            _bendrt.write_png(path, np.asarray(self))
            with open(path, "rb") as f:
                return f.read()

    def write_png(self, path):
        """Writes the sRGB-encoded, clamped 8-bit PNG bendrt writes beside every EXR."""
        _bendrt.write_png(os.fspath(path), np.asarray(self))


_mask_names = itertools.count(1)


class Edit:
    """One edit of a texture's stack: an operator, its parameters and an optional mask.

    Parameters are the `Edit` directive's, as keyword arguments: `Edit("bend", band="roughen",
    gain=2.0)` is `Edit "tex" "bend" "string band" "roughen" "float gain" 2`; the operator is
    positional, so `Edit("cortex", operator="edge.json")` names the cortex operator's file. `mask` is the name
    of a scene `Mask` or an array of alpha values (rows x columns of the texture, in [0, 1]).
    Edits are values: change one with replace() and assign it back into the stack.
    """

    __slots__ = ("operator", "params", "mask", "_mask_name")

    def __init__(self, op, /, mask=None, **params):
        # `op` positional-only: "operator" is a parameter name too (the cortex operator's file).
        self.operator = str(op)
        self.params = dict(params)
        if mask is not None and not isinstance(mask, str):
            mask = np.array(mask, dtype=np.float32)  # a copy: the edit keeps the values it was given
            mask.setflags(write=False)
            self._mask_name = "python mask %d" % next(_mask_names)
        else:
            self._mask_name = mask
        self.mask = mask

    def replace(self, mask=..., **params):
        """A copy with some parameters (or the mask) changed."""
        merged = dict(self.params)
        merged.update(params)
        return Edit(self.operator, mask=self.mask if mask is ... else mask, **merged)

    def _spec(self):
        return (self.operator, self.params, self._mask_name)

    def __eq__(self, other):
        if not isinstance(other, Edit):
            return NotImplemented
        same_mask = (self.mask is other.mask or (isinstance(self.mask, str) and self.mask == other.mask) or
                     (isinstance(self.mask, np.ndarray) and isinstance(other.mask, np.ndarray) and
                      np.array_equal(self.mask, other.mask)))
        return self.operator == other.operator and self.params == other.params and same_mask

    def __repr__(self):
        args = [repr(self.operator)] + ["%s=%r" % kv for kv in self.params.items()]
        if self.mask is not None:
            args.append("mask=%r" % (self.mask if isinstance(self.mask, str) else "<%dx%d array>" % self.mask.shape[::-1]))
        return "Edit(%s)" % ", ".join(args)


class EditStack(MutableSequence):
    """A texture's edits, in order (first the scene file's `Edit` directives). Every change —
    append, assignment, deletion, insert, clear — is applied at once; one that fails raises
    bendrt.Error and leaves the stack and the scene as they were."""

    def __init__(self, texture):
        self._texture = texture
        self._items = [Edit(d["operator"], mask=d["mask"], **d["params"])
                       for d in texture._scene._live.edits(texture.name)]

    def _commit(self, items):
        items = [e if isinstance(e, Edit) else Edit(*e) for e in items]
        self._texture._scene._set_edits(self._texture.name, items)
        self._items = items

    def __getitem__(self, i):
        return self._items[i]

    def __len__(self):
        return len(self._items)

    def __setitem__(self, i, edit):
        items = list(self._items)
        items[i] = edit
        self._commit(items)

    def __delitem__(self, i):
        items = list(self._items)
        del items[i]
        self._commit(items)

    def insert(self, i, edit):
        items = list(self._items)
        items.insert(i, edit)
        self._commit(items)

    def clear(self):
        self._commit([])

    def extend(self, edits):
        self._commit(list(self._items) + list(edits))

    def set(self, edits):
        """Replaces the whole stack in one change."""
        self._commit(list(edits))

    def __repr__(self):
        return "EditStack(%r)" % self._items


class Texture:
    """An editable (measured) texture of a live scene: a BTF's eigen-textures or SVBRDF maps."""

    def __init__(self, scene, name):
        self._scene = scene
        self.name = name
        self._edits = None

    @property
    def _info(self):
        return self._scene._live.texture_info(self.name)

    @property
    def kind(self):
        """"BTF" or "SVBRDF maps"."""
        return self._info["kind"]

    @property
    def size(self):
        """(width, height) in texels."""
        return tuple(self._info["size"])

    @property
    def groups(self):
        """{group name: number of planes}, the default group first (what "string group" names)."""
        return dict(self._info["groups"])

    @property
    def mm_per_texel(self):
        return self._info["mm_per_texel"]

    def planes(self, group=None, edited=True):
        """The group's planes (eigen-textures or maps) as read-only numpy views of bendrt's own
        data, without copying: each rows x columns, in the stored precision (a BTF's may be
        float16) and domain (a BTF's Y holds ln(Y + 1e-5)). `edited=False` gives the data as the
        Texture directive loaded it."""
        return self._scene._live.planes(self.name, group or "", edited)

    @property
    def edits(self):
        if self._edits is None:
            self._edits = EditStack(self)
        return self._edits

    @edits.setter
    def edits(self, edits):
        self.edits.set(edits)

    def edit(self, op, /, mask=None, **params):
        edit = Edit(op, mask=mask, **params)
        self.edits.append(edit)
        return edit

    def __repr__(self):
        return "<bendrt.Texture %r: %s %dx%d, groups %s, %d edits>" % (
            self.name, self.kind, *self.size, ", ".join(self.groups), len(self.edits))


def _edit_doc():
    parts = ["Appends an edit (operator, keyword parameters as in the scene file's Edit directive;\n"
             "mask: a scene Mask name or an alpha array) and applies it. Returns the Edit.\n",
             _bendrt.edit_common_doc]
    parts += [doc for doc in operators.values()]
    return "\n\n".join(parts)


Texture.edit.__doc__ = _edit_doc()
Edit.__doc__ += "\n\n" + "\n\n".join(operators.values())


class Material:
    """A material of a live scene ("Material #N" for the N-th Material directive, or a named
    one): its type and parameters as the scene file (and changes since) give them."""

    def __init__(self, scene, name):
        self._scene = scene
        self.name = name

    @property
    def type(self):
        return self._scene._live.material(self.name)["type"]

    @property
    def params(self):
        """{name: value} (a copy: change them with set())."""
        return self._scene._live.material(self.name)["params"]

    def set(self, **params):
        """Changes parameters and re-creates the material (and the mixes that read it); the
        shapes use it at the next render. A name keeps its parameter's type (`roughness=0.2`);
        for a new parameter or another type give "type name" keys:
        `m.set(**{"rgb reflectance": [0.5, 0.2, 0.1]})`, `m.set(**{"texture reflectance": "t"})`.
        Errors (bad or unused parameters) raise bendrt.Error and change nothing."""
        self._scene._live.set_material(self.name, params)

    def __repr__(self):
        return "<bendrt.Material %r: %s %r>" % (self.name, self.type, self.params)


class _Materials(Mapping):
    def __init__(self, scene):
        self._scene = scene

    def __getitem__(self, name):
        if name not in self._scene._live.materials():
            raise KeyError("%r: no material of that name (%s)" % (name, ", ".join(self._scene._live.materials())))
        return Material(self._scene, name)

    def __iter__(self):
        return iter(self._scene._live.materials())

    def __len__(self):
        return len(self._scene._live.materials())


class _Textures(Mapping):
    def __init__(self, scene):
        self._scene = scene
        self._cache = {}

    def __getitem__(self, name):
        if name not in self._cache:
            names = self._scene._live.editable_textures()
            if name not in names:
                raise KeyError("%r: no editable texture of that name (%s)" % (name, ", ".join(names) or "none"))
            self._cache[name] = Texture(self._scene, name)
        return self._cache[name]

    def __iter__(self):
        return iter(self._scene._live.editable_textures())

    def __len__(self):
        return len(self._scene._live.editable_textures())


class Scene:
    """A live scene (bendrt.load). render() gives the pixels `bendrt render` writes for the same
    spp and seed; textures[name] are its editable textures."""

    def __init__(self, live):
        self._live = live
        self._masks_set = set()
        self.textures = _Textures(self)
        self.materials = _Materials(self)

    @property
    def filename(self):
        return self._live.filename

    @property
    def resolution(self):
        """(width, height) of the full image."""
        return tuple(self._live.resolution)

    def render(self, spp=None, seed=None, threads=None, crop=None, progress=None):
        """Renders and returns an Image (H x W x 3 float32 linear RGB, the crop window's pixels).

        spp, seed, threads and crop (x0, x1, y0, y1 in [0, 1]) override the scene file as
        `bendrt render --spp --seed --threads --crop` do. progress: a progress bar on stderr
        (default: when stderr is a terminal). The GIL is released while rendering; Ctrl-C stops
        the render and raises KeyboardInterrupt, leaving the scene usable."""
        if progress is None:
            progress = os.isatty(2)
        return Image(self._live.render(spp, seed, threads, None if crop is None else tuple(crop), bool(progress)))

    @property
    def last_render_seconds(self):
        return self._live.last_render_seconds

    def write(self, path):
        """Writes the last render as `bendrt render` does: EXR (with metadata) plus a PNG beside
        it, or only the PNG for a .png name; through a temporary file and a rename."""
        self._live.write(os.fspath(path))

    def save(self, path):
        """Writes the scene as scene text with its edits as they are now: the scene file with its
        Edit directives replaced by the current stacks, changed materials rewritten, and masks
        set from Python written beside it as EXR files (`Mask "name" "image"`). `bendrt render`
        of the saved file gives this scene's image (same spp and seed). The file goes in the
        scene file's directory, where its relative names resolve. Returns the files written."""
        return self._live.save(os.fspath(path))

    @contextlib.contextmanager
    def _saved(self):
        """The scene saved (with its live edits) to a hidden file beside its own, removed after."""
        d = os.path.dirname(os.path.abspath(self.filename))
        written = self.save(os.path.join(d, ".bendrt-live-%d-%x.pbrt" % (os.getpid(), id(self))))
        try:
            yield written[0]
        finally:
            for f in written:
                with contextlib.suppress(OSError):
                    os.remove(f)

    def turntable(self, out_dir, **options):
        """bendrt.turntable of this scene as it is now, live edits included (saved to a hidden
        file beside the scene file for the CLI, then removed: the scene's directory must be
        writable). Options as bendrt.turntable."""
        with self._saved() as path:
            return turntable(path, out_dir, **options)

    def compare(self, texture, edit, spp=None, seed=None):
        """bendrt.compare of this scene as it is now (live edits included) against one more edit."""
        with self._saved() as path:
            return compare(path, texture, edit, spp=spp, seed=seed)

    def set_mask(self, name, alpha):
        """Defines or replaces mask `name` (rows x columns in [0, 1]) that edits can name;
        edits already naming it are applied again."""
        self._live.set_mask(name, np.asarray(alpha, dtype=np.float32))
        self._masks_set.add(name)

    def mask(self, name):
        """The alpha of a scene Mask (computed now if no edit used it yet)."""
        return self._live.mask(name)

    def _set_edits(self, texture, edits):
        for e in edits:
            if isinstance(e.mask, np.ndarray) and e._mask_name not in self._masks_set:
                self._live.set_mask(e._mask_name, e.mask)
                self._masks_set.add(e._mask_name)
        self._live.set_edits(texture, [e._spec() for e in edits])

    def __repr__(self):
        return "<bendrt.Scene %r %dx%d, editable textures: %s>" % (
            self.filename, *self.resolution, ", ".join(self.textures) or "none")


def load(path):
    """Parses and creates a pbrt-v4 scene file (what `bendrt render` does before rendering)."""
    return Scene(_bendrt.load(os.fspath(path)))


def loads(text, directory="."):
    """A scene from text; relative file names resolve against `directory`."""
    return Scene(_bendrt.load_string(text, os.fspath(directory)))


def mask(method, material, strokes, seed=1, fallback=None, pattern="auto"):
    """A mask from strokes (`bendrt mask METHOD MATERIAL --strokes S`): method pushpins, svm or
    appprop; material an SVBRDF EXR or .btf path, or a Texture of a live scene (as it is edited
    now); strokes a red (foreground) / blue (background) image path, or an H x W x 3 array in
    [0, 1]. Returns alpha, rows x columns float32. Where pushpins finds no lattice it raises
    bendrt.Error, unless fallback="svm" (then the SVM mask, with a bendrt.Warning saying why).
    pattern: the plane pushpins finds the repetition on (`bendrt mask --pattern`): "auto",
    "lightness", "pca", "svm" or a plane's name."""
    fallback = fallback or ""
    if isinstance(material, Texture):
        material = (material._scene._live, material.name)
    else:
        material = os.fspath(material)
    if isinstance(strokes, (str, os.PathLike)):
        return _bendrt.stroke_mask(method, material, os.fspath(strokes), seed, fallback, pattern)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "strokes.png")
        _bendrt.write_png(path, np.asarray(strokes, dtype=np.float32))
        return _bendrt.stroke_mask(method, material, path, seed, fallback, pattern)


def compare(scene, texture, edit, spp=None, seed=None):
    """Material space vs image space (`bendrt compare`): the scene unedited (a), edited at load
    time (b) and a edited in image space (c), with SSIM/PSNR over the texture's pixels (all,
    frontal, grazing). edit is the Edit's text: 'bend "string band" "roughen" "float gain" 2'."""
    r = _bendrt.compare(os.fspath(scene), texture, edit, spp, seed)
    for k in ("a", "b", "c"):
        r[k] = Image(r[k])
    return r


def _executable():
    return os.environ.get("BENDRT_EXECUTABLE", _paths.BENDRT_EXECUTABLE)


def _run_cli(args):
    p = subprocess.run([_executable()] + [os.fspath(a) for a in args], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise Error(p.stderr.strip() or "bendrt %s failed (exit %d)" % (args[0], p.returncode))
    return p.stdout


def turntable(scene, out_dir, frames=36, degrees=None, rotate=None, spp=None, seed=None, threads=None, video=None):
    """`bendrt turntable SCENE -o OUT_DIR --frames N ...` (the CLI itself, run as a process):
    OUT_DIR/frame_NNNN.exr/.png, the contact sheet and, with video=PATH, an H.264 MP4. Returns
    the frames as Images, in order."""
    out_dir = os.fspath(out_dir)
    args = ["turntable", scene, "-o", out_dir, "--frames", str(frames), "--quiet"]
    for flag, v in (("--degrees", degrees), ("--rotate", rotate), ("--spp", spp), ("--seed", seed),
                    ("--threads", threads), ("--video", video)):
        if v is not None:
            args += [flag, str(v)]
    _run_cli(args)
    names = sorted(f for f in os.listdir(out_dir) if f.startswith("frame_") and f.endswith(".exr")
                   and not f.endswith(".partial.exr"))
    return [Image(read_image(os.path.join(out_dir, f))[..., :3]) for f in names]


class cortex:
    """Cortex operators (thesis Ch. 5): `bendrt cortex learn` from Python."""

    @staticmethod
    def learn(operator, out, *args):
        """`bendrt cortex learn OPERATOR -o OUT ARGS...` (the CLI itself, run as a process; see
        `bendrt cortex learn --help` for ARGS, e.g. "--train", "a.png", "--size", "64"). Returns
        the operator file's path, for Edit("cortex", operator=path)."""
        _run_cli(["cortex", "learn", operator, "-o", out, "--quiet"] + [os.fspath(a) for a in args])
        return os.fspath(out)

// The Python module's C++ half (`bendrt._bendrt`, pybind11): a LiveScene per `bendrt.load`, its
// editable textures' data as zero-copy numpy views, edit stacks set from Python values, renders
// that release the GIL and stop on Ctrl-C, and the CLI's mask and comparison as functions.
// python/bendrt/__init__.py is the Python half (the edit list, images for Jupyter).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/image_file.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/svbrdf_maps.h"
#include "python/python_params.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"
#include "renderer/render/compare.h"
#include "renderer/render/live_scene.h"
#include "renderer/render/reference.h"
#include "renderer/render/scene_save.h"
#include "renderer/scene/parser.h"

namespace py = pybind11;

namespace bendrt {
namespace {

py::object ErrorType() { return py::module_::import("bendrt._bendrt").attr("Error"); }

// Raises bendrt.Error with the messages (and, for an edit, the parameter they name).
[[noreturn]] void RaiseUserError(const UserError &e, const PythonEditLocations *where = nullptr) {
    py::list messages;
    std::string text, parameter;
    for (const auto &m : e.Messages()) {
        std::string shown = m;
        if (where) shown = where->Describe(m, parameter.empty() ? &parameter : nullptr);
        messages.append(shown);
        text += (text.empty() ? "" : "\n") + shown;
    }
    py::object exc = ErrorType()(text.empty() ? std::string("error") : text);
    exc.attr("messages") = messages;
    exc.attr("parameter") = parameter.empty() ? py::object(py::none()) : py::object(py::str(parameter));
    PyErr_SetObject(ErrorType().ptr(), exc.ptr());
    throw py::error_already_set();
}

// Warnings of the C++ side (clamp counts, ignored parameters) become Python warnings once the
// call returns; the sink may be called from any thread.
class WarningQueue {
  public:
    WarningQueue() {
        SetDiagnosticSink([this](const std::string &line) {
            std::lock_guard<std::mutex> lock(mutex_);
            lines_.push_back(line);
        });
    }
    void Flush(const PythonEditLocations *where = nullptr) {
        std::vector<std::string> lines;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            lines.swap(lines_);
        }
        if (lines.empty()) return;
        py::object warn = py::module_::import("warnings").attr("warn");
        py::object category = py::module_::import("bendrt._bendrt").attr("Warning");
        for (auto l : lines) {
            if (l.rfind("Warning: ", 0) == 0) l = l.substr(9);
            if (where) l = where->Describe(l, nullptr);
            warn(l, category, 3);
        }
    }

  private:
    std::mutex mutex_;
    std::vector<std::string> lines_;
};

WarningQueue &Warnings() {
    static WarningQueue *q = new WarningQueue;  // lives as long as the interpreter
    return *q;
}

// Runs f, turning UserError into bendrt.Error and queued warnings into Python warnings.
template <typename F> auto Guarded(F &&f, const PythonEditLocations *where = nullptr) {
    struct FlushAtExit {
        const PythonEditLocations *where;
        ~FlushAtExit() {
            if (!PyErr_Occurred()) Warnings().Flush(where);
        }
    } flush{where};
    try {
        return f();
    } catch (const UserError &e) {
        RaiseUserError(e, where);
    }
}

struct PyScene {
    std::unique_ptr<LiveScene> live;
    std::optional<RenderedImageFiles> last;
    RenderOptions lastOptions;
    std::mutex mutex;  // one change or render at a time, even from several Python threads
};

// The scene's lock, taken without the GIL: a thread that holds it may need the GIL (to raise, to
// check signals), so no thread may wait for it while holding the GIL.
std::unique_lock<std::mutex> Lock(PyScene &s) {
    std::unique_lock<std::mutex> lock(s.mutex, std::defer_lock);
    py::gil_scoped_release nogil;
    lock.lock();
    return lock;
}

std::shared_ptr<const EditableData> DataOf(PyScene &s, const std::string &texture, bool edited) {
    const TextureEditStack &st = s.live->EditStack(texture);
    return (edited ? st.Current() : st.base)->EditData();
}

// Zero-copy read-only views of a group's planes, each kept alive by the data it views.
py::list PlaneViews(std::shared_ptr<const EditableData> data, const std::string &group) {
    auto groups = data->EditGroups();
    auto it = std::find_if(groups.begin(), groups.end(), [&](const EditGroup &g) { return g.name == group; });
    if (it == groups.end()) {
        std::string names;
        for (const auto &g : groups) names += (names.empty() ? "" : ", ") + g.name;
        throw UserError("\"" + group + "\" is not a group of this " + data->Kind() + " (" + names + ")");
    }
    auto *holder = new std::shared_ptr<const EditableData>(data);
    py::capsule owner(holder, [](void *p) { delete static_cast<std::shared_ptr<const EditableData> *>(p); });
    const ssize_t w = data->Width(), h = data->Height();
    py::list views;
    if (auto *btf = dynamic_cast<const DfmfBtf *>(data.get())) {
        // Eigen-texture k of a channel is column k of its SxV factor: one row per texel, in the
        // file's precision, rows Pitch() bytes apart (channels interleaved).
        const FactorMatrix &f = btf->SxV(int(it - groups.begin()));
        const bool half = f.Type() == FactorMatrix::Scalar::Half;
        py::dtype dt = half ? py::dtype("float16") : py::dtype::of<float>();
        const ssize_t pitch = ssize_t(f.Pitch()), bytes = ssize_t(f.ScalarBytes());
        for (uint32_t k = 0; k < f.K(); ++k) {
            py::array a(dt, {h, w}, {w * pitch, pitch}, static_cast<const uint8_t *>(f.Row(0)) + k * bytes, owner);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            views.append(a);
        }
        return views;
    }
    auto *maps = dynamic_cast<const SvbrdfMaps *>(data.get());
    if (!maps) throw UserError("planes: not available for " + data->Kind());
    for (int i : it->planes) {
        py::array_t<float> a({h, w}, {w * ssize_t(sizeof(float)), ssize_t(sizeof(float))}, maps->Stack().Plane(i).data(),
                             owner);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        views.append(a);
    }
    return views;
}

RenderOptions OptionsFrom(std::optional<int> spp, std::optional<int> seed, std::optional<int> threads,
                          std::optional<std::array<float, 4>> crop, bool progress) {
    RenderOptions o;  // the scene file's, unless given: not those of the last render
    if (spp) {
        if (*spp <= 0) throw UserError("render: spp must be positive");
        o.spp = *spp;
    }
    if (seed) {
        if (*seed < 0) throw UserError("render: seed must be non-negative");
        o.seed = *seed;
    }
    if (threads) {
        if (*threads < 0) throw UserError("render: threads must be non-negative (0: all cores)");
        o.threads = *threads;
    }
    if (crop) {
        const auto &c = *crop;
        for (float v : c)
            if (!(v >= 0 && v <= 1)) throw UserError("render: crop values must lie in [0, 1] (NDC, x0 x1 y0 y1)");
        if (c[0] >= c[1] || c[2] >= c[3]) throw UserError("render: crop needs x0 < x1 and y0 < y1");
        o.crop = c;
    }
    o.quiet = !progress;
    return o;
}

// Renders on a worker thread while this one, without the GIL, wakes every 50 ms to let Python
// handle signals: Ctrl-C cancels the render (the tiles stop) and raises KeyboardInterrupt.
RenderedImageFiles RenderReleasingGil(LiveScene &live, const RenderOptions &o) {
    std::atomic<bool> cancel{false};
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::optional<RenderedImageFiles> result;
    std::exception_ptr error;
    std::thread worker([&] {
        try {
            result = live.Render(o, &cancel);
        } catch (...) {
            error = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(m);
        done = true;
        cv.notify_all();
    });
    for (;;) {
        {
            py::gil_scoped_release nogil;
            std::unique_lock<std::mutex> lock(m);
            if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
        }
        if (PyErr_CheckSignals() != 0) {
            cancel = true;
            {
                py::gil_scoped_release nogil;
                worker.join();
            }
            throw py::error_already_set();
        }
    }
    worker.join();
    if (error) std::rethrow_exception(error);
    return std::move(*result);
}

py::array_t<float> PixelsOf(const Film &film) {
    const PixelBounds &b = film.Bounds();
    py::array_t<float> a({ssize_t(b.Height()), ssize_t(b.Width()), ssize_t(3)});
    float *out = a.mutable_data();
    std::vector<RGB> px = film.Pixels();
    for (size_t i = 0; i < px.size(); ++i)
        for (int c = 0; c < 3; ++c) out[i * 3 + c] = px[i][c];
    return a;
}

py::array_t<float> ImageArray(int w, int h, int channels, const float *data) {
    py::array_t<float> a(channels == 1 ? std::vector<ssize_t>{h, w} : std::vector<ssize_t>{h, w, channels});
    std::copy(data, data + size_t(w) * h * channels, a.mutable_data());
    return a;
}

py::dict EditAsDict(const EditEntity &e) {
    py::dict params;
    py::object mask = py::none();
    for (const auto &p : e.params.Parameters()) {
        if (p.name == "mask" && p.strings.size() == 1) {
            mask = py::str(p.strings[0]);
            continue;
        }
        params[py::str(p.name)] = PythonValueOf(p);
    }
    py::dict d;
    d["operator"] = e.type;
    d["params"] = params;
    d["mask"] = mask;
    d["location"] = e.loc.ToString();
    return d;
}

}  // namespace
}  // namespace bendrt

using namespace bendrt;

PYBIND11_MODULE(_bendrt, m) {
    m.doc() = "bendrt's C++ core: live scenes, edits, renders (see the bendrt package)";
    py::register_exception<UserError>(m, "Error", PyExc_ValueError);
    m.attr("Warning") = py::handle(PyExc_UserWarning);
    m.attr("version") = BENDRT_VERSION_STRING;
    Warnings();  // diagnostics from here on become Python warnings

    py::class_<PyScene, std::shared_ptr<PyScene>>(m, "LiveScene")
        .def_property_readonly("filename", [](PyScene &s) { return s.live->Description().filename; })
        .def_property_readonly("resolution",
                               [](PyScene &s) { return std::make_pair(s.live->Scene().Resolution().x, s.live->Scene().Resolution().y); })
        .def_property_readonly("spp", [](PyScene &s) { return s.live->Scene().GetSampler().SamplesPerPixel(); })
        .def("editable_textures", [](PyScene &s) {
            auto lock = Lock(s);
            return s.live->EditableTextures();
        })
        .def("texture_info",
             [](PyScene &s, const std::string &name) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     auto d = DataOf(s, name, true);
                     py::dict info;
                     info["kind"] = d->Kind();
                     info["size"] = std::make_pair(d->Width(), d->Height());
                     info["mm_per_texel"] = d->MmPerTexel();
                     py::list groups;
                     for (const auto &g : d->EditGroups()) groups.append(py::make_tuple(g.name, g.planes.size()));
                     info["groups"] = groups;
                     return info;
                 });
             })
        .def("planes",
             [](PyScene &s, const std::string &name, const std::string &group, bool edited) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     auto d = DataOf(s, name, edited);
                     return PlaneViews(d, group.empty() ? d->EditGroups().front().name : group);
                 });
             })
        .def("data_address",  // where the C++ data of plane 0 of a group lies, for the zero-copy check
             [](PyScene &s, const std::string &name, const std::string &group) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     auto d = DataOf(s, name, true);
                     auto groups = d->EditGroups();
                     size_t g = 0;
                     while (g < groups.size() && groups[g].name != group) ++g;
                     if (g == groups.size()) throw UserError("\"" + group + "\": no such group");
                     if (auto *btf = dynamic_cast<const DfmfBtf *>(d.get())) return uintptr_t(btf->SxV(int(g)).Row(0));
                     auto *maps = dynamic_cast<const SvbrdfMaps *>(d.get());
                     return uintptr_t(maps->Stack().Plane(groups[g].planes[0]).data());
                 });
             })
        .def("edits",
             [](PyScene &s, const std::string &name) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     py::list l;
                     for (const auto &e : s.live->EditStack(name).edits) l.append(EditAsDict(e));
                     return l;
                 });
             })
        .def("set_edits",
             [](PyScene &s, const std::string &name, const py::list &edits) {
                 PythonEditLocations where(name);
                 std::vector<EditEntity> entities;
                 Guarded([&] {
                     for (size_t i = 0; i < edits.size(); ++i) entities.push_back(EditFromPython(edits[i], i, &where));
                 }, &where);
                 auto lock = Lock(s);
                 Guarded([&] {
                     py::gil_scoped_release nogil;
                     s.live->SetEdits(name, std::move(entities));
                 }, &where);
             })
        .def("materials", [](PyScene &s) {
            auto lock = Lock(s);
            return s.live->Materials();
        })
        .def("material",
             [](PyScene &s, const std::string &id) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     const SceneEntity &m = s.live->Material(id);
                     py::dict params, types;
                     for (const auto &p : m.params.Parameters()) {
                         params[py::str(p.name)] = PythonValueOf(p);
                         types[py::str(p.name)] = p.type;
                     }
                     py::dict d;
                     d["type"] = m.type;
                     d["params"] = params;
                     d["types"] = types;
                     d["location"] = m.loc.ToString();
                     return d;
                 });
             })
        .def("set_material",
             [](PyScene &s, const std::string &id, const py::dict &values) {
                 PythonEditLocations where(id, true);
                 std::vector<ParsedParameter> params;
                 Guarded([&] {
                     const SceneEntity &m = s.live->Material(id);
                     size_t k = 0;
                     for (auto [key, value] : values) {
                         // "rgb reflectance" gives the type; a bare name keeps the parameter's own.
                         std::string name = key.cast<std::string>(), type;
                         if (auto sp = name.find(' '); sp != std::string::npos) {
                             type = name.substr(0, sp);
                             name = name.substr(sp + 1);
                         } else if (const ParsedParameter *old = m.params.Find(name)) {
                             type = old->type;
                         }
                         params.push_back(ParameterFromPython(name, value, where.Parameter(0, k++, name), type));
                     }
                 }, &where);
                 auto lock = Lock(s);
                 Guarded([&] {
                     py::gil_scoped_release nogil;
                     s.live->SetMaterialParameters(id, params);
                 }, &where);
             })
        .def("set_mask",
             [](PyScene &s, const std::string &name, py::array_t<float, py::array::c_style | py::array::forcecast> a) {
                 if (a.ndim() != 2) throw py::value_error("a mask is a 2-D array (rows x columns) of values in [0, 1]");
                 MaskImage mask;
                 mask.height = int(a.shape(0));
                 mask.width = int(a.shape(1));
                 mask.alpha.assign(a.data(), a.data() + a.size());
                 auto lock = Lock(s);
                 Guarded([&] {
                     py::gil_scoped_release nogil;
                     s.live->SetMask(name, std::move(mask));
                 });
             })
        .def("mask",
             [](PyScene &s, const std::string &name) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     auto mk = s.live->Mask(name);
                     return ImageArray(mk->width, mk->height, 1, mk->alpha.data());
                 });
             })
        .def("render",
             [](PyScene &s, std::optional<int> spp, std::optional<int> seed, std::optional<int> threads,
                std::optional<std::array<float, 4>> crop, bool progress) {
                 auto lock = Lock(s);
                 return Guarded([&] {
                     RenderOptions o = OptionsFrom(spp, seed, threads, crop, progress);
                     s.last = RenderReleasingGil(*s.live, o);
                     s.lastOptions = o;
                     if (s.last->stats.nonFiniteSamples > 0)
                         Warning(std::to_string(s.last->stats.nonFiniteSamples) + " non-finite radiance samples were dropped");
                     return PixelsOf(*s.last->film);
                 });
             },
             py::arg("spp") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = py::none(),
             py::arg("crop") = py::none(), py::arg("progress") = false)
        .def_property_readonly("last_render_seconds", [](PyScene &s) { return s.last ? s.last->stats.seconds : 0.0; })
        .def("save",
             [](PyScene &s, const std::string &path) {
                 auto lock = Lock(s);
                 return Guarded([&] { return SaveLiveScene(*s.live, path); });
             })
        .def("write",
             [](PyScene &s, const std::string &path) {
                 auto lock = Lock(s);
                 if (!s.last) throw py::value_error("write: nothing rendered yet (call render() first)");
                 Guarded([&] { WriteImageFiles(*s.last->film, path, s.live->Metadata(s.lastOptions, s.last->stats)); });
             });

    m.def("load",
          [](const std::string &path) {
              return Guarded([&] {
                  auto s = std::make_shared<PyScene>();
                  py::gil_scoped_release nogil;
                  RenderOptions o;
                  o.quiet = true;
                  s->live = LiveScene::Load(path, o);
                  return s;
              });
          },
          py::arg("path"));
    m.def("load_string",
          [](const std::string &text, const std::string &directory) {
              return Guarded([&] {
                  auto s = std::make_shared<PyScene>();
                  RenderOptions o;
                  o.quiet = true;
                  s->live = std::make_unique<LiveScene>(ParseSceneString(text, "<string>", directory), o);
                  return s;
              });
          },
          py::arg("text"), py::arg("directory") = ".");
    m.def("read_image",
          [](const std::string &path) {
              return Guarded([&] {
                  ImageFile img = ReadImageFile(path);
                  return ImageArray(img.width, img.height, img.channels, img.pixels.data());
              });
          },
          py::arg("path"));
    m.def("write_png",
          [](const std::string &path, py::array_t<float, py::array::c_style | py::array::forcecast> a) {
              if (a.ndim() != 3 || a.shape(2) != 3) throw py::value_error("write_png: an H x W x 3 array");
              const int w = int(a.shape(1)), h = int(a.shape(0));
              const float *p = a.data();
              Guarded([&] {
                  WriteSrgbPng(path, w, h, [&](int x, int y) {
                      const float *q = p + (size_t(y) * w + x) * 3;
                      return RGB(q[0], q[1], q[2]);
                  });
              });
          });
    m.def("operators", [] {
        py::list l;
        for (const EditOperator *op : EditOperators()) l.append(py::make_tuple(op->name, op->doc, op->linear));
        return l;
    });
    m.attr("edit_common_doc") = std::string(kEditCommonDoc);
    m.def("help",
          [](const std::string &topic) {
              return Guarded([&] {
                  if (topic.empty()) return FullReferenceMarkdown();
                  auto md = ReferenceMarkdown(topic);
                  if (!md) throw UserError("help: unknown topic \"" + topic + "\" (" + ReferenceTopicList(", ") + ")");
                  return *md;
              });
          },
          py::arg("topic") = "");
    m.def("mask_methods", [] {
        py::list l;
        for (const MaskType *t : StrokeMaskTypes()) l.append(py::make_tuple(t->name, t->doc));
        return l;
    });
    m.def("stroke_mask",
          [](const std::string &method, py::object material, const std::string &strokes, uint64_t seed) {
              return Guarded([&] {
                  const MaskType *type = MaskTypeRegistry().Find(method);
                  if (!type || !type->strokeMethod)
                      throw UserError("mask: unknown method \"" + method + "\" (methods: " + StrokeMaskTypeList() + ")");
                  MaskMaterial mm;
                  if (py::isinstance<py::str>(material)) {
                      mm = LoadMaskMaterial(material.cast<std::string>());
                  } else {
                      auto [scene, name] = material.cast<std::pair<std::shared_ptr<PyScene>, std::string>>();
                      auto lock = Lock(*scene);
                      mm = MaskMaterialFrom(*DataOf(*scene, name, true), "\"" + name + "\"");
                  }
                  StrokeLabels labels = ReadStrokes(strokes, mm.features.Width(), mm.features.Height());
                  StrokeMaskOptions options;
                  options.seed = seed;
                  bool cached = false;
                  StrokeMaskResult r;
                  {
                      py::gil_scoped_release nogil;
                      r = CachedStrokeMask(*type->strokeMethod, mm, labels, options, &cached);
                  }
                  for (const auto &w : r.warnings) Warning("mask: " + w);
                  return ImageArray(mm.features.Width(), mm.features.Height(), 1, r.alpha.data());
              });
          },
          py::arg("method"), py::arg("material"), py::arg("strokes"), py::arg("seed") = 1);
    m.def("compare",
          [](const std::string &scene, const std::string &texture, const std::string &edit, std::optional<int> spp,
             std::optional<int> seed) {
              return Guarded([&] {
                  CompareOptions o;
                  o.texture = texture;
                  o.edit = edit;
                  o.render.quiet = true;
                  if (spp) o.render.spp = *spp;
                  if (seed) o.render.seed = *seed;
                  CompareResult r;
                  {
                      py::gil_scoped_release nogil;
                      r = RunComparison(ParseSceneFile(scene), o);
                  }
                  py::dict d;
                  d["a"] = PixelsOf(*r.a);
                  d["b"] = PixelsOf(*r.b);
                  const int w = r.a->Bounds().Width(), h = r.a->Bounds().Height();
                  std::vector<float> c(size_t(w) * h * 3);
                  for (size_t i = 0; i < r.c.size(); ++i)
                      for (int k = 0; k < 3; ++k) c[i * 3 + k] = r.c[i][k];
                  d["c"] = ImageArray(w, h, 3, c.data());
                  d["ssim_map"] = ImageArray(w, h, 1, r.ssimMap.data());
                  auto region = [](const RegionMetrics &m) {
                      py::dict x;
                      x["pixels"] = m.pixels;
                      x["ssim"] = m.ssim;
                      x["psnr"] = m.psnr ? py::object(py::float_(*m.psnr)) : py::object(py::none());
                      return x;
                  };
                  d["all"] = region(r.all);
                  d["frontal"] = region(r.frontal);
                  d["grazing"] = region(r.grazing);
                  d["mm_per_pixel"] = r.mmPerPixel;
                  d["image_edit"] = r.imageEdit;
                  d["operator"] = r.operatorName;
                  d["spp"] = r.spp;
                  return d;
              });
          },
          py::arg("scene"), py::arg("texture"), py::arg("edit"), py::arg("spp") = py::none(), py::arg("seed") = py::none());
}

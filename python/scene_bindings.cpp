// The live scene as Python sees it (bendrt._bendrt.LiveScene; python/bendrt/__init__.py wraps it):
// textures and their data as zero-copy numpy views, edit stacks and material parameters set from
// Python values, masks, renders that release the GIL and stop on Ctrl-C, saving.
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <thread>

#include "materials/btf/dfmf_btf.h"
#include "materials/svbrdf_maps.h"
#include "python/module_support.h"
#include "renderer/render/scene_save.h"
#include "renderer/scene/parser.h"

namespace py = pybind11;

namespace bendrt {

namespace {

// The index of a texture's group; a UserError (the Edit's own text) for another name.
size_t GroupIndex(const EditableData &data, const std::vector<EditGroup> &groups, const std::string &group) {
    const int g = FindEditGroup(groups, group);
    if (g < 0) throw UserError("\"" + group + "\" is not a group of this " + data.Kind() + " (" + EditGroupNames(groups) + ")");
    return size_t(g);
}

// Zero-copy read-only views of a group's planes, each kept alive by the data it views.
py::list PlaneViews(std::shared_ptr<const EditableData> data, const std::string &group) {
    const auto groups = data->EditGroups();
    const size_t g = GroupIndex(*data, groups, group);
    auto *holder = new std::shared_ptr<const EditableData>(data);
    py::capsule owner(holder, [](void *p) { delete static_cast<std::shared_ptr<const EditableData> *>(p); });
    const ssize_t w = data->Width(), h = data->Height();
    py::list views;
    if (auto *btf = dynamic_cast<const DfmfBtf *>(data.get())) {
        // Eigen-texture k of a channel is column k of its SxV factor: one row per texel, in the
        // file's precision, rows Pitch() bytes apart (channels interleaved).
        const FactorMatrix &f = btf->SxV(int(g));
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
    for (int i : groups[g].planes) {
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
        CheckCropWindow(*crop, "render: crop");
        o.crop = crop;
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

void BindLiveScene(py::module_ &m) {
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
                     const auto groups = d->EditGroups();
                     const size_t g = GroupIndex(*d, groups, group);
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
}

}  // namespace bendrt

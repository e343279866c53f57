// The Python module's C++ half (`bendrt._bendrt`, pybind11): the live scene (scene_bindings.cpp)
// and the CLI's images, reference, masks and comparison as functions. python/bendrt/__init__.py
// is the Python half (the edit list, images for Jupyter).
#include <pybind11/stl.h>

#include "core/image_file.h"
#include "editops/edit_operator.h"
#include "python/module_support.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"
#include "renderer/render/compare.h"
#include "renderer/render/reference.h"
#include "renderer/scene/parser.h"

namespace py = pybind11;
using namespace bendrt;

PYBIND11_MODULE(_bendrt, m) {
    m.doc() = "bendrt's C++ core: live scenes, edits, renders (see the bendrt package)";
    py::register_exception<UserError>(m, "Error", PyExc_ValueError);
    m.attr("Warning") = py::handle(PyExc_UserWarning);
    m.attr("version") = BENDRT_VERSION_STRING;
    Warnings();  // diagnostics from here on become Python warnings

    BindLiveScene(m);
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
          [](const std::string &method, py::object material, const std::string &strokes, uint64_t seed,
             const std::string &fallback, const std::string &pattern) {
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
                  options.pattern = pattern;
                  if (*type->strokeMethod == StrokeMaskMethod::Pushpins)
                      if (auto e = PatternSourceError(mm, pattern)) throw UserError("mask: pushpins: " + *e);
                  bool cached = false;
                  StrokeMaskResult r;
                  {
                      py::gil_scoped_release nogil;
                      r = CachedStrokeMask(*type->strokeMethod, mm, labels, options, &cached);
                  }
                  if (r.fallback && fallback != "svm")
                      throw UserError("mask: pushpins could not build a tile mask: " + *r.fallback +
                                      " (fallback=\"svm\" returns the SVM mask instead)");
                  for (const auto &w : r.warnings) Warning("mask: " + w);
                  return ImageArray(mm.features.Width(), mm.features.Height(), 1, r.alpha.data());
              });
          },
          py::arg("method"), py::arg("material"), py::arg("strokes"), py::arg("seed") = 1, py::arg("fallback") = "",
          py::arg("pattern") = "auto");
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

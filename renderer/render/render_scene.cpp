#include "renderer/render/render_scene.h"

#include <functional>
#include <set>

#include <map>
#include <sstream>

#include "materials/material_registry.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/media/medium_registry.h"
#include "materials/textures/texture_registry.h"
#include "renderer/render/collect_errors.h"
#include "renderer/render/light_factory.h"
#include "renderer/render/shape_factory.h"

namespace bendrt {

namespace {
// The textures a texture's or material's parameters name ("texture reflectance" "leather").
std::set<std::string> TextureNamesIn(const ParameterDictionary &params) {
    std::set<std::string> names;
    for (const auto &p : params.Parameters())
        if (p.type == "texture") names.insert(p.strings.begin(), p.strings.end());
    return names;
}
}  // namespace

void CheckCropWindow(const std::array<float, 4> &crop, const std::string &option) {
    for (float c : crop)
        if (!(c >= 0 && c <= 1)) throw UserError(option + ": values must lie in [0, 1] (NDC, like pbrt's --cropwindow)");
    if (crop[0] >= crop[1] || crop[2] >= crop[3]) throw UserError(option + ": expected X0 < X1 and Y0 < Y1");
}

void CheckResolution(Point2i r) {
    if (r.x <= 0 || r.y <= 0 || r.x > 65536 || r.y > 65536)
        throw UserError("resolution " + std::to_string(r.x) + "x" + std::to_string(r.y) + ": must lie in [1, 65536]");
}

RenderScene::~RenderScene() = default;

RenderScene::RenderScene(const SceneDescription &desc, const RenderOptions &options) : sceneFile_(desc.filename) {
    ErrorCollector errors;
    CreateFilmCameraSampler(desc, options, &errors);
    CreateMaterials(desc, &errors);
    CreateMedia(desc, &errors);
    CreateShapes(desc, &errors);
    CreateInstances(desc, &errors);
    CreateLights(desc, &errors);
    errors.ThrowIfAny();
    FindInterfaces();
    if (!media_.empty() && integrator_.type == "path")
        Warning(&desc.integrator.loc, "the scene has participating media, which the \"path\" integrator ignores (\"volpath\" renders them)");
    accel_.Commit();
    Bounds3f bounds;
    for (const auto &s : topShapes_)
        if (s) bounds.Extend(s->Bounds());
    for (const auto &inst : instancesByGeom_)
        if (inst)
            for (const Shape *s : inst->shapes) {
                if (!s) continue;
                bounds.Extend(inst->renderFromInstance.ApplyBounds(s->Bounds()));
                for (const Transform &t : inst->motionSteps) bounds.Extend(t.ApplyBounds(s->Bounds()));
            }
    if (bounds.Empty()) bounds.Extend(Point3f(0, 0, 0));
    worldBounds_ = bounds;
    auto label = [&](const std::shared_ptr<Material> &m, const std::string &what) {
        if (!m || materialIds_.count(m.get())) return;
        materialIds_[m.get()] = int(materialLabels_.size()) + 1;
        materialLabels_.push_back(what + ": " + m->ToString());
        materialsById_.push_back(m.get());
    };
    for (size_t i = 0; i < materials_.size(); ++i) label(materials_[i], "Material #" + std::to_string(i + 1));
    for (const auto &[n, m] : namedMaterials_) label(m, "NamedMaterial \"" + n + "\"");
    for (const auto &m : extraMaterials_) label(m, "glTF base colour");
    std::vector<const Light *> lights;
    for (const auto &l : lights_) {
        l->Preprocess(bounds);
        lights.push_back(l.get());
    }
    lightSampler_ = MakeLightSampler(integrator_.lightSampler, lights);
}

void RenderScene::CreateFilmCameraSampler(const SceneDescription &desc, const RenderOptions &options,
                                          ErrorCollector *errors) {
    const auto &fp = desc.film.params;
    float filmDiagonal = 35;
    Collect(errors, desc.film.loc, [&] {
        if (desc.film.type == "gbuffer") {
            gbuffer_ = true;
            fp.Ignore("coordinatesystem", "AOV positions and normals are in render (world) space");
        } else if (desc.film.type == "spectral") {
            Warning(&desc.film.loc, "film \"spectral\" is written as \"rgb\"");
        } else if (desc.film.type != "rgb") {
            throw UnknownType(desc.film.loc, "film type", desc.film.type, " (rgb, gbuffer, spectral)");
        }
        resolution_ = {fp.GetOneInt("xresolution", 1280), fp.GetOneInt("yresolution", 720)};
        if (resolution_.x <= 0 || resolution_.y <= 0 || resolution_.x > 65536 || resolution_.y > 65536)
            throw UserError(desc.film.loc, "film resolution must lie in [1, 65536]");
        filmResolution_ = resolution_;
        if (options.resolution) {
            CheckResolution(*options.resolution);
            resolution_ = *options.resolution;
        }
        auto crop = fp.GetFloatArray("cropwindow");
        if (!crop.empty()) {
            if (crop.size() != 4) throw UserError(fp.Find("cropwindow")->loc, "\"cropwindow\" needs four values");
            filmCrop_ = {std::min(crop[0], crop[1]), std::max(crop[0], crop[1]), std::min(crop[2], crop[3]),
                         std::max(crop[2], crop[3])};
        }
        crop_ = options.crop ? *options.crop : filmCrop_;
        outputFilename_ = OutputFilenameOf(desc, options);
        integrator_.maxComponentValue = fp.GetOneFloat("maxcomponentvalue", Infinity);
        // pbrt-v4's exposure time is the camera's shutter interval.
        const auto &cp = desc.camera.params;
        shutterOpen_ = cp.GetOneFloat("shutteropen", 0);
        shutterClose_ = cp.GetOneFloat("shutterclose", 1);
        const float exposure = shutterClose_ - shutterOpen_;
        if (!(exposure > 0))
            throw UserError(cp.Find("shutterclose") ? cp.Find("shutterclose")->loc : desc.camera.loc,
                            "the exposure time (\"shutterclose\" - \"shutteropen\") must be positive");
        integrator_.sensor = CreatePixelSensor(fp, exposure, desc.film.loc);
        filmDiagonal = fp.GetOneFloat("diagonal", 35);  // mm; the realistic camera's sensor
        if (!(filmDiagonal > 0)) throw UserError(fp.Find("diagonal")->loc, "\"diagonal\" must be positive");
        filmDiagonal_ = filmDiagonal;
        fp.Ignore("savefp16", "EXR output is always 32-bit float");
        fp.ReportUnused();
    });
    accel_.SetTimeRange(desc.transformStartTime, desc.transformEndTime);
    Collect(errors, desc.camera.loc, [&] {
        if (!(desc.camera.cameraFromWorld.Matrix() == desc.camera.cameraFromWorldEnd.Matrix())) {
            if (desc.camera.cameraFromWorldEnd.IsSingular())
                throw UserError(desc.camera.loc, "the camera's end-time transformation is singular");
            worldFromCamera_ = AnimatedTransform(Inverse(desc.camera.cameraFromWorld), desc.transformStartTime,
                                                 Inverse(desc.camera.cameraFromWorldEnd), desc.transformEndTime);
        }
        camera_ = CreateCamera(desc.camera.type, desc.camera.params, desc.camera.loc, desc.camera.cameraFromWorld,
                               resolution_, filmDiagonal, desc.searchDirectory);
    });
    Collect(errors, desc.sampler.loc, [&] { MakeSampler(desc, options.spp, options.seed); });
    rgbBasis_ = options.rgbBasis;
    Collect(errors, desc.filter.loc,
            [&] { filter_ = CreateFilter(desc.filter.type, desc.filter.params, desc.filter.loc); });
    Collect(errors, desc.integrator.loc, [&] {
        const auto &ip = desc.integrator.params;
        std::string type = desc.integrator.type;
        if (type == "bdpt" || type == "sppm") {
            // Consistent estimators of the same light transport: the converged image is volpath's
            // (bdpt traces media) or path's (sppm ignores them); sppm's caustics converge more
            // slowly under path tracing.
            const char *as = type == "bdpt" ? "volpath" : "path";
            Warning(&desc.integrator.loc, "integrator \"" + type + "\" is rendered as \"" + as + "\" (the same converged image)");
            for (const char *name : {"visualizestrategies", "visualizeweights", "iterations", "photonsperiteration",
                                     "radius", "seed"})
                ip.Ignore(name, std::string("a parameter of \"") + type + "\"'s own estimator");
            type = as;
        }
        const IntegratorType *it = IntegratorRegistry().Find(type);
        if (!it)
            throw UnknownType(desc.integrator.loc, "integrator type", type,
                              " (" + IntegratorRegistry().NameList() + "; \"bdpt\", \"sppm\" render as \"volpath\", \"path\").");
        integrator_.type = type;
        integrator_.li = it->li;
        integrator_.maxDepth = ip.GetOneInt("maxdepth", 5);
        if (integrator_.maxDepth < 0) throw UserError(desc.integrator.loc, "\"maxdepth\" must be non-negative");
        integrator_.lightSampler = ip.GetOneString("lightsampler", "bvh");
        const auto &names = LightSamplerNames();
        if (std::find(names.begin(), names.end(), integrator_.lightSampler) == names.end()) {
            std::string known;
            for (const auto &n : names) known += (known.empty() ? "" : ", ") + n;
            throw UserError(ip.Find("lightsampler")->loc,
                            "\"" + integrator_.lightSampler + "\": unknown light sampler (" + known + ")");
        }
        integrator_.regularize = ip.GetOneBool("regularize", false);
        ip.ReportUnused();
    });
}

void RenderScene::CreateMaterials(const SceneDescription &desc, ErrorCollector *errors) {
    textureInputs_.clear();
    for (const auto &t : desc.textures) {
        textureInputs_.push_back(TextureNamesIn(t.params));
        Collect(errors, t.loc, [&] {
            TextureCreateContext ctx{t.params, t.loc, t.renderFromObject, textures_, desc.searchDirectory, t.isFloat};
            auto tex = CreateTexture(t.type, ctx);
            (t.isFloat ? textures_.floats : textures_.spectra)[t.name] = tex;
            if (!t.isFloat) {
                if (tex->EditData()) editStacks_[t.name] = TextureEditStack{tex, {}, {}, {}};
                else editStacks_.erase(t.name);
            }
        });
    }
    ApplyEdits(desc, errors);
    std::vector<size_t> anonymous(desc.materials.size());
    for (size_t i = 0; i < anonymous.size(); ++i) anonymous[i] = i;
    std::vector<std::string> named;
    for (const auto &[name, m] : desc.namedMaterials) named.push_back(name);
    materials_.assign(desc.materials.size(), nullptr);
    materialInputs_.assign(desc.materials.size(), {});
    CreateMaterialSet(desc, anonymous, named, errors);
    materialsCreated_ = true;
}

// Named materials are created on first request (a mix asks for the ones it mixes), each once;
// a failed one is reported once, at its definition, and mixes naming it fail quietly. Each
// creation records the textures its parameters name and the named materials it asked for: what
// a live edit re-creates it for.
void RenderScene::CreateMaterialSet(const SceneDescription &desc, const std::vector<size_t> &anonymous,
                                    const std::vector<std::string> &namedToCreate, ErrorCollector *errors) {
    std::set<std::string> creating, failed;
    std::vector<MaterialInputs *> recording;  // the materials being created, innermost last
    std::function<std::shared_ptr<const Material>(const std::string &)> named = [&](const std::string &name)
        -> std::shared_ptr<const Material> {
        if (!recording.empty()) recording.back()->named.insert(name);
        if (auto it = namedMaterials_.find(name); it != namedMaterials_.end()) return it->second;
        auto d = desc.namedMaterials.find(name);
        if (d == desc.namedMaterials.end()) return nullptr;
        if (failed.count(name)) throw UserError(std::vector<std::string>{});
        if (!creating.insert(name).second)
            throw UserError(d->second.loc, "mix: named material \"" + name + "\" contains itself");
        const SceneEntity &m = d->second;
        MaterialInputs &inputs = namedMaterialInputs_[name];
        inputs = MaterialInputs{TextureNamesIn(m.params), {}};
        recording.push_back(&inputs);
        try {
            auto mat = CreateMaterial(m.type, MaterialCreateContext{m.params, m.loc, textures_, desc.searchDirectory, named});
            recording.pop_back();
            creating.erase(name);
            namedMaterials_[name] = mat;
            return mat;
        } catch (...) {
            recording.pop_back();
            creating.erase(name);
            failed.insert(name);
            throw;
        }
    };
    for (size_t i : anonymous) {
        const SceneEntity &m = desc.materials[i];
        materialInputs_[i] = MaterialInputs{TextureNamesIn(m.params), {}};
        recording.push_back(&materialInputs_[i]);
        std::shared_ptr<Material> mat;
        Collect(errors, m.loc, [&] {
            mat = CreateMaterial(m.type, MaterialCreateContext{m.params, m.loc, textures_, desc.searchDirectory, named});
        });
        recording.pop_back();
        materials_[i] = mat;
    }
    for (const std::string &name : namedToCreate)
        if (!failed.count(name)) Collect(errors, desc.namedMaterials.at(name).loc, [&] { named(name); });
}

std::string RenderScene::OutputFilenameOf(const SceneDescription &desc, const RenderOptions &options) {
    // Read even when --output overrides it, so that the Film's "filename" counts as used.
    std::string file = desc.film.params.GetOneString("filename", "pbrt.exr");
    return options.output.empty() ? file : options.output;
}

int RenderScene::MaterialId(const Material *m) const {
    auto it = materialIds_.find(m);
    return it == materialIds_.end() ? 0 : it->second;
}

const Texture *RenderScene::FindTexture(const std::string &name) const {
    auto it = textures_.spectra.find(name);
    return it == textures_.spectra.end() ? nullptr : it->second.get();
}

const Material *RenderScene::FindNamedMaterial(const std::string &name) const {
    auto it = namedMaterials_.find(name);
    return it == namedMaterials_.end() ? nullptr : it->second.get();
}

std::vector<std::string> RenderScene::NamedMaterials() const {
    std::vector<std::string> r;
    for (const auto &[n, m] : namedMaterials_) r.push_back(n);
    return r;
}

const Material *RenderScene::ResolveMaterial(const MaterialRef &ref, const SceneDescription &desc) const {
    if (ref.index >= 0) return materials_[ref.index].get();
    auto it = namedMaterials_.find(ref.named);
    if (it != namedMaterials_.end()) return it->second.get();
    // Defined but not created: its own error is already reported.
    if (desc.namedMaterials.count(ref.named)) return nullptr;
    throw UserError(ref.loc, "\"" + ref.named + "\": no named material defined.");
}

void RenderScene::FindInterfaces() {
    hasInterfaces_ = std::any_of(shapes_.begin(), shapes_.end(),
                                 [](const auto &s) { return s->material && s->material->IsInterface(); });
}

void RenderScene::CreateMedia(const SceneDescription &desc, ErrorCollector *errors) {
    for (const auto &entry : desc.media) {
        // (Named, not a structured binding: clang 14 cannot capture those in a lambda.)
        const std::string &name = entry.first;
        const TransformedEntity &e = entry.second;
        Collect(errors, e.loc, [&] {
            media_[name] = CreateMedium(e.type, MediumCreateContext{e.params, e.loc, e.renderFromObject, desc.searchDirectory});
        });
    }
    Collect(errors, desc.camera.loc, [&] {
        cameraMedium_ = ResolveMedia(MediumNames{desc.camera.medium, desc.camera.medium, desc.camera.loc}).outside;
    });
}

MediumInterface RenderScene::ResolveMedia(const MediumNames &names) const {
    auto find = [&](const std::string &name) -> const Medium * {
        if (name.empty()) return nullptr;
        if (auto it = media_.find(name); it != media_.end()) return it->second.get();
        throw UserError(names.loc, "\"" + name + "\": medium not defined (MakeNamedMedium)");
    };
    return MediumInterface{find(names.inside), find(names.outside)};
}

void RenderScene::CreateShapes(const SceneDescription &desc, ErrorCollector *errors) {
    for (const auto &e : desc.shapes) {
        Collect(errors, e.loc, [&] {
            // A moving shape is made in its object space and placed by a moving instance.
            ShapeEntity local;
            if (e.Animated()) {
                local = e;
                local.renderFromObject = local.renderFromObjectEnd = Transform();
            }
            auto created = bendrt::CreateShapes(e.Animated() ? local : e, desc.searchDirectory, textures_);
            RTCScene scene = e.Animated() ? accel_.NewChildScene() : accel_.TopScene();
            std::vector<const Shape *> byId;
            for (auto &c : created) {
                Shape *s = c.shape.get();
                s->material = ResolveMaterial(e.material, desc);
                s->mediumInterface = ResolveMedia(e.media);
                if (c.baseColor) {
                    std::vector<ParsedParameter> pp(1);
                    pp[0].type = "rgb";
                    pp[0].name = "reflectance";
                    pp[0].loc = e.loc;
                    for (int k = 0; k < 3; ++k) pp[0].numbers.push_back(std::clamp((*c.baseColor)[k], 0.f, 1.f));
                    ParameterDictionary params(pp);
                    auto mat = CreateMaterial("diffuse", MaterialCreateContext{params, e.loc, textures_, desc.searchDirectory});
                    extraMaterials_.push_back(mat);
                    s->material = mat.get();
                }
                if (e.areaLight >= 0) {  // never animated (the builder keeps emitters still)
                    auto light = CreateAreaLight(desc.areaLights[e.areaLight], s);
                    s->areaLight = light.get();
                    lights_.push_back(std::move(light));
                }
                unsigned id = s->AddToEmbree(accel_.Device(), scene);
                auto &table = e.Animated() ? byId : topShapes_;
                if (table.size() <= id) table.resize(id + 1, nullptr);
                table[id] = s;
                shapes_.push_back(std::move(c.shape));
            }
            if (e.Animated()) {
                accel_.CommitScene(scene);
                AddMovingInstance(scene, std::move(byId),
                                  AnimatedTransform(e.renderFromObject, desc.transformStartTime, e.renderFromObjectEnd,
                                                    desc.transformEndTime));
            }
        });
    }
}

void RenderScene::CreateInstances(const SceneDescription &desc, ErrorCollector *errors) {
    std::map<std::string, std::pair<RTCScene, std::vector<const Shape *>>> built;
    for (const auto &use : desc.instanceUses) {
        Collect(errors, use.loc, [&] {
            auto def = desc.instances.find(use.name);
            if (def == desc.instances.end()) throw UserError(use.loc, use.name + ": object instance not defined");
            auto it = built.find(use.name);
            if (it == built.end()) {
                RTCScene child = accel_.NewChildScene();
                std::vector<const Shape *> byId;
                for (const auto &e : def->second.shapes) {
                    for (auto &c : bendrt::CreateShapes(e, desc.searchDirectory, textures_)) {
                        Shape *s = c.shape.get();
                        s->material = ResolveMaterial(e.material, desc);
                        s->mediumInterface = ResolveMedia(e.media);
                        unsigned id = s->AddToEmbree(accel_.Device(), child);
                        if (byId.size() <= id) byId.resize(id + 1, nullptr);
                        byId[id] = s;
                        shapes_.push_back(std::move(c.shape));
                    }
                }
                accel_.CommitScene(child);
                it = built.emplace(use.name, std::make_pair(child, byId)).first;
            }
            if (it->second.second.empty()) return;  // an empty definition
            if (!(use.renderFromInstance.Matrix() == use.renderFromInstanceEnd.Matrix())) {
                AddMovingInstance(it->second.first, it->second.second,
                                  AnimatedTransform(use.renderFromInstance, desc.transformStartTime,
                                                    use.renderFromInstanceEnd, desc.transformEndTime));
                return;
            }
            if (use.renderFromInstance.IsSingular()) {
                // pbrt-v4 traces NaN rays into it: it is never hit.
                Warning(&use.loc, "ObjectInstance \"" + use.name + "\": singular transformation; the instance is invisible");
                return;
            }
            unsigned id = accel_.AddInstance(it->second.first, use.renderFromInstance);
            auto inst = std::make_unique<Instance>();
            inst->shapes = it->second.second;
            inst->renderFromInstance = use.renderFromInstance;
            inst->instanceFromRender = Inverse(use.renderFromInstance);
            if (instancesByGeom_.size() <= id) instancesByGeom_.resize(id + 1);
            if (topShapes_.size() <= id) topShapes_.resize(id + 1, nullptr);
            instancesByGeom_[id] = std::move(inst);
        });
    }
}

void RenderScene::CreateLights(const SceneDescription &desc, ErrorCollector *errors) {
    for (const auto &e : desc.lights) {
        Collect(errors, e.loc, [&] {
            std::unique_ptr<Light> light = CreateLight(e, desc.searchDirectory);
            if (light->Type() == LightType::Infinite) infiniteLights_.push_back(light.get());
            lights_.push_back(std::move(light));
        });
    }
}

namespace {
// pbrt-v4's GeometricPrimitive: a shape between two media hands the hit its interface; any other
// hit is in the medium the ray travelled in.
void SetMedia(SurfaceInteraction *si, const Shape &shape, const Ray &ray) {
    if (shape.mediumInterface.IsTransition()) si->mediumInterface = &shape.mediumInterface;
    else si->medium = ray.medium;
}
}  // namespace

std::optional<SurfaceInteraction> RenderScene::Intersect(const Ray &ray, float tMax) const {
    RayHit hit;
    if (!accel_.Intersect(ray, tMax, &hit)) return std::nullopt;
    if (hit.instID != RTC_INVALID_GEOMETRY_ID) {
        const Instance &inst = *instancesByGeom_[hit.instID];
        Transform moved, movedInverse;
        if (!inst.motionSteps.empty()) {
            moved = accel_.MotionInstanceTransform(hit.instID, ray.time);
            movedInverse = Inverse(moved);
        }
        const Transform &x = inst.motionSteps.empty() ? inst.renderFromInstance : moved;
        const Transform &xi = inst.motionSteps.empty() ? inst.instanceFromRender : movedInverse;
        Ray local(xi.ApplyPoint(ray.o), xi.ApplyVector(ray.d));
        SurfaceInteraction si = inst.shapes[hit.geomID]->Interaction(local, hit.t, hit.primID, hit.u, hit.v);
        si.p = x.ApplyPoint(si.p);
        si.n = Normalize(x.ApplyNormal(si.n));
        si.ns = Normalize(x.ApplyNormal(si.ns));
        si.dpdu = x.ApplyVector(si.dpdu);
        si.dpdv = x.ApplyVector(si.dpdv);
        si.dndu = x.ApplyNormal(si.dndu);
        si.dndv = x.ApplyNormal(si.dndv);
        si.wo = -Normalize(ray.d);
        si.time = ray.time;
        SetMedia(&si, *inst.shapes[hit.geomID], ray);
        return si;
    }
    const Shape &shape = *topShapes_[hit.geomID];
    SurfaceInteraction si = shape.Interaction(ray, hit.t, hit.primID, hit.u, hit.v);
    si.time = ray.time;
    SetMedia(&si, shape, ray);
    return si;
}

std::optional<SampledLight> RenderScene::SampleLight(const LightSampleContext &ctx, float u) const {
    return lightSampler_ ? lightSampler_->Sample(ctx, u) : std::nullopt;
}

float RenderScene::LightPMF(const LightSampleContext &ctx, const Light *light) const {
    return lightSampler_ ? lightSampler_->PMF(ctx, light) : 0.f;
}

std::string RenderScene::ToString() const {
    std::ostringstream s;
    s << "camera: " << camera_->ToString() << "\nsampler: " << sampler_->ToString() << "\nfilter: "
      << filter_->ToString() << "\nfilm: " << resolution_.x << "x" << resolution_.y << " -> " << outputFilename_
      << "\nintegrator: " << integrator_.type << " maxdepth=" << integrator_.maxDepth << "\n";
    for (size_t i = 0; i < materials_.size(); ++i)
        if (materials_[i]) s << "material[" << i << "]: " << materials_[i]->ToString() << "\n";
    for (const auto &[n, m] : namedMaterials_) s << "material \"" << n << "\": " << m->ToString() << "\n";
    for (const auto &sh : shapes_) s << "shape: " << sh->ToString() << "\n";
    for (const auto &l : lights_) s << "light: " << l->ToString() << "\n";
    return s.str();
}

}  // namespace bendrt

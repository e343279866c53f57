#include "renderer/scene/scene_builder.h"

namespace bendrt {

SceneBuilder::SceneBuilder(SceneDescription *scene) : scene_(scene) {
    // pbrt-v4's defaults for directives that never appear.
    scene_->camera.type = "perspective";
    scene_->film.type = "rgb";
    scene_->sampler.type = "zsobol";
    scene_->filter.type = "gaussian";
    scene_->integrator.type = "volpath";
    scene_->materials.push_back(SceneEntity{"diffuse", {}, {}});
    state_.material.index = 0;
}

void SceneBuilder::VerifyOptions(const char *directive, const FileLoc &loc) const {
    if (inWorld_)
        throw UserError(loc, std::string("Options cannot be set inside world block; \"") +
                                 directive + "\" not allowed.");
}

void SceneBuilder::VerifyWorld(const char *directive, const FileLoc &loc) const {
    if (!inWorld_)
        throw UserError(loc, std::string("Scene description must be inside world block; \"") +
                                 directive + "\" not allowed.");
}

void SceneBuilder::Identity() {
    ForActive([](bendrt::Transform &t) { t = bendrt::Transform(); });
}
void SceneBuilder::Translate(const Vector3f &d) {
    ForActive([&](bendrt::Transform &t) { t = t * bendrt::Translate(d); });
}
void SceneBuilder::Scale(const Vector3f &s) {
    ForActive([&](bendrt::Transform &t) { t = t * bendrt::Scale(s.x, s.y, s.z); });
}
void SceneBuilder::Rotate(float angle, const Vector3f &axis) {
    if (Length(axis) == 0) throw UserError("Rotate: zero-length axis");
    ForActive([&](bendrt::Transform &t) { t = t * bendrt::Rotate(angle, axis); });
}
void SceneBuilder::LookAt(const Point3f &eye, const Point3f &look, const Vector3f &up) {
    ForActive([&](bendrt::Transform &t) { t = t * bendrt::LookAt(eye, look, up); });
}

static Matrix4 ColumnMajor(const double m[16]) {
    // pbrt reads the 16 numbers row-major and transposes them: translation in 12..14.
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[j][i] = m[i * 4 + j];
    return r;
}
void SceneBuilder::Transform(const double m[16]) {
    ForActive([&](bendrt::Transform &t) { t = bendrt::Transform(ColumnMajor(m)); });
}
void SceneBuilder::ConcatTransform(const double m[16]) {
    ForActive([&](bendrt::Transform &t) { t = t * bendrt::Transform(ColumnMajor(m)); });
}
void SceneBuilder::CoordinateSystem(const std::string &name) { namedCoordinateSystems_[name] = {state_.ctm, state_.ctmEnd}; }
void SceneBuilder::CoordSysTransform(const std::string &name, const FileLoc &loc) {
    auto it = namedCoordinateSystems_.find(name);
    if (it == namedCoordinateSystems_.end())
        throw UserError(loc, "Couldn't find named coordinate system \"" + name + "\"");
    state_.ctm = it->second.first;
    state_.ctmEnd = it->second.second;
}
void SceneBuilder::TransformTimes(float start, float end, const FileLoc &loc) {
    VerifyOptions("TransformTimes", loc);
    if (!(end >= start)) throw UserError(loc, "TransformTimes: the end time must not precede the start time");
    scene_->transformStartTime = start;
    scene_->transformEndTime = end;
}
void SceneBuilder::WarnIfAnimated(const char *what, const FileLoc &loc) {
    if (state_.ctm.Matrix() == state_.ctmEnd.Matrix()) return;
    if (warnedAnimated_.insert(what).second)
        Warning(&loc, std::string(what) + ": an animated transform is not supported here; the start time's is used");
}

void SceneBuilder::WorldBegin(const FileLoc &loc) {
    VerifyOptions("WorldBegin", loc);
    inWorld_ = true;
    state_.ctm = state_.ctmEnd = bendrt::Transform();
    namedCoordinateSystems_["world"] = {state_.ctm, state_.ctmEnd};
}

void SceneBuilder::AttributeBegin(const FileLoc &loc) { stack_.emplace_back(state_, loc); }

void SceneBuilder::AttributeEnd(const FileLoc &loc) {
    size_t floor = importStackDepth_.empty() ? 0 : importStackDepth_.back();
    if (stack_.size() <= floor) throw UserError(loc, "Unmatched AttributeEnd encountered. Ignoring it.");
    state_ = stack_.back().first;
    stack_.pop_back();
}

void SceneBuilder::Attribute(const std::string &target, ParameterDictionary params, const FileLoc &loc) {
    if (target != "shape" && target != "light" && target != "material" && target != "medium" &&
        target != "texture")
        throw UserError(loc, "Unknown attribute target \"" + target +
                                 "\". Must be \"shape\", \"light\", \"material\", \"medium\", or \"texture\".");
    ParameterDictionary &d = state_.attributes[target];
    params.AddDefaults(d);
    d = std::move(params);
}

void SceneBuilder::ApplyAttributes(const std::string &target, ParameterDictionary *params) const {
    auto it = state_.attributes.find(target);
    if (it != state_.attributes.end()) params->AddDefaults(it->second);
}

void SceneBuilder::PushImport() {
    importSaved_.push_back(state_);
    importStackDepth_.push_back(stack_.size());
}

void SceneBuilder::PopImport() {
    stack_.resize(std::min(stack_.size(), importStackDepth_.back()));
    importStackDepth_.pop_back();
    state_ = importSaved_.back();
    importSaved_.pop_back();
}

void SceneBuilder::ObjectBegin(const std::string &name, const FileLoc &loc) {
    VerifyWorld("ObjectBegin", loc);
    if (currentInstance_) throw UserError(loc, "ObjectBegin called inside of instance definition");
    AttributeBegin(loc);
    if (scene_->instances.count(name)) throw UserError(loc, "\"" + name + "\": trying to redefine an object instance");
    InstanceDefinition &def = scene_->instances[name];
    def.name = name;
    def.loc = loc;
    currentInstance_ = &def;
}

void SceneBuilder::ObjectEnd(const FileLoc &loc) {
    VerifyWorld("ObjectEnd", loc);
    if (!currentInstance_) throw UserError(loc, "ObjectEnd called outside of instance definition");
    currentInstance_ = nullptr;
    AttributeEnd(loc);
}

void SceneBuilder::ObjectInstance(const std::string &name, const FileLoc &loc) {
    VerifyWorld("ObjectInstance", loc);
    if (currentInstance_) throw UserError(loc, "ObjectInstance can't be called inside instance definition");
    scene_->instanceUses.push_back(InstanceUse{name, loc, state_.ctm, state_.ctmEnd});
}

void SceneBuilder::Camera(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyOptions("Camera", loc);
    scene_->camera.type = type;
    scene_->camera.params = std::move(params);
    scene_->camera.loc = loc;
    scene_->camera.cameraFromWorld = state_.ctm;
    scene_->camera.cameraFromWorldEnd = state_.ctmEnd;
    scene_->camera.medium = state_.media.outside;
    namedCoordinateSystems_["camera"] = {bendrt::Inverse(state_.ctm), bendrt::Inverse(state_.ctmEnd)};
    cameraSet_ = true;
}

void SceneBuilder::Film(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyOptions("Film", loc);
    scene_->film = SceneEntity{type, std::move(params), loc};
}
void SceneBuilder::Sampler(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyOptions("Sampler", loc);
    scene_->sampler = SceneEntity{type, std::move(params), loc};
}
void SceneBuilder::PixelFilter(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyOptions("PixelFilter", loc);
    scene_->filter = SceneEntity{type, std::move(params), loc};
}
void SceneBuilder::Integrator(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyOptions("Integrator", loc);
    scene_->integrator = SceneEntity{type, std::move(params), loc};
}
void SceneBuilder::Accelerator(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyOptions("Accelerator", loc);
    if (type != "bvh" && type != "kdtree") throw UnknownType(loc, "accelerator type", type, ".");
    // Embree builds the BVH; pbrt's tuning parameters have no meaning here.
    for (const auto &p : params.Parameters()) p.lookedUp = true;
}
void SceneBuilder::ColorSpace(const std::string &name, const FileLoc &loc) {
    const RGBColorSpace *cs = RGBColorSpace::Named(name);
    if (!cs) {
        std::string names;
        for (const RGBColorSpace *c : RGBColorSpace::All()) names += (names.empty() ? "\"" : ", \"") + c->Name() + "\"";
        throw UserError(loc, "\"" + name + "\": unknown colour space (known: " + names + ")");
    }
    state_.colorSpace = cs;
}
void SceneBuilder::Option(const std::string &name, const std::string &value, const FileLoc &loc) {
    Warning(&loc, "Option \"" + name + "\" is ignored by bendrt");
}
void SceneBuilder::MakeNamedMedium(const std::string &name, ParameterDictionary params, const FileLoc &loc) {
    ApplyAttributes("medium", &params);
    if (scene_->media.count(name)) throw UserError(loc, "\"" + name + "\": named medium redefined.");
    std::string type = params.GetOneString("type", "");
    if (type.empty()) throw UserError(loc, "\"string type\" not provided in named medium's parameters.");
    TransformedEntity e;
    e.type = type;
    e.params = std::move(params);
    e.loc = loc;
    e.renderFromObject = state_.ctm;
    scene_->media[name] = std::move(e);
}

void SceneBuilder::MediumInterface(const std::string &inside, const std::string &outside, const FileLoc &loc) {
    state_.media = MediumNames{inside, outside, loc};
}

void SceneBuilder::Shape(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyWorld("Shape", loc);
    ApplyAttributes("shape", &params);
    ShapeEntity e;
    e.type = type;
    e.params = std::move(params);
    e.loc = loc;
    e.renderFromObject = state_.ctm;
    e.renderFromObjectEnd = state_.ctmEnd;
    e.reverseOrientation = state_.reverseOrientation;
    e.material = state_.material;
    e.areaLight = state_.areaLight;
    e.media = state_.media;
    if (e.Animated() && (currentInstance_ || e.areaLight >= 0)) {
        // pbrt-v4 moves neither an emitter nor a shape inside an object definition (the instance's
        // own transform moves).
        WarnIfAnimated(currentInstance_ ? "a Shape in an object definition" : "an emitting Shape", loc);
        e.renderFromObjectEnd = e.renderFromObject;
    }
    if (currentInstance_) {
        if (e.areaLight >= 0) {
            Warning(&loc, "Area lights not supported with object instancing; shape is not emissive");
            e.areaLight = -1;
        }
        currentInstance_->shapes.push_back(std::move(e));
    } else {
        scene_->shapes.push_back(std::move(e));
    }
}

void SceneBuilder::LightSource(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyWorld("LightSource", loc);
    ApplyAttributes("light", &params);
    TransformedEntity e;
    e.type = type;
    e.params = std::move(params);
    e.loc = loc;
    e.renderFromObject = state_.ctm;
    WarnIfAnimated("LightSource", loc);
    scene_->lights.push_back(std::move(e));
}

void SceneBuilder::AreaLightSource(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyWorld("AreaLightSource", loc);
    ApplyAttributes("light", &params);
    scene_->areaLights.push_back(SceneEntity{type, std::move(params), loc});
    state_.areaLight = int(scene_->areaLights.size()) - 1;
}

void SceneBuilder::Material(const std::string &type, ParameterDictionary params, const FileLoc &loc) {
    VerifyWorld("Material", loc);
    ApplyAttributes("material", &params);
    // pbrt-v4: `Material ""` (or "none") is no surface at all, which is what "interface" is.
    const std::string t = type.empty() || type == "none" ? "interface" : type;
    scene_->materials.push_back(SceneEntity{t, std::move(params), loc});
    state_.material = MaterialRef{int(scene_->materials.size()) - 1, "", FileLoc{}};
}

void SceneBuilder::MakeNamedMaterial(const std::string &name, ParameterDictionary params,
                                     const FileLoc &loc) {
    VerifyWorld("MakeNamedMaterial", loc);
    ApplyAttributes("material", &params);
    if (scene_->namedMaterials.count(name))
        throw UserError(loc, "\"" + name + "\": named material redefined.");
    std::string type = params.GetOneString("type", "");
    if (type.empty()) throw UserError(loc, "\"string type\" not provided in named material's parameters.");
    scene_->namedMaterials[name] = SceneEntity{type, std::move(params), loc};
}

void SceneBuilder::NamedMaterial(const std::string &name, const FileLoc &loc) {
    VerifyWorld("NamedMaterial", loc);
    state_.material = MaterialRef{-1, name, loc};
}

void SceneBuilder::Texture(const std::string &name, const std::string &kind, const std::string &type,
                           ParameterDictionary params, const FileLoc &loc) {
    VerifyWorld("Texture", loc);
    ApplyAttributes("texture", &params);
    if (kind != "float" && kind != "spectrum")
        throw UserError(loc, "Texture type \"" + kind + "\" unknown. Must be \"float\" or \"spectrum\".");
    bool isFloat = kind == "float";
    for (const auto &t : scene_->textures)
        if (t.name == name && t.isFloat == isFloat)
            throw UserError(loc, "Redefining texture \"" + name + "\".");
    TextureEntity e;
    e.type = type;
    e.params = std::move(params);
    e.loc = loc;
    e.renderFromObject = state_.ctm;
    e.name = name;
    e.isFloat = isFloat;
    scene_->textures.push_back(std::move(e));
}

void SceneBuilder::Mask(const std::string &name, const std::string &type, ParameterDictionary params,
                        const FileLoc &loc) {
    VerifyWorld("Mask", loc);
    for (const auto &m : scene_->masks)
        if (m.name == name) throw UserError(loc, "Redefining mask \"" + name + "\".");
    MaskEntity e;
    e.type = type;
    e.params = std::move(params);
    e.loc = loc;
    e.name = name;
    scene_->masks.push_back(std::move(e));
}

void SceneBuilder::Edit(const std::string &texture, const std::string &op, ParameterDictionary params,
                        const FileLoc &loc) {
    VerifyWorld("Edit", loc);
    EditEntity e;
    e.type = op;
    e.params = std::move(params);
    e.loc = loc;
    e.texture = texture;
    scene_->edits.push_back(std::move(e));
}

void SceneBuilder::EndOfFile(ErrorCollector *errors) {
    if (currentInstance_) errors->Add(currentInstance_->loc, "Missing end to ObjectBegin");
    for (const auto &[state, loc] : stack_) errors->Add(loc, "Missing end to AttributeBegin");
}

}  // namespace bendrt

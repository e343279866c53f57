// The live part of RenderScene: each editable texture keeps its edit stack, every edit's result
// and what it depends on; a change re-applies the stack from the first edit that differs, then
// re-creates what reads the texture — textures, materials, the mixes of those materials — and
// points the shapes at the new materials. Geometry, lights and the BVH are never touched. The
// scene's load runs the same functions: its Edit directives build the stacks edit by edit.
#include <cctype>
#include <cstdio>

#include "materials/material_registry.h"
#include "materials/textures/texture_registry.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/render/collect_errors.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

namespace {

bool Intersects(const std::set<std::string> &a, const std::set<std::string> &b) {
    for (const auto &x : a)
        if (b.count(x)) return true;
    return false;
}

std::string ListNames(const std::vector<std::string> &names) {
    std::string s;
    for (const auto &n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
}

}  // namespace

// Edit directives in file order, each on the texture as the edits before it left it. A Mask
// is computed at the first Edit naming it and shared; one that fails is reported once.
void RenderScene::ApplyEdits(const SceneDescription &desc, ErrorCollector *errors) {
    std::set<std::string> failedMasks, edited;
    for (const auto &e : desc.edits) {
        Collect(errors, e.loc, [&] {
            auto it = editStacks_.find(e.texture);
            if (it == editStacks_.end()) {
                auto t = textures_.spectra.find(e.texture);
                if (t == textures_.spectra.end())
                    throw UserError(e.loc, "\"" + e.texture + "\": no spectrum texture of that name to edit");
                throw UserError(e.loc, "\"" + e.texture + "\": only measured textures (svbrdf, btf) can be edited, not " +
                                           t->second->ToString());
            }
            if (const ParsedParameter *ref = e.params.Find("mask"); ref && ref->strings.size() == 1) {
                const std::string &name = ref->strings[0];
                if (failedMasks.count(name)) return;  // its error is already reported at the Mask directive
                if (!masks_.count(name) && std::any_of(desc.masks.begin(), desc.masks.end(),
                                                       [&](const MaskEntity &m) { return m.name == name; })) {
                    try {
                        Mask(desc, name, ref->loc);
                    } catch (const UserError &err) {
                        failedMasks.insert(name);
                        errors->Add(err);
                        return;
                    }
                }
            }
            TextureEditStack &stack = it->second;
            auto result = ApplyEdit(desc, e, stack.Current());
            stack.edits.push_back(e);
            stack.keys.push_back(EditKey(e));
            stack.results.push_back(result);
            textures_.spectra[e.texture] = result;
            edited.insert(e.texture);
        });
    }
    for (const auto &m : desc.masks)
        if (!masks_.count(m.name) && !failedMasks.count(m.name))
            Warning(&m.loc, "mask \"" + m.name + "\" is not used by any Edit");
    if (!edited.empty()) Collect(errors, FileLoc{}, [&] { TexturesChanged(desc, edited); });
}

std::shared_ptr<const MaskImage> RenderScene::Mask(const SceneDescription &desc, const std::string &name,
                                                   const FileLoc &loc) {
    if (auto it = masks_.find(name); it != masks_.end()) return it->second;
    auto m = std::find_if(desc.masks.begin(), desc.masks.end(), [&](const MaskEntity &x) { return x.name == name; });
    if (m == desc.masks.end()) throw UserError(loc, "\"" + name + "\": no mask of that name defined");
    ErrorCollector errors;
    std::shared_ptr<const MaskImage> image;
    Collect(&errors, m->loc, [&] {
        image = std::make_shared<const MaskImage>(
            CreateMask(m->type, MaskCreateContext{m->params, m->loc, desc.searchDirectory, textures_}));
    });
    errors.ThrowIfAny();
    masks_[name] = image;
    return image;
}

void RenderScene::SetMask(const SceneDescription &desc, const std::string &name, MaskImage mask) {
    if (name.empty()) throw UserError("a mask needs a name");
    if (mask.width <= 0 || mask.height <= 0 || mask.alpha.size() != size_t(mask.width) * mask.height)
        throw UserError("mask \"" + name + "\": " + std::to_string(mask.alpha.size()) + " values do not make a " +
                        std::to_string(mask.width) + "x" + std::to_string(mask.height) + " image");
    for (float a : mask.alpha)
        if (!(a >= 0 && a <= 1)) throw UserError("mask \"" + name + "\": values must lie in [0, 1]");
    auto previous = masks_.find(name);
    std::shared_ptr<const MaskImage> old = previous == masks_.end() ? nullptr : previous->second;
    const uint64_t oldVersion = maskVersions_[name];
    masks_[name] = std::make_shared<const MaskImage>(std::move(mask));
    ++maskVersions_[name];
    // Every stack whose edits name it is edited again (its keys now differ from that edit on).
    try {
        for (auto &[texture, stack] : editStacks_) {
            bool uses = false;
            for (const auto &e : stack.edits)
                if (const ParsedParameter *ref = e.params.Find("mask"); ref && ref->strings.size() == 1)
                    uses |= ref->strings[0] == name;
            if (uses) SetEdits(desc, texture, stack.edits);
        }
    } catch (...) {
        if (old) masks_[name] = old;
        else masks_.erase(name);
        maskVersions_[name] = oldVersion;
        throw;
    }
}

// What an edit's result depends on besides its input: operator, every parameter (numbers to the
// last bit) and the version of the mask it names.
std::string RenderScene::EditKey(const EditEntity &e) const {
    std::string key = e.type;
    char buf[32];
    for (const auto &p : e.params.Parameters()) {
        key += "|" + p.type + " " + p.name + ":";
        for (double d : p.numbers) {
            std::snprintf(buf, sizeof buf, "%.17g,", d);
            key += buf;
        }
        for (const auto &s : p.strings) key += std::to_string(s.size()) + "'" + s + ",";
        for (bool b : p.bools) key += b ? "T," : "F,";
        if (p.name == "mask" && p.strings.size() == 1) {
            auto v = maskVersions_.find(p.strings[0]);
            key += "#" + std::to_string(v == maskVersions_.end() ? 0 : v->second);
        }
    }
    return key;
}

std::shared_ptr<const Texture> RenderScene::ApplyEdit(const SceneDescription &desc, const EditEntity &e,
                                                      const std::shared_ptr<const Texture> &input) {
    auto data = input->EditData();
    if (!data) throw UserError(e.loc, "\"" + e.texture + "\": only measured textures (svbrdf, btf) can be edited");
    std::shared_ptr<const MaskImage> mask;
    e.params.GetOneString("mask", "");
    if (const ParsedParameter *ref = e.params.Find("mask")) {
        mask = Mask(desc, ref->strings[0], ref->loc);
        try {
            CheckMaskSize(*mask, data->Width(), data->Height(), "\"" + ref->strings[0] + "\"");
        } catch (const UserError &err) {
            throw err.At(ref->loc);
        }
    }
    EditedData r = EditMaterialData(*data, e.type, e.params, e.loc,
                                    mask ? std::span<const float>(mask->alpha) : std::span<const float>(),
                                    desc.searchDirectory);
    if (!r.warning.empty()) Warning(&e.loc, r.warning);
    return input->WithEditData(r.data);
}

std::vector<std::string> RenderScene::EditableTextures() const {
    std::vector<std::string> names;
    for (const auto &[n, s] : editStacks_) names.push_back(n);
    return names;
}

const TextureEditStack &RenderScene::EditStack(const std::string &texture) const {
    auto it = editStacks_.find(texture);
    if (it == editStacks_.end())
        throw UserError("\"" + texture + "\": no editable texture of that name (" + ListNames(EditableTextures()) + ")");
    return it->second;
}

void RenderScene::SetEdits(const SceneDescription &desc, const std::string &texture, std::vector<EditEntity> edits) {
    EditStack(texture);  // the error for a texture that is not editable
    TextureEditStack &current = editStacks_.at(texture);
    for (auto &e : edits) e.texture = texture;
    TextureEditStack next{current.base, std::move(edits), {}, {}};
    for (const auto &e : next.edits) next.keys.push_back(EditKey(e));
    size_t same = 0;
    while (same < next.keys.size() && same < current.keys.size() && next.keys[same] == current.keys[same]) ++same;
    if (same == next.keys.size() && same == current.keys.size()) {
        current.edits = std::move(next.edits);  // nothing to re-apply (the locations may differ)
        return;
    }
    next.results.assign(current.results.begin(), current.results.begin() + same);
    for (size_t i = same; i < next.edits.size(); ++i) next.results.push_back(ApplyEdit(desc, next.edits[i], next.Current()));
    current = std::move(next);
    textures_.spectra[texture] = current.Current();
    TexturesChanged(desc, {texture});
}

void RenderScene::TexturesChanged(const SceneDescription &desc, std::set<std::string> changed) {
    ErrorCollector errors;
    // Textures that read a changed one, in file order (a texture names only textures before it);
    // an editable one runs its whole stack again on its new base.
    for (size_t j = 0; j < desc.textures.size(); ++j) {
        const TextureEntity &t = desc.textures[j];
        if (t.isFloat || j >= textureInputs_.size() || !Intersects(textureInputs_[j], changed)) continue;
        bool last = true;  // a later definition of the name replaced this one
        for (size_t k = j + 1; k < desc.textures.size(); ++k)
            last &= !(desc.textures[k].name == t.name && !desc.textures[k].isFloat);
        if (!last) continue;
        Collect(&errors, t.loc, [&] {
            TextureCreateContext ctx{t.params, t.loc, t.renderFromObject, textures_, desc.searchDirectory, t.isFloat};
            std::shared_ptr<const Texture> tex = CreateTexture(t.type, ctx);
            if (auto s = editStacks_.find(t.name); s != editStacks_.end()) {
                s->second.base = tex;
                s->second.results.clear();
                for (const auto &e : s->second.edits) s->second.results.push_back(ApplyEdit(desc, e, s->second.Current()));
                tex = s->second.Current();
            }
            textures_.spectra[t.name] = tex;
            changed.insert(t.name);
        });
    }
    errors.ThrowIfAny();
    if (!materialsCreated_) return;  // the load creates the materials after its edits
    MaterialsChanged(desc, changed, {}, {});
}

// Re-creates the anonymous materials `anonymous`, the named ones in `named`, those that read a
// texture in `textures`, and (to a fixed point) the named materials and mixes that read any of
// them; then points the shapes at the new ones. If any fails, the old ones stay and it throws.
void RenderScene::MaterialsChanged(const SceneDescription &desc, const std::set<std::string> &textures,
                                   std::set<std::string> named, std::set<size_t> anonymous) {
    for (bool grew = true; grew;) {
        grew = false;
        for (const auto &[name, in] : namedMaterialInputs_)
            if (!named.count(name) && (Intersects(in.textures, textures) || Intersects(in.named, named)))
                grew = named.insert(name).second;
    }
    for (size_t i = 0; i < materialInputs_.size(); ++i)
        if (Intersects(materialInputs_[i].textures, textures) || Intersects(materialInputs_[i].named, named))
            anonymous.insert(i);
    // The old materials stay alive until the shapes point at their replacements.
    std::map<std::string, std::shared_ptr<Material>> oldNamed;
    for (const auto &n : named)
        if (auto it = namedMaterials_.find(n); it != namedMaterials_.end()) {
            oldNamed[n] = it->second;
            namedMaterials_.erase(it);
        }
    const std::vector<size_t> anon(anonymous.begin(), anonymous.end());
    std::vector<std::shared_ptr<Material>> oldAnonymous;
    for (size_t i : anon) oldAnonymous.push_back(materials_[i]);
    const auto oldInputs = materialInputs_;
    const auto oldNamedInputs = namedMaterialInputs_;
    ErrorCollector errors;
    CreateMaterialSet(desc, anon, std::vector<std::string>(named.begin(), named.end()), &errors);
    if (!errors.Empty()) {
        for (const auto &n : named) namedMaterials_.erase(n);
        for (auto &[n, m] : oldNamed) namedMaterials_[n] = m;
        for (size_t k = 0; k < anon.size(); ++k) materials_[anon[k]] = oldAnonymous[k];
        materialInputs_ = oldInputs;
        namedMaterialInputs_ = oldNamedInputs;
        errors.ThrowIfAny();
    }
    std::map<const Material *, const Material *> replaced;
    for (const auto &[n, m] : oldNamed)
        if (auto it = namedMaterials_.find(n); it != namedMaterials_.end()) replaced[m.get()] = it->second.get();
    for (size_t k = 0; k < anon.size(); ++k)
        if (oldAnonymous[k]) replaced[oldAnonymous[k].get()] = materials_[anon[k]].get();
    RebindMaterials(replaced);
}

std::vector<std::string> RenderScene::LiveMaterials(const SceneDescription &desc) const {
    std::vector<std::string> ids;
    for (size_t i = 0; i < desc.materials.size(); ++i) ids.push_back("Material #" + std::to_string(i + 1));
    for (const auto &[name, m] : desc.namedMaterials) ids.push_back(name);
    return ids;
}

const SceneEntity &RenderScene::MaterialEntity(const SceneDescription &desc, const std::string &id,
                                               size_t *anonymous) const {
    size_t unused;
    if (!anonymous) anonymous = &unused;
    *anonymous = size_t(-1);
    if (auto it = desc.namedMaterials.find(id); it != desc.namedMaterials.end()) return it->second;
    if (id.rfind("Material #", 0) == 0) {
        const std::string digits = id.substr(10);
        size_t i = 0;
        for (char c : digits) i = std::isdigit((unsigned char)c) ? i * 10 + size_t(c - '0') : 0;
        if (!digits.empty() && digits.size() < 9 && i >= 1 && i <= desc.materials.size()) {
            *anonymous = i - 1;
            return desc.materials[i - 1];
        }
    }
    std::string all;
    for (const auto &n : LiveMaterials(desc)) all += (all.empty() ? "" : ", ") + ("\"" + n + "\"");
    throw UserError("\"" + id + "\": no material of that name (" + (all.empty() ? "none" : all) + ")");
}

void RenderScene::SetMaterialParameters(SceneDescription &desc, const std::string &id,
                                        const std::vector<ParsedParameter> &changes) {
    size_t anonymous;
    SceneEntity &entity = const_cast<SceneEntity &>(MaterialEntity(desc, id, &anonymous));  // desc is ours to change
    ParameterDictionary old = entity.params;
    std::vector<ParsedParameter> params = old.Parameters();
    for (const ParsedParameter &c : changes) {
        auto it = std::find_if(params.begin(), params.end(), [&](const ParsedParameter &p) { return p.name == c.name; });
        if (it != params.end()) *it = c;
        else params.push_back(c);
    }
    for (auto &p : params) p.lookedUp = false;
    entity.params = ParameterDictionary(std::move(params));
    try {
        if (anonymous != size_t(-1)) MaterialsChanged(desc, {}, {}, {anonymous});
        else MaterialsChanged(desc, {}, {id}, {});
    } catch (...) {
        entity.params = std::move(old);
        throw;
    }
}

void RenderScene::RebindMaterials(const std::map<const Material *, const Material *> &replaced) {
    if (replaced.empty()) return;
    for (auto &s : shapes_)
        if (auto it = replaced.find(s->material); it != replaced.end()) s->material = it->second;
    FindInterfaces();
    std::map<const Material *, int> ids;
    for (auto &[m, id] : materialIds_) {
        auto it = replaced.find(m);
        const Material *now = it == replaced.end() ? m : it->second;
        ids[now] = id;
        materialsById_[id - 1] = now;
        if (now && it != replaced.end()) {
            const std::string &label = materialLabels_[id - 1];
            materialLabels_[id - 1] = label.substr(0, label.find(": ")) + ": " + now->ToString();
        }
    }
    materialIds_ = std::move(ids);
}

void RenderScene::MakeSampler(const SceneDescription &desc, int spp, int seed) {
    sampler_ = CreateSampler(desc.sampler.type, desc.sampler.params, desc.sampler.loc, resolution_, spp, seed);
    spp_ = spp;
    seed_ = seed;
}

void RenderScene::SetRenderOptions(const SceneDescription &desc, const RenderOptions &options) {
    const Point2i resolution = options.resolution.value_or(filmResolution_);
    if (resolution != resolution_) {
        CheckResolution(resolution);
        camera_ = CreateCamera(desc.camera.type, desc.camera.params, desc.camera.loc, desc.camera.cameraFromWorld,
                               resolution, filmDiagonal_, desc.searchDirectory);
        resolution_ = resolution;
        MakeSampler(desc, options.spp, options.seed);
    }
    if (options.spp != spp_ || options.seed != seed_) MakeSampler(desc, options.spp, options.seed);
    crop_ = options.crop ? *options.crop : filmCrop_;
}

}  // namespace bendrt

// A scene loaded once and rendered many times (Mitsuba 3's traverse / parameters_changed): it owns
// the parsed description and the created RenderScene, and changes go through the RenderScene's
// live functions, which re-apply only what depends on the change. `bendrt render` is the same
// code run once; the Python module (python/) and the studio keep one alive between renders.
// Not thread-safe: one change or render at a time (the front ends serialise them).
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "renderer/render/render_output.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

// What was changed live besides the edit stacks (which are whole): for writing the scene back.
struct LiveChanges {
    std::set<std::string> materials;  // ids whose parameters were set
    std::set<std::string> masks;      // names set by SetMask
};

class LiveScene {
  public:
    // Creates every object of `desc` (all errors as one UserError). `options` are the first
    // render's; Render() may change any of them (a resolution re-creates camera and sampler).
    LiveScene(SceneDescription desc, const RenderOptions &options);
    static std::unique_ptr<LiveScene> Load(const std::string &path, const RenderOptions &options = {});

    const SceneDescription &Description() const { return desc_; }
    const RenderScene &Scene() const { return *scene_; }

    // Renders the crop window with `options` (spp, seed, crop, resolution and threads; output
    // ignored). Options left unset give the scene file's own values.
    RenderedImageFiles Render(const RenderOptions &options, const std::atomic<bool> *cancel = nullptr);
    // The metadata of a render with `options` (as `bendrt render` writes it).
    std::map<std::string, std::string> Metadata(const RenderOptions &options, const RenderStats &stats) const;

    std::vector<std::string> EditableTextures() const { return scene_->EditableTextures(); }
    const TextureEditStack &EditStack(const std::string &texture) const { return scene_->EditStack(texture); }
    void SetEdits(const std::string &texture, std::vector<EditEntity> edits) {
        scene_->SetEdits(desc_, texture, std::move(edits));
    }
    void SetMask(const std::string &name, MaskImage mask) {
        scene_->SetMask(desc_, name, std::move(mask));
        changes_.masks.insert(name);
    }
    // A mask set by SetMask (nullptr if none).
    std::shared_ptr<const MaskImage> LiveMask(const std::string &name) const { return scene_->FindMask(name); }
    std::shared_ptr<const MaskImage> Mask(const std::string &name) { return scene_->Mask(desc_, name, FileLoc{}); }
    std::vector<std::string> Materials() const { return scene_->LiveMaterials(desc_); }
    // The material's entity as the scene file (and the changes since) define it.
    const SceneEntity &Material(const std::string &id) const;
    void SetMaterialParameters(const std::string &id, const std::vector<ParsedParameter> &params) {
        scene_->SetMaterialParameters(desc_, id, params);
        changes_.materials.insert(id);
    }
    const LiveChanges &Changes() const { return changes_; }

  private:
    SceneDescription desc_;
    std::unique_ptr<RenderScene> scene_;
    LiveChanges changes_;
};

}  // namespace bendrt

#include "renderer/render/live_scene.h"

#include "renderer/scene/parser.h"

namespace bendrt {

LiveScene::LiveScene(SceneDescription desc, const RenderOptions &options)
    : desc_(std::move(desc)), scene_(std::make_unique<RenderScene>(desc_, options)) {}

std::unique_ptr<LiveScene> LiveScene::Load(const std::string &path, const RenderOptions &options) {
    return std::make_unique<LiveScene>(ParseSceneFile(path), options);
}

RenderedImageFiles LiveScene::Render(const RenderOptions &options, const std::atomic<bool> *cancel) {
    scene_->SetRenderOptions(desc_, options);
    return RenderFilm(*scene_, options.threads, options.quiet, cancel);
}

const SceneEntity &LiveScene::Material(const std::string &id) const { return scene_->MaterialEntity(desc_, id); }

std::map<std::string, std::string> LiveScene::Metadata(const RenderOptions &options, const RenderStats &stats) const {
    return RenderMetadata(desc_.filename, *scene_, desc_, options, stats);
}

}  // namespace bendrt

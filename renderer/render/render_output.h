// Rendering a created scene into a film and writing it as bendrt writes every image: a float
// EXR with metadata plus an sRGB PNG preview beside it (an 8-bit output name gets only that),
// each through a temporary file and a rename. Shared by render, turntable and compare.
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "renderer/film/film.h"
#include "renderer/render/gbuffer.h"
#include "renderer/render/render_loop.h"

namespace bendrt {

struct RenderedImageFiles {
    std::unique_ptr<Film> film;
    RenderStats stats;
    std::optional<GBuffer> gbuffer;  // for `Film "gbuffer"` (also attached to the film as AOVs)
};

// Renders the scene's crop window (and its G-buffer when the Film asks for one).
RenderedImageFiles RenderFilm(const RenderScene &scene, int threads, bool quiet, const std::atomic<bool> *cancel = nullptr);

// The metadata every bendrt EXR carries.
std::map<std::string, std::string> RenderMetadata(const std::string &sceneName, const RenderScene &scene,
                                                  const SceneDescription &desc, const RenderOptions &options,
                                                  const RenderStats &stats);

// "1 = Material #1: diffuse ...\n2 = ...": what the G-buffer's materialId values mean.
std::string MaterialIdMetadata(const RenderScene &scene);

// OUT.exr + OUT.png, or only OUT for .png/.jpg names. Creates missing directories.
void WriteImageFiles(const Film &film, const std::string &out, const std::map<std::string, std::string> &meta);

// `path` with its extension replaced by `ext` (".png").
std::string WithExtension(const std::string &path, const std::string &ext);

}  // namespace bendrt

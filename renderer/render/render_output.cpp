#include "renderer/render/render_output.h"

#include <filesystem>

namespace bendrt {

RenderedImageFiles RenderFilm(const RenderScene &scene, int threads, bool quiet, const std::atomic<bool> *cancel) {
    const float crop[4] = {scene.CropWindow()[0], scene.CropWindow()[1], scene.CropWindow()[2], scene.CropWindow()[3]};
    RenderedImageFiles r;
    r.film = std::make_unique<Film>(scene.Resolution(), crop);
    r.film->SetColorSpace(scene.Integrator().sensor.Output());
    r.stats = RenderImage(scene, *r.film, threads, quiet, cancel);
    if (scene.WantsGBuffer()) {
        r.gbuffer = ComputeGBuffer(scene, r.film->Bounds(), threads);
        r.film->SetAovs(r.gbuffer->names, r.gbuffer->planes);
    }
    return r;
}

std::map<std::string, std::string> RenderMetadata(const std::string &sceneName, const RenderScene &scene,
                                                  const SceneDescription &desc, const RenderOptions &options,
                                                  const RenderStats &stats) {
    std::map<std::string, std::string> meta = {{"Software", "bendrt " BENDRT_VERSION_STRING},
            {"bendrt:scene", sceneName},
            {"bendrt:spp", std::to_string(scene.GetSampler().SamplesPerPixel())},
            {"bendrt:seed", std::to_string(options.seed >= 0 ? options.seed : desc.sampler.params.GetOneInt("seed", 0))},
            {"bendrt:renderTimeSeconds", std::to_string(stats.seconds)},
            {"bendrt:nonFiniteSamples", std::to_string(stats.nonFiniteSamples)}};
    if (scene.WantsGBuffer()) meta["bendrt:materialIds"] = MaterialIdMetadata(scene);
    return meta;
}

std::string MaterialIdMetadata(const RenderScene &scene) {
    std::string s;
    for (size_t i = 0; i < scene.MaterialLabels().size(); ++i)
        s += std::to_string(i + 1) + " = " + scene.MaterialLabels()[i] + "\n";
    return s;
}

std::string WithExtension(const std::string &path, const std::string &ext) {
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + ext)).string();
}

void WriteImageFiles(const Film &film, const std::string &out, const std::map<std::string, std::string> &meta) {
    std::filesystem::path dir = std::filesystem::path(out).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    std::string ext = std::filesystem::path(out).extension().string();
    for (char &c : ext) c = char(std::tolower((unsigned char)c));
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") {
        film.WritePNG(out);  // an 8-bit name gets the sRGB-encoded image, as pbrt writes it
        return;
    }
    film.WriteEXR(out, meta);
    film.WritePNG(WithExtension(out, ".png"));
}

}  // namespace bendrt

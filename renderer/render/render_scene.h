// Everything a render needs, created from a SceneDescription: camera, sampler, filter,
// film settings, materials, shapes in Embree, lights with a power-proportional selection
// distribution, and the integrator settings.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/film/pixel_sensor.h"
#include "materials/material.h"
#include "renderer/accel/embree_accel.h"
#include "renderer/cameras/camera.h"
#include "core/distribution.h"
#include "renderer/film/filter.h"
#include "renderer/lights/light.h"
#include "renderer/samplers/sampler.h"
#include "renderer/scene/scene_description.h"
#include "renderer/shapes/shape.h"

namespace bendrt {

// Command-line overrides of what the scene file says.
struct RenderOptions {
    int spp = 0;      // > 0 overrides pixelsamples
    int seed = -1;    // >= 0 overrides the sampler seed
    int threads = 0;  // 0 = all cores
    std::optional<std::array<float, 4>> crop;  // NDC x0 x1 y0 y1
    std::string output;  // overrides Film "filename"
    bool quiet = false;
};

struct IntegratorSettings {
    int maxDepth = 5;
    float maxComponentValue = Infinity;  // film clamp of each sample's RGB
    PixelSensor sensor;                  // exposure and white balance, applied to each sample first
    bool uniformLightSampling = false;   // "lightsampler" "uniform"; else lights by power
};

class RenderScene {
  public:
    // Creates every object; all errors are collected and thrown as one UserError.
    RenderScene(const SceneDescription &desc, const RenderOptions &options);
    ~RenderScene();

    std::optional<SurfaceInteraction> Intersect(const Ray &ray, float tMax = Infinity) const;
    bool Occluded(const Ray &ray, float tMax) const { return accel_.Occluded(ray, tMax); }

    // Picks a light with probability proportional to its power.
    const Light *SampleLight(float u, float *pmf) const;
    float LightPMF(const Light *light) const;
    const std::vector<const Light *> &InfiniteLights() const { return infiniteLights_; }
    size_t NumLights() const { return lights_.size(); }

    const EmbreeAccel &Accel() const { return accel_; }
    // A material made with MakeNamedMaterial, or nullptr; NamedMaterials() lists the names.
    const Material *FindNamedMaterial(const std::string &name) const;
    std::vector<std::string> NamedMaterials() const;
    const Camera &GetCamera() const { return *camera_; }
    const Sampler &GetSampler() const { return *sampler_; }
    const Filter &GetFilter() const { return *filter_; }
    Point2i Resolution() const { return resolution_; }
    const std::array<float, 4> &CropWindow() const { return crop_; }
    const std::string &OutputFilename() const { return outputFilename_; }
    // Where a render of `desc` goes (--output, else the Film's "filename"), without creating it.
    static std::string OutputFilenameOf(const SceneDescription &desc, const RenderOptions &options);
    // `Film "gbuffer"`: write the AOVs (renderer/render/gbuffer.h) beside RGB.
    bool WantsGBuffer() const { return gbuffer_; }
    const IntegratorSettings &Integrator() const { return integrator_; }
    const std::string &SceneFile() const { return sceneFile_; }
    // Material ids for the G-buffer: 1..n in creation order (anonymous, named, then glTF
    // base-colour materials); 0 is "no surface". Labels[id - 1] says which material it is.
    int MaterialId(const Material *m) const;
    const Material *MaterialById(int id) const {
        return id >= 1 && size_t(id) <= materialsById_.size() ? materialsById_[id - 1] : nullptr;
    }
    const std::vector<std::string> &MaterialLabels() const { return materialLabels_; }
    // A spectrum texture by name (after edits), or nullptr.
    const Texture *FindTexture(const std::string &name) const;
    // The render-space bounds of every shape (instances included); a point at the origin when empty.
    const Bounds3f &WorldBounds() const { return worldBounds_; }
    std::string ToString() const;

  private:
    struct Instance {
        std::vector<const Shape *> shapes;  // by child geometry ID
        Transform renderFromInstance, instanceFromRender;
    };
    void CreateFilmCameraSampler(const SceneDescription &desc, const RenderOptions &options, ErrorCollector *errors);
    void CreateMaterials(const SceneDescription &desc, ErrorCollector *errors);
    void ApplyEdits(const SceneDescription &desc, ErrorCollector *errors);
    void CreateShapes(const SceneDescription &desc, ErrorCollector *errors);
    void CreateInstances(const SceneDescription &desc, ErrorCollector *errors);
    void CreateLights(const SceneDescription &desc, ErrorCollector *errors);
    const Material *ResolveMaterial(const MaterialRef &ref, const SceneDescription &desc) const;

    EmbreeAccel accel_;
    std::unique_ptr<Camera> camera_;
    std::unique_ptr<Sampler> sampler_;
    std::unique_ptr<Filter> filter_;
    Point2i resolution_{1280, 720};
    std::array<float, 4> crop_{0, 1, 0, 1};
    std::string outputFilename_ = "pbrt.exr";
    std::string sceneFile_;
    IntegratorSettings integrator_;
    Bounds3f worldBounds_;
    bool gbuffer_ = false;
    std::map<const Material *, int> materialIds_;
    std::vector<std::string> materialLabels_;
    std::vector<const Material *> materialsById_;

    NamedTextures textures_;
    std::vector<std::shared_ptr<Material>> materials_;  // anonymous, by index
    std::map<std::string, std::shared_ptr<Material>> namedMaterials_;
    std::vector<std::shared_ptr<Material>> extraMaterials_;  // e.g. glTF base colours
    std::vector<std::unique_ptr<Shape>> shapes_;
    std::vector<const Shape *> topShapes_;  // by top-level geometry ID (nullptr: instance)
    std::vector<std::unique_ptr<Instance>> instancesByGeom_;
    std::vector<std::unique_ptr<Light>> lights_;
    std::vector<const Light *> infiniteLights_;
    PiecewiseConstant1D lightDistribution_;
    std::map<const Light *, int> lightIndex_;
};

}  // namespace bendrt

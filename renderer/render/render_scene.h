// Everything a render needs, created from a SceneDescription: camera, sampler, filter,
// film settings, materials, shapes in Embree, lights with a power-proportional selection
// distribution, and the integrator settings.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/animated_transform.h"
#include "renderer/film/pixel_sensor.h"
#include "materials/material.h"
#include "renderer/accel/embree_accel.h"
#include "renderer/cameras/camera.h"
#include "core/distribution.h"
#include "renderer/film/filter.h"
#include "renderer/integrators/integrator.h"
#include "renderer/lights/light.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/media/medium.h"
#include "renderer/edits/mask_registry.h"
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
    // Replaces the Film's resolution (the studio's preview): the camera and sampler are made for
    // it; the crop window stays in NDC.
    std::optional<Point2i> resolution;
    std::string output;  // overrides Film "filename"
    bool quiet = false;
    // Transport in the RGB basis (core/sampled_spectrum.h) instead of sampled wavelengths: the
    // integrator's arithmetic without spectral noise and linear in the scene's RGB (the
    // analytic tests; `bendrt compare --rgb-basis`).
    bool rgbBasis = false;
};

// Throws a UserError naming `option` unless the NDC crop window x0 x1 y0 y1 lies in [0, 1] with
// x0 < x1 and y0 < y1 (`bendrt render --crop`, the Python render's crop).
void CheckCropWindow(const std::array<float, 4> &crop, const std::string &option);
// Throws a UserError unless both sides lie in [1, 65536] (a Film's, or RenderOptions::resolution).
void CheckResolution(Point2i resolution);

struct IntegratorSettings {
    int maxDepth = 5;
    float maxComponentValue = Infinity;  // film clamp of each sample's RGB
    PixelSensor sensor;                  // exposure and white balance, applied to each sample first
    std::string lightSampler = "bvh";    // "lightsampler": bvh, power or uniform
    std::string type = "volpath";        // the Integrator's (bdpt renders as volpath, sppm as path)
    bool regularize = false;             // pbrt-v4's: widen near-specular lobes after a non-specular bounce
    RadianceEstimator li = nullptr;      // its radiance estimator
};

// One editable texture's edit stack: the texture as its `Texture` directive made it, its edits
// in order and what each produced, so that changing edit k re-applies edits k.. only.
struct TextureEditStack {
    std::shared_ptr<const Texture> base;
    std::vector<EditEntity> edits;
    std::vector<std::string> keys;  // everything result i depends on besides the texture before it
    std::vector<std::shared_ptr<const Texture>> results;  // results[i]: base with edits[0..i] applied
    const std::shared_ptr<const Texture> &Current() const { return results.empty() ? base : results.back(); }
};

class RenderScene {
  public:
    // Creates every object; all errors are collected and thrown as one UserError.
    RenderScene(const SceneDescription &desc, const RenderOptions &options);
    ~RenderScene();

    std::optional<SurfaceInteraction> Intersect(const Ray &ray, float tMax = Infinity) const;
    bool Occluded(const Ray &ray, float tMax) const { return accel_.Occluded(ray, tMax); }

    // Picks a light for next-event estimation at ctx (the Integrator's "lightsampler").
    std::optional<SampledLight> SampleLight(const LightSampleContext &ctx, float u) const;
    // The probability that SampleLight at ctx picks `light`.
    float LightPMF(const LightSampleContext &ctx, const Light *light) const;
    const std::vector<const Light *> &InfiniteLights() const { return infiniteLights_; }
    size_t NumLights() const { return lights_.size(); }

    // The medium camera rays start in (the Camera directive's MediumInterface), or nullptr.
    const Medium *CameraMedium() const { return cameraMedium_; }
    bool HasMedia() const { return !media_.empty(); }
    // Whether volpath's shadow rays must be traced through surfaces (media or "interface"
    // materials exist); otherwise an occlusion test answers.
    bool ShadowsCrossInterfaces() const { return !media_.empty() || hasInterfaces_; }

    bool RgbBasis() const { return rgbBasis_; }
    const EmbreeAccel &Accel() const { return accel_; }
    // A material made with MakeNamedMaterial, or nullptr; NamedMaterials() lists the names.
    const Material *FindNamedMaterial(const std::string &name) const;
    std::vector<std::string> NamedMaterials() const;
    const Camera &GetCamera() const { return *camera_; }
    // A camera ray's time for the sample u in [0, 1): in the shutter interval (pbrt-v4's
    // shutteropen, shutterclose).
    float SampleTime(float u) const { return shutterOpen_ + u * (shutterClose_ - shutterOpen_); }
    // Moves a camera ray (made by the camera at its start-time placement) and its
    // differentials to where the camera is at ray.time; nothing for a camera that does not move.
    void MoveCameraRay(Ray *ray, RayDifferentials *differentials) const;
    const Sampler &GetSampler() const { return *sampler_; }
    const Filter &GetFilter() const { return *filter_; }
    Point2i Resolution() const { return resolution_; }
    const std::array<float, 4> &CropWindow() const { return crop_; }
    const std::string &OutputFilename() const { return outputFilename_; }
    // Where a render of `desc` goes (--output, else the Film's "filename"), without creating it.
    static std::string OutputFilenameOf(const SceneDescription &desc, const RenderOptions &options);
    // `Film "gbuffer"`: write the AOVs (renderer/render/gbuffer.h) beside RGB.
    bool WantsGBuffer() const { return gbuffer_; }
    // Whether anything reads a pixel's footprint (TextureEvalContext's dpdx ... dvdy): an image
    // texture's MIP level and bump mapping's step, both only through named textures (an
    // inline displacement is a constant, whose differences are 0 at any step). Without one,
    // neither the camera's ray differentials nor each hit's footprint is computed (3% of a
    // render).
    bool ReadsPixelFootprints() const { return !textures_.floats.empty() || !textures_.spectra.empty(); }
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

    // --- The live scene (renderer/render/scene_edits.cpp; LiveScene is its owner) ---
    // `desc` must be the description this scene was created from. Each change re-applies only
    // what depends on it — the texture's edits from the first one that differs, the textures and
    // materials that read the texture — and rebinds the shapes to the new materials: no parsing,
    // no geometry, no BVH. A change that fails throws a UserError and leaves the scene as it was.

    // Spectrum textures that can be edited (measured ones), in name order.
    std::vector<std::string> EditableTextures() const;
    // The texture's stack (its Edit directives in file order, or what SetEdits last set); throws
    // a UserError for a texture that is not editable.
    const TextureEditStack &EditStack(const std::string &texture) const;
    bool HasEditStack(const std::string &texture) const { return editStacks_.count(texture) > 0; }
    void SetEdits(const SceneDescription &desc, const std::string &texture, std::vector<EditEntity> edits);
    // Defines or replaces mask `name` (as a `Mask` directive would), for edits that name it;
    // textures whose edits use it are edited again.
    void SetMask(const SceneDescription &desc, const std::string &name, MaskImage mask);
    // The mask `name` (a scene Mask computed now if it was not yet), or a UserError at `loc`.
    std::shared_ptr<const MaskImage> Mask(const SceneDescription &desc, const std::string &name, const FileLoc &loc);
    // The materials parameters can be changed on: "Material #N" (the N-th Material directive)
    // and the named ones.
    std::vector<std::string> LiveMaterials(const SceneDescription &desc) const;
    // Material `id`'s entity in `desc` (*anonymous: its index, or -1 for a named one).
    const SceneEntity &MaterialEntity(const SceneDescription &desc, const std::string &id,
                                      size_t *anonymous = nullptr) const;
    // Replaces (or adds) parameters of material `id` in `desc` and re-creates it, the mixes that
    // read it, and rebinds the shapes; errors (bad or unused parameters) leave both as they were.
    void SetMaterialParameters(SceneDescription &desc, const std::string &id, const std::vector<ParsedParameter> &params);
    // A mask already created or set, or nullptr.
    std::shared_ptr<const MaskImage> FindMask(const std::string &name) const {
        auto it = masks_.find(name);
        return it == masks_.end() ? nullptr : it->second;
    }
    // Sampler spp/seed and the crop window for the next render (--spp, --seed, --crop).
    void SetRenderOptions(const SceneDescription &desc, const RenderOptions &options);

  private:
    struct Instance {
        std::vector<const Shape *> shapes;  // by child geometry ID
        Transform renderFromInstance, instanceFromRender;
        // A moving instance (an animated shape or ObjectInstance): Embree's motion steps, its
        // transform at a ray's time comes from Embree.
        std::vector<Transform> motionSteps;
    };
    // The motion steps of `motion` over the scene's time range: two where linear interpolation
    // of the matrices is the decomposed interpolation (no change of rotation), else 32.
    std::vector<Transform> MotionSteps(const AnimatedTransform &motion) const;
    // Adds `child` (its shapes by geometry ID) as an instance moving along `motion`.
    void AddMovingInstance(RTCScene child, std::vector<const Shape *> shapes, const AnimatedTransform &motion);
    void CreateFilmCameraSampler(const SceneDescription &desc, const RenderOptions &options, ErrorCollector *errors);
    void CreateMaterials(const SceneDescription &desc, ErrorCollector *errors);
    void CreateMedia(const SceneDescription &desc, ErrorCollector *errors);
    // The media a MediumInterface names; a UserError at its directive for an undefined one.
    MediumInterface ResolveMedia(const MediumNames &names) const;
    void ApplyEdits(const SceneDescription &desc, ErrorCollector *errors);
    void CreateShapes(const SceneDescription &desc, ErrorCollector *errors);
    void CreateInstances(const SceneDescription &desc, ErrorCollector *errors);
    void CreateLights(const SceneDescription &desc, ErrorCollector *errors);
    const Material *ResolveMaterial(const MaterialRef &ref, const SceneDescription &desc) const;
    // What a material read while it was created: texture names and named materials.
    struct MaterialInputs {
        std::set<std::string> textures, named;
    };
    // Creates the anonymous materials `anonymous` and the named ones in `named` (others already
    // created are reused), recording their inputs.
    void CreateMaterialSet(const SceneDescription &desc, const std::vector<size_t> &anonymous,
                           const std::vector<std::string> &named, ErrorCollector *errors);
    // The result of applying edit `e` to `input` (the texture before it).
    std::shared_ptr<const Texture> ApplyEdit(const SceneDescription &desc, const EditEntity &e,
                                             const std::shared_ptr<const Texture> &input);
    std::string EditKey(const EditEntity &e) const;
    // Publishes a changed texture: re-creates the textures that read it (and their edits) and the
    // materials that read any of them, and points the shapes at the new materials.
    void TexturesChanged(const SceneDescription &desc, std::set<std::string> changed);
    void MaterialsChanged(const SceneDescription &desc, const std::set<std::string> &textures,
                          std::set<std::string> named, std::set<size_t> anonymous);
    void RebindMaterials(const std::map<const Material *, const Material *> &replaced);
    void MakeSampler(const SceneDescription &desc, int spp, int seed);
    bool materialsCreated_ = false;

    EmbreeAccel accel_;
    std::unique_ptr<Camera> camera_;
    float shutterOpen_ = 0, shutterClose_ = 1;
    AnimatedTransform worldFromCamera_;  // animated when the camera moves
    std::unique_ptr<Sampler> sampler_;
    std::unique_ptr<Filter> filter_;
    Point2i resolution_{1280, 720};
    Point2i filmResolution_{1280, 720};  // the Film directive's; resolution_ is what renders
    float filmDiagonal_ = 35;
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
    std::map<std::string, std::unique_ptr<Medium>> media_;
    const Medium *cameraMedium_ = nullptr;
    bool hasInterfaces_ = false;  // some shape's material is an "interface"
    void FindInterfaces();
    std::vector<const Light *> infiniteLights_;
    std::unique_ptr<LightSampler> lightSampler_;

    // Live editing.
    std::map<std::string, TextureEditStack> editStacks_;           // editable spectrum textures
    std::vector<std::set<std::string>> textureInputs_;             // per desc.textures entry
    std::vector<MaterialInputs> materialInputs_;                   // per anonymous material
    std::map<std::string, MaterialInputs> namedMaterialInputs_;
    std::map<std::string, std::shared_ptr<const MaskImage>> masks_;  // created (nullptr: failed)
    std::map<std::string, uint64_t> maskVersions_;                   // bumped by SetMask
    std::array<float, 4> filmCrop_{0, 1, 0, 1};                      // the Film's own cropwindow
    int spp_ = 0, seed_ = -1;                                        // the sampler's overrides
    bool rgbBasis_ = false;                                          // RenderOptions::rgbBasis
};

}  // namespace bendrt

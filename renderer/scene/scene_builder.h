// Graphics state of pbrt-v4's BasicSceneBuilder: the CTM, attribute stack, current
// material and area light, named coordinate systems and object definitions. The parser
// calls one method per directive; each may throw UserError at the directive's location.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/color_space.h"
#include "renderer/scene/scene_description.h"

namespace bendrt {

class SceneBuilder {
  public:
    explicit SceneBuilder(SceneDescription *scene);

    // Transforms.
    void Identity();
    void Translate(const Vector3f &d);
    void Scale(const Vector3f &s);
    void Rotate(float angle, const Vector3f &axis);
    void LookAt(const Point3f &eye, const Point3f &look, const Vector3f &up);
    void Transform(const double m[16]);
    void ConcatTransform(const double m[16]);
    void CoordinateSystem(const std::string &name);
    void CoordSysTransform(const std::string &name, const FileLoc &loc);
    // Motion: which of the two transforms (start, end time) later transform directives change,
    // and the times they stand for (pbrt-v4's ActiveTransform and TransformTimes).
    enum ActiveBits { kStart = 1, kEnd = 2, kAll = 3 };
    void ActiveTransform(int bits) { state_.activeBits = bits; }
    void TransformTimes(float start, float end, const FileLoc &loc);
    void ReverseOrientation() { state_.reverseOrientation = !state_.reverseOrientation; }

    // Blocks.
    void WorldBegin(const FileLoc &loc);
    void AttributeBegin(const FileLoc &loc);
    void AttributeEnd(const FileLoc &loc);
    void Attribute(const std::string &target, ParameterDictionary params, const FileLoc &loc);
    void ObjectBegin(const std::string &name, const FileLoc &loc);
    void ObjectEnd(const FileLoc &loc);
    void ObjectInstance(const std::string &name, const FileLoc &loc);
    // Import: the graphics state of the imported file must not leak out.
    void PushImport();
    void PopImport();

    // Options-block entities.
    void Camera(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void Film(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void Sampler(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void PixelFilter(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void Integrator(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void Accelerator(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void ColorSpace(const std::string &name, const FileLoc &loc);
    // The colour space a directive's RGB values are in now (ColorSpace, scoped by attributes).
    const RGBColorSpace &CurrentColorSpace() const { return *state_.colorSpace; }
    void Option(const std::string &name, const std::string &value, const FileLoc &loc);

    // World-block entities.
    void Shape(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void LightSource(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void AreaLightSource(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void Material(const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void MakeNamedMaterial(const std::string &name, ParameterDictionary params, const FileLoc &loc);
    void NamedMaterial(const std::string &name, const FileLoc &loc);
    void Texture(const std::string &name, const std::string &kind, const std::string &type,
                 ParameterDictionary params, const FileLoc &loc);
    void MakeNamedMedium(const std::string &name, ParameterDictionary params, const FileLoc &loc);
    void MediumInterface(const std::string &inside, const std::string &outside, const FileLoc &loc);
    void Mask(const std::string &name, const std::string &type, ParameterDictionary params, const FileLoc &loc);
    void Edit(const std::string &texture, const std::string &op, ParameterDictionary params, const FileLoc &loc);

    // Checks what can only be checked at end of input (open blocks).
    void EndOfFile(ErrorCollector *errors);
    bool InWorld() const { return inWorld_; }

  private:
    struct GraphicsState {
        bendrt::Transform ctm, ctmEnd;  // at the start and end times
        int activeBits = kAll;
        bool reverseOrientation = false;
        MaterialRef material;
        int areaLight = -1;
        MediumNames media;
        std::map<std::string, ParameterDictionary> attributes;  // target -> defaults
        const RGBColorSpace *colorSpace = &RGBColorSpace::SRGB();  // of the RGB values that follow
    };
    void VerifyOptions(const char *directive, const FileLoc &loc) const;
    void VerifyWorld(const char *directive, const FileLoc &loc) const;
    void ApplyAttributes(const std::string &target, ParameterDictionary *params) const;

    SceneDescription *scene_;
    GraphicsState state_;
    std::vector<std::pair<GraphicsState, FileLoc>> stack_;
    std::vector<size_t> importStackDepth_;
    std::vector<GraphicsState> importSaved_;
    std::map<std::string, std::pair<bendrt::Transform, bendrt::Transform>> namedCoordinateSystems_;
    // Applies f to each active transform of the CTM.
    template <typename F> void ForActive(F f) {
        if (state_.activeBits & kStart) f(state_.ctm);
        if (state_.activeBits & kEnd) f(state_.ctmEnd);
    }
    // Warns (once per directive kind) when the CTM moves where bendrt uses its start only.
    void WarnIfAnimated(const char *what, const FileLoc &loc);
    bool inWorld_ = false;
    bool cameraSet_ = false;
    InstanceDefinition *currentInstance_ = nullptr;
    std::set<std::string> warnedAnimated_;
};

}  // namespace bendrt

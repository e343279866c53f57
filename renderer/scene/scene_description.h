// What a scene file says, resolved into entities with transforms and locations but not yet
// turned into render objects (pbrt-v4's BasicScene entities). The loader creates objects.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/transform.h"
#include "core/paramdict.h"

namespace bendrt {

struct SceneEntity {
    std::string type;  // e.g. "perspective", "diffuse", "sphere"
    ParameterDictionary params;
    FileLoc loc;
};

struct CameraEntity : SceneEntity {
    Transform cameraFromWorld;
    Transform cameraFromWorldEnd;  // at the end time (motion blur; the same when the camera is still)
    std::string medium;  // the outside medium of the MediumInterface in force at Camera ("": none)
};

struct TransformedEntity : SceneEntity {
    Transform renderFromObject;
};

struct TextureEntity : TransformedEntity {
    std::string name;
    bool isFloat = false;  // "float" vs "spectrum" texture
};

struct MaterialRef {
    int index = -1;     // into SceneDescription::materials, or
    std::string named;  // a named material, resolved when the scene is created (pbrt-v4 allows
                        // NamedMaterial before its MakeNamedMaterial)
    FileLoc loc;        // of the NamedMaterial directive
};

// The MediumInterface directive in force: media names ("": none) and where it was given.
struct MediumNames {
    std::string inside, outside;
    FileLoc loc;
};

struct ShapeEntity : TransformedEntity {
    bool reverseOrientation = false;
    MaterialRef material;
    int areaLight = -1;  // into SceneDescription::areaLights
    MediumNames media;
    Transform renderFromObjectEnd;  // at the end time (ActiveTransform)
    bool Animated() const { return !(renderFromObject.Matrix() == renderFromObjectEnd.Matrix()); }
};

struct InstanceDefinition {
    std::string name;
    FileLoc loc;
    std::vector<ShapeEntity> shapes;
};

struct InstanceUse {
    std::string name;
    FileLoc loc;
    Transform renderFromInstance;
    Transform renderFromInstanceEnd;  // at the end time
};

// `Edit "texture" "op" params` and `Mask "name" "type" params`, in file order.
struct EditEntity : SceneEntity {
    std::string texture;
};
struct MaskEntity : SceneEntity {
    std::string name;
};

struct SceneDescription {
    std::string filename;         // the scene named on the command line
    float transformStartTime = 0, transformEndTime = 1;  // TransformTimes
    std::string searchDirectory;  // where relative file parameters resolve
    CameraEntity camera;
    SceneEntity film, sampler, filter, integrator;
    std::vector<SceneEntity> materials;  // anonymous `Material` directives
    std::map<std::string, SceneEntity> namedMaterials;
    std::vector<TextureEntity> textures;  // in file order
    std::vector<TransformedEntity> lights;
    std::vector<SceneEntity> areaLights;
    std::vector<ShapeEntity> shapes;
    std::map<std::string, TransformedEntity> media;  // MakeNamedMedium, by name
    std::map<std::string, InstanceDefinition> instances;
    std::vector<InstanceUse> instanceUses;
    std::vector<MaskEntity> masks;
    std::vector<EditEntity> edits;
};

}  // namespace bendrt

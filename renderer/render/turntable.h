// Turntables: frame i of N shows the scene rotated by i * degrees / N about an axis through a
// centre — the shapes (with their area lights and texture spaces) with camera and other lights
// fixed, or the environment (infinite lights) alone, or the camera orbiting. Each frame is a
// pure function of (description, frame), so a frame rendered alone equals the same frame of
// the sequence bit for bit; angles are reduced modulo 360 and angle 0 leaves the description
// untouched, so frame 0 is `bendrt render` of the scene and a full turn returns to it exactly.
#pragma once
#include <string>

#include "renderer/scene/scene_description.h"

namespace bendrt {

enum class TurntableRotate { Objects, Environment, Camera };

// "objects", "environment", "camera"; throws UserError for anything else.
TurntableRotate ParseTurntableRotate(const std::string &name);

struct TurntableSpec {
    int frames = 36;
    float degrees = 360;
    Vector3f axis{0, 1, 0};
    Point3f center;  // render space
    TurntableRotate rotate = TurntableRotate::Objects;
};

// The angle of frame i in degrees, in [0, 360).
float TurntableAngle(const TurntableSpec &spec, int frame);

// The description of frame i.
SceneDescription TurntableFrame(const SceneDescription &desc, const TurntableSpec &spec, int frame);

}  // namespace bendrt

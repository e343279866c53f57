#include "renderer/render/turntable.h"

#include <cmath>

#include "core/error.h"

namespace bendrt {

TurntableRotate ParseTurntableRotate(const std::string &name) {
    if (name == "objects") return TurntableRotate::Objects;
    if (name == "environment") return TurntableRotate::Environment;
    if (name == "camera") return TurntableRotate::Camera;
    throw UserError("--rotate: \"" + name + "\" unknown (objects, environment, camera)");
}

float TurntableAngle(const TurntableSpec &spec, int frame) {
    // In double, then reduced: 36 frames of 10 degrees land on exact multiples.
    double a = std::fmod(double(frame) * spec.degrees / spec.frames, 360.0);
    if (a < 0) a += 360;
    return float(a);
}

SceneDescription TurntableFrame(const SceneDescription &desc, const TurntableSpec &spec, int frame) {
    SceneDescription d = desc;
    const float angle = TurntableAngle(spec, frame);
    if (angle == 0) return d;
    const Vector3f c(spec.center.x, spec.center.y, spec.center.z);
    const Transform R = Translate(c) * Rotate(angle, spec.axis) * Translate(-c);
    switch (spec.rotate) {
    case TurntableRotate::Objects:
        for (auto &s : d.shapes) s.renderFromObject = R * s.renderFromObject;
        for (auto &u : d.instanceUses) u.renderFromInstance = R * u.renderFromInstance;
        for (auto &t : d.textures) t.renderFromObject = R * t.renderFromObject;  // 3D mappings turn along
        break;
    case TurntableRotate::Environment:
        for (auto &l : d.lights)
            if (l.type == "infinite") l.renderFromObject = R * l.renderFromObject;
        break;
    case TurntableRotate::Camera:
        // The camera moves by R around the centre: world-from-camera' = R * world-from-camera.
        d.camera.cameraFromWorld = d.camera.cameraFromWorld * Inverse(R);
        break;
    }
    return d;
}

}  // namespace bendrt

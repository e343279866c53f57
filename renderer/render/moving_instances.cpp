// Motion blur's side of RenderScene: moving shapes and object instances as Embree motion-blurred
// instances, and the moving camera's rays (pbrt-v4's AnimatedTransform, core/animated_transform).
#include "renderer/render/render_scene.h"

namespace bendrt {

std::vector<Transform> RenderScene::MotionSteps(const AnimatedTransform &motion) const {
    const int n = motion.RotationIsConstant() ? 2 : 32;
    std::vector<Transform> steps;
    for (int i = 0; i < n; ++i)
        steps.push_back(motion.Interpolate(motion.StartTime() + (motion.EndTime() - motion.StartTime()) * float(i) / float(n - 1)));
    return steps;
}

void RenderScene::AddMovingInstance(RTCScene child, std::vector<const Shape *> shapes, const AnimatedTransform &motion) {
    auto inst = std::make_unique<Instance>();
    inst->motionSteps = MotionSteps(motion);
    for (const Transform &t : inst->motionSteps)
        if (t.IsSingular()) {
            Warning(nullptr, "a moving shape or instance has a singular transformation during the shutter; it is invisible");
            return;
        }
    unsigned id = accel_.AddMotionInstance(child, inst->motionSteps);
    inst->shapes = std::move(shapes);
    inst->renderFromInstance = inst->motionSteps.front();
    inst->instanceFromRender = Inverse(inst->renderFromInstance);
    if (instancesByGeom_.size() <= id) instancesByGeom_.resize(id + 1);
    if (topShapes_.size() <= id) topShapes_.resize(id + 1, nullptr);
    instancesByGeom_[id] = std::move(inst);
}

void RenderScene::MoveCameraRay(Ray *ray, RayDifferentials *differentials) const {
    if (!worldFromCamera_.IsAnimated()) return;
    // From the start-time placement the camera made the ray in to the placement at ray.time.
    const Transform move = worldFromCamera_.Interpolate(ray->time) * Inverse(worldFromCamera_.Start());
    ray->o = move.ApplyPoint(ray->o);
    ray->d = Normalize(move.ApplyVector(ray->d));
    if (differentials) {
        differentials->ox = move.ApplyPoint(differentials->ox);
        differentials->oy = move.ApplyPoint(differentials->oy);
        differentials->dx = move.ApplyVector(differentials->dx);
        differentials->dy = move.ApplyVector(differentials->dy);
    }
}

}  // namespace bendrt

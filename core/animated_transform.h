// pbrt-v4's AnimatedTransform: a transform given at two times (TransformTimes, ActiveTransform)
// and interpolated between them by decomposition, so that rotations turn rather than shear:
// each end is split into translation T, rotation R and the remaining stretch S (M = T R S, R S
// the polar decomposition of the 3x3 part), then T and S are interpolated linearly and R by
// quaternion slerp. Outside [startTime, endTime] the nearer end holds.
#pragma once
#include <string>

#include "core/transform.h"

namespace bendrt {

class AnimatedTransform {
  public:
    AnimatedTransform() = default;
    explicit AnimatedTransform(const Transform &t) : start_(t), end_(t) {}
    AnimatedTransform(const Transform &start, float startTime, const Transform &end, float endTime);

    bool IsAnimated() const { return animated_; }
    const Transform &Start() const { return start_; }
    const Transform &End() const { return end_; }
    float StartTime() const { return startTime_; }
    float EndTime() const { return endTime_; }
    // Whether the two ends share their rotation: then every in-between matrix is the linear
    // interpolation of the ends' matrices (what Embree's two-step motion blur does).
    bool RotationIsConstant() const { return sameRotation_; }
    // The transform at `time`.
    Transform Interpolate(float time) const;

  private:
    struct Decomposed {
        double t[3];
        double q[4];     // rotation quaternion (w, x, y, z)
        double s[3][3];  // symmetric stretch
    };
    static Decomposed Decompose(const Matrix4 &m);
    Transform start_, end_;
    float startTime_ = 0, endTime_ = 1;
    bool animated_ = false, sameRotation_ = true;
    Decomposed d_[2] = {};
};

}  // namespace bendrt

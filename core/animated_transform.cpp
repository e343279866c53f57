#include "core/animated_transform.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>

namespace bendrt {

AnimatedTransform::Decomposed AnimatedTransform::Decompose(const Matrix4 &m) {
    Decomposed d;
    for (int i = 0; i < 3; ++i) d.t[i] = m.m[i][3];
    Eigen::Matrix3d a;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a(r, c) = m.m[r][c];
    // Polar decomposition A = R S from the SVD A = U W V^T: R = U V^T, S = V W V^T. A reflection
    // (det < 0) stays in S, so that R is a rotation slerp can interpolate.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
    Eigen::Vector3d w = svd.singularValues();
    if ((U * V.transpose()).determinant() < 0) {
        U.col(2) = -U.col(2);
        w(2) = -w(2);
    }
    const Eigen::Matrix3d R = U * V.transpose();
    const Eigen::Matrix3d S = V * w.asDiagonal() * V.transpose();
    Eigen::Quaterniond q(R);
    q.normalize();
    d.q[0] = q.w(), d.q[1] = q.x(), d.q[2] = q.y(), d.q[3] = q.z();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) d.s[r][c] = S(r, c);
    return d;
}

AnimatedTransform::AnimatedTransform(const Transform &start, float startTime, const Transform &end, float endTime)
    : start_(start), end_(end), startTime_(startTime), endTime_(endTime) {
    animated_ = !(start.Matrix() == end.Matrix()) && endTime > startTime;
    if (!animated_) return;
    d_[0] = Decompose(start.Matrix());
    d_[1] = Decompose(end.Matrix());
    // The shorter way round.
    double dot = 0;
    for (int i = 0; i < 4; ++i) dot += d_[0].q[i] * d_[1].q[i];
    if (dot < 0)
        for (double &x : d_[1].q) x = -x;
    sameRotation_ = std::abs(std::abs(dot) - 1) < 1e-12;
}

Transform AnimatedTransform::Interpolate(float time) const {
    if (!animated_ || time <= startTime_) return start_;
    if (time >= endTime_) return end_;
    const double dt = (double(time) - startTime_) / (double(endTime_) - startTime_);
    const Eigen::Quaterniond q0(d_[0].q[0], d_[0].q[1], d_[0].q[2], d_[0].q[3]),
        q1(d_[1].q[0], d_[1].q[1], d_[1].q[2], d_[1].q[3]);
    const Eigen::Matrix3d R = q0.slerp(dt, q1).toRotationMatrix();
    Eigen::Matrix3d S;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) S(r, c) = (1 - dt) * d_[0].s[r][c] + dt * d_[1].s[r][c];
    const Eigen::Matrix3d A = R * S;
    Matrix4 m = Matrix4::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m.m[r][c] = A(r, c);
        m.m[r][3] = (1 - dt) * d_[0].t[r] + dt * d_[1].t[r];
    }
    return Transform(m);
}

}  // namespace bendrt

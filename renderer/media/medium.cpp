#include "renderer/media/medium.h"

#include <algorithm>
#include <sstream>

namespace bendrt {

bool IntersectBounds(const Bounds3f &b, const Ray &ray, float tMax, float *t0, float *t1) {
    float lo = 0, hi = tMax;
    for (int axis = 0; axis < 3; ++axis) {
        const float inv = 1 / ray.d[axis];
        float tNear = (b.pMin[axis] - ray.o[axis]) * inv, tFar = (b.pMax[axis] - ray.o[axis]) * inv;
        if (tNear > tFar) std::swap(tNear, tFar);
        // A ray parallel to a slab and outside it gives NaN or equal infinities: no overlap.
        if (std::isnan(tNear) || std::isnan(tFar)) {
            if (ray.o[axis] < b.pMin[axis] || ray.o[axis] > b.pMax[axis]) return false;
            continue;
        }
        tFar *= 1 + 2 * 3 * std::numeric_limits<float>::epsilon();  // conservative far end (pbrt-v4's gamma(3))
        lo = std::max(lo, tNear);
        hi = std::min(hi, tFar);
        if (lo > hi) return false;
    }
    *t0 = lo;
    *t1 = hi;
    return true;
}

std::string MediumBox::ToString() const {
    std::ostringstream s;
    s << "[" << bounds.pMin.x << " " << bounds.pMin.y << " " << bounds.pMin.z << "]-[" << bounds.pMax.x << " "
      << bounds.pMax.y << " " << bounds.pMax.z << "]";
    return s.str();
}

MajorantIterator::MajorantIterator(const Ray &ray, float tMin, float tMax, const MajorantGrid *grid,
                                   const SampledSpectrum &sigma_t)
    : sigma_t_(sigma_t), tMin_(tMin), tMax_(tMax), grid_(grid) {
    // The ray in the grid's unit cube: t is unchanged, so segments keep the caller's parameter.
    const Vector3f diag = grid->bounds.pMax - grid->bounds.pMin;
    const Point3f o((ray.o.x - grid->bounds.pMin.x) / diag.x, (ray.o.y - grid->bounds.pMin.y) / diag.y,
                    (ray.o.z - grid->bounds.pMin.z) / diag.z);
    Vector3f d(ray.d.x / diag.x, ray.d.y / diag.y, ray.d.z / diag.z);
    const Point3f start = o + d * tMin;
    for (int axis = 0; axis < 3; ++axis) {
        const int res = grid->res[axis];
        voxel_[axis] = std::clamp(int(start[axis] * float(res)), 0, res - 1);
        deltaT_[axis] = 1 / (std::abs(d[axis]) * float(res));
        if (d[axis] == -0.f) d[axis] = 0.f;
        if (d[axis] >= 0) {
            const float next = float(voxel_[axis] + 1) / float(res);
            nextCrossingT_[axis] = d[axis] == 0 ? Infinity : tMin + (next - start[axis]) / d[axis];
            step_[axis] = 1;
            voxelLimit_[axis] = res;
        } else {
            const float next = float(voxel_[axis]) / float(res);
            nextCrossingT_[axis] = tMin + (next - start[axis]) / d[axis];
            step_[axis] = -1;
            voxelLimit_[axis] = -1;
        }
    }
}

std::optional<RayMajorantSegment> MajorantIterator::NextVoxel() {
    // The axis whose voxel boundary comes first.
    int axis = 0;
    if (nextCrossingT_[1] < nextCrossingT_[axis]) axis = 1;
    if (nextCrossingT_[2] < nextCrossingT_[axis]) axis = 2;
    const float tExit = std::min(tMax_, nextCrossingT_[axis]);
    RayMajorantSegment seg{tMin_, tExit, sigma_t_ * grid_->Lookup(voxel_[0], voxel_[1], voxel_[2])};
    tMin_ = tExit;
    if (nextCrossingT_[axis] > tMax_) tMin_ = tMax_;
    voxel_[axis] += step_[axis];
    if (voxel_[axis] == voxelLimit_[axis]) tMin_ = tMax_;
    nextCrossingT_[axis] += deltaT_[axis];
    return seg;
}

}  // namespace bendrt

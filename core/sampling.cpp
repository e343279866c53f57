#include "core/sampling.h"

namespace bendrt {

Point2f SampleUniformDiskConcentric(Point2f u) {
    Point2f o(2 * u.x - 1, 2 * u.y - 1);
    if (o.x == 0 && o.y == 0) return {0, 0};
    float theta, r;
    if (std::abs(o.x) > std::abs(o.y)) {
        r = o.x;
        theta = PiOver4 * (o.y / o.x);
    } else {
        r = o.y;
        theta = PiOver2 - PiOver4 * (o.x / o.y);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

Vector3f SampleUniformHemisphere(Point2f u) {
    float z = u.x;
    float r = SafeSqrt(1 - z * z);
    float phi = 2 * Pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

Vector3f SampleUniformSphere(Point2f u) {
    float z = 1 - 2 * u.x;
    float r = SafeSqrt(1 - z * z);
    float phi = 2 * Pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

Vector3f SampleCosineHemisphere(Point2f u) {
    Point2f d = SampleUniformDiskConcentric(u);
    float z = SafeSqrt(1 - d.x * d.x - d.y * d.y);
    return {d.x, d.y, z};
}

Vector3f SampleUniformCone(Point2f u, float cosThetaMax) {
    float cosTheta = (1 - u.x) + u.x * cosThetaMax;
    float sinTheta = SafeSqrt(1 - cosTheta * cosTheta);
    float phi = u.y * 2 * Pi;
    return SphericalDirection(sinTheta, cosTheta, phi);
}

void SampleUniformTriangle(Point2f u, float b[3]) {
    float b0, b1;
    if (u.x < u.y) {
        b0 = u.x / 2;
        b1 = u.y - b0;
    } else {
        b1 = u.y / 2;
        b0 = u.x - b1;
    }
    b[0] = b0;
    b[1] = b1;
    b[2] = 1 - b0 - b1;
}

float SampleTent(float u, float r) {
    // Split at the peak, then invert the CDF of each linear half.
    if (u < 0.5f) {
        float up = u * 2;  // in [0,1): left half
        return -r + r * std::sqrt(up);
    }
    float up = (u - 0.5f) * 2;
    return r - r * std::sqrt(1 - up);
}

}  // namespace bendrt

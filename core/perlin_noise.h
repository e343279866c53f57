// Ken Perlin's improved gradient noise (SIGGRAPH 2002) with his reference permutation, as pbrt-v4
// uses it (the cloud medium): Noise in about [-1, 1], zero at integer lattice points, and its
// forward-difference gradient DNoise.
#pragma once
#include "core/vecmath.h"

namespace bendrt {

float PerlinNoise(const Point3f &p);
Vector3f PerlinNoiseGradient(const Point3f &p);  // forward differences with step 0.01

}  // namespace bendrt

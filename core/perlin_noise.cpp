#include "core/perlin_noise.h"

#include <cmath>

namespace bendrt {

namespace {

// Perlin's reference permutation of 0..255 (repeated so that index sums need no wrap).
constexpr unsigned char kPermutation[256] = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103, 30,  69,  142,
    8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,  197, 62,  94,  252, 219, 203,
    117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174, 20,  125, 136, 171, 168, 68,  175, 74,  165,
    71,  134, 139, 48,  27,  166, 77,  146, 158, 231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,
    55,  46,  245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,
    18,  169, 200, 196, 135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250,
    124, 123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,  182, 189,
    28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,
    129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,
    242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,
    181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114,
    67,  29,  24,  72,  243, 141, 128, 195, 78,  66,  215, 61,  156, 180};

int Perm(int i) { return kPermutation[i & 255]; }

// The dot product of the lattice point's gradient (one of 12 edge directions, hashed) with the
// offset to it.
float Gradient(int x, int y, int z, float dx, float dy, float dz) {
    const int h = Perm(Perm(Perm(x) + y) + z) & 15;
    const float u = h < 8 || h == 12 || h == 13 ? dx : dy;
    const float v = h < 4 || h == 12 || h == 13 ? dy : dz;
    return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

float Fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

}  // namespace

float PerlinNoise(const Point3f &p) {
    // Wrapped so that the lattice coordinates fit an int.
    const float x = std::fmod(p.x, float(1 << 30)), y = std::fmod(p.y, float(1 << 30)), z = std::fmod(p.z, float(1 << 30));
    int ix = int(std::floor(x)), iy = int(std::floor(y)), iz = int(std::floor(z));
    const float dx = x - float(ix), dy = y - float(iy), dz = z - float(iz);
    ix &= 255, iy &= 255, iz &= 255;
    const float w000 = Gradient(ix, iy, iz, dx, dy, dz), w100 = Gradient(ix + 1, iy, iz, dx - 1, dy, dz);
    const float w010 = Gradient(ix, iy + 1, iz, dx, dy - 1, dz), w110 = Gradient(ix + 1, iy + 1, iz, dx - 1, dy - 1, dz);
    const float w001 = Gradient(ix, iy, iz + 1, dx, dy, dz - 1), w101 = Gradient(ix + 1, iy, iz + 1, dx - 1, dy, dz - 1);
    const float w011 = Gradient(ix, iy + 1, iz + 1, dx, dy - 1, dz - 1);
    const float w111 = Gradient(ix + 1, iy + 1, iz + 1, dx - 1, dy - 1, dz - 1);
    const float wx = Fade(dx), wy = Fade(dy), wz = Fade(dz);
    const float x00 = Lerp(wx, w000, w100), x10 = Lerp(wx, w010, w110), x01 = Lerp(wx, w001, w101), x11 = Lerp(wx, w011, w111);
    return Lerp(wz, Lerp(wy, x00, x10), Lerp(wy, x01, x11));
}

Vector3f PerlinNoiseGradient(const Point3f &p) {
    const float delta = .01f, n = PerlinNoise(p);
    return Vector3f(PerlinNoise(p + Vector3f(delta, 0, 0)) - n, PerlinNoise(p + Vector3f(0, delta, 0)) - n,
                    PerlinNoise(p + Vector3f(0, 0, delta)) - n) /
           delta;
}

}  // namespace bendrt

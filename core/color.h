// Linear RGB triples (Rec.709 primaries, the renderer's working space).
#pragma once
#include <algorithm>
#include <cmath>

namespace bendrt {

struct RGB {
    float r = 0, g = 0, b = 0;
    RGB() = default;
    constexpr explicit RGB(float v) : r(v), g(v), b(v) {}
    constexpr RGB(float r, float g, float b) : r(r), g(g), b(b) {}
    float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
    float &operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
    RGB operator+(const RGB &o) const { return {r + o.r, g + o.g, b + o.b}; }
    RGB operator-(const RGB &o) const { return {r - o.r, g - o.g, b - o.b}; }
    RGB operator*(const RGB &o) const { return {r * o.r, g * o.g, b * o.b}; }
    RGB operator/(const RGB &o) const {
        return {o.r != 0 ? r / o.r : 0, o.g != 0 ? g / o.g : 0, o.b != 0 ? b / o.b : 0};
    }
    RGB operator*(float s) const { return {r * s, g * s, b * s}; }
    RGB operator/(float s) const { return {r / s, g / s, b / s}; }
    RGB &operator+=(const RGB &o) { r += o.r; g += o.g; b += o.b; return *this; }
    RGB &operator*=(const RGB &o) { r *= o.r; g *= o.g; b *= o.b; return *this; }
    RGB &operator*=(float s) { r *= s; g *= s; b *= s; return *this; }
    RGB &operator/=(float s) { r /= s; g /= s; b /= s; return *this; }
    bool operator==(const RGB &) const = default;
    bool IsBlack() const { return r == 0 && g == 0 && b == 0; }
    float MaxComponent() const { return std::max(r, std::max(g, b)); }
    float Average() const { return (r + g + b) / 3; }
    float Luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
    bool IsFinite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};
inline RGB operator*(float s, const RGB &c) { return c * s; }
inline RGB Sqrt(const RGB &c) { return {std::sqrt(c.r), std::sqrt(c.g), std::sqrt(c.b)}; }
inline RGB Exp(const RGB &c) { return {std::exp(c.r), std::exp(c.g), std::exp(c.b)}; }
inline RGB ClampZero(const RGB &c) {
    return {std::max(0.f, c.r), std::max(0.f, c.g), std::max(0.f, c.b)};
}

inline float SRGBToLinear(float v) {
    if (v <= 0.04045f) return v / 12.92f;
    return std::pow((v + 0.055f) / 1.055f, 2.4f);
}
inline float LinearToSRGB(float v) {
    if (v <= 0.0031308f) return 12.92f * v;
    return 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

}  // namespace bendrt

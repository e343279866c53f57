// pbrt-v4's MIPMap for image textures: level 0 the image, each next level half the resolution
// (rounded up) to 1x1, each the area average of the one below (OpenCV's INTER_AREA resize). A
// lookup picks its level from the footprint's widest extent in texture space, as pbrt-v4's
// point, bilinear and trilinear filters do.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "core/vecmath.h"
#include "materials/textures/image.h"

namespace bendrt {

enum class MIPFilter { Point, Bilinear, Trilinear };

class MIPMap {
  public:
    explicit MIPMap(std::shared_ptr<const Image> image);
    int Levels() const { return int(levels_.size()); }
    const Image &Level(int i) const { return *levels_[size_t(i)]; }
    // st in [0, 1]^2, (0, 0) at the image's top left; dst = {ds/dx, ds/dy, dt/dx, dt/dy}. A zero
    // footprint reads level 0.
    RGB Filter(Point2f st, const std::array<float, 4> &dst, MIPFilter filter, WrapMode wrap) const;
    // The continuous level for a footprint of `width` (in st units): Levels() - 1 + log2(width).
    float LevelFor(float width) const;

  private:
    RGB Lookup(int level, Point2f st, MIPFilter filter, WrapMode wrap) const;
    std::vector<std::shared_ptr<const Image>> levels_;
};

// One pyramid per image (textures reading the same file share it).
std::shared_ptr<const MIPMap> MIPMapOf(const std::shared_ptr<const Image> &image);

}  // namespace bendrt

// Float grids in NanoVDB files (.nvdb), which pbrt-v4's "nanovdb" medium reads (Debian 12
// packages no NanoVDB headers, so the format is read here; layout of NanoVDB 32.x, the ABI
// pbrt-v4 is built with).
//
// A file is segments: a 16-byte header ("NanoVDB0", version, grid count, codec), per grid a
// 176-byte record (sizes, name hash, type, class, bounds, counts) and its name, then each grid's
// buffer (as stored, or zlib-compressed behind its byte count). A buffer is NanoVDB's in-memory
// tree, walked here by byte offsets: the grid header (index-to-world map, world bounds), the tree
// header (offsets of the first node of each level), the root's tiles keyed by their 4096^3 block,
// 32^3 upper and 16^3 lower internal nodes (a child offset or a tile value per entry), 8^3
// leaves. Every offset is checked against the buffer, so a damaged file is an error naming it,
// never a read outside it. Voxel (i, j, k) sits at index-space point (i, j, k).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vecmath.h"

namespace bendrt {

class NanoVdbGrid {
  public:
    // The float grid named `name` in `path`; nullopt when the file has no grid of that name. A
    // file that is not NanoVDB 32.x, a grid that is not float, BLOSC compression (not packaged by
    // the NanoVDB build pbrt-v4 uses either) and damaged data are UserErrors naming the file.
    static std::optional<NanoVdbGrid> Read(const std::string &path, const std::string &name);

    const std::string &Name() const { return name_; }
    bool IsFogVolume() const { return gridClass_ == 2; }
    bool IsUnknownClass() const { return gridClass_ == 0; }
    // The voxel's value (inactive voxels keep theirs), or the background outside the tree.
    float Value(int i, int j, int k) const;
    // Trilinear interpolation between the voxels around an index-space point (NanoVDB's
    // first-order SampleFromVoxels).
    float Sample(const Point3f &index) const;
    Point3f WorldToIndex(const Point3f &world) const;
    // The header's world-space bounds and the tree's inclusive index bounds of active voxels.
    Bounds3f WorldBounds() const { return worldBounds_; }
    const std::array<int, 6> &IndexBounds() const { return indexBounds_; }
    // The root's minimum and maximum active values.
    float Minimum() const { return minimum_; }
    float Maximum() const { return maximum_; }

  private:
    NanoVdbGrid() = default;
    void Parse(const std::string &path);
    template <typename T>
    T At(uint64_t offset) const;
    std::vector<uint64_t> storage_;  // the grid's buffer (8-byte aligned)
    uint64_t size_ = 0, root_ = 0;
    uint32_t tiles_ = 0, gridClass_ = 0;
    float background_ = 0, minimum_ = 0, maximum_ = 0;
    std::string name_;
    double invMat_[9] = {}, vec_[3] = {};
    Bounds3f worldBounds_;
    std::array<int, 6> indexBounds_{};
};

// A dense float grid to write: nx x ny x nz values, x fastest, voxel (i, j, k) at world point
// origin + (i, j, k) * voxelSize.
struct NanoVdbDenseGrid {
    std::string name;
    int nx = 0, ny = 0, nz = 0;
    std::vector<float> values;
    Point3f origin;
    float voxelSize = 1;
};
// Writes the grids as one uncompressed NanoVDB 32.3 segment (fog volumes; leaves for every 8^3
// block with a non-zero value, zero voxels inactive), through a temporary file.
void WriteNanoVdbFile(const std::string &path, const std::vector<NanoVdbDenseGrid> &grids);

}  // namespace bendrt

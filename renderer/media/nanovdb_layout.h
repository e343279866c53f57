// NanoVDB 32.x's on-disk and in-memory layout (NanoVDB.h and util/IO.h of that ABI, the one
// pbrt-v4 builds): the constants and index arithmetic the reader (nanovdb_grid.cpp) and the
// writer (nanovdb_writer.cpp) share. Internal to those two files.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>

namespace bendrt::nanovdb_layout {

// NanoVDB 32.x's constants and byte layout (NanoVDB.h, util/IO.h of that ABI).
constexpr uint64_t kMagic = 0x304244566f6e614eULL;      // "NanoVDB0"
constexpr uint64_t kMagicFile = 0x324244566f6e614eULL;  // "NanoVDB2" (files of 32.6 and later)
constexpr uint64_t kMagicGrid = 0x314244566f6e614eULL;  // "NanoVDB1"
constexpr uint32_t kMajor = 32, kVersion = (32u << 21) | (3u << 10) | 3u;
constexpr uint32_t kGridTypeFloat = 1, kGridClassFog = 2;
constexpr uint16_t kCodecNone = 0, kCodecZip = 1, kCodecBlosc = 2;
constexpr uint64_t kHeaderSize = 16, kMetaSize = 176;
// The grid header (GridData, 672 bytes) and tree header (TreeData, 64 bytes).
constexpr uint64_t kGridSize = 672, kTreeSize = 64;
constexpr uint64_t kGridName = 40, kMap = 296, kMapInvMatD = kMap + 160, kMapVecD = kMap + 232, kWorldBBox = 560,
                   kVoxelSize = 608, kGridClass = 632, kGridType = 636;
// Root: RootData (bbox, tile count, background, min, max, average, deviation) padded to 64 bytes;
// each tile 32 bytes: key, child offset (from the root; 0: a value tile), state, value.
constexpr uint64_t kRootSize = 64, kTileSize = 32;
// Internal nodes: bbox (24), flags (8), value mask, child mask, min, max, average, deviation, then
// the table aligned to 32 bytes, 8 bytes per entry (a child offset from the node, or a value).
constexpr uint64_t kUpperValueMask = 32, kUpperChildMask = 32 + 4096, kUpperStats = 32 + 8192, kUpperTable = 8256,
                   kUpperSize = kUpperTable + 8 * 32768;
constexpr uint64_t kLowerValueMask = 32, kLowerChildMask = 32 + 512, kLowerStats = 32 + 1024, kLowerTable = 1088,
                   kLowerSize = kLowerTable + 8 * 4096;
// Leaves: bbox min (12), bbox extent (3), flags (1), value mask (64), min, max, average,
// deviation, values at 96.
constexpr uint64_t kLeafValueMask = 16, kLeafStats = 80, kLeafValues = 96, kLeafSize = kLeafValues + 4 * 512;

// io::stringHash: the file's name key.
inline uint64_t NameHash(const std::string &s) {
    uint64_t hash = 0;
    for (unsigned char c : s) {
        const uint64_t overflow = hash >> 56;
        hash = hash * 67 + c + overflow;
    }
    return hash;
}

inline uint64_t RootKey(int i, int j, int k) {
    return uint64_t(uint32_t(k) >> 12) | (uint64_t(uint32_t(j) >> 12) << 21) | (uint64_t(uint32_t(i) >> 12) << 42);
}
inline uint32_t UpperEntry(int i, int j, int k) {
    return (((uint32_t(i) & 4095) >> 7) << 10) | (((uint32_t(j) & 4095) >> 7) << 5) | ((uint32_t(k) & 4095) >> 7);
}
inline uint32_t LowerEntry(int i, int j, int k) {
    return (((uint32_t(i) & 127) >> 3) << 8) | (((uint32_t(j) & 127) >> 3) << 4) | ((uint32_t(k) & 127) >> 3);
}
inline uint32_t LeafEntry(int i, int j, int k) { return ((uint32_t(i) & 7) << 6) | ((uint32_t(j) & 7) << 3) | (uint32_t(k) & 7); }

template <typename T>
T Load(const char *p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}


}  // namespace bendrt::nanovdb_layout

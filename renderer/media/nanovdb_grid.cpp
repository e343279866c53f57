#include "renderer/media/nanovdb_grid.h"
#include "renderer/media/nanovdb_layout.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/error.h"

namespace bendrt {

using namespace nanovdb_layout;

namespace {

struct FileRecord {
    uint64_t gridSize = 0, fileSize = 0, nameKey = 0;
    uint16_t codec = 0;
    std::string name;
};

}  // namespace

template <typename T>
T NanoVdbGrid::At(uint64_t offset) const {
    if (offset > size_ || size_ - offset < sizeof(T)) throw std::out_of_range("offset");
    return Load<T>(reinterpret_cast<const char *>(storage_.data()) + offset);
}

std::optional<NanoVdbGrid> NanoVdbGrid::Read(const std::string &path, const std::string &name) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UserError(path + ": cannot open NanoVDB file");
    auto fail = [&](const std::string &why) { return UserError(path + ": not a readable NanoVDB file: " + why); };
    while (true) {
        char header[kHeaderSize];
        in.read(header, kHeaderSize);
        if (in.gcount() == 0 && in.eof()) return std::nullopt;  // no more segments
        if (in.gcount() != std::streamsize(kHeaderSize)) throw fail("truncated segment header");
        const uint64_t magic = Load<uint64_t>(header);
        if (magic != kMagic && magic != kMagicFile) throw fail("wrong magic number");
        const uint32_t major = Load<uint32_t>(header + 8) >> 21;
        if (major != kMajor)
            throw fail("NanoVDB version " + std::to_string(major) + ".x; bendrt reads " + std::to_string(kMajor) + ".x");
        const uint16_t count = Load<uint16_t>(header + 12), codec = Load<uint16_t>(header + 14);
        std::vector<FileRecord> records(count);
        for (FileRecord &r : records) {
            char meta[kMetaSize];
            if (!in.read(meta, kMetaSize)) throw fail("truncated grid record");
            r.gridSize = Load<uint64_t>(meta);
            r.fileSize = Load<uint64_t>(meta + 8);
            r.nameKey = Load<uint64_t>(meta + 16);
            r.codec = codec;
            const uint32_t nameSize = Load<uint32_t>(meta + 136);
            if (nameSize == 0 || nameSize > 1u << 20) throw fail("grid name of " + std::to_string(nameSize) + " bytes");
            std::string n(nameSize, '\0');
            if (!in.read(n.data(), nameSize)) throw fail("truncated grid name");
            r.name = n.c_str();
        }
        for (const FileRecord &r : records) {
            if (r.name != name) {
                in.seekg(std::streamoff(r.fileSize), std::ios::cur);
                continue;
            }
            if (r.codec == kCodecBlosc) throw fail("grid \"" + name + "\" is BLOSC-compressed (unsupported; rewrite it uncompressed or with ZIP)");
            if (r.codec != kCodecNone && r.codec != kCodecZip) throw fail("unknown codec " + std::to_string(r.codec));
            if (r.gridSize < kGridSize + kTreeSize || r.gridSize > (uint64_t(1) << 40)) throw fail("grid of " + std::to_string(r.gridSize) + " bytes");
            NanoVdbGrid g;
            g.name_ = name;
            g.size_ = r.gridSize;
            g.storage_.assign((r.gridSize + 7) / 8, 0);
            char *dst = reinterpret_cast<char *>(g.storage_.data());
            if (r.codec == kCodecNone) {
                if (!in.read(dst, std::streamsize(r.gridSize))) throw fail("truncated grid \"" + name + "\"");
            } else {
                uint64_t packed = 0;
                if (!in.read(reinterpret_cast<char *>(&packed), 8) || packed > (uint64_t(1) << 40)) throw fail("truncated ZIP grid");
                std::vector<unsigned char> z(packed);
                if (!in.read(reinterpret_cast<char *>(z.data()), std::streamsize(packed))) throw fail("truncated ZIP grid");
                uLongf out = uLongf(r.gridSize);
                if (uncompress(reinterpret_cast<Bytef *>(dst), &out, z.data(), uLong(packed)) != Z_OK || out != r.gridSize)
                    throw fail("corrupt ZIP data in grid \"" + name + "\"");
            }
            try {
                g.Parse(path);
            } catch (const std::out_of_range &) {
                throw fail("grid \"" + name + "\" has an offset outside its " + std::to_string(r.gridSize) + " bytes");
            }
            return g;
        }
    }
}

void NanoVdbGrid::Parse(const std::string &path) {
    const uint64_t magic = At<uint64_t>(0);
    if (magic != kMagic && magic != kMagicGrid) throw UserError(path + ": grid \"" + name_ + "\": wrong grid magic number");
    if (At<uint32_t>(kGridType) != kGridTypeFloat)
        throw UserError(path + ": grid \"" + name_ + "\" is not a float grid (type " + std::to_string(At<uint32_t>(kGridType)) + ")");
    gridClass_ = At<uint32_t>(kGridClass);
    for (int i = 0; i < 9; ++i) invMat_[i] = At<double>(kMapInvMatD + 8 * uint64_t(i));
    for (int i = 0; i < 3; ++i) vec_[i] = At<double>(kMapVecD + 8 * uint64_t(i));
    Point3f lo, hi;
    for (int c = 0; c < 3; ++c) {
        lo[c] = float(At<double>(kWorldBBox + 8 * uint64_t(c)));
        hi[c] = float(At<double>(kWorldBBox + 24 + 8 * uint64_t(c)));
    }
    worldBounds_ = Bounds3f{lo, hi};
    root_ = kGridSize + At<uint64_t>(kGridSize + 24);  // the tree's root offset, from the tree
    for (int c = 0; c < 6; ++c) indexBounds_[size_t(c)] = At<int32_t>(root_ + 4 * uint64_t(c));
    tiles_ = At<uint32_t>(root_ + 24);
    background_ = At<float>(root_ + 28);
    minimum_ = At<float>(root_ + 32);
    maximum_ = At<float>(root_ + 36);
    // Every node the lookups can reach lies inside the buffer (checked once, so that lookups
    // need not check).
    auto inside = [&](uint64_t node, int64_t offset, uint64_t nodeSize) {
        const uint64_t at = node + uint64_t(offset);
        if (offset <= 0 || at < node || at > size_ || size_ - at < nodeSize) throw std::out_of_range("node");
        return at;
    };
    At<char>(root_ + kRootSize + uint64_t(tiles_) * kTileSize - 1);
    const char *base = reinterpret_cast<const char *>(storage_.data());
    auto children = [&](uint64_t node, uint64_t childMask, uint64_t table, uint32_t entries, uint64_t childSize,
                        const auto &visit) {
        for (uint32_t n = 0; n < entries; n += 64) {
            uint64_t word = Load<uint64_t>(base + node + childMask + n / 8);
            for (; word; word &= word - 1) {
                const uint32_t e = n + uint32_t(__builtin_ctzll(word));
                visit(inside(node, At<int64_t>(node + table + 8 * uint64_t(e)), childSize));
            }
        }
    };
    for (uint32_t t = 0; t < tiles_; ++t) {
        const uint64_t tile = root_ + kRootSize + uint64_t(t) * kTileSize;
        if (const int64_t child = At<int64_t>(tile + 8); child != 0) {
            const uint64_t upper = inside(root_, child, kUpperSize);
            children(upper, kUpperChildMask, kUpperTable, 32768, kLowerSize, [&](uint64_t lower) {
                children(lower, kLowerChildMask, kLowerTable, 4096, kLeafSize, [](uint64_t) {});
            });
        }
    }
}

namespace {
bool Bit(const char *masks, uint32_t n) { return (Load<uint64_t>(masks + 8 * (n >> 6)) >> (n & 63)) & 1; }
}  // namespace

float NanoVdbGrid::Value(int i, int j, int k) const {
    // Parse checked every node reachable here, so the loads need no bounds checks.
    const uint64_t key = RootKey(i, j, k);
    const char *base = reinterpret_cast<const char *>(storage_.data());
    for (uint32_t t = 0; t < tiles_; ++t) {
        const char *tile = base + root_ + kRootSize + uint64_t(t) * kTileSize;
        if (Load<uint64_t>(tile) != key) continue;
        const int64_t child = Load<int64_t>(tile + 8);
        if (child == 0) return Load<float>(tile + 20);
        const char *upper = base + root_ + child;
        const uint32_t n1 = UpperEntry(i, j, k);
        if (!Bit(upper + kUpperChildMask, n1)) return Load<float>(upper + kUpperTable + 8 * n1);
        const char *lower = upper + Load<int64_t>(upper + kUpperTable + 8 * n1);
        const uint32_t n2 = LowerEntry(i, j, k);
        if (!Bit(lower + kLowerChildMask, n2)) return Load<float>(lower + kLowerTable + 8 * n2);
        const char *leaf = lower + Load<int64_t>(lower + kLowerTable + 8 * n2);
        return Load<float>(leaf + kLeafValues + 4 * LeafEntry(i, j, k));
    }
    return background_;
}

float NanoVdbGrid::Sample(const Point3f &p) const {
    const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
    const int i = int(fx), j = int(fy), k = int(fz);
    const float u = p.x - fx, v = p.y - fy, w = p.z - fz;
    auto lerp = [](float t, float a, float b) { return a + t * (b - a); };
    const float c00 = lerp(w, Value(i, j, k), Value(i, j, k + 1)), c01 = lerp(w, Value(i, j + 1, k), Value(i, j + 1, k + 1));
    const float c10 = lerp(w, Value(i + 1, j, k), Value(i + 1, j, k + 1)),
                c11 = lerp(w, Value(i + 1, j + 1, k), Value(i + 1, j + 1, k + 1));
    return lerp(u, lerp(v, c00, c01), lerp(v, c10, c11));
}

Point3f NanoVdbGrid::WorldToIndex(const Point3f &p) const {
    const double d[3] = {p.x - vec_[0], p.y - vec_[1], p.z - vec_[2]};
    return Point3f(float(invMat_[0] * d[0] + invMat_[1] * d[1] + invMat_[2] * d[2]),
                   float(invMat_[3] * d[0] + invMat_[4] * d[1] + invMat_[5] * d[2]),
                   float(invMat_[6] * d[0] + invMat_[7] * d[1] + invMat_[8] * d[2]));
}

}  // namespace bendrt

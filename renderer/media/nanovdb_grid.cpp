#include "renderer/media/nanovdb_grid.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>

#include "core/error.h"
#include "core/file_path.h"

namespace bendrt {

namespace {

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
uint64_t NameHash(const std::string &s) {
    uint64_t hash = 0;
    for (unsigned char c : s) {
        const uint64_t overflow = hash >> 56;
        hash = hash * 67 + c + overflow;
    }
    return hash;
}

uint64_t RootKey(int i, int j, int k) {
    return uint64_t(uint32_t(k) >> 12) | (uint64_t(uint32_t(j) >> 12) << 21) | (uint64_t(uint32_t(i) >> 12) << 42);
}
uint32_t UpperEntry(int i, int j, int k) {
    return (((uint32_t(i) & 4095) >> 7) << 10) | (((uint32_t(j) & 4095) >> 7) << 5) | ((uint32_t(k) & 4095) >> 7);
}
uint32_t LowerEntry(int i, int j, int k) {
    return (((uint32_t(i) & 127) >> 3) << 8) | (((uint32_t(j) & 127) >> 3) << 4) | ((uint32_t(k) & 127) >> 3);
}
uint32_t LeafEntry(int i, int j, int k) { return ((uint32_t(i) & 7) << 6) | ((uint32_t(j) & 7) << 3) | (uint32_t(k) & 7); }

struct FileRecord {
    uint64_t gridSize = 0, fileSize = 0, nameKey = 0;
    uint16_t codec = 0;
    std::string name;
};

template <typename T>
T Load(const char *p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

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

// ---------------------------------------------------------------------------------------------
// Writing: a dense grid as a breadth-first NanoVDB tree.

namespace {

class Buffer {
  public:
    explicit Buffer(uint64_t size) : bytes_(size, 0) {}
    template <typename T>
    void Put(uint64_t offset, T v) { std::memcpy(bytes_.data() + offset, &v, sizeof(T)); }
    void SetBit(uint64_t masks, uint32_t n) {
        uint64_t w;
        std::memcpy(&w, bytes_.data() + masks + 8 * (n >> 6), 8);
        w |= uint64_t(1) << (n & 63);
        std::memcpy(bytes_.data() + masks + 8 * (n >> 6), &w, 8);
    }
    void PutBytes(uint64_t offset, const std::string &s) { std::memcpy(bytes_.data() + offset, s.data(), s.size()); }
    const std::vector<char> &Bytes() const { return bytes_; }

  private:
    std::vector<char> bytes_;
};

// Active-value statistics and index bounds of a node, merged upwards.
struct NodeStats {
    float min = INFINITY, max = -INFINITY;
    double sum = 0, sumSq = 0;
    uint64_t count = 0;
    int lo[3] = {INT32_MAX, INT32_MAX, INT32_MAX}, hi[3] = {INT32_MIN, INT32_MIN, INT32_MIN};
    void Add(float v, int i, int j, int k) {
        min = std::min(min, v);
        max = std::max(max, v);
        sum += v;
        sumSq += double(v) * v;
        ++count;
        const int c[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
    void Merge(const NodeStats &o) {
        if (!o.count) return;
        min = std::min(min, o.min);
        max = std::max(max, o.max);
        sum += o.sum;
        sumSq += o.sumSq;
        count += o.count;
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], o.lo[a]), hi[a] = std::max(hi[a], o.hi[a]);
    }
    // min, max, average, standard deviation at `at`; bbox (6 int32) at `bbox` (none: origin).
    void Write(Buffer &b, uint64_t at, uint64_t bbox, const int origin[3]) const {
        const double avg = count ? sum / double(count) : 0, var = count ? std::max(0.0, sumSq / double(count) - avg * avg) : 0;
        b.Put<float>(at, count ? min : 0.f);
        b.Put<float>(at + 4, count ? max : 0.f);
        b.Put<float>(at + 8, float(avg));
        b.Put<float>(at + 12, float(std::sqrt(var)));
        for (int a = 0; a < 3; ++a) {
            b.Put<int32_t>(bbox + 4 * uint64_t(a), count ? lo[a] : origin[a]);
            b.Put<int32_t>(bbox + 12 + 4 * uint64_t(a), count ? hi[a] : origin[a]);
        }
    }
};

struct BuiltGrid {
    std::vector<char> bytes;
    uint64_t activeVoxels = 0;
    uint32_t nodeCount[3] = {0, 0, 0};
    int indexBox[6] = {0, 0, 0, 0, 0, 0};
    double worldBox[6] = {0, 0, 0, 0, 0, 0};
};

BuiltGrid BuildGrid(const NanoVdbDenseGrid &g) {
    if (g.nx < 1 || g.ny < 1 || g.nz < 1 || g.values.size() != size_t(g.nx) * g.ny * g.nz || !(g.voxelSize > 0))
        throw UserError("NanoVDB grid \"" + g.name + "\": bad size");
    // Which 8^3 leaves hold a non-zero value, by their origin, in the order of their key.
    auto value = [&](int i, int j, int k) { return g.values[(size_t(k) * g.ny + j) * g.nx + i]; };
    std::map<std::array<int, 3>, int> leaves;  // leaf origin -> index
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i)
                if (value(i, j, k) != 0) leaves.emplace(std::array<int, 3>{i & ~7, j & ~7, k & ~7}, 0);
    std::map<std::array<int, 3>, int> lowers, uppers;
    for (const auto &[o, n] : leaves) lowers.emplace(std::array<int, 3>{o[0] & ~127, o[1] & ~127, o[2] & ~127}, 0);
    for (const auto &[o, n] : lowers) uppers.emplace(std::array<int, 3>{o[0] & ~4095, o[1] & ~4095, o[2] & ~4095}, 0);
    int index = 0;
    for (auto &[o, n] : uppers) n = index++;
    index = 0;
    for (auto &[o, n] : lowers) n = index++;
    index = 0;
    for (auto &[o, n] : leaves) n = index++;
    const uint64_t tree = kGridSize, root = tree + kTreeSize, upper0 = root + kRootSize + kTileSize * uppers.size();
    const uint64_t lower0 = upper0 + kUpperSize * uppers.size(), leaf0 = lower0 + kLowerSize * lowers.size();
    const uint64_t total = leaf0 + kLeafSize * leaves.size();
    Buffer b(total);
    BuiltGrid out;
    // Leaves: every voxel of the dense grid inside them, active where non-zero.
    std::vector<NodeStats> leafStats(leaves.size()), lowerStats(lowers.size()), upperStats(uppers.size());
    for (const auto &[o, n] : leaves) {
        const uint64_t at = leaf0 + kLeafSize * uint64_t(n);
        for (int a = 0; a < 3; ++a) b.Put<int32_t>(at + 4 * uint64_t(a), o[size_t(a)]);
        for (int di = 0; di < 8; ++di)
            for (int dj = 0; dj < 8; ++dj)
                for (int dk = 0; dk < 8; ++dk) {
                    const int i = o[0] + di, j = o[1] + dj, k = o[2] + dk;
                    if (i >= g.nx || j >= g.ny || k >= g.nz) continue;
                    const float v = value(i, j, k);
                    const uint32_t e = LeafEntry(i, j, k);
                    b.Put<float>(at + kLeafValues + 4 * uint64_t(e), v);
                    if (v != 0) {
                        b.SetBit(at + kLeafValueMask, e);
                        leafStats[size_t(n)].Add(v, i, j, k);
                    }
                }
        const NodeStats &s = leafStats[size_t(n)];
        for (int a = 0; a < 3; ++a) {
            b.Put<int32_t>(at + 4 * uint64_t(a), s.lo[a]);  // the leaf's bbox: min, then extent
            b.Put<uint8_t>(at + 12 + uint64_t(a), uint8_t(s.hi[a] - s.lo[a]));
        }
        b.Put<uint8_t>(at + 15, 2);  // has a bounding box
        const double avg = s.sum / double(s.count);
        b.Put<float>(at + kLeafStats, s.min);
        b.Put<float>(at + kLeafStats + 4, s.max);
        b.Put<float>(at + kLeafStats + 8, float(avg));
        b.Put<float>(at + kLeafStats + 12, float(std::sqrt(std::max(0.0, s.sumSq / double(s.count) - avg * avg))));
        const std::array<int, 3> lo{o[0] & ~127, o[1] & ~127, o[2] & ~127};
        const int parent = lowers.at(lo);
        const uint64_t pAt = lower0 + kLowerSize * uint64_t(parent);
        const uint32_t e = LowerEntry(o[0], o[1], o[2]);
        b.SetBit(pAt + kLowerChildMask, e);
        b.Put<int64_t>(pAt + kLowerTable + 8 * uint64_t(e), int64_t(at) - int64_t(pAt));
        lowerStats[size_t(parent)].Merge(s);
    }
    for (const auto &[o, n] : lowers) {
        const uint64_t at = lower0 + kLowerSize * uint64_t(n);
        const NodeStats &s = lowerStats[size_t(n)];
        s.Write(b, at + kLowerStats, at, o.data());
        b.Put<uint64_t>(at + 24, 2);
        const std::array<int, 3> up{o[0] & ~4095, o[1] & ~4095, o[2] & ~4095};
        const int parent = uppers.at(up);
        const uint64_t pAt = upper0 + kUpperSize * uint64_t(parent);
        const uint32_t e = UpperEntry(o[0], o[1], o[2]);
        b.SetBit(pAt + kUpperChildMask, e);
        b.Put<int64_t>(pAt + kUpperTable + 8 * uint64_t(e), int64_t(at) - int64_t(pAt));
        upperStats[size_t(parent)].Merge(s);
    }
    NodeStats all;
    for (const auto &[o, n] : uppers) {
        const uint64_t at = upper0 + kUpperSize * uint64_t(n);
        upperStats[size_t(n)].Write(b, at + kUpperStats, at, o.data());
        b.Put<uint64_t>(at + 24, 2);
        all.Merge(upperStats[size_t(n)]);
    }
    // Root: its tiles in key order, each pointing at its upper node.
    std::vector<std::pair<uint64_t, int>> keyed;
    for (const auto &[o, n] : uppers) keyed.push_back({RootKey(o[0], o[1], o[2]), n});
    std::sort(keyed.begin(), keyed.end());
    const int zero[3] = {0, 0, 0};
    all.Write(b, root + 32, root, zero);
    b.Put<uint32_t>(root + 24, uint32_t(keyed.size()));
    b.Put<float>(root + 28, 0.f);  // background
    for (size_t t = 0; t < keyed.size(); ++t) {
        const uint64_t at = root + kRootSize + kTileSize * t;
        b.Put<uint64_t>(at, keyed[t].first);
        b.Put<int64_t>(at + 8, int64_t(upper0 + kUpperSize * uint64_t(keyed[t].second)) - int64_t(root));
    }
    // Tree header: offsets of the first leaf, lower, upper node and the root, from the tree.
    b.Put<uint64_t>(tree, leaves.empty() ? 0 : leaf0 - tree);
    b.Put<uint64_t>(tree + 8, lowers.empty() ? 0 : lower0 - tree);
    b.Put<uint64_t>(tree + 16, uppers.empty() ? 0 : upper0 - tree);
    b.Put<uint64_t>(tree + 24, root - tree);
    out.nodeCount[0] = uint32_t(leaves.size());
    out.nodeCount[1] = uint32_t(lowers.size());
    out.nodeCount[2] = uint32_t(uppers.size());
    for (int l = 0; l < 3; ++l) b.Put<uint32_t>(tree + 32 + 4 * uint64_t(l), out.nodeCount[l]);
    b.Put<uint64_t>(tree + 56, all.count);
    // Grid header: the map index -> world (scale and translation) and its inverse, in float and
    // double; world bounds of the active voxels' cells [i, i + 1].
    b.Put<uint64_t>(0, kMagic);
    b.Put<uint64_t>(8, ~uint64_t(0));  // no checksum
    b.Put<uint32_t>(16, kVersion);
    b.Put<uint32_t>(20, (1u << 1) | (1u << 2) | (1u << 5));  // bbox, min/max, breadth-first
    // Each buffer is a grid of its own (a file's grids are separate buffers): index 0 of 1.
    b.Put<uint32_t>(24, 0);
    b.Put<uint32_t>(28, 1);
    b.Put<uint64_t>(32, total);
    if (g.name.size() > 255) throw UserError("NanoVDB grid name longer than 255 characters: " + g.name);
    b.PutBytes(kGridName, g.name);
    const double s = g.voxelSize, o[3] = {g.origin.x, g.origin.y, g.origin.z};
    for (int r = 0; r < 3; ++r) {
        b.Put<float>(kMap + 4 * uint64_t(4 * r), float(s));                    // matF diagonal
        b.Put<float>(kMap + 36 + 4 * uint64_t(4 * r), float(1 / s));           // invMatF
        b.Put<float>(kMap + 72 + 4 * uint64_t(r), float(o[r]));               // vecF
        b.Put<double>(kMap + 88 + 8 * uint64_t(4 * r), s);                     // matD
        b.Put<double>(kMapInvMatD + 8 * uint64_t(4 * r), 1 / s);               // invMatD
        b.Put<double>(kMapVecD + 8 * uint64_t(r), o[r]);                       // vecD
    }
    b.Put<float>(kMap + 84, 1.f);  // taper
    b.Put<double>(kMap + 256, 1.0);
    for (int a = 0; a < 3; ++a) {
        out.indexBox[a] = all.count ? all.lo[a] : 0;
        out.indexBox[3 + a] = all.count ? all.hi[a] : 0;
        out.worldBox[a] = o[a] + s * out.indexBox[a];
        out.worldBox[3 + a] = o[a] + s * (out.indexBox[3 + a] + 1);
        b.Put<double>(kWorldBBox + 8 * uint64_t(a), out.worldBox[a]);
        b.Put<double>(kWorldBBox + 24 + 8 * uint64_t(a), out.worldBox[3 + a]);
        b.Put<double>(kVoxelSize + 8 * uint64_t(a), s);
    }
    b.Put<uint32_t>(kGridClass, kGridClassFog);
    b.Put<uint32_t>(kGridType, kGridTypeFloat);
    out.activeVoxels = all.count;
    out.bytes = b.Bytes();
    return out;
}

}  // namespace

void WriteNanoVdbFile(const std::string &path, const std::vector<NanoVdbDenseGrid> &grids) {
    if (grids.empty() || grids.size() > 65535) throw UserError(path + ": a NanoVDB file needs 1 to 65535 grids");
    std::vector<BuiltGrid> built;
    for (const NanoVdbDenseGrid &g : grids) built.push_back(BuildGrid(g));
    WriteAtomically(path, [&](const std::string &tmp) {
        std::ofstream out(tmp, std::ios::binary);
        auto put = [&](auto v) { out.write(reinterpret_cast<const char *>(&v), sizeof(v)); };
        put(kMagic);
        put(kVersion);
        put(uint16_t(grids.size()));
        put(kCodecNone);
        for (size_t i = 0; i < grids.size(); ++i) {
            const BuiltGrid &b = built[i];
            const uint64_t size = b.bytes.size();
            put(size);  // in memory
            put(size);  // on disk
            put(NameHash(grids[i].name));
            put(b.activeVoxels);
            put(kGridTypeFloat);
            put(kGridClassFog);
            for (double v : b.worldBox) put(v);
            for (int v : b.indexBox) put(int32_t(v));
            for (int a = 0; a < 3; ++a) put(double(grids[i].voxelSize));
            put(uint32_t(grids[i].name.size() + 1));
            for (int l = 0; l < 3; ++l) put(b.nodeCount[l]);
            put(uint32_t(1));  // one root
            for (int l = 0; l < 3; ++l) put(uint32_t(0));  // active tiles
            put(kCodecNone);
            put(uint16_t(0));
            put(kVersion);
            out.write(grids[i].name.c_str(), std::streamsize(grids[i].name.size() + 1));
        }
        for (const BuiltGrid &b : built) out.write(b.bytes.data(), std::streamsize(b.bytes.size()));
        if (!out.flush()) throw UserError(path + ": cannot write NanoVDB file");
    });
}

}  // namespace bendrt

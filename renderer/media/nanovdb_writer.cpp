// Writing dense float grids as NanoVDB files (renderer/media/nanovdb_grid.h): a breadth-first
// tree of the leaves holding a non-zero value, their lower and upper internal nodes and the
// root's tiles, with NanoVDB's node statistics and bounds, one grid per buffer.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "core/error.h"
#include "core/file_path.h"
#include "renderer/media/nanovdb_grid.h"
#include "renderer/media/nanovdb_layout.h"

namespace bendrt {

using namespace nanovdb_layout;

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
    // min, max, average, standard deviation at `at` (zeros for no active value).
    void WriteStats(Buffer &b, uint64_t at) const {
        const double avg = count ? sum / double(count) : 0, var = count ? std::max(0.0, sumSq / double(count) - avg * avg) : 0;
        b.Put<float>(at, count ? min : 0.f);
        b.Put<float>(at + 4, count ? max : 0.f);
        b.Put<float>(at + 8, float(avg));
        b.Put<float>(at + 12, float(std::sqrt(var)));
    }
    // The statistics at `at` and the bbox (6 int32: min, max) at `bbox` (none: origin).
    void Write(Buffer &b, uint64_t at, uint64_t bbox, const int origin[3]) const {
        WriteStats(b, at);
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
    // Child `child` of the internal node at `parent`: its child-mask bit and its offset from the parent.
    auto link = [&](uint64_t parent, uint64_t childMask, uint64_t table, uint32_t entry, uint64_t child) {
        b.SetBit(parent + childMask, entry);
        b.Put<int64_t>(parent + table + 8 * uint64_t(entry), int64_t(child) - int64_t(parent));
    };
    for (const auto &[o, n] : leaves) {
        const uint64_t at = leaf0 + kLeafSize * uint64_t(n);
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
        s.WriteStats(b, at + kLeafStats);
        const int parent = lowers.at({o[0] & ~127, o[1] & ~127, o[2] & ~127});
        link(lower0 + kLowerSize * uint64_t(parent), kLowerChildMask, kLowerTable, LowerEntry(o[0], o[1], o[2]), at);
        lowerStats[size_t(parent)].Merge(s);
    }
    for (const auto &[o, n] : lowers) {
        const uint64_t at = lower0 + kLowerSize * uint64_t(n);
        const NodeStats &s = lowerStats[size_t(n)];
        s.Write(b, at + kLowerStats, at, o.data());
        b.Put<uint64_t>(at + 24, 2);
        const int parent = uppers.at({o[0] & ~4095, o[1] & ~4095, o[2] & ~4095});
        link(upper0 + kUpperSize * uint64_t(parent), kUpperChildMask, kUpperTable, UpperEntry(o[0], o[1], o[2]), at);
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

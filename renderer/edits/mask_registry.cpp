#include "renderer/edits/mask_registry.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_path.h"

namespace bendrt {

// The rows, one file each under renderer/edits/masks/: a new mask type is its file plus a line here.
extern const MaskType kImageMask;     // image_mask.cpp: alpha from an image file
extern const MaskType kPushpinsMask;  // pushpins_mask.cpp: the thesis' pipeline from strokes
extern const MaskType kSvmMask;       // svm_mask.cpp: its classification step alone
extern const MaskType kAppPropMask;   // appprop_mask.cpp: An & Pellacini 2008

namespace {
const MaskType *const kMaskTypes[] = {
    &kImageMask,
    &kPushpinsMask,
    &kSvmMask,
    &kAppPropMask,
};
}  // namespace

const Registry<const MaskType *> &MaskTypeRegistry() {
    static const Registry<const MaskType *> r(kMaskTypes, "mask type");
    return r;
}

std::vector<const MaskType *> StrokeMaskTypes() {
    std::vector<const MaskType *> rows;
    for (const MaskType *t : kMaskTypes)
        if (t->strokeMethod) rows.push_back(t);
    return rows;
}

std::string StrokeMaskTypeList() {
    std::string s;
    for (const MaskType *t : StrokeMaskTypes()) s += (s.empty() ? "" : ", ") + std::string(t->name);
    return s;
}

MaskImage CreateMask(const std::string &type, const MaskCreateContext &ctx) {
    const MaskType &t = MaskTypeRegistry().Get(type, ctx.loc);
    MaskImage m = t.create(ctx);
    ctx.params.ReportUnused();
    return m;
}

void CheckMaskSize(const MaskImage &m, int width, int height, const std::string &what) {
    if (m.width != width || m.height != height)
        throw UserError(what + ": mask is " + std::to_string(m.width) + "x" + std::to_string(m.height) +
                        ", the texture " + std::to_string(width) + "x" + std::to_string(height));
}

// --- MaskDiskCache ------------------------------------------------------------

namespace {
constexpr char kMagic[8] = {'B', 'R', 'T', 'M', 'A', 'S', 'K', '2'};  // 2: with a note

uint64_t Fnv1a(std::string_view bytes, uint64_t h) {
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}
}  // namespace

std::string MaskDiskCache::Key(const std::vector<std::string> &parts) {
    // Two independent 64-bit FNV-1a hashes over length-prefixed parts: 128 bits, no collisions in practice.
    uint64_t a = 14695981039346656037ull, b = 0x84222325cbf29ce4ull;
    for (const auto &p : parts) {
        std::string len = std::to_string(p.size()) + ":";
        a = Fnv1a(p, Fnv1a(len, a));
        b = Fnv1a(p, Fnv1a(len, b ^ 0x9e3779b97f4a7c15ull));
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%016llx%016llx", (unsigned long long)a, (unsigned long long)b);
    return buf;
}

std::string MaskDiskCache::Directory() {
    namespace fs = std::filesystem;
    if (const char *d = std::getenv("BENDRT_CACHE_DIR"); d && *d) return (fs::path(d) / "masks").string();
    if (const char *d = std::getenv("XDG_CACHE_HOME"); d && *d) return (fs::path(d) / "bendrt" / "masks").string();
    if (const char *d = std::getenv("HOME"); d && *d) return (fs::path(d) / ".cache" / "bendrt" / "masks").string();
    return (fs::temp_directory_path() / "bendrt-cache" / "masks").string();
}

std::optional<MaskImage> MaskDiskCache::Load(const std::string &key, std::string *note) {
    std::ifstream in(Directory() + "/" + key + ".mask", std::ios::binary);
    if (!in) return std::nullopt;
    char magic[8];
    int32_t wh[2];
    if (!in.read(magic, 8) || std::string_view(magic, 8) != std::string_view(kMagic, 8) ||
        !in.read(reinterpret_cast<char *>(wh), sizeof wh) || wh[0] <= 0 || wh[1] <= 0 || wh[0] > 1 << 16 ||
        wh[1] > 1 << 16)
        return std::nullopt;
    MaskImage m{wh[0], wh[1], std::vector<float>(size_t(wh[0]) * wh[1])};
    if (!in.read(reinterpret_cast<char *>(m.alpha.data()), std::streamsize(m.alpha.size() * sizeof(float))))
        return std::nullopt;
    // The note: its length and bytes, then the end of the file.
    uint32_t len = 0;
    if (!in.read(reinterpret_cast<char *>(&len), sizeof len) || len > (1u << 20)) return std::nullopt;
    std::string text(len, '\0');
    if (!in.read(text.data(), std::streamsize(len)) || in.peek() != std::char_traits<char>::eof()) return std::nullopt;
    if (note) *note = std::move(text);
    for (float a : m.alpha)
        if (!(a >= 0 && a <= 1)) return std::nullopt;
    return m;
}

void MaskDiskCache::Store(const std::string &key, const MaskImage &m, const std::string &note) {
    try {
        std::filesystem::create_directories(Directory());
        WriteAtomically(Directory() + "/" + key + ".mask", [&](const std::string &tmp) {
            std::ofstream out(tmp, std::ios::binary);
            int32_t wh[2] = {m.width, m.height};
            out.write(kMagic, 8);
            out.write(reinterpret_cast<const char *>(wh), sizeof wh);
            out.write(reinterpret_cast<const char *>(m.alpha.data()), std::streamsize(m.alpha.size() * sizeof(float)));
            uint32_t len = uint32_t(note.size());
            out.write(reinterpret_cast<const char *>(&len), sizeof len);
            out.write(note.data(), std::streamsize(note.size()));
            if (!out) throw std::runtime_error("write failed");
        });
    } catch (const std::exception &e) {
        Warning("mask cache: cannot store in " + Directory() + " (" + e.what() + "); the mask will be recomputed next time");
    }
}

}  // namespace bendrt

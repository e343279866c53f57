#include "studio/access_guard.h"

#include <random>

#include "core/error.h"

namespace bendrt {

namespace fs = std::filesystem;

std::string NewStudioToken() {
    std::random_device device;
    static const char kHex[] = "0123456789abcdef";
    std::string token;
    for (int i = 0; i < 4; ++i) {
        uint32_t v = device();
        for (int k = 0; k < 8; ++k, v >>= 4) token += kHex[v & 15];
    }
    return token;
}

bool TokensEqual(const std::string &a, const std::string &b) {
    // Every byte of the longer string is looked at, whatever the first difference.
    const size_t n = std::max(a.size(), b.size());
    unsigned diff = unsigned(a.size() ^ b.size());
    for (size_t i = 0; i < n; ++i) {
        const unsigned char x = i < a.size() ? (unsigned char)a[i] : 0, y = i < b.size() ? (unsigned char)b[i] : 0;
        diff |= unsigned(x ^ y);
    }
    return diff == 0 && n > 0;
}

fs::path ConfinedPath(const fs::path &root, const std::string &relative) {
    auto refuse = [&](const std::string &why) { throw UserError(relative + ": " + why); };
    if (relative.empty()) throw UserError("a file name is needed");
    if (relative.find('\\') != std::string::npos || relative.find('\0') != std::string::npos)
        refuse("file names may not hold backslashes");
    const fs::path rel(relative);
    if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
        refuse("give a name relative to " + root.string() + ", not an absolute path");
    for (const auto &part : rel)
        if (part == ".." || part == ".") refuse("\"..\" and \".\" are not allowed in file names");
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(root, ec);
    if (ec) refuse("cannot resolve " + root.string() + ": " + ec.message());
    const fs::path full = base / rel;
    // weakly_canonical follows every symbolic link of the part that exists.
    const fs::path resolved = fs::weakly_canonical(full, ec);
    if (ec) refuse("cannot resolve: " + ec.message());
    auto [b, r] = std::mismatch(base.begin(), base.end(), resolved.begin(), resolved.end());
    if (b != base.end()) refuse("leads outside " + base.string() + " (through a symbolic link)");
    return full;
}

}  // namespace bendrt

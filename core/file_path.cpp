#include "core/file_path.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "platform/executable_path.h"

namespace bendrt {

namespace fs = std::filesystem;

const std::vector<std::string> &AssetSearchPath() {
    static const std::vector<std::string> path = [] {
        std::vector<std::string> dirs;
        if (const char *env = std::getenv("BENDRT_ASSET_PATH")) {
            std::stringstream ss(env);
            for (std::string dir; std::getline(ss, dir, ':');)
                if (!dir.empty()) dirs.push_back(dir);
        }
        if (fs::path exe = ExecutablePath(); !exe.empty()) dirs.push_back((exe.parent_path() / "scenes").string());
        return dirs;
    }();
    return path;
}

std::string ResolveFilePath(const std::string &searchDir, const std::string &filename) {
    if (filename.empty() || fs::path(filename).is_absolute()) return filename;
    std::error_code ec;
    fs::path p = fs::path(searchDir) / filename;
    if (fs::exists(p, ec)) return p.lexically_normal().string();
    for (const std::string &dir : AssetSearchPath()) {
        fs::path q = fs::path(dir) / filename;
        if (fs::exists(q, ec)) return q.lexically_normal().string();
    }
    return filename;
}

namespace {

// The process's umask, read without changing it (umask(2) would race with other threads).
mode_t ProcessUmask() {
    static const mode_t mask = [] {
        std::ifstream status("/proc/self/status");
        for (std::string line; std::getline(status, line);)
            if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
        return static_cast<mode_t>(022);
    }();
    return mask;
}

// A new, empty, uniquely named file beside `target` (mkstemps: unique across threads, processes
// and hosts sharing the directory), ending in the target's own name so writers that choose a
// format by extension still see it. Given the permissions a plain create would give.
fs::path MakeTemporaryBeside(const fs::path &target) {
    fs::path dir = target.parent_path();
    std::string suffix = target.filename().string();
    suffix.insert(suffix.begin(), '-');  // (not "-" + name: GCC 12 warns falsely, -Wrestrict)
    std::string name = ".tmp-XXXXXX";
    name += suffix;
    std::string pattern = (dir / name).string();
    int fd = mkstemps(pattern.data(), static_cast<int>(suffix.size()));
    if (fd < 0) throw UserError(target.string() + ": cannot create a temporary file beside it: " + std::strerror(errno));
    fchmod(fd, 0666 & ~ProcessUmask());
    close(fd);
    return pattern;
}

}  // namespace

void WriteAtomically(const std::string &path, const std::function<void(const std::string &)> &write) {
    fs::path p(path);
    fs::path tmp = MakeTemporaryBeside(p);
    try {
        write(tmp.string());
        std::error_code ec;
        fs::rename(tmp, p, ec);
        if (ec) throw UserError(path + ": cannot write: " + ec.message());
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

}  // namespace bendrt

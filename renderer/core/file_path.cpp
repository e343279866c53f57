#include "renderer/core/file_path.h"

#include <unistd.h>

#include "renderer/core/error.h"

namespace bendrt {

void WriteAtomically(const std::string &path, const std::function<void(const std::string &)> &write) {
    namespace fs = std::filesystem;
    fs::path p(path);
    fs::path tmp = p.parent_path() / (".tmp-" + std::to_string(getpid()) + "-" + p.filename().string());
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

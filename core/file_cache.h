// FileCache<T>: data loaded from files, shared by every front end of one process (a scene that
// names a file many times, a long-lived Python session or studio). An entry is keyed by the
// file's path and a variant (how it was read: colour encoding, interpolation mode), and is valid
// for the file's size and modification time when it was read: a file changed since is read again,
// so a long-lived process sees an edited file. Load errors propagate and are never cached.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace bendrt {

// What identifies one version of a file: its size and modification time (ns), or exists = false.
struct FileStamp {
    bool exists = false;
    uint64_t size = 0;
    int64_t mtimeNs = 0;
    bool operator==(const FileStamp &) const = default;
};
FileStamp StampOf(const std::string &path);

template <typename T> class FileCache {
  public:
    using Loader = std::function<std::shared_ptr<const T>()>;

    // The cached value for (path, variant) if the file is unchanged, else load() (run without the
    // lock, so loaders may run parallel loops), stored under the stamp taken before loading.
    std::shared_ptr<const T> Get(const std::string &path, const std::string &variant, const Loader &load) {
        const FileStamp stamp = StampOf(path);
        const Key key{path, variant};
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = entries_.find(key);
            if (it != entries_.end() && stamp.exists && it->second.first == stamp) return it->second.second;
        }
        std::shared_ptr<const T> value = load();
        if (stamp.exists && StampOf(path) == stamp) {  // not changed while it was read
            std::lock_guard<std::mutex> lock(mutex_);
            entries_[key] = {stamp, value};
        }
        return value;
    }

  private:
    using Key = std::pair<std::string, std::string>;
    std::mutex mutex_;
    std::map<Key, std::pair<FileStamp, std::shared_ptr<const T>>> entries_;
};

}  // namespace bendrt

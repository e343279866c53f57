// Shared by the libFuzzer targets: the input bytes as a file (every reader takes a path), with
// a per-process name, and diagnostics silenced. A clean UserError (or any std::exception) is
// the expected answer to bad input; crashes, leaks and undefined behaviour are the findings.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "core/error.h"

namespace bendrt::fuzz {

inline std::string AsFile(const uint8_t *data, size_t size, const std::string &extension) {
    // In memory where there is a tmpfs: on a disk-backed /tmp the writes, not the reader, bound
    // the execution rate (the glTF target spent 40 % of its time waiting on them).
    static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    static const std::string path = dir + "/bendrt-fuzz-" + std::to_string(getpid()) + extension;
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char *>(data), std::streamsize(size));
    return path;
}

inline void Quiet() {
    static bool once = [] {
        SetDiagnosticSink([](const std::string &) {});
        return true;
    }();
    (void)once;
}

template <typename F> void Expecting(F &&f) {
    try {
        f();
    } catch (const std::exception &) {
    }
}

}  // namespace bendrt::fuzz

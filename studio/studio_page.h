// The studio's page: the files of studio/page, embedded in the binary at build time
// (studio/embed_page.cmake), so nothing is fetched at run time.
#pragma once
#include <cstddef>
#include <span>

namespace bendrt {

struct StudioPageFile {
    const char *name;  // "index.html", "studio.js", ...
    const char *mime;
    const char *content;
    size_t size;
};

std::span<const StudioPageFile> StudioPageFiles();

}  // namespace bendrt

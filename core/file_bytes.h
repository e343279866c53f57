// Reading a whole input file, gzip-compressed or not: pbrt-v4 reads `.pbrt.gz` scenes (Include,
// Import) and `.ply.gz` meshes transparently, and so does bendrt. Compression is recognised by
// its magic bytes (1f 8b), not by the name, and inflated with zlib.
#pragma once
#include <string>

namespace bendrt {

// The file's bytes, inflated when it is gzip data (several concatenated members included).
// Throws UserError naming the file when it cannot be read or its compressed data are corrupt
// or truncated.
std::string ReadFileBytes(const std::string &path);

}  // namespace bendrt

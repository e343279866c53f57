// What keeps the studio's server to its user: a random token every request must carry (compared
// in constant time), and file names from requests confined to the directories the studio may
// read and write (no absolute names, no "..", no symlink leading out).
#pragma once
#include <filesystem>
#include <string>

namespace bendrt {

// 32 hex digits from the system's random source (std::random_device: /dev/urandom).
std::string NewStudioToken();

// Equal strings, in time that depends only on their lengths.
bool TokensEqual(const std::string &a, const std::string &b);

// `relative` inside `root`. Throws UserError ("path: ...") for an empty, absolute or
// backslash-holding name, one with a "." or ".." component, and one whose resolved location
// (symbolic links followed as far as the path exists) lies outside root's.
std::filesystem::path ConfinedPath(const std::filesystem::path &root, const std::string &relative);

}  // namespace bendrt

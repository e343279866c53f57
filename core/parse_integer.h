// Integers from command-line and file-name text, strictly: the whole text is one decimal integer
// that fits an int ("5x", " 5", "99999999999" are not), so no caller meets std::stoi's
// out_of_range or its silent acceptance of a numeric prefix.
#pragma once
#include <charconv>
#include <optional>
#include <string_view>

namespace bendrt {

inline std::optional<int> ParseInteger(std::string_view text) {
    int value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
    return value;
}

}  // namespace bendrt

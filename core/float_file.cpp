#include "core/float_file.h"

#include <cctype>
#include <charconv>
#include <string_view>

#include "core/error.h"

namespace bendrt {

std::vector<double> ParseFloatFile(const std::string &text, const std::string &path, const std::string &what) {
    std::vector<double> numbers;
    auto separator = [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == ','; };
    size_t i = 0;
    int line = 1;
    while (i < text.size()) {
        char c = text[i];
        if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
            continue;
        }
        if (separator(c)) {
            line += c == '\n';
            ++i;
            continue;
        }
        size_t end = i;
        while (end < text.size() && !separator(text[end]) && text[end] != '#') ++end;
        std::string_view token(text.data() + i, end - i);
        std::string_view digits = token.substr(token[0] == '+' ? 1 : 0);
        double v;
        auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size())
            throw UserError(path + ":" + std::to_string(line) + ": \"" + std::string(token) + "\": not a number (" + what + ")");
        numbers.push_back(v);
        i = end;
    }
    return numbers;
}

}  // namespace bendrt

#include "renderer/scene/tokenizer.h"

#include <charconv>

#include "core/file_bytes.h"

#include <fstream>
#include <sstream>

namespace bendrt {

std::string Token::Dequoted() const {
    std::string_view s = text;
    if (!IsQuoted()) return std::string(s);
    s = s.substr(1, s.size() - 2);
    std::string out;
    out.reserve(s.size());
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\' || i + 1 == s.size()) {
            out += s[i];
            continue;
        }
        switch (s[++i]) {
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        default: out += s[i]; break;  // \\ \' \" and anything else: the character itself
        }
    }
    return out;
}

Tokenizer::Tokenizer(std::string text, const std::string &filename)
    : contents_(std::move(text)), filename_(filename) {
    loc_.filename = InternFilename(filename);
    loc_.line = 1;
    loc_.column = 1;
}

std::unique_ptr<Tokenizer> Tokenizer::FromFile(const std::string &path, const FileLoc *includedFrom) {
    std::string text;
    try {
        text = ReadFileBytes(path);  // .pbrt.gz inflated, as pbrt-v4 does
    } catch (const UserError &e) {
        if (includedFrom) throw e.At(*includedFrom);
        throw;
    }
    if (text.size() >= 2 && ((uint8_t(text[0]) == 0xFF && uint8_t(text[1]) == 0xFE) ||
                             (uint8_t(text[0]) == 0xFE && uint8_t(text[1]) == 0xFF)))
        throw UserError(path + ": UTF-16 scene files are not supported; convert to UTF-8");
    return std::unique_ptr<Tokenizer>(new Tokenizer(std::move(text), path));
}

std::unique_ptr<Tokenizer> Tokenizer::FromString(std::string text, const std::string &name) {
    return std::unique_ptr<Tokenizer>(new Tokenizer(std::move(text), name));
}

int Tokenizer::GetChar() {
    if (pos_ >= contents_.size()) return EOF;
    char c = contents_[pos_++];
    if (c == '\n') {
        ++loc_.line;
        loc_.column = 1;
    } else {
        ++loc_.column;
    }
    return c;
}

std::optional<Token> Tokenizer::Next() {
    while (true) {
        size_t start = pos_;
        FileLoc startLoc = loc_;
        int c = GetChar();
        if (c == EOF) return std::nullopt;
        if (c == ' ' || c == '\n' || c == '\t' || c == '\r') continue;
        if (c == '"') {
            bool escaped = false;
            while (true) {
                c = GetChar();
                if (c == EOF || c == '\n') throw UserError(startLoc, "unterminated string");
                if (escaped) {
                    escaped = false;
                    continue;
                }
                if (c == '\\') escaped = true;
                else if (c == '"') break;
            }
            return Token{std::string_view(contents_).substr(start, pos_ - start), startLoc};
        }
        if (c == '[' || c == ']')
            return Token{std::string_view(contents_).substr(start, 1), startLoc};
        if (c == '#') {
            while (pos_ < contents_.size() && contents_[pos_] != '\n' && contents_[pos_] != '\r')
                GetChar();
            continue;
        }
        while (pos_ < contents_.size()) {
            char d = contents_[pos_];
            if (d == ' ' || d == '\n' || d == '\t' || d == '\r' || d == '"' || d == '[' ||
                d == ']' || d == '#')
                break;
            GetChar();
        }
        return Token{std::string_view(contents_).substr(start, pos_ - start), startLoc};
    }
}

bool ParseNumber(std::string_view s, double *v) {
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *v);
    return ec == std::errc() && ptr == s.data() + s.size();
}

bool IsDirectiveCandidate(const Token &t) {
    if (t.IsQuoted() || t.text == "[" || t.text == "]") return false;
    double v;
    return !ParseNumber(t.text, &v) && t.text != "true" && t.text != "false";
}

}  // namespace bendrt

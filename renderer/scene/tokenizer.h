// Splits pbrt-v4 scene text into tokens: quoted strings, '[' and ']', bare words and
// numbers; '#' comments run to the end of the line.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"

namespace bendrt {

struct Token {
    std::string_view text;  // quoted strings keep their quotes
    FileLoc loc;
    bool IsQuoted() const { return text.size() >= 2 && text.front() == '"'; }
    // The string without quotes, with escapes resolved.
    std::string Dequoted() const;
};

class Tokenizer {
  public:
    // Reads the whole file; throws UserError naming the file when it cannot be read.
    static std::unique_ptr<Tokenizer> FromFile(const std::string &path, const FileLoc *includedFrom);
    static std::unique_ptr<Tokenizer> FromString(std::string text, const std::string &name);

    // Returns the next token, or nullopt at end of input. Lexical errors throw UserError.
    std::optional<Token> Next();
    const std::string &Filename() const { return filename_; }

  private:
    Tokenizer(std::string text, const std::string &filename);
    int GetChar();
    std::string contents_;
    std::string filename_;
    size_t pos_ = 0;
    FileLoc loc_;
};

// A number as scene text writes it (a leading '+' allowed), the whole token.
bool ParseNumber(std::string_view s, double *v);
// An unquoted word that is not a number, a bracket or a bare true/false: where a directive starts.
bool IsDirectiveCandidate(const Token &t);

}  // namespace bendrt

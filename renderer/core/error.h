// The user-error channel: every message a user sees about bad input goes through here,
// formatted "Error: file:line:col: message" (columns 1-based, like compilers and editors).
// Programmer errors use assert; user errors never abort, they are collected and reported.
#pragma once
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bendrt {

struct FileLoc {
    std::string_view filename;  // interned, lives for the whole run
    int line = 1, column = 1;
    std::string ToString() const;
};

// Returns a string_view whose storage lives until the process exits.
std::string_view InternFilename(const std::string &name);

// Where diagnostics go: stderr by default; tests install a capturing sink.
using DiagnosticSink = std::function<void(const std::string &line)>;
void SetDiagnosticSink(DiagnosticSink sink);
void Warning(const FileLoc *loc, const std::string &message);
void Warning(const std::string &message);
// While alive, each distinct diagnostic line is passed on once (a turntable's frames or a
// comparison's renders load the same scene again and would repeat its warnings).
class UniqueDiagnostics {
  public:
    UniqueDiagnostics();
    ~UniqueDiagnostics();

  private:
    std::vector<std::string> seen_;
    DiagnosticSink previous_;
};
// Prints "Error: ..." through the sink without throwing.
void ReportError(const std::string &formatted);

// One or more user errors. what() joins them with newlines; each entry is already
// formatted "file:line:col: message" (or just "message" when there is no location).
class UserError : public std::runtime_error {
  public:
    explicit UserError(std::vector<std::string> messages);
    UserError(const FileLoc &loc, const std::string &message);
    explicit UserError(const std::string &message);
    const std::vector<std::string> &Messages() const { return messages_; }

  private:
    std::vector<std::string> messages_;
};

// Collects errors so that one run reports all of them (pbrt's deferred errors).
class ErrorCollector {
  public:
    void Add(const FileLoc &loc, const std::string &message) {
        messages_.push_back(loc.ToString() + ": " + message);
    }
    void Add(const UserError &e) {
        messages_.insert(messages_.end(), e.Messages().begin(), e.Messages().end());
    }
    bool Empty() const { return messages_.empty(); }
    // Throws a UserError holding everything collected, if anything was.
    void ThrowIfAny() const {
        if (!messages_.empty()) throw UserError(messages_);
    }

  private:
    std::vector<std::string> messages_;
};

}  // namespace bendrt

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

// What a message reports, for tools that count problems (the coverage survey): set where the
// error is raised, so nothing ever classifies an error by reading its text.
enum class ErrorKind {
    Other,
    UnknownType,      // subject: the kind and name, e.g. material "subsurface"
    UnusedParameter,  // subject: the parameter's name
    MissingFile,      // subject: the path
};
struct ErrorCause {
    ErrorKind kind = ErrorKind::Other;
    std::string subject;
};

// One or more user errors. what() joins them with newlines; each entry is already
// formatted "file:line:col: message" (or just "message" when there is no location), and has
// its cause (Causes()[i] for Messages()[i]).
class UserError : public std::runtime_error {
  public:
    explicit UserError(std::vector<std::string> messages, std::vector<ErrorCause> causes = {});
    UserError(const FileLoc &loc, const std::string &message, ErrorCause cause = {});
    explicit UserError(const std::string &message, ErrorCause cause = {});
    const std::vector<std::string> &Messages() const { return messages_; }
    const std::vector<ErrorCause> &Causes() const { return causes_; }
    // The same errors reported at `loc`, each message prefixed "file:line:col: " + `prefix`;
    // the causes are kept (a file reader's MissingFile stays one at the directive naming it).
    UserError At(const FileLoc &loc, const std::string &prefix = "") const;

  private:
    std::vector<std::string> messages_;
    std::vector<ErrorCause> causes_;
};

// "\"name\": <kind> unknown<detail>" at loc, an UnknownType error. `kind` names the plugin kind as
// messages do ("material type", "edit operator"); the cause's subject drops a trailing " type"
// (material "velvet"). Registry::Get and the factories without a registry all report through it.
UserError UnknownType(const FileLoc &loc, const std::string &kind, const std::string &name, const std::string &detail);

// The cause of failing to open `path`: MissingFile when it does not exist, else Other.
ErrorCause OpenFailureCause(const std::string &path);

// Collects errors so that one run reports all of them (pbrt's deferred errors).
class ErrorCollector {
  public:
    void Add(const FileLoc &loc, const std::string &message, ErrorCause cause = {}) {
        messages_.push_back(loc.ToString() + ": " + message);
        causes_.push_back(std::move(cause));
    }
    void Add(const UserError &e) {
        messages_.insert(messages_.end(), e.Messages().begin(), e.Messages().end());
        causes_.insert(causes_.end(), e.Causes().begin(), e.Causes().end());
    }
    bool Empty() const { return messages_.empty(); }
    // Throws a UserError holding everything collected, if anything was.
    void ThrowIfAny() const {
        if (!messages_.empty()) throw UserError(messages_, causes_);
    }

  private:
    std::vector<std::string> messages_;
    std::vector<ErrorCause> causes_;
};

}  // namespace bendrt

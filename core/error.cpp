#include "core/error.h"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <unordered_set>

namespace bendrt {

namespace {
std::mutex &Mutex() {
    static std::mutex m;
    return m;
}
DiagnosticSink &Sink() {
    static DiagnosticSink sink;
    return sink;
}
void Emit(const std::string &line) {
    std::lock_guard<std::mutex> lock(Mutex());
    if (Sink())
        Sink()(line);
    else
        std::cerr << line << std::endl;
}
std::string JoinLines(const std::vector<std::string> &v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "\n" : "") + v[i];
    return s;
}
}  // namespace

std::string FileLoc::ToString() const {
    return std::string(filename) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string_view InternFilename(const std::string &name) {
    static std::mutex m;
    static std::unordered_set<std::string> names;
    std::lock_guard<std::mutex> lock(m);
    return *names.insert(name).first;
}

void SetDiagnosticSink(DiagnosticSink sink) {
    std::lock_guard<std::mutex> lock(Mutex());
    Sink() = std::move(sink);
}

void Warning(const FileLoc *loc, const std::string &message) {
    Emit("Warning: " + (loc ? loc->ToString() + ": " : std::string()) + message);
}
void Warning(const std::string &message) { Warning(nullptr, message); }
void ReportError(const std::string &formatted) { Emit("Error: " + formatted); }

UserError::UserError(std::vector<std::string> messages, std::vector<ErrorCause> causes)
    : std::runtime_error(JoinLines(messages)), messages_(std::move(messages)), causes_(std::move(causes)) {
    causes_.resize(messages_.size());
}
UserError::UserError(const FileLoc &loc, const std::string &message, ErrorCause cause)
    : UserError(std::vector<std::string>{loc.ToString() + ": " + message}, {std::move(cause)}) {}
UserError::UserError(const std::string &message, ErrorCause cause)
    : UserError(std::vector<std::string>{message}, {std::move(cause)}) {}

UserError UserError::At(const FileLoc &loc, const std::string &prefix) const {
    std::vector<std::string> m;
    for (const auto &msg : messages_) m.push_back(loc.ToString() + ": " + prefix + msg);
    return UserError(std::move(m), causes_);
}

UserError UnknownType(const FileLoc &loc, const std::string &kind, const std::string &name, const std::string &detail) {
    std::string subject = kind.ends_with(" type") ? kind.substr(0, kind.size() - 5) : kind;
    return UserError(loc, "\"" + name + "\": " + kind + " unknown" + detail,
                     {ErrorKind::UnknownType, subject + " \"" + name + "\""});
}

ErrorCause OpenFailureCause(const std::string &path) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return {};
    return {ErrorKind::MissingFile, path};
}

}  // namespace bendrt

namespace bendrt {

// The sink runs under Emit's lock, so seen_ needs no lock of its own.
UniqueDiagnostics::UniqueDiagnostics() : previous_(Sink()) {
    SetDiagnosticSink([this](const std::string &line) {
        if (std::find(seen_.begin(), seen_.end(), line) != seen_.end()) return;
        seen_.push_back(line);
        if (previous_) previous_(line);
        else std::cerr << line << std::endl;
    });
}

UniqueDiagnostics::~UniqueDiagnostics() { SetDiagnosticSink(previous_); }

}  // namespace bendrt

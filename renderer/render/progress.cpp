#include "renderer/render/progress.h"

#include <unistd.h>

#include <cstdio>

namespace bendrt {

ProgressReporter::ProgressReporter(int64_t totalWork, std::string title, bool quiet)
    : total_(std::max<int64_t>(totalWork, 1)), title_(std::move(title)), enabled_(!quiet && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), lastPrint_(start_) {}

double ProgressReporter::ElapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::Update(int64_t work) {
    done_ += work;
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || now - lastPrint_ < std::chrono::milliseconds(250)) return;
    lastPrint_ = now;
    Print(false);
}

void ProgressReporter::Print(bool final) {
    double frac = std::min(1.0, double(done_) / double(total_));
    double elapsed = ElapsedSeconds();
    const int width = 40;
    int filled = int(frac * width);
    std::string bar(filled, '=');
    if (filled < width) bar += '>' + std::string(width - filled - 1, ' ');
    char tail[64];
    if (final) std::snprintf(tail, sizeof tail, "(%.1fs)", elapsed);
    else if (frac > 0) std::snprintf(tail, sizeof tail, "(%.1fs|%.1fs)", elapsed, elapsed / frac - elapsed);
    else std::snprintf(tail, sizeof tail, "(%.1fs|?s)", elapsed);
    std::fprintf(stderr, "\r%s [%s] %3d%% %s%s", title_.c_str(), bar.c_str(), int(frac * 100), tail, final ? "\n" : "");
    std::fflush(stderr);
}

void ProgressReporter::Done() {
    if (finished_) return;
    finished_ = true;
    if (enabled_) {
        std::lock_guard<std::mutex> lock(mutex_);
        Print(true);
    }
}

}  // namespace bendrt

// A progress bar with ETA on stderr, quiet when stderr is not a terminal or when asked.
#pragma once
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace bendrt {

class ProgressReporter {
  public:
    ProgressReporter(int64_t totalWork, std::string title, bool quiet);
    ~ProgressReporter() { Done(); }
    void Update(int64_t work = 1);
    void Done();
    double ElapsedSeconds() const;

  private:
    void Print(bool final);
    int64_t total_;
    std::atomic<int64_t> done_{0};
    std::string title_;
    bool enabled_, finished_ = false;
    std::chrono::steady_clock::time_point start_, lastPrint_;
    std::mutex mutex_;
};

}  // namespace bendrt

// The studio server's worker threads: cpp-httplib's own pool queues accepted connections without
// limit, so a flood of requests grows memory. This one blocks the accepting thread once
// `queueLimit` connections wait, leaving the rest in the kernel's listen backlog.
#pragma once
#include <httplib.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bendrt {

class BoundedThreadPool final : public httplib::TaskQueue {
  public:
    BoundedThreadPool(size_t threads, size_t queueLimit);
    ~BoundedThreadPool() override;
    void enqueue(std::function<void()> fn) override;
    // Runs what is queued, then joins the threads.
    void shutdown() override;

  private:
    void Work();
    std::mutex mutex_;
    std::condition_variable ready_, room_;
    std::deque<std::function<void()>> queue_;
    std::vector<std::thread> threads_;
    size_t limit_;
    bool shutdown_ = false;
};

}  // namespace bendrt

#include "studio/bounded_thread_pool.h"

namespace bendrt {

BoundedThreadPool::BoundedThreadPool(size_t threads, size_t queueLimit) : limit_(queueLimit) {
    for (size_t i = 0; i < threads; ++i) threads_.emplace_back([this] { Work(); });
}

BoundedThreadPool::~BoundedThreadPool() { shutdown(); }

void BoundedThreadPool::enqueue(std::function<void()> fn) {
    std::unique_lock<std::mutex> lock(mutex_);
    room_.wait(lock, [&] { return shutdown_ || queue_.size() < limit_; });
    queue_.push_back(std::move(fn));  // after shutdown too: the job closes its connection
    ready_.notify_one();
}

void BoundedThreadPool::shutdown() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (shutdown_ && threads_.empty()) return;
        shutdown_ = true;
    }
    ready_.notify_all();
    room_.notify_all();
    for (auto &t : threads_)
        if (t.joinable()) t.join();
    threads_.clear();
}

void BoundedThreadPool::Work() {
    while (true) {
        std::function<void()> fn;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            ready_.wait(lock, [&] { return shutdown_ || !queue_.empty(); });
            if (queue_.empty()) return;  // shut down with nothing left
            fn = std::move(queue_.front());
            queue_.pop_front();
        }
        room_.notify_one();
        fn();
    }
}

}  // namespace bendrt

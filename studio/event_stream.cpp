#include "studio/event_stream.h"

#include <chrono>

namespace bendrt {

std::optional<std::string> EventStream::Subscriber::Next(int ms) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::milliseconds(ms), [&] { return closed_ || !queue_.empty(); });
    if (queue_.empty()) return std::nullopt;
    std::string e = std::move(queue_.front());
    queue_.pop_front();
    return e;
}

std::shared_ptr<EventStream::Subscriber> EventStream::Subscribe(const std::string &first) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_ || subscribers_.size() >= kSubscriberLimit) return nullptr;
    auto s = std::make_shared<Subscriber>();
    if (!first.empty()) s->queue_.push_back(first);
    subscribers_.insert(s);
    return s;
}

void EventStream::Unsubscribe(const std::shared_ptr<Subscriber> &s) {
    std::lock_guard<std::mutex> lock(mutex_);
    subscribers_.erase(s);
}

std::string EventStream::Text(const std::string &event, const std::string &data) {
    return "event: " + event + "\ndata: " + data + "\n\n";
}

void EventStream::Publish(const std::string &event, const std::string &data) {
    const std::string text = Text(event, data);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto &s : subscribers_) {
        {
            std::lock_guard<std::mutex> l(s->mutex_);
            if (s->queue_.size() >= kQueueLimit) s->queue_.pop_front();
            s->queue_.push_back(text);
        }
        s->cv_.notify_one();
    }
}

void EventStream::Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    for (const auto &s : subscribers_) {
        {
            std::lock_guard<std::mutex> l(s->mutex_);
            s->closed_ = true;
        }
        s->cv_.notify_all();
    }
}

size_t EventStream::Subscribers() {
    std::lock_guard<std::mutex> lock(mutex_);
    return subscribers_.size();
}

}  // namespace bendrt

// Server-sent events for the studio's page: whoever changes something publishes an event (a new
// preview frame, a job's stage, a changed stack), and each open page receives it through its own
// bounded queue, so a page that stops reading loses old events instead of growing the server.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace bendrt {

class EventStream {
  public:
    class Subscriber {
      public:
        // The next event as SSE text ("event: NAME\ndata: JSON\n\n"), or nullopt after `ms`
        // milliseconds without one (or once the stream closed).
        std::optional<std::string> Next(int ms);

      private:
        friend class EventStream;
        std::mutex mutex_;
        std::condition_variable cv_;
        std::deque<std::string> queue_;
        bool closed_ = false;
    };

    static constexpr size_t kQueueLimit = 64;   // events kept per subscriber
    // Open pages; each holds one of the server's 8 worker threads, so half of them stay for requests.
    static constexpr size_t kSubscriberLimit = 4;

    // nullptr when kSubscriberLimit pages are open already. `first` (SSE text, e.g. the latest
    // frame's event) is the new subscriber's first event: a page that opens after the preview
    // converged still sees it.
    std::shared_ptr<Subscriber> Subscribe(const std::string &first = "");
    void Unsubscribe(const std::shared_ptr<Subscriber> &s);
    // `data` is one line of JSON.
    static std::string Text(const std::string &event, const std::string &data);
    void Publish(const std::string &event, const std::string &data);
    // Wakes every subscriber for good (the server stops).
    void Close();
    size_t Subscribers();

  private:
    std::mutex mutex_;
    std::set<std::shared_ptr<Subscriber>> subscribers_;
    bool closed_ = false;
};

}  // namespace bendrt

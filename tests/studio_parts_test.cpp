// The studio's parts below its HTTP routes: the token comparison, the confinement of file names
// (absolute names, "..", symbolic links out), the bounded event queues and the bounded thread
// pool; and PNG in memory, byte for byte what the file writer writes.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "tests/test_util.h"  // (the renderer's headers, Eigen among them, before cpp-httplib's)

#include "core/error.h"
#include "core/image_file.h"
#include "studio/access_guard.h"
#include "studio/bounded_thread_pool.h"
#include "studio/event_stream.h"

namespace bendrt {
namespace {

namespace fs = std::filesystem;

TEST(StudioParts, TokensAreRandomAndComparedWhole) {
    const std::string a = NewStudioToken(), b = NewStudioToken();
    EXPECT_EQ(a.size(), 32u);
    EXPECT_NE(a, b);
    EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_TRUE(TokensEqual(a, a));
    EXPECT_FALSE(TokensEqual(a, b));
    EXPECT_FALSE(TokensEqual(a, a.substr(0, 31)));
    EXPECT_FALSE(TokensEqual(a, a + "0"));
    EXPECT_FALSE(TokensEqual("", ""));
    std::string last = a;
    last.back() = last.back() == '0' ? '1' : '0';
    EXPECT_FALSE(TokensEqual(a, last));
}

TEST(StudioParts, FileNamesStayInTheirDirectory) {
    const fs::path dir = fs::path(test::TempDir("studio-confine"));
    const fs::path root = dir / "root", outside = dir / "outside";
    fs::create_directories(root / "sub");
    fs::create_directories(outside);
    fs::create_symlink(outside, root / "out-link");
    fs::create_symlink(root / "sub", root / "in-link");
    EXPECT_EQ(ConfinedPath(root, "a.pbrt"), fs::weakly_canonical(root) / "a.pbrt");
    EXPECT_EQ(ConfinedPath(root, "sub/b.png"), fs::weakly_canonical(root) / "sub/b.png");
    EXPECT_NO_THROW(ConfinedPath(root, "in-link/c.png"));  // a link that stays inside
    EXPECT_NO_THROW(ConfinedPath(root, "new/dir/d.png"));  // not there yet
    for (const char *bad : {"", "/etc/passwd", "../x", "sub/../../x", "./a", "sub/./a", "a\\\\b", "out-link/x.png", "out-link"}) {
        try {
            ConfinedPath(root, bad);
            ADD_FAILURE() << bad;
        } catch (const UserError &e) {
            if (*bad) EXPECT_EQ(std::string(e.what()).rfind(bad, 0), 0u) << e.what();
        }
    }
}

TEST(StudioParts, EventQueuesAreBoundedAndSubscribersLimited) {
    EventStream events;
    auto slow = events.Subscribe("event: frame\ndata: {}\n\n");
    ASSERT_TRUE(slow);
    EXPECT_EQ(*slow->Next(0), "event: frame\ndata: {}\n\n");
    for (int i = 0; i < 1000; ++i) events.Publish("job", std::to_string(i));
    // The oldest were dropped: the queue holds the last kQueueLimit.
    EXPECT_EQ(*slow->Next(0), EventStream::Text("job", std::to_string(1000 - int(EventStream::kQueueLimit))));
    int left = 1;
    while (slow->Next(0)) ++left;
    EXPECT_EQ(left, int(EventStream::kQueueLimit));
    EXPECT_FALSE(slow->Next(10));
    std::vector<std::shared_ptr<EventStream::Subscriber>> more;
    while (auto s = events.Subscribe()) more.push_back(s);
    EXPECT_EQ(events.Subscribers(), EventStream::kSubscriberLimit);
    events.Unsubscribe(more.back());
    EXPECT_TRUE(events.Subscribe());
    // Close wakes a waiting subscriber at once.
    std::thread closer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        events.Close();
    });
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(slow->Next(10000));
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
    closer.join();
    EXPECT_FALSE(events.Subscribe());
}

TEST(StudioParts, TheThreadPoolBlocksItsProducerAtItsLimitAndRunsEverything) {
    std::atomic<int> done{0}, queuedMax{0};
    std::atomic<bool> release{false};
    {
        BoundedThreadPool pool(2, 3);
        std::atomic<int> enqueued{0};
        std::thread producer([&] {
            for (int i = 0; i < 20; ++i) {
                pool.enqueue([&] {
                    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                    ++done;
                });
                ++enqueued;
            }
        });
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        queuedMax = enqueued.load();
        EXPECT_LE(queuedMax, 2 + 3);  // two running, three waiting: the producer is blocked
        release = true;
        producer.join();
        pool.shutdown();
    }
    EXPECT_EQ(done, 20);
}

TEST(StudioParts, PngInMemoryIsWhatTheFileWriterWrites) {
    std::vector<uint8_t> bytes(7 * 5 * 3);
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(i * 37 % 256);
    const ImageFile img = ImageFromBytes(7, 5, 3, bytes.data());
    const std::string path = (fs::path(test::TempDir("studio-png")) / "a.png").string();
    WritePngFile(path, img);
    const std::string encoded = EncodePngBytes(img);
    EXPECT_EQ(encoded, test::ReadFile(path));
    const ImageFile back = DecodePngBytes(encoded, "strokes");
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.channels, 3);
    for (size_t i = 0; i < bytes.size(); ++i) EXPECT_EQ(std::lround(back.pixels[i] * 255), bytes[i]);
    try {
        DecodePngBytes("not a png", "strokes");
        ADD_FAILURE();
    } catch (const UserError &e) {
        EXPECT_EQ(std::string(e.what()).rfind("strokes: cannot read image", 0), 0u) << e.what();
    }
    EXPECT_THROW(DecodePngBytes("", "strokes"), UserError);
}

}  // namespace
}  // namespace bendrt

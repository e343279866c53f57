// Shared state reached from TBB tasks: caches that compute with parallel loops must not hold a
// lock while they do (a task of the same loop, stolen by the computing thread, would wait on it
// forever), and lazily loaded tables must be published once. The deadlock tests run the work
// under a watchdog so a regression fails in seconds instead of hanging the suite; the race tests
// are meant for the ThreadSanitizer run (scripts/test.sh --full), where a race is a report.
#include <gtest/gtest.h>

#include <tbb/global_control.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <thread>

#include "core/heavy_library.h"
#include "core/paramdict.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/cortex/gabor_bank.h"
#include "editops/edit_operator.h"
#include "renderer/edits/scene_edit_params.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// Runs `work` and fails (ending the process: the stuck threads cannot be joined) if it has not
// finished within `limit`.
// The deadlock needs a third thread: one holds the lock in its nested loop and then idles, one
// blocks on the lock, one steals the nested loop's tasks, which lets the first steal an outer task
// that takes the lock again. On a 2-core machine TBB would give the arena one worker only.
void WithWatchdog(std::chrono::seconds limit, const char *what, std::function<void()> work) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 6);
    auto done = std::async(std::launch::async, std::move(work));
    if (done.wait_for(limit) == std::future_status::timeout) {
        std::fprintf(stderr, "%s did not finish within %lld s: deadlock\n", what, (long long)limit.count());
        std::fflush(stderr);
        std::_Exit(1);
    }
    done.get();
}

// Runs task(i) for i in [0, tasks) as one stealable TBB task each (simple_partitioner) in an arena
// of 6 threads, under the watchdog; every `otherEvery`-th index is 2 ms of other work instead,
// whose thread is then free to steal the nested loops' tasks while outer tasks still wait.
void NestedTasksUnderWatchdog(const char *what, int tasks, int otherEvery, const std::function<void(int)> &task) {
    WithWatchdog(std::chrono::seconds(120), what, [&] {
        tbb::task_arena arena(6);
        arena.execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<int>(0, tasks, 1),
                [&](const tbb::blocked_range<int> &r) {
                    for (int i = r.begin(); i < r.end(); ++i) {
                        if (i % otherEvery == otherEvery - 1) {
                            auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
                            while (std::chrono::steady_clock::now() < until) {
                            }
                        } else {
                            task(i);
                        }
                    }
                },
                tbb::simple_partitioner());
        });
    });
}

TEST(ThreadSafety, GaborSpectraRequestedFromInsideTbbTasks) {
    // A bank of its own seed: its spectra are in no cache yet, and the sizes keep missing the
    // two-entry cache, so every task computes.
    auto bank = GaborBank::Create(0x5eedf00dULL);
    NestedTasksUnderWatchdog("GaborBank::Spectra from TBB tasks", 64, 2, [&](int i) {
        const int n = 4 + i % 32;
        auto spectra = bank->Spectra(n, n, GaborBank::kRetinaTexelsPerDegree);
        EXPECT_EQ(spectra->size(), size_t(n) * (n / 2 + 1) * bank->Size());
    });
    // The cache returns what a fresh computation gives.
    auto again = bank->Spectra(10, 10, GaborBank::kRetinaTexelsPerDegree);
    auto fresh = GaborBank::Create(0x5eedf00dULL)->Spectra(10, 10, GaborBank::kRetinaTexelsPerDegree);
    EXPECT_EQ(*again, *fresh);
}

// Runs a on a thread and, 20 ms into it, b on this one: their durations in seconds. When b waits
// for a lock that a holds while it computes, b takes about as long as the rest of a.
std::pair<double, double> TimeAWhileB(const std::function<void()> &a, const std::function<void()> &b) {
    using Clock = std::chrono::steady_clock;
    double aSeconds = 0;
    std::thread t([&] {
        auto t0 = Clock::now();
        a();
        aSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    auto t0 = Clock::now();
    b();
    const double bSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    t.join();
    return {aSeconds, bSeconds};
}

// The direct check that no lock is held while spectra are computed: a cached size is returned
// while another size is still being computed (a held lock would make it wait for that).
TEST(ThreadSafety, CachedGaborSpectraAreServedWhileOthersAreComputed) {
    auto bank = GaborBank::Create(0x5eedf00eULL);
    const double tpd = GaborBank::kRetinaTexelsPerDegree;
    auto small = bank->Spectra(8, 8, tpd);
    std::shared_ptr<const std::vector<std::complex<double>>> again;
    auto [bigSeconds, smallSeconds] = TimeAWhileB([&] { bank->Spectra(128, 128, tpd); },
                                                  [&] { again = bank->Spectra(8, 8, tpd); });
    EXPECT_EQ(again, small);
    EXPECT_LT(smallSeconds, bigSeconds / 4) << "the cached spectra waited for another size's computation";
}

// A cortex edit's parsed settings (the registry row's parse) for a small learned operator.
std::shared_ptr<const EditOpSettings> CortexSettingsForTest(const EditOperator *op) {
    const std::string dir = test::TempDir("cortex_threads");
    CortexOperatorFile f;
    f.operatorName = "test";
    f.identityCoefficients = ReadCortexOperatorFile(test::SourceDir() + "/scenes/cortex/identity.json").coefficients;
    f.coefficients = f.identityCoefficients;
    for (double &c : f.coefficients) c += 0.001;  // every filter in the difference: a transfer that takes time
    test::WriteFile(dir + "/op.json", CortexOperatorJson(f));
    auto dict = ParseParameterList("\"string operator\" \"" + dir + "/op.json\"", "<test>");
    return op->parse(SceneEditParams(dict, FileLoc{}));
}

// Applying at a size whose transfer is cached does not wait for another size's computation.
TEST(ThreadSafety, ACortexEditAtACachedSizeDoesNotWaitForAnotherSize) {
    const EditOperator *op = FindEditOperator("cortex");
    ASSERT_NE(op, nullptr);
    auto settings = CortexSettingsForTest(op);
    auto apply = [&](int n) {
        std::vector<float> plane(size_t(n) * n, 0.5f);
        EditPlanes planes{{std::span<float>(plane)}, n, n, 0.1f};
        op->apply(planes, *settings);
    };
    apply(8);
    // The other size: 256² takes over two minutes under ThreadSanitizer, 64² a few seconds, and
    // either is many times the cached 8².
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define BENDRT_TEST_UNDER_TSAN 1
#endif
#endif
#ifdef BENDRT_TEST_UNDER_TSAN
    const int big = 64;
#else
    const int big = 256;
#endif
    auto [bigSeconds, smallSeconds] = TimeAWhileB([&, big] { apply(big); }, [&] { apply(8); });
    EXPECT_LT(smallSeconds, bigSeconds / 4) << "the cached transfer waited for another size's computation";
}

TEST(ThreadSafety, OneCortexEditAppliedFromInsideTbbTasks) {
    const EditOperator *op = FindEditOperator("cortex");
    ASSERT_NE(op, nullptr);
    auto settings = CortexSettingsForTest(op);
    // Alternating sizes make each apply recompute the settings' cached transfer delta.
    NestedTasksUnderWatchdog("one cortex edit from TBB tasks", 32, 3, [&](int i) {
        const int n = i % 3 ? 12 : 16;
        std::vector<float> plane(size_t(n) * n, 0.5f);
        EditPlanes planes{{std::span<float>(plane)}, n, n, 0.1f};
        op->apply(planes, *settings);
        for (float v : plane) ASSERT_TRUE(std::isfinite(v));
        EXPECT_NEAR(plane[0], 0.5f, 0.5f);  // a constant plane stays near itself
    });
}

// Child of HeavyLibraryIsLoadedOnceByRacingThreads: a fresh process, so these are the first calls.
TEST(ThreadSafety, HeavyLibraryRacingFirstCallsChild) {
    if (!std::getenv("BENDRT_HEAVY_RACE_CHILD")) GTEST_SKIP() << "only run as a child of HeavyLibraryIsLoadedOnceByRacingThreads";
    std::vector<const void *> seen(8);
    std::vector<std::thread> threads;
    for (size_t i = 0; i < seen.size(); ++i)
        threads.emplace_back([&, i] { seen[i] = HeavyLibrary().functions; });
    for (auto &t : threads) t.join();
    for (const void *s : seen) EXPECT_EQ(s, seen[0]);
    EXPECT_NE(seen[0], nullptr);
}

TEST(ThreadSafety, HeavyLibraryIsLoadedOnceByRacingThreads) {
    std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::string cmd = "BENDRT_HEAVY_RACE_CHILD=1 '" + self +
                      "' --gtest_filter=ThreadSafety.HeavyLibraryRacingFirstCallsChild > /dev/null 2>&1";
    // Under ThreadSanitizer an unsynchronised first load is a report, and the child exits non-zero.
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

}  // namespace
}  // namespace bendrt

// Shared state reached from TBB tasks: caches that compute with parallel loops must not hold a
// lock while they do (a task of the same loop, stolen by the computing thread, would wait on it
// forever), and lazily loaded tables must be published once. The deadlock tests run the work
// under a watchdog so a regression fails in seconds instead of hanging the suite; the race tests
// are meant for the ThreadSanitizer run (scripts/test.sh --full), where a race is a report.
#include <gtest/gtest.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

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
void WithWatchdog(std::chrono::seconds limit, const char *what, std::function<void()> work) {
    auto done = std::async(std::launch::async, std::move(work));
    if (done.wait_for(limit) == std::future_status::timeout) {
        std::fprintf(stderr, "%s did not finish within %lld s: deadlock\n", what, (long long)limit.count());
        std::fflush(stderr);
        std::_Exit(1);
    }
    done.get();
}

TEST(ThreadSafety, GaborSpectraRequestedFromInsideTbbTasks) {
    // A bank of its own seed: its spectra are in no cache yet, so every task computes.
    auto bank = GaborBank::Create(0x5eedf00dULL);
    WithWatchdog(std::chrono::seconds(120), "GaborBank::Spectra from TBB tasks", [&] {
        tbb::task_arena arena(4);
        arena.execute([&] {
            tbb::parallel_for(0, 16, [&](int i) {
                const int n = 8 + 2 * i;  // distinct sizes: each task misses the cache
                auto spectra = bank->Spectra(n, n, GaborBank::kRetinaTexelsPerDegree);
                EXPECT_EQ(spectra->size(), size_t(n) * (n / 2 + 1) * bank->Size());
            });
        });
    });
    // The cache returns what a fresh computation gives.
    auto again = bank->Spectra(10, 10, GaborBank::kRetinaTexelsPerDegree);
    auto fresh = GaborBank::Create(0x5eedf00dULL)->Spectra(10, 10, GaborBank::kRetinaTexelsPerDegree);
    EXPECT_EQ(*again, *fresh);
}

TEST(ThreadSafety, OneCortexEditAppliedFromInsideTbbTasks) {
    const std::string dir = test::TempDir("cortex_threads");
    CortexOperatorFile f;
    f.operatorName = "test";
    f.identityCoefficients = ReadCortexOperatorFile(test::SourceDir() + "/scenes/cortex/identity.json").coefficients;
    f.coefficients = f.identityCoefficients;
    for (size_t i = 0; i < f.coefficients.size(); i += 7) f.coefficients[i] += 0.01;
    test::WriteFile(dir + "/op.json", CortexOperatorJson(f));
    const EditOperator *op = FindEditOperator("cortex");
    ASSERT_NE(op, nullptr);
    auto dict = ParseParameterList("\"string operator\" \"" + dir + "/op.json\"", "<test>");
    auto settings = op->parse(SceneEditParams(dict, FileLoc{}));
    WithWatchdog(std::chrono::seconds(120), "one cortex edit from TBB tasks", [&] {
        tbb::task_arena arena(4);
        arena.execute([&] {
            // Alternating sizes make each apply recompute the settings' cached transfer delta.
            tbb::parallel_for(0, 16, [&](int i) {
                const int n = i % 2 ? 12 : 16;
                std::vector<float> plane(size_t(n) * n, 0.5f);
                EditPlanes planes{{std::span<float>(plane)}, n, n, 0.1f};
                op->apply(planes, *settings);
                for (float v : plane) ASSERT_TRUE(std::isfinite(v));
                EXPECT_NEAR(plane[0], 0.5f, 0.5f);  // a constant plane stays near itself
            });
        });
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

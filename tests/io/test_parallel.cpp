// parallel_for (study/parallel.hpp): every index once, each result in its own slot and the
// same for any number of jobs, progress on the calling thread, and an exception that
// reaches the caller only after every worker has stopped.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "trackline/study/parallel.hpp"
#include "trackline/study/random.hpp"

namespace trackline::io {
namespace test_parallel {

/// A result that depends on its index only, and takes a little time that varies with it,
/// so that the workers finish out of order.
std::uint64_t slow_result(std::size_t i) {
  Random random(case_seed(42, i));
  std::uint64_t x = 0;
  for (std::size_t k = 0; k < 200 + 50 * (i % 7); ++k) x ^= random.next();
  return x;
}

TEST(ParallelFor, ResultsInTheirSlotsDoNotDependOnJobs) {
  constexpr std::size_t count = 97;
  std::vector<std::uint64_t> reference(count);
  for (std::size_t i = 0; i < count; ++i) reference[i] = slow_result(i);
  for (unsigned jobs : {1u, 2u, 3u, 8u, 200u}) {
    std::vector<std::uint64_t> out(count, 0);
    std::vector<std::atomic<int>> calls(count);
    parallel_for(count, jobs, [&](std::size_t i) {
      ++calls[i];
      out[i] = slow_result(i);
    });
    EXPECT_EQ(out, reference) << "jobs " << jobs;
    for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i << ", jobs " << jobs;
  }
}

TEST(ParallelFor, ProgressIsReportedOnTheCallingThreadAndEndsWithTheCount) {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::size_t> reports;
  bool on_caller = true;
  std::atomic<bool> body_on_caller{false};
  parallel_for(
      6, 2,
      [&](std::size_t) {
        if (std::this_thread::get_id() == caller) body_on_caller = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(120));
      },
      [&](std::size_t done) {
        on_caller = on_caller && std::this_thread::get_id() == caller;
        reports.push_back(done);
      });
  EXPECT_TRUE(on_caller);
  EXPECT_FALSE(body_on_caller.load());
  ASSERT_GE(reports.size(), 2u);  // about 360 ms of work: at least one report before the end
  EXPECT_EQ(reports.back(), 6u);
  for (std::size_t k = 1; k < reports.size(); ++k) EXPECT_LE(reports[k - 1], reports[k]);
}

TEST(ParallelFor, AnExceptionPropagatesAfterTheWorkersStop) {
  for (unsigned jobs : {1u, 4u}) {
    std::atomic<int> running{0};
    std::atomic<int> started{0};
    std::atomic<int> finished{0};
    bool final_progress = false;
    const auto body = [&](std::size_t i) {
      ++started;
      ++running;
      if (i == 3) {
        --running;
        throw std::runtime_error("case 3 failed");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      --running;
      ++finished;
    };
    try {
      parallel_for(1000, jobs, body, [&](std::size_t done) { final_progress = final_progress || done == 1000; });
      ADD_FAILURE() << "no exception, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "case 3 failed");
      // Every worker has returned: nothing runs any more, and nothing starts later.
      EXPECT_EQ(running.load(), 0);
      const int after = started.load();
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      EXPECT_EQ(started.load(), after);
      EXPECT_EQ(finished.load(), after - 1);
    }
    EXPECT_LT(started.load(), 1000) << "the workers went on after the exception, jobs " << jobs;
    EXPECT_FALSE(final_progress);
  }
}

TEST(ParallelFor, NothingToDoCallsNoBody) {
  int calls = 0;
  std::vector<std::size_t> reports;
  parallel_for(
      0, 4, [&](std::size_t) { ++calls; }, [&](std::size_t done) { reports.push_back(done); });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(reports, std::vector<std::size_t>{0});
}

}  // namespace test_parallel
}  // namespace trackline::io

#include "vmrd/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace vmrd {
namespace {

TEST(Parallel, EveryIndexOnceAndProgressOnTheCallingThread) {
  for (std::size_t total : {0u, 1u, 63u, 64u, 1000u, 4097u}) {
    for (unsigned threads : {0u, 1u, 2u, 5u}) {
      std::vector<std::atomic<int>> seen(total);
      std::size_t last = 0, calls = 0;
      const auto caller = std::this_thread::get_id();
      parallel_for(
          total, threads, [&](std::size_t k) { ++seen[k]; },
          [&](std::size_t done, std::size_t all) {
            EXPECT_EQ(std::this_thread::get_id(), caller);
            EXPECT_EQ(all, total);
            EXPECT_GE(done, last);
            last = done;
            ++calls;
          });
      for (std::size_t k = 0; k < total; ++k) ASSERT_EQ(seen[k].load(), 1) << total << " " << k;
      EXPECT_EQ(last, total);
      EXPECT_GE(calls, 1u);
    }
  }
}

}  // namespace
}  // namespace vmrd

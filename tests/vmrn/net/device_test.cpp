// Device names: auto, cpu, cuda and cuda:N, refused with a reason; batches moved whole; freed
// memory kept; OpenBLAS kept on one thread beside libtorch's.
#include "vmrn/net/device.hpp"

#include <gtest/gtest.h>
#include <torch/cuda.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>

#include <sys/resource.h>

namespace vmrn {
namespace {

std::string error_of(const std::string& name) {
  try {
    resolve_device(name);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Device, NamesAndRefusals) {
  EXPECT_EQ(resolve_device("cpu"), c10::Device(c10::kCPU));
  EXPECT_EQ(error_of("gpu"), "device 'gpu': use auto, cpu, cuda or cuda:N");
  EXPECT_EQ(error_of("cuda0"), "device 'cuda0': use auto, cpu, cuda or cuda:N");
  EXPECT_EQ(error_of("cuda:"), "device 'cuda:': use auto, cpu, cuda or cuda:N");
  EXPECT_EQ(error_of("cuda:x"), "device 'cuda:x': use auto, cpu, cuda or cuda:N");
  if (torch::cuda::is_available()) {
    EXPECT_EQ(resolve_device("auto"), c10::Device(c10::kCUDA, 0));
    EXPECT_EQ(resolve_device("cuda"), c10::Device(c10::kCUDA, 0));
    const auto gpus = static_cast<int>(torch::cuda::device_count());
    EXPECT_EQ(error_of("cuda:" + std::to_string(gpus)),
              "cuda:" + std::to_string(gpus) + ": this libtorch sees " + std::to_string(gpus) +
                  (gpus == 1 ? " GPU" : " GPUs"));
  } else {
    EXPECT_EQ(resolve_device("auto"), c10::Device(c10::kCPU));
    EXPECT_EQ(error_of("cuda"), "cuda: no CUDA device is available (this libtorch sees 0 GPUs)");
    EXPECT_EQ(error_of("cuda:1"),
              "cuda:1: no CUDA device is available (this libtorch sees 0 GPUs)");
  }
}

TEST(Device, BatchMovesWhole) {
  Batch b;
  b.images = torch::rand({2, 3, 8, 8});
  b.boxes = {torch::rand({3, 4}), torch::rand({0, 4})};
  b.classes = {torch::zeros({3}, torch::kLong), torch::zeros({0}, torch::kLong)};
  b.relations = {torch::zeros({3, 3}, torch::kLong), torch::zeros({0, 0}, torch::kLong)};
  b.ids = {"a", "b"};
  b.indices = {4, 1};
  const c10::Device device = resolve_device("auto");
  const Batch moved = to_device(b, device);
  EXPECT_EQ(moved.images.device(), device);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved.boxes[1].device(), device);
  EXPECT_EQ(moved.relations[0].device(), device);
  EXPECT_TRUE(torch::equal(moved.images.cpu(), b.images));
  EXPECT_EQ(moved.ids, b.ids);
  EXPECT_EQ(moved.indices, b.indices);
}

// Page faults of 10 rounds of three 12 MiB blocks allocated, written and freed: with glibc's
// moving thresholds the freed 36 MiB at the top of the heap go back to the system every round
// and come back a page fault per page; kept, only the first round faults.
long faults_of_rounds() {
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  for (int round = 0; round < 10; ++round) {
    void* blocks[3];
    for (void*& b : blocks) {
      b = std::malloc(12 << 20);
      std::memset(b, round + 1, 12 << 20);
    }
    for (int k = 2; k >= 0; --k) std::free(blocks[k]);
  }
  getrusage(RUSAGE_SELF, &after);
  return after.ru_minflt - before.ru_minflt;
}

TEST(Device, FreedMemoryIsKept) {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  if (std::getenv("MALLOC_MMAP_THRESHOLD_") || std::getenv("MALLOC_TRIM_THRESHOLD_")) {
    EXPECT_FALSE(keep_freed_memory());  // the environment rules
    return;
  }
  const long before = faults_of_rounds();  // glibc's defaults (ctest runs each test alone)
  ASSERT_TRUE(keep_freed_memory());
  faults_of_rounds();  // the first round after the change takes the blocks from the system
  const long after = faults_of_rounds();
  const long pages = 3 * (12 << 20) / 4096;
  std::cout << "page faults of 10 rounds: " << before << " with glibc's thresholds, " << after
            << " kept (" << pages << " pages a round)\n";
  EXPECT_LT(after, pages / 10);
#else
  EXPECT_FALSE(keep_freed_memory());
#endif
}

TEST(Device, SetThreadsKeepsOpenBlasOnOneThread) {
  const int before = blas_threads();
  if (before == 0) GTEST_SKIP() << "the BLAS loaded is not OpenBLAS (scripts/packages.txt has it)";
  set_threads(2);
  EXPECT_EQ(torch::get_num_threads(), 2);
  if (std::getenv("OPENBLAS_NUM_THREADS")) {
    EXPECT_EQ(blas_threads(), before);  // the environment rules
  } else {
    EXPECT_EQ(blas_threads(), 1);
  }
  set_threads(0);  // every core for libtorch, still one for OpenBLAS
  EXPECT_EQ(torch::get_num_threads(),
            static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_EQ(blas_threads(), std::getenv("OPENBLAS_NUM_THREADS") ? before : 1);
}

}  // namespace
}  // namespace vmrn

// vmrd_validate_bench: what the image checks of `vmrd validate` cost. Target (docs/performance.md):
// with images present, validating 50,000 annotations takes <= 2 x the time without image checks,
// because only image headers are read.
//
//   build/tests/bench/vmrd_validate_bench [--sizes=5185,50000] [--repetitions=5] [--data-dir=DIR]
//
// It writes random annotations (fixed seed) and, for each, a JPEG of the annotation's size (a
// real frame header followed by 30 KB, about the size of a VMRD photo; only the header is ever
// read), warms the page cache, then times vmrd::validators::validate_dataset with and without
// image checks (both on one thread per core), interleaved, and prints the medians and ratio. It
// never fails on timing.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "support/jpeg_stub.hpp"
#include "support/random_annotation.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/validators/validate.hpp"

namespace fs = std::filesystem;

namespace {

double seconds(const fs::path& root, bool images) {
  vmrd::validators::ValidateOptions options;
  options.check_images = images;
  const auto t0 = std::chrono::steady_clock::now();
  const auto report = vmrd::validators::validate_dataset(root, options);
  benchmark::DoNotOptimize(report.findings.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Row {
  int size;
  double without_images, with_images;
};
std::vector<Row> rows;

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {5185, 50000};
  int repetitions = 5;
  fs::path base = std::getenv("VMRD_BENCH_DIR") ? std::getenv("VMRD_BENCH_DIR")
                                                : fs::temp_directory_path().string();
  std::vector<char*> rest = {argv[0]};
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a.rfind("--sizes=", 0) == 0) {
      sizes.clear();
      for (std::size_t p = 8; p < a.size();) {
        std::size_t q = a.find(',', p);
        sizes.push_back(std::atoi(a.substr(p, q - p).c_str()));
        p = q == std::string::npos ? a.size() : q + 1;
      }
    } else if (a.rfind("--repetitions=", 0) == 0) {
      repetitions = std::max(1, std::atoi(a.c_str() + 14));
    } else if (a.rfind("--data-dir=", 0) == 0) {
      base = a.substr(11);
    } else {
      rest.push_back(argv[k]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());

  const fs::path scratch = base / ("vmrd-validate-bench-" + std::to_string(::getpid()));
  for (int size : sizes) {
    const fs::path root = scratch / std::to_string(size);
    vmrd::testing::RandomOptions random;
    random.max_objects = 6;
    random.extras = false;
    const auto ids = vmrd::testing::write_random_dataset(root, size, 2024, random);
    const std::string jpeg = vmrd::testing::jpeg_header_stub(random.width, random.height, 30000);
    fs::create_directories(root / "JPEGImages");
    for (const std::string& id : ids) {
      vmrd::write_file_atomic(vmrd::image_path(root, id), jpeg, /*durable=*/false);
    }
    seconds(root, true);  // warm the page cache
    std::vector<double> without, with;
    for (int r = 0; r < repetitions; ++r) {
      if (r % 2 == 0) {
        without.push_back(seconds(root, false));
        with.push_back(seconds(root, true));
      } else {
        with.push_back(seconds(root, true));
        without.push_back(seconds(root, false));
      }
    }
    rows.push_back({size, median(without), median(with)});
    for (bool images : {false, true}) {
      const std::string name =
          "validate/" + std::to_string(size) + (images ? "/images" : "/no_images");
      benchmark::RegisterBenchmark(name.c_str(),
                                   [root, images](benchmark::State& state) {
                                     for (auto _ : state)
                                       state.SetIterationTime(seconds(root, images));
                                   })
          ->UseManualTime()
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  std::printf("\nvalidate: image checks read headers only (target: with images <= 2 x without)\n");
  std::printf("%10s %16s %16s %8s\n", "files", "no images ms", "with images ms", "ratio");
  for (const Row& r : rows) {
    std::printf("%10d %16.1f %16.1f %8.2f\n", r.size, r.without_images * 1e3, r.with_images * 1e3,
                r.with_images / r.without_images);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  benchmark::Shutdown();
  return 0;
}

#include "vmrn/net/bench.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/cuda.h>
#include <torch/torch.h>

#include "vmrn/net/data_loader.hpp"

namespace vmrn {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Median milliseconds of `f` over `runs` timed runs after `warmup` untimed ones.
template <class F>
double time_ms(const F& f, int runs, int warmup, const c10::Device& device) {
  const auto sync = [&] {
    if (device.is_cuda()) torch::cuda::synchronize(device.index());
  };
  for (int k = 0; k < warmup; ++k) f();
  sync();
  std::vector<double> ms;
  for (int k = 0; k < runs; ++k) {
    const auto t0 = Clock::now();
    f();
    sync();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return median(ms);
}

at::Tensor pseudo_random_boxes(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + static_cast<std::uint64_t>(n));
  std::uniform_real_distribution<float> side(0.1f, 0.4f), where(0.0f, 1.0f);
  std::vector<float> v;
  for (int k = 0; k < n; ++k) {
    const float w = side(rng), h = side(rng);
    const float x0 = where(rng) * (1 - w), y0 = where(rng) * (1 - h);
    v.insert(v.end(), {x0, y0, x0 + w, y0 + h});
  }
  return at::tensor(v, at::kFloat).view({n, 4});
}

}  // namespace

BenchResult bench(VmrnImpl& net, const BenchOptions& options, const vmrd::TensorFile* images) {
  for (int n : options.objects)
    if (n < 2 || n > 100)
      throw std::invalid_argument("bench: object counts are 2 to 100, not " + std::to_string(n));
  if (options.runs < 1) throw std::invalid_argument("bench: runs must be at least 1");
  if (options.warmup < 0) throw std::invalid_argument("bench: warmup cannot be negative");
  const int size = net.config().image_size;
  const c10::Device device = net.priors().device();
  BenchResult result;
  at::Tensor image;
  if (images != nullptr && images->size() > 0) {
    if (images->image_size() != size)
      throw std::invalid_argument("bench: the tensor file's images are " +
                                  std::to_string(images->image_size()) + " pixels, the network's " +
                                  std::to_string(size));
    const vmrd::TensorSample s = images->sample(0);
    image = make_batch({s}).images;
    result.image = s.id;
  } else {
    const at::Generator g = at::make_generator<at::CPUGeneratorImpl>(options.seed);
    image = at::randn({1, 3, size, size}, g, at::TensorOptions().dtype(at::kFloat));
    result.image = "pseudo-random";
  }
  image = image.to(device);

  const bool was_training = net.is_training();
  net.eval();
  torch::NoGradGuard no_grad;
  // With options.flip each part also runs on the image flipped left to right, and the two passes
  // are combined as vmrn predict --flip combines them.
  const at::Tensor flipped_image = image.flip({3});
  const std::vector<at::Tensor> maps = net.features(image);
  const std::vector<at::Tensor> flipped_maps =
      options.flip ? net.features(flipped_image) : std::vector<at::Tensor>{};
  const double features = time_ms(
      [&] {
        net.features(image);
        if (options.flip) net.features(image.flip({3}));
      },
      options.runs, options.warmup, device);
  const double detector = time_ms(
      [&] {
        const VmrnOutput out = net.heads(maps);
        // The class head's second look, where the network has one, is the detector's.
        const std::vector<Detections> d =
            net.rescore(out.maps, flipped_maps,
                        options.flip ? net.detect(out, net.heads(flipped_maps)) : net.detect(out));
        result.detections = static_cast<std::size_t>(d[0].scores.size(0));
      },
      options.runs, options.warmup, device);
  for (int n : options.objects) {
    const at::Tensor boxes = pseudo_random_boxes(n, options.seed).to(device);
    BenchRow row;
    row.objects = n;
    row.features_ms = features;
    row.detector_ms = detector;
    row.relations_ms = time_ms(
        [&] {
          if (options.flip)
            net.relation_scores(maps.front(), flipped_maps.front(), {boxes});
          else
            net.relation_scores(maps.front(), {boxes});
        },
        options.runs, options.warmup, device);
    result.rows.push_back(row);
  }
  if (was_training) net.train();

  for (const at::Tensor& p : net.parameters()) result.parameters += p.numel();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  result.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  result.threads = torch::get_num_threads();
  result.device = device.str();
  result.flip = options.flip;
  return result;
}

std::string format_bench(const BenchResult& r) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line,
                "batch 1, %s, %d threads, image %s (%zu detections), %.2f M parameters%s\n",
                r.device.c_str(), r.threads, r.image.c_str(), r.detections,
                static_cast<double>(r.parameters) / 1e6,
                r.flip ? ", flipped pass too (--flip)" : "");
  s += line;
  s += "objects  features ms  detector ms  OP2L+head ms  total ms  OP2L+head share\n";
  for (const BenchRow& row : r.rows) {
    std::snprintf(line, sizeof line, "%7d  %11.2f  %11.2f  %12.2f  %8.2f  %14.1f%%\n", row.objects,
                  row.features_ms, row.detector_ms, row.relations_ms, row.total_ms(),
                  100 * row.relation_share());
    s += line;
  }
  std::snprintf(line, sizeof line, "peak memory %.1f MB (resident, whole process)\n",
                r.peak_rss_mb);
  s += line;
  return s;
}

}  // namespace vmrn

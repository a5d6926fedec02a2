// vmrd_synth_bench: how fast `vmrd synth` makes images, next to merely JPEG-encoding the same
// pictures.
//
// Run it from a Release build:
//   cmake --build build-release --target vmrd_synth_bench &&
//   build-release/tests/bench/vmrd_synth_bench
//
// Measured, medians over interleaved repetitions:
//   synth   vmrd::synthesize_image for N images (compose, render, boxes, grasps, JPEG) on every
//           core (vmrd::parallel_for, as synthesize_dataset does), files not written;
//   jpeg    cv::imencode of the same N pictures (decoded once beforehand) at quality 90, on as
//           many threads.
// Target, printed and never enforced: synth >= 20 images/s at 640x480 on 2 cores.
// Options: --images=N (default 200), --repetitions=N (default 3), --threads=N (default: cores).
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "vmrd/classes.hpp"
#include "vmrd/parallel.hpp"
#include "vmrd/scene/synth.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int images = 200, repetitions = 3;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  for (int k = 1; k < argc; ++k) {
    if (std::strncmp(argv[k], "--images=", 9) == 0) {
      images = std::atoi(argv[k] + 9);
    } else if (std::strncmp(argv[k], "--repetitions=", 14) == 0) {
      repetitions = std::atoi(argv[k] + 14);
    } else if (std::strncmp(argv[k], "--threads=", 10) == 0) {
      threads = static_cast<unsigned>(std::atoi(argv[k] + 10));
    } else {
      std::fprintf(stderr, "usage: %s [--images=N] [--repetitions=N] [--threads=N]\n", argv[0]);
      return 2;
    }
  }
  if (images < 1 || repetitions < 1 || threads < 1) return 2;
  const vmrd::SceneComposer composer(vmrd::load_object_library({}, vmrd::vmrd_classes()));
  vmrd::SynthOptions options;
  options.seed = 1;
  std::vector<cv::Mat> pictures(images);
  std::vector<double> synth_s, jpeg_s;
  std::size_t objects = 0, redraws = 0;
  using clock = std::chrono::steady_clock;
  for (int rep = 0; rep < repetitions; ++rep) {
    std::vector<std::vector<unsigned char>> jpegs(images);
    std::vector<std::size_t> counts(images), redrawn(images);
    auto t0 = clock::now();
    vmrd::parallel_for(static_cast<std::size_t>(images), threads, [&](std::size_t k) {
      vmrd::SynthImage im = vmrd::synthesize_image(composer, options, k);
      counts[k] = im.annotation.objects.size();
      redrawn[k] = static_cast<std::size_t>(im.redraws);
      jpegs[k] = std::move(im.jpeg);
    });
    synth_s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    if (rep == 0) {
      for (int k = 0; k < images; ++k) {
        pictures[k] = cv::imdecode(jpegs[k], cv::IMREAD_COLOR);
        objects += counts[k];
        redraws += redrawn[k];
      }
    }
    t0 = clock::now();
    vmrd::parallel_for(static_cast<std::size_t>(images), threads, [&](std::size_t k) {
      std::vector<unsigned char> buf;
      cv::imencode(".jpg", pictures[k], buf, {cv::IMWRITE_JPEG_QUALITY, 90});
    });
    jpeg_s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
  }
  const double synth = median(synth_s), jpeg = median(jpeg_s);
  std::printf("== vmrd_synth_bench: %d images at %dx%d, %u threads, median of %d ==\n", images,
              options.width, options.height, threads, repetitions);
  std::printf("objects per image %.2f, scenes redrawn per image %.2f\n",
              static_cast<double>(objects) / images, static_cast<double>(redraws) / images);
  std::printf("synth %.1f images/s (%.1f ms per image per thread); JPEG alone %.1f images/s\n",
              images / synth, 1000 * synth * threads / images, images / jpeg);
  std::printf("ratio synth / JPEG-encoding alone: %.2f x the time; target >= 20 images/s: %s\n",
              synth / jpeg, images / synth >= 20 ? "met" : "NOT met");
  return 0;
}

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
// Printed besides: where the time of the synth run went (dropping and settling the piles, the
// support test, rendering with the view checks; thread-seconds, from vmrd::SynthImage::timing),
// and what the images hold (the share with a relation, with a chain of three or more, with an
// object of two parents, and per object count), the figures docs/synthetic-data.md quotes.
// Target, printed and never enforced: synth >= 10 images/s at 640x480 on 2 cores, with physics
// and shadows.
// Options: --images=N (default 200), --repetitions=N (default 3), --threads=N (default: cores),
// --sheet=FILE.png: also a sheet of the first 12 pictures (4 x 3, each 320x240), the picture in
// docs/synthetic-data.md.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "vmrd/classes.hpp"
#include "vmrd/parallel.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/scene/synth.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int images = 200, repetitions = 3;
  std::string sheet;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  for (int k = 1; k < argc; ++k) {
    if (std::strncmp(argv[k], "--images=", 9) == 0) {
      images = std::atoi(argv[k] + 9);
    } else if (std::strncmp(argv[k], "--repetitions=", 14) == 0) {
      repetitions = std::atoi(argv[k] + 14);
    } else if (std::strncmp(argv[k], "--sheet=", 8) == 0) {
      sheet = argv[k] + 8;
    } else if (std::strncmp(argv[k], "--threads=", 10) == 0) {
      threads = static_cast<unsigned>(std::atoi(argv[k] + 10));
    } else {
      std::fprintf(stderr,
                   "usage: %s [--images=N] [--repetitions=N] [--threads=N] [--sheet=FILE.png]\n",
                   argv[0]);
      return 2;
    }
  }
  if (images < 1 || repetitions < 1 || threads < 1) return 2;
  vmrd::SynthOptions options;
  options.seed = 1;
  // The models `vmrd synth` uses: the builtin designs and their variants.
  const vmrd::SceneComposer composer(vmrd::synth_library(options));
  std::vector<cv::Mat> pictures(images);
  std::vector<double> synth_s, jpeg_s;
  std::size_t objects = 0, redraws = 0, unsettled = 0, with_relation = 0, chains = 0,
              two_parents = 0;
  std::map<std::size_t, std::size_t> per_count;
  vmrd::SynthImage::Timing spent;
  using clock = std::chrono::steady_clock;
  for (int rep = 0; rep < repetitions; ++rep) {
    std::vector<std::vector<unsigned char>> jpegs(images);
    std::vector<std::size_t> counts(images), redrawn(images), restless(images);
    std::vector<vmrd::SynthImage::Timing> timing(images);
    std::vector<vmrd::Annotation> annotations(images);
    auto t0 = clock::now();
    vmrd::parallel_for(static_cast<std::size_t>(images), threads, [&](std::size_t k) {
      vmrd::SynthImage im = vmrd::synthesize_image(composer, options, k);
      counts[k] = im.annotation.objects.size();
      redrawn[k] = static_cast<std::size_t>(im.redraws);
      restless[k] = static_cast<std::size_t>(im.unsettled + im.fell_off);
      timing[k] = im.timing;
      annotations[k] = std::move(im.annotation);
      jpegs[k] = std::move(im.jpeg);
    });
    synth_s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    if (rep == 0) {
      for (int k = 0; k < images; ++k) {
        pictures[k] = cv::imdecode(jpegs[k], cv::IMREAD_COLOR);
        objects += counts[k];
        redraws += redrawn[k];
        unsettled += restless[k];
        spent.settling += timing[k].settling;
        spent.relations += timing[k].relations;
        spent.rendering += timing[k].rendering;
        spent.physics_steps += timing[k].physics_steps;
        const vmrd::Annotation& a = annotations[k];
        ++per_count[a.objects.size()];
        bool related = false, two = false;
        for (const vmrd::Object& o : a.objects) {
          related = related || !o.parents.empty();
          two = two || o.parents.size() >= 2;
        }
        with_relation += related ? 1 : 0;
        two_parents += two ? 1 : 0;
        chains += vmrd::pick_layers(a).size() >= 3 ? 1 : 0;
      }
    }
    t0 = clock::now();
    vmrd::parallel_for(static_cast<std::size_t>(images), threads, [&](std::size_t k) {
      std::vector<unsigned char> buf;
      cv::imencode(".jpg", pictures[k], buf, {cv::IMWRITE_JPEG_QUALITY, 90});
    });
    jpeg_s.push_back(std::chrono::duration<double>(clock::now() - t0).count());
  }
  if (!sheet.empty()) {
    std::vector<cv::Mat> rows;
    for (int r = 0; r < 3; ++r) {
      std::vector<cv::Mat> row;
      for (int c = 0; c < 4; ++c) {
        const int k = std::min(images - 1, 4 * r + c);
        cv::Mat small;
        cv::resize(pictures[k], small, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
        row.push_back(small);
      }
      cv::Mat line;
      cv::hconcat(row, line);
      rows.push_back(line);
    }
    cv::Mat all;
    cv::vconcat(rows, all);
    if (!cv::imwrite(sheet, all)) {
      std::fprintf(stderr, "cannot write %s\n", sheet.c_str());
      return 1;
    }
  }
  const double synth = median(synth_s), jpeg = median(jpeg_s);
  std::printf("== vmrd_synth_bench: %d images at %dx%d, %u threads, median of %d ==\n", images,
              options.width, options.height, threads, repetitions);
  const auto share = [&](std::size_t n) { return 100.0 * static_cast<double>(n) / images; };
  std::printf(
      "objects per image %.2f; scenes drawn again per image: %.2f for the view, %.2f "
      "unsettled or an object off the table\n",
      static_cast<double>(objects) / images, static_cast<double>(redraws) / images,
      static_cast<double>(unsettled) / images);
  std::printf(
      "images with a relation %.1f%%, with a chain of three or more %.1f%%, with an object "
      "of two parents %.1f%%\n",
      share(with_relation), share(chains), share(two_parents));
  std::printf("images per object count:");
  for (const auto& [count, n] : per_count) std::printf(" %zu: %.1f%%", count, share(n));
  std::printf("\n");
  const double total = spent.settling + spent.relations + spent.rendering;
  std::printf(
      "time per image (one thread, first repetition): settling %.1f ms (%.0f%%), support "
      "test %.1f ms (%.0f%%), rendering and views %.1f ms (%.0f%%); %.0f physics steps\n",
      1000 * spent.settling / images, 100 * spent.settling / total, 1000 * spent.relations / images,
      100 * spent.relations / total, 1000 * spent.rendering / images, 100 * spent.rendering / total,
      static_cast<double>(spent.physics_steps) / images);
  std::printf("synth %.1f images/s (%.1f ms per image per thread); JPEG alone %.1f images/s\n",
              images / synth, 1000 * synth * threads / images, images / jpeg);
  std::printf("ratio synth / JPEG-encoding alone: %.2f x the time; target >= 10 images/s: %s\n",
              synth / jpeg, images / synth >= 10 ? "met" : "NOT met");
  return 0;
}

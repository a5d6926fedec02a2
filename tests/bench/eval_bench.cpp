// vmrn_eval_bench: what computing the published metrics costs (vmrn::evaluate), next to what
// reading its inputs costs (loading the ground truth of a split and parsing a predictions file),
// and the whole path of `vmrd eval --json`.
//
// Run it from a Release build:
//   cmake -S . -B build-release -G Ninja -DCMAKE_BUILD_TYPE=Release
//   cmake --build build-release --target vmrn_eval_bench
//   build-release/tests/bench/vmrn_eval_bench
//
// It writes random annotations (tests/support/random_annotation.hpp, seed = the image count; odd
// class names off, as evaluate refuses a class that is not in the class list) for 50,000 images
// into a new folder, a split file ImageSets/Main/bench.txt listing all of them, and
// random predictions for them (tests/support/random_predictions.hpp: jittered, missed, spurious
// and mislabelled detections, relations as labels and scores in both directions, gt_relations;
// seed = the image count + 1) in predictions.json; measures; prints Google Benchmark's table and
// then a summary; and removes the folder. With a warm page cache (every file is read once before
// anything is measured):
//   load            vmrd::load_dataset(root, split "bench") (its default thread count: one per
//                   core).
//   parse           vmrn::read_predictions(predictions.json) (one thread: the SAX reader).
//   metrics         vmrn::evaluate on the loaded dataset and predictions (default threads: one per
//                   core), every metric of the reference protocol (mAP, Obj. Rec., Obj. Prec.,
//                   Img., Rel.).
//   metrics_1thread the same with EvalOptions::threads = 1, for information.
//   whole           load + parse + evaluate + vmrn::format_metrics_json, as `vmrd eval --json`
//                   does (without the process start and the printing; freeing the dataset and
//                   the predictions is timed here, as the command does it too).
// Times are medians over the repetitions, of the work only (freeing the result is not timed,
// except in `whole`).
// The target, printed and never enforced: metrics <= 0.5 x (load + parse), i.e. the command is
// limited by reading its input; the summary also gives the share of the whole that load + parse
// take, and the ratio in CPU time (user + system, all threads), which another load on the machine
// disturbs less than the wall-clock ratio.
// Memory, for information: a child process is forked to run the whole path, and its peak RSS
// (ru_maxrss from wait4) is read; a child that exits right after the same fork gives the
// baseline.
//
// Options, besides Google Benchmark's own --benchmark_* flags:
//   --data-dir=DIR     create the scratch folder under DIR (default: $VMRD_BENCH_DIR, else the
//                      system temporary folder)
//   --images=N         images in the split (default 50000)
//   --repetitions=N    repetitions of each measurement (default 5), interleaved at random
//   --max-objects=N    objects per image are uniform in 1..N (default 6: mean 3.5, VMRD has ~3.4)
//   --keep             leave the scratch folder in place
// The exit status is non-zero only on errors (bad options, a file that cannot be written or
// read, a child that fails, a measurement that computed other metrics than the first one).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"
#include "support/random_annotation.hpp"
#include "support/random_predictions.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/types.hpp"
#include "vmrn/metrics/metrics.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kMB = 1e6;
constexpr double kTarget = 0.5;  // metrics / (load + parse)
constexpr const char* kSplit = "bench";

struct Options {
  fs::path data_dir;
  int images = 50000;
  int repetitions = 5;
  int max_objects = 6;
  bool keep = false;
};

// A median's wall-clock and CPU samples, in ms.
struct Samples {
  std::vector<double> wall, cpu;
};

struct Results {
  std::uintmax_t annotation_bytes = 0;
  std::uintmax_t predictions_bytes = 0;
  std::size_t objects = 0, detections = 0, relations = 0, gt_relations = 0;
  Samples load, parse, metrics, metrics1, whole;
  double peak_rss_mb = 0, baseline_rss_mb = 0;
  vmrn::Metrics reference;  // computed once before measuring; every measurement must agree
  bool wrong = false;       // a measurement saw other data or computed other metrics
};

using vmrd::bench::cpu_seconds;
using vmrd::bench::median;
using vmrd::bench::numbered;
using vmrd::bench::seconds_since;

template <typename Job>
double child_peak_rss_mb(Job&& job) {
  return vmrd::bench::child_peak_rss_mb("vmrn_eval_bench", std::forward<Job>(job));
}

bool parse_int_option(const char* text, int& out) {
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < 1 || v > 10'000'000) return false;
  out = static_cast<int>(v);
  return true;
}

// Parses the options left after benchmark::Initialize; false (with a message) on a bad one.
bool parse_options(int argc, char** argv, Options& opt) {
  if (const char* env = std::getenv("VMRD_BENCH_DIR"); env != nullptr && *env != '\0') {
    opt.data_dir = env;
  }
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* name) -> const char* {
      const std::size_t n = std::strlen(name);
      return arg.compare(0, n, name) == 0 ? argv[i] + n : nullptr;
    };
    auto int_option = [&](const char* v, const char* name, int& out) {
      if (parse_int_option(v, out)) return true;
      std::fprintf(stderr, "vmrn_eval_bench: bad %s: %s\n", name, v);
      return false;
    };
    if (const char* v = value("--data-dir=")) {
      opt.data_dir = v;
    } else if (const char* v = value("--images=")) {
      if (!int_option(v, "--images", opt.images)) return false;
    } else if (const char* v = value("--repetitions=")) {
      if (!int_option(v, "--repetitions", opt.repetitions)) return false;
    } else if (const char* v = value("--max-objects=")) {
      if (!int_option(v, "--max-objects", opt.max_objects)) return false;
    } else if (arg == "--keep") {
      opt.keep = true;
    } else {
      std::fprintf(stderr, "vmrn_eval_bench: unknown option %s (see the top of eval_bench.cpp)\n",
                   arg.c_str());
      return false;
    }
  }
  if (opt.data_dir.empty()) opt.data_dir = fs::temp_directory_path();
  return true;
}

// The scratch folder: created with mkdtemp, removed at the end unless kept.
class Scratch {
 public:
  Scratch(const fs::path& parent, bool keep) : keep_(keep) {
    fs::create_directories(parent);
    std::string tmpl = (parent / "vmrn-eval-bench-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) {
      throw std::runtime_error("cannot create a folder under " + parent.string() + ": " +
                               std::strerror(errno));
    }
    path_ = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    if (!keep_) fs::remove_all(path_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool keep_;
};

vmrd::Dataset load_split(const fs::path& root) {
  vmrd::LoadOptions options;
  options.split = kSplit;
  return vmrd::load_dataset(root, options);
}

vmrn::EvalOptions eval_options(const fs::path& predictions, unsigned threads) {
  vmrn::EvalOptions options;
  options.source = predictions.string();
  options.split = kSplit;
  options.threads = threads;
  return options;
}

// The whole path of `vmrd eval --json`: the metrics' JSON text.
std::string whole_path(const fs::path& root, const fs::path& predictions_file) {
  const vmrd::Dataset dataset = load_split(root);
  const vmrn::Predictions predictions = vmrn::read_predictions(predictions_file);
  const vmrn::Metrics metrics =
      vmrn::evaluate(dataset, predictions, eval_options(predictions_file, 0));
  return vmrn::format_metrics_json(metrics, 1);
}

// Reads every file of the dataset and the predictions once, so that the page cache is warm.
std::uintmax_t warm_page_cache(const fs::path& root, const vmrd::Dataset& dataset,
                               const fs::path& predictions_file) {
  std::uintmax_t bytes = 0;
  for (const std::string& id : dataset.ids) {
    bytes += vmrd::read_file(vmrd::annotation_path(root, id)).size();
  }
  bytes += vmrd::read_file(predictions_file).size();
  return bytes;
}

// "12.3 ms", or "n/a" when the measurement was filtered out.
std::string ms_text(const std::vector<double>& samples) {
  if (samples.empty()) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", median(samples));
  return buf;
}

void print_summary(const Options& opt, const Results& r) {
  std::printf(
      "\n== vmrn_eval_bench summary: median of %d repetitions, warm page cache; %d images, "
      "objects per image uniform in 1..%d; MB = 10^6 bytes ==\n",
      opt.repetitions, opt.images, opt.max_objects);
  const double n = opt.images;
  std::printf(
      "inputs: annotations %.1f MB (%.2f objects/image); predictions.json %.1f MB "
      "(%.2f detections, %.2f relations, %.2f gt_relations per image)\n",
      static_cast<double>(r.annotation_bytes) / kMB, static_cast<double>(r.objects) / n,
      static_cast<double>(r.predictions_bytes) / kMB, static_cast<double>(r.detections) / n,
      static_cast<double>(r.relations) / n, static_cast<double>(r.gt_relations) / n);
  std::printf(
      "load %s, parse %s, metrics %s (%u threads; 1 thread: %s), whole (load + parse + metrics + "
      "JSON) %s\n",
      ms_text(r.load.wall).c_str(), ms_text(r.parse.wall).c_str(), ms_text(r.metrics.wall).c_str(),
      std::max(1u, std::thread::hardware_concurrency()), ms_text(r.metrics1.wall).c_str(),
      ms_text(r.whole.wall).c_str());
  const bool timed = !r.load.wall.empty() && !r.parse.wall.empty() && !r.metrics.wall.empty();
  if (timed) {
    const double input = median(r.load.wall) + median(r.parse.wall);
    const double ratio = median(r.metrics.wall) / input;
    const double cpu_input = median(r.load.cpu) + median(r.parse.cpu);
    const double cpu_metrics = median(r.metrics.cpu);
    std::printf(
        "ratio metrics / (load + parse) %.2f (%.1f / %.1f ms; target <= %.1f: %s; in CPU time "
        "%.0f / %.0f ms = %.2f)\n",
        ratio, median(r.metrics.wall), input, kTarget, ratio <= kTarget ? "met" : "MISSED",
        cpu_metrics, cpu_input, cpu_input > 0 ? cpu_metrics / cpu_input : 0.0);
    if (!r.whole.wall.empty()) {
      const double whole = median(r.whole.wall);
      std::printf(
          "load + parse take %.0f%% of the whole (%.1f of %.1f ms; the rest, metrics, JSON and "
          "freeing, %.0f%%: a difference of medians)\n",
          100.0 * input / whole, input, whole, 100.0 * (whole - input) / whole);
    }
  } else {
    std::printf("ratio metrics / (load + parse): n/a (not measured)\n");
  }
  std::printf("peak RSS of the whole path %.1f MB (baseline child %.1f MB), for information\n",
              r.peak_rss_mb, r.baseline_rss_mb);
}

int run(int argc, char** argv) {
  // Repetitions of the different measurements are interleaved at random, so that a change in
  // the machine's load while it runs does not fall on one measurement only (a flag given on the
  // command line still wins: it comes later).
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  std::vector<char*> args{argv[0], interleave.data()};
  args.insert(args.end(), argv + 1, argv + argc);
  args.push_back(nullptr);
  argc = static_cast<int>(args.size()) - 1;
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  Options opt;
  if (!parse_options(argc, argv, opt)) return 2;

  Scratch scratch(opt.data_dir, opt.keep);
  vmrd::testing::RandomOptions random;
  random.min_objects = 1;
  random.max_objects = opt.max_objects;
  // Every object's class must be in the class list for evaluate (odd names add ones that are not).
  random.odd_names = false;
  std::printf(
      "vmrn_eval_bench: data in %s%s; RandomOptions min_objects=%d max_objects=%d "
      "(decimals and extras on, odd names off); default RandomPredictionOptions; %u hardware "
      "threads\n",
      scratch.path().c_str(), opt.keep ? " (kept)" : " (removed at the end)", random.min_objects,
      random.max_objects, std::thread::hardware_concurrency());

  // The inputs: annotations, the split, the predictions. Generated in a child process, so that
  // this one stays small for the memory measurement (its children start as copies of it).
  Results r;
  const fs::path root = scratch.path() / numbered("n", opt.images);
  const fs::path predictions_file = root / "predictions.json";
  child_peak_rss_mb([&] {
    const auto start = std::chrono::steady_clock::now();
    const auto seed = static_cast<std::uint64_t>(opt.images);
    const std::vector<std::string> ids =
        vmrd::testing::write_random_dataset(root, opt.images, seed, random);
    vmrd::write_image_set(vmrd::image_set_path(root, kSplit), ids);
    const vmrd::Dataset dataset = load_split(root);
    vmrn::write_predictions(predictions_file,
                            vmrd::testing::random_predictions(dataset.ids, dataset.annotations,
                                                              dataset.classes, seed + 1));
    std::printf("generated %d annotations (seed %d) and their predictions (seed %d) in %.1f s\n",
                opt.images, opt.images, opt.images + 1, seconds_since(start));
  });

  // Memory first, while this process is small (the children start as copies of it).
  r.baseline_rss_mb = child_peak_rss_mb([] {});
  r.peak_rss_mb = child_peak_rss_mb([&] {
    const std::string json = whole_path(root, predictions_file);
    benchmark::DoNotOptimize(json.data());
  });

  // The inputs the metrics measurements work on, and the metrics every measurement must give.
  const vmrd::Dataset dataset = load_split(root);
  const vmrn::Predictions predictions = vmrn::read_predictions(predictions_file);
  r.reference = vmrn::evaluate(dataset, predictions, eval_options(predictions_file, 0));
  const std::string reference_json = vmrn::format_metrics_json(r.reference, 1);
  if (vmrn::evaluate(dataset, predictions, eval_options(predictions_file, 1)) != r.reference) {
    throw std::runtime_error("evaluate on 1 thread gives other metrics than on several");
  }
  for (const std::string& id : dataset.ids) {
    r.annotation_bytes += fs::file_size(vmrd::annotation_path(root, id));
  }
  r.predictions_bytes = fs::file_size(predictions_file);
  for (const vmrd::Annotation& a : dataset.annotations) r.objects += a.objects.size();
  for (const vmrn::ImagePredictions& image : predictions.images) {
    r.detections += image.detections.size();
    r.relations += image.relations.size();
    r.gt_relations += image.gt_relations ? image.gt_relations->size() : 0;
  }
  std::printf("annotations: %ju bytes (%.1f MB); predictions.json: %ju bytes (%.1f MB)\n",
              r.annotation_bytes, static_cast<double>(r.annotation_bytes) / kMB,
              r.predictions_bytes, static_cast<double>(r.predictions_bytes) / kMB);
  if (dataset.ids.size() != static_cast<std::size_t>(opt.images) ||
      predictions.images.size() != dataset.ids.size() ||
      warm_page_cache(root, dataset, predictions_file) !=
          r.annotation_bytes + r.predictions_bytes) {
    throw std::runtime_error("the files changed while measuring");
  }

  Results* res = &r;
  const vmrd::Dataset* gt = &dataset;
  const vmrn::Predictions* pred = &predictions;
  const auto images = static_cast<std::size_t>(opt.images);
  auto finish = [&opt](benchmark::internal::Benchmark* b) {
    b->UseManualTime()
        ->Iterations(1)
        ->Repetitions(opt.repetitions)
        ->DisplayAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond);
  };
  // Times `work` into `samples`; then `check` says whether its result is the expected one (the
  // check and freeing the result are not timed).
  auto timed = [res](benchmark::State& state, Samples& samples, auto&& work, auto&& check) {
    for (auto _ : state) {
      const double cpu = cpu_seconds();
      const auto start = std::chrono::steady_clock::now();
      const auto result = work();
      const double s = seconds_since(start);
      state.SetIterationTime(s);
      samples.wall.push_back(s * 1e3);
      samples.cpu.push_back((cpu_seconds() - cpu) * 1e3);
      if (!check(result)) {
        res->wrong = true;
        state.SkipWithError("the result differs from the one computed before measuring");
      }
    }
  };
  finish(benchmark::RegisterBenchmark(
      numbered("load/", opt.images).c_str(), [=, &root](benchmark::State& state) {
        timed(
            state, res->load, [&] { return load_split(root); },
            [&](const vmrd::Dataset& loaded) {
              return loaded.annotations.size() == images && loaded.ids == gt->ids;
            });
        state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(res->annotation_bytes));
      }));
  finish(benchmark::RegisterBenchmark(
      numbered("parse/", opt.images).c_str(), [=, &predictions_file](benchmark::State& state) {
        timed(
            state, res->parse, [&] { return vmrn::read_predictions(predictions_file); },
            [&](const vmrn::Predictions& parsed) {
              return parsed.images.size() == pred->images.size();
            });
        state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(res->predictions_bytes));
      }));
  for (unsigned threads : {0u, 1u}) {
    Samples* samples = threads == 0 ? &res->metrics : &res->metrics1;
    finish(benchmark::RegisterBenchmark(
        numbered(threads == 0 ? "metrics/" : "metrics_1thread/", opt.images).c_str(),
        [=, &predictions_file](benchmark::State& state) {
          const vmrn::EvalOptions options = eval_options(predictions_file, threads);
          timed(
              state, *samples, [&] { return vmrn::evaluate(*gt, *pred, options); },
              [&](const vmrn::Metrics& m) { return m == res->reference; });
        }));
  }
  finish(benchmark::RegisterBenchmark(
      numbered("whole/", opt.images).c_str(),
      [=, &root, &predictions_file, &reference_json](benchmark::State& state) {
        timed(
            state, res->whole, [&] { return whole_path(root, predictions_file); },
            [&](const std::string& json) { return json == reference_json; });
      }));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_summary(opt, r);
  if (r.wrong) {
    std::fprintf(stderr,
                 "vmrn_eval_bench: a measurement read other data than was generated or computed "
                 "other metrics\n");
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmrn_eval_bench: %s\n", e.what());
    return 1;
  }
}

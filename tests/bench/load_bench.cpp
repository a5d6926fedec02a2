// vmrd_load_bench: what loading a dataset into the data model costs, next to what merely reading
// its files costs, and how much memory loading takes.
//
// Run it from a Release build:
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
//   cmake --build build --target vmrd_load_bench
//   build/tests/bench/vmrd_load_bench
//
// It writes random annotations (tests/support/random_annotation.hpp, fixed seeds) for 5,185 and
// 50,000 images into a new folder, measures, prints Google Benchmark's table and then a summary
// per size, and removes the folder. For each size, with a warm page cache (every file is read once
// before anything is measured):
//   load+graphs   vmrd::load_dataset (its default thread count: one per core) and then
//                 vmrd::build_relation_graphs (one per core) for every annotation, graphs kept
//                 until the end.
//   bytes         the same files listed the same way (vmrd::list_annotation_ids) and read with
//                 vmrd::read_file, on as many threads as load_dataset uses, in the same chunks.
//   bytes_1thread the same on one thread, for information.
// Times are medians over the repetitions, of the work only (freeing the result is not timed).
// The summary also gives the ratio in CPU time (user + system, all threads), which another load
// on the machine disturbs less than the wall-clock ratio the target is about.
// Memory: a child process is forked to load the dataset and build the graphs, and its peak RSS
// (ru_maxrss from wait4) is read; a child that exits right after the same fork gives the
// baseline. Targets, printed and never enforced: load/bytes <= 1.5 and
// peak RSS <= 3 x (annotation bytes) + 50 MB (MB = 10^6 bytes here).
//
// Options, besides Google Benchmark's own --benchmark_* flags:
//   --data-dir=DIR     create the scratch folder under DIR (default: $VMRD_BENCH_DIR, else the
//                      system temporary folder)
//   --sizes=N[,N...]   annotation counts (default 5185,50000)
//   --repetitions=N    repetitions of each measurement (default 7), interleaved at random
//   --max-objects=N    objects per image are uniform in 1..N (default 6: mean 3.5, VMRD has ~3.4)
//   --keep             leave the scratch folder in place
// The exit status is non-zero only on errors (bad options, a file that cannot be written or
// read, a child that fails).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"
#include "support/random_annotation.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/types.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kMB = 1e6;
constexpr std::size_t kChunk = 16;  // as load_dataset hands out work

struct Options {
  fs::path data_dir;
  std::vector<int> sizes = {5185, 50000};
  int repetitions = 7;
  int max_objects = 6;
  bool keep = false;
};

// What one dataset size measured.
struct SizeResult {
  int files = 0;
  std::uintmax_t bytes = 0;
  std::size_t objects = 0;
  unsigned threads = 0;
  std::vector<double> load_ms, bytes_ms, bytes1_ms;
  std::vector<double> load_cpu_ms, bytes_cpu_ms;  // CPU time of the process (all threads)
  double peak_rss_mb = 0, baseline_rss_mb = 0;
  bool wrong = false;  // a measurement saw other data than was generated
};

// The thread count load_dataset picks with LoadOptions::threads == 0.
unsigned load_threads(std::size_t total) {
  unsigned threads = std::thread::hardware_concurrency();
  return std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(total / 64 + 1)));
}

struct Loaded {
  vmrd::Dataset dataset;
  std::vector<vmrd::RelationGraph> graphs;
};

Loaded load_with_graphs(const fs::path& root) {
  Loaded loaded;
  loaded.dataset = vmrd::load_dataset(root);
  loaded.graphs = vmrd::build_relation_graphs(loaded.dataset.annotations);
  return loaded;
}

// Reads every Annotations/*.xml (listed as load_dataset lists them) on `threads` threads; returns
// the number of bytes read.
std::uintmax_t read_all_bytes(const fs::path& root, unsigned threads) {
  const std::vector<std::string> ids = vmrd::list_annotation_ids(root);
  std::atomic<std::size_t> next{0};
  std::atomic<std::uintmax_t> bytes{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto work = [&] {
    std::uintmax_t mine = 0;
    try {
      for (;;) {
        const std::size_t begin = next.fetch_add(kChunk);
        if (begin >= ids.size()) break;
        const std::size_t end = std::min(ids.size(), begin + kChunk);
        for (std::size_t k = begin; k < end; ++k) {
          mine += vmrd::read_file(vmrd::annotation_path(root, ids[k])).size();
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
    bytes += mine;
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return bytes.load();
}

using vmrd::bench::cpu_seconds;
using vmrd::bench::median;
using vmrd::bench::numbered;
using vmrd::bench::seconds_since;

template <typename Job>
double child_peak_rss_mb(Job&& job) {
  return vmrd::bench::child_peak_rss_mb("vmrd_load_bench", std::forward<Job>(job));
}

std::uintmax_t annotation_bytes(const fs::path& root, int& files) {
  std::uintmax_t total = 0;
  files = 0;
  for (const std::string& id : vmrd::list_annotation_ids(root)) {
    total += fs::file_size(vmrd::annotation_path(root, id));
    ++files;
  }
  return total;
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
    if (const char* v = value("--data-dir=")) {
      opt.data_dir = v;
    } else if (const char* v = value("--sizes=")) {
      opt.sizes.clear();
      std::string list = v;
      std::size_t start = 0;
      while (start <= list.size()) {
        std::size_t comma = list.find(',', start);
        if (comma == std::string::npos) comma = list.size();
        int n = 0;
        if (!parse_int_option(list.substr(start, comma - start).c_str(), n)) {
          std::fprintf(stderr, "vmrd_load_bench: bad --sizes: %s\n", v);
          return false;
        }
        opt.sizes.push_back(n);
        start = comma + 1;
      }
    } else if (const char* v = value("--repetitions=")) {
      if (!parse_int_option(v, opt.repetitions)) {
        std::fprintf(stderr, "vmrd_load_bench: bad --repetitions: %s\n", v);
        return false;
      }
    } else if (const char* v = value("--max-objects=")) {
      if (!parse_int_option(v, opt.max_objects)) {
        std::fprintf(stderr, "vmrd_load_bench: bad --max-objects: %s\n", v);
        return false;
      }
    } else if (arg == "--keep") {
      opt.keep = true;
    } else {
      std::fprintf(stderr, "vmrd_load_bench: unknown option %s (see the top of load_bench.cpp)\n",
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
    std::string tmpl = (parent / "vmrd-load-bench-XXXXXX").string();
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

// "12.3 ms", or "n/a" when the measurement was filtered out.
std::string ms_text(const std::vector<double>& samples) {
  if (samples.empty()) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", median(samples));
  return buf;
}

void print_summary(const Options& opt, const std::map<int, SizeResult>& results) {
  std::printf(
      "\n== vmrd_load_bench summary: median of %d repetitions, warm page cache; "
      "objects per image uniform in 1..%d; MB = 10^6 bytes ==\n",
      opt.repetitions, opt.max_objects);
  for (const auto& [size, r] : results) {
    const bool timed = !r.load_ms.empty() && !r.bytes_ms.empty();
    const double ratio = timed ? median(r.load_ms) / median(r.bytes_ms) : 0;
    const double limit = 3.0 * static_cast<double>(r.bytes) / kMB + 50.0;
    const double mem_ratio = r.peak_rss_mb / limit;
    char objects_text[32] = "n/a";
    if (!r.load_ms.empty() && r.files > 0) {
      std::snprintf(objects_text, sizeof objects_text, "%.2f",
                    static_cast<double>(r.objects) / r.files);
    }
    char ratio_text[160] = "n/a (not measured)";
    if (timed) {
      const double cpu_load = median(r.load_cpu_ms), cpu_bytes = median(r.bytes_cpu_ms);
      std::snprintf(ratio_text, sizeof ratio_text,
                    "%.2f (target <= 1.5: %s; in CPU time %.0f / %.0f ms = %.2f)", ratio,
                    ratio <= 1.5 ? "met" : "MISSED", cpu_load, cpu_bytes,
                    cpu_bytes > 0 ? cpu_load / cpu_bytes : 0.0);
    }
    std::printf(
        "size %d: files %d, total bytes %ju (%.1f MB, %s objects/image), load+graphs %s, "
        "bytes-only %s (%u threads; 1 thread: %s), ratio load/bytes %s, peak RSS %.1f MB "
        "(baseline child %.1f MB), limit %.1f MB, ratio peak/limit %.2f (target <= 1: %s)\n",
        size, r.files, r.bytes, static_cast<double>(r.bytes) / kMB, objects_text,
        ms_text(r.load_ms).c_str(), ms_text(r.bytes_ms).c_str(), r.threads,
        ms_text(r.bytes1_ms).c_str(), ratio_text, r.peak_rss_mb, r.baseline_rss_mb, limit,
        mem_ratio, mem_ratio <= 1 ? "met" : "MISSED");
  }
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
  std::printf(
      "vmrd_load_bench: data in %s%s; RandomOptions min_objects=%d max_objects=%d "
      "(decimals, extras and odd names on); %u hardware threads\n",
      scratch.path().c_str(), opt.keep ? " (kept)" : " (removed at the end)", random.min_objects,
      random.max_objects, std::thread::hardware_concurrency());

  std::map<int, SizeResult> results;
  std::map<int, fs::path> roots;
  for (int size : opt.sizes) {
    if (results.count(size)) continue;
    const fs::path root = scratch.path() / numbered("n", size);
    const auto start = std::chrono::steady_clock::now();
    vmrd::testing::write_random_dataset(root, size, /*seed=*/static_cast<std::uint64_t>(size),
                                        random);
    SizeResult& r = results[size];
    r.bytes = annotation_bytes(root, r.files);
    r.threads = load_threads(static_cast<std::size_t>(r.files));
    roots[size] = root;
    std::printf("generated %d annotations (seed %d, %ju bytes) in %.1f s\n", size, size, r.bytes,
                seconds_since(start));
  }

  // Memory first, while this process is small (the children start as copies of it).
  for (auto& [size, r] : results) {
    const fs::path root = roots[size];
    r.baseline_rss_mb = child_peak_rss_mb([] {});
    r.peak_rss_mb = child_peak_rss_mb([&root] {
      Loaded loaded = load_with_graphs(root);
      benchmark::DoNotOptimize(loaded.graphs.data());
    });
  }

  // Warm the page cache, then measure.
  for (auto& [size, r] : results) {
    if (read_all_bytes(roots[size], r.threads) != r.bytes) {
      throw std::runtime_error("the files changed while measuring");
    }
  }
  for (auto& [size, r] : results) {
    const fs::path root = roots[size];
    SizeResult* res = &r;
    const int64_t bytes = static_cast<int64_t>(r.bytes);
    auto finish = [](benchmark::internal::Benchmark* b, int reps) {
      b->UseManualTime()->Iterations(1)->Repetitions(reps)->DisplayAggregatesOnly(true)->Unit(
          benchmark::kMillisecond);
    };
    finish(benchmark::RegisterBenchmark(
               numbered("load+graphs/", size).c_str(),
               [root, res, bytes](benchmark::State& state) {
                 for (auto _ : state) {
                   const double cpu = cpu_seconds();
                   const auto start = std::chrono::steady_clock::now();
                   Loaded loaded = load_with_graphs(root);
                   const double s = seconds_since(start);
                   state.SetIterationTime(s);
                   res->load_ms.push_back(s * 1e3);
                   res->load_cpu_ms.push_back((cpu_seconds() - cpu) * 1e3);
                   res->objects = 0;
                   for (const vmrd::Annotation& a : loaded.dataset.annotations) {
                     res->objects += a.objects.size();
                   }
                   if (loaded.graphs.size() != static_cast<std::size_t>(res->files)) {
                     res->wrong = true;
                     state.SkipWithError("loaded a different number of annotations");
                   }
                   benchmark::DoNotOptimize(loaded.graphs.data());
                 }
                 state.SetBytesProcessed(state.iterations() * bytes);
               }),
           opt.repetitions);
    for (unsigned threads : {r.threads, 1u}) {
      std::vector<double>* samples = threads == 1 && r.threads != 1 ? &r.bytes1_ms : &r.bytes_ms;
      std::string name = numbered(threads == r.threads ? "bytes/" : "bytes_1thread/", size);
      if (threads == r.threads) name += numbered("/threads:", threads);
      finish(benchmark::RegisterBenchmark(
                 name.c_str(),
                 [root, res, bytes, threads, samples](benchmark::State& state) {
                   for (auto _ : state) {
                     const double cpu = cpu_seconds();
                     const auto start = std::chrono::steady_clock::now();
                     const std::uintmax_t got = read_all_bytes(root, threads);
                     const double s = seconds_since(start);
                     state.SetIterationTime(s);
                     samples->push_back(s * 1e3);
                     if (samples == &res->bytes_ms) {
                       res->bytes_cpu_ms.push_back((cpu_seconds() - cpu) * 1e3);
                     }
                     if (got != res->bytes) {
                       res->wrong = true;
                       state.SkipWithError("read a different number of bytes");
                     }
                   }
                   state.SetBytesProcessed(state.iterations() * bytes);
                 }),
             opt.repetitions);
      if (r.threads == 1) break;  // the single-threaded figure is the same measurement
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (auto& [size, r] : results) {
    if (r.threads == 1) r.bytes1_ms = r.bytes_ms;
  }
  print_summary(opt, results);
  for (const auto& [size, r] : results) {
    if (r.wrong) {
      std::fprintf(stderr,
                   "vmrd_load_bench: size %d: a measurement read other data than was "
                   "generated\n",
                   size);
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmrd_load_bench: %s\n", e.what());
    return 1;
  }
}

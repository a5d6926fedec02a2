// vmrd_tensors_bench: the time and peak memory of vmrd::export_tensors (vmrd export-tensors) on
// a large generated dataset, to show that memory does not grow with the number of images.
//
// Run it from a Release build:
//   cmake --build build --target vmrd_tensors_bench
//   build/tests/bench/vmrd_tensors_bench [--images=20000] [--size=300] [--compress]
//
// It writes random annotations and grasps (tests/support/random_annotation.hpp, fixed seeds) for
// the images asked for, and one 640x480 JPEG (a smooth picture with noise, encoded once)
// hard-linked as every JPEGImages/<id>.jpg, into a new folder under --data-dir (default:
// $VMRD_BENCH_DIR, else the system temporary folder). A forked child exports every image to
// tensors.h5 in that folder; its wall-clock time and peak RSS (ru_maxrss from wait4) are printed,
// with the peak RSS of a child that exits right after the same fork as the baseline. Target,
// printed and never enforced: peak RSS under 300 MB (MB = 10^6 bytes) whatever the number of
// images. The folder is removed at the end unless --keep. The exit status is non-zero only on
// errors.
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/random_annotation.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrd/xml_io.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kMB = 1e6;

struct Options {
  fs::path data_dir;
  int images = 20000;
  int size = 300;
  bool compress = false;
  bool keep = false;
};

Options parse(int argc, char** argv) {
  Options o;
  if (const char* env = std::getenv("VMRD_BENCH_DIR")) o.data_dir = env;
  if (o.data_dir.empty()) o.data_dir = fs::temp_directory_path();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* prefix) -> const char* {
      const std::size_t n = std::strlen(prefix);
      return a.compare(0, n, prefix) == 0 ? argv[i] + n : nullptr;
    };
    if (const char* v = value("--images=")) {
      o.images = std::atoi(v);
    } else if (const char* v2 = value("--size=")) {
      o.size = std::atoi(v2);
    } else if (const char* v3 = value("--data-dir=")) {
      o.data_dir = v3;
    } else if (a == "--compress") {
      o.compress = true;
    } else if (a == "--keep") {
      o.keep = true;
    } else {
      throw std::invalid_argument("unknown option " + a);
    }
  }
  if (o.images < 1 || o.size < 1) throw std::invalid_argument("--images and --size must be >= 1");
  return o;
}

// Forks a child that runs `job` (or nothing) and exits; returns the child's peak RSS in MB and
// sets `seconds` to its wall-clock time.
template <typename Job>
double child_peak_rss_mb(Job&& job, double& seconds) {
  std::fflush(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    int code = 0;
    try {
      job();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vmrd_tensors_bench: child: %s\n", e.what());
      code = 2;
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("wait4: ") + std::strerror(errno));
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("the child measuring memory failed");
  }
  return static_cast<double>(usage.ru_maxrss) * 1024.0 / kMB;  // ru_maxrss is in KiB
}

void make_dataset(const fs::path& root, int images) {
  vmrd::testing::RandomOptions options;
  options.min_objects = 1;
  options.max_objects = 6;
  const std::vector<std::string> ids =
      vmrd::testing::write_random_dataset(root, images, 1, options);
  // One picture, encoded once: a gradient with noise, so that decoding it costs what a photo does.
  cv::Mat picture(480, 640, CV_8UC3);
  std::mt19937 rng(3);
  for (int y = 0; y < picture.rows; ++y) {
    for (int x = 0; x < picture.cols; ++x) {
      const int n = static_cast<int>(rng() % 32);
      picture.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(x * 200 / 640 + n), static_cast<uchar>(y * 200 / 480 + n),
                    static_cast<uchar>(128 + n));
    }
  }
  std::vector<uchar> jpeg;
  cv::imencode(".jpg", picture, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
  const fs::path master = root / "picture.jpg";
  vmrd::write_file_atomic(master, std::string(jpeg.begin(), jpeg.end()), false);
  fs::create_directories(root / "JPEGImages");
  fs::create_directories(root / "Grasps");
  std::mt19937_64 grng(5);
  for (const std::string& id : ids) {
    fs::create_hard_link(master, vmrd::image_path(root, id));
    const vmrd::Annotation a = vmrd::read_annotation(vmrd::annotation_path(root, id));
    vmrd::write_grasps(vmrd::grasp_path(root, id), vmrd::testing::random_grasps(grng, a), false);
  }
  std::printf("dataset: %d images, one %zu-byte 640x480 JPEG hard-linked for each\n", images,
              jpeg.size());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const fs::path root = o.data_dir / ("vmrd_tensors_bench." + std::to_string(::getpid()));
    fs::create_directories(root);
    make_dataset(root, o.images);
    vmrd::sync_folder(root);
    const fs::path out = root / "tensors.h5";
    double baseline_s = 0, seconds = 0;
    const double baseline = child_peak_rss_mb([] {}, baseline_s);
    const double peak = child_peak_rss_mb(
        [&] {
          vmrd::TensorExportOptions options;
          options.size = o.size;
          options.compress = o.compress;
          vmrd::export_tensors(root, out, options);
        },
        seconds);
    const double bytes = static_cast<double>(fs::file_size(out));
    // Read back, as a check that the file is whole.
    vmrd::TensorFile file(out);
    if (file.size() != static_cast<std::size_t>(o.images)) {
      throw std::runtime_error("the file has " + std::to_string(file.size()) + " images");
    }
    (void)file.batch(file.size() - 8, 8);
    std::printf(
        "export_tensors: %d images at %dx%d%s in %.1f s (%.0f images/s), file %.1f MB\n"
        "peak RSS %.1f MB (baseline after fork %.1f MB); target < 300 MB: %s\n",
        o.images, o.size, o.size, o.compress ? ", compressed" : "", seconds, o.images / seconds,
        bytes / kMB, peak, baseline, peak < 300 ? "met" : "NOT met");
    if (!o.keep) fs::remove_all(root);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmrd_tensors_bench: %s\n", e.what());
    return 1;
  }
}

// vmrd_annotator_bench: how long the annotator takes to show the first image of a large folder,
// and to redraw an image with many boxes and relations.
//
// Run it from a Release build:
//   cmake --build build --target vmrd_annotator_bench
//   build/tests/bench/vmrd_annotator_bench [--images=10000] [--repetitions=15] [--keep]
//
// It writes a folder under --data-dir (default: $VMRD_BENCH_DIR, else the system temporary
// folder): random annotations (tests/support/random_annotation.hpp, fixed seed) for --images
// images, and one 640x480 JPEG (a smooth picture with noise, encoded once) hard-linked as every
// JPEGImages/<id>.jpg, so that each image costs a real decode. Then, with a warm page cache:
//   open           Session construction on the folder + annotation() + cv::imread of
//                  image_file() + Canvas::set_image + Canvas::draw: the first image drawn.
//                  Baseline: listing Annotations/ and JPEGImages/ and sorting the names.
//   redraw         Canvas::draw of a 1280x960 image with 20 boxes, their labels, pick numbers
//                  and 19 relations (arrows), one box selected. Baseline: copying the scaled
//                  image into the canvas (what any redraw must do).
//   redraw+help    the same with the help overlay shown.
// Each is the median of --repetitions runs (the redraws: of 200 draws per run). Targets, printed
// and never enforced: open <= 1 s, redraw <= 16 ms. The folder is removed at the end unless
// --keep. The exit status is non-zero only on errors.
#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "support/random_annotation.hpp"
#include "vmrd/annotator/canvas.hpp"
#include "vmrd/annotator/session.hpp"
#include "vmrd/classes.hpp"

namespace fs = std::filesystem;
using vmrd::bench::median;
using vmrd::bench::seconds_since;

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  fs::path data_dir;
  int images = 10000;
  int repetitions = 15;
  bool keep = false;
};

Options parse(int argc, char** argv) {
  Options o;
  if (const char* env = std::getenv("VMRD_BENCH_DIR")) o.data_dir = env;
  if (o.data_dir.empty()) o.data_dir = fs::temp_directory_path();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      const std::size_t n = std::strlen(name);
      return a.compare(0, n, name) == 0 ? a.c_str() + n : nullptr;
    };
    if (const char* v = value("--data-dir=")) {
      o.data_dir = v;
    } else if (const char* v = value("--images=")) {
      o.images = std::max(1, std::atoi(v));
    } else if (const char* v = value("--repetitions=")) {
      o.repetitions = std::max(1, std::atoi(v));
    } else if (a == "--keep") {
      o.keep = true;
    } else {
      throw std::invalid_argument("unknown option " + a +
                                  " (usage: vmrd_annotator_bench [--data-dir=DIR] [--images=N] "
                                  "[--repetitions=N] [--keep])");
    }
  }
  return o;
}

// A smooth picture with some noise: JPEG-encodes and decodes like a photograph more than a flat
// colour does.
cv::Mat picture(int width, int height, unsigned seed) {
  cv::Mat small(height / 16, width / 16, CV_8UC3);
  cv::randu(small, cv::Scalar::all(40), cv::Scalar::all(220));
  cv::Mat image;
  cv::resize(small, image, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
  cv::Mat noise(height, width, CV_8UC3);
  cv::theRNG().state = seed;
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(12));
  image += noise;
  return image;
}

void make_dataset(const fs::path& root, int images) {
  vmrd::testing::RandomOptions options;
  options.max_objects = 6;
  vmrd::testing::write_random_dataset(root, images, 7, options);
  fs::create_directories(root / "JPEGImages");
  std::vector<uchar> jpeg;
  cv::imencode(".jpg", picture(640, 480, 3), jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
  const fs::path first = root / "JPEGImages" / "00001.jpg";
  {
    std::FILE* f = std::fopen(first.c_str(), "wb");
    if (!f || std::fwrite(jpeg.data(), 1, jpeg.size(), f) != jpeg.size() || std::fclose(f) != 0) {
      throw std::runtime_error("cannot write " + first.string());
    }
  }
  for (const auto& entry : fs::directory_iterator(root / "Annotations")) {
    const fs::path jpg = root / "JPEGImages" / (entry.path().stem().string() + ".jpg");
    if (jpg != first) fs::create_hard_link(first, jpg);
  }
}

// Everything the window does before the first image is on the screen, bar the window itself.
double open_and_draw(const fs::path& root, cv::Mat& out) {
  const auto start = Clock::now();
  vmrd::annotator::Session session(root);
  const vmrd::Annotation& annotation = session.annotation();
  const cv::Mat image = cv::imread(session.image_file().string(), cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error("cannot read " + session.image_file().string());
  vmrd::annotator::Canvas canvas;
  canvas.set_image(image);
  vmrd::annotator::CanvasState state;
  state.count = session.size();
  state.id = session.current_id();
  canvas.draw(annotation, session.classes(), state, out);
  const double s = seconds_since(start);
  session.close(true);
  return s;
}

double list_folder(const fs::path& root) {
  const auto start = Clock::now();
  std::vector<std::string> names;
  for (const char* sub : {"Annotations", "JPEGImages"}) {
    for (const auto& entry : fs::directory_iterator(root / sub)) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  const double s = seconds_since(start);
  if (names.empty()) throw std::runtime_error("empty folder");
  return s;
}

// 20 objects with VMRD class names and a relation tree, on a 1280x960 image.
vmrd::Annotation busy_scene() {
  std::mt19937_64 rng(11);
  vmrd::testing::RandomOptions options;
  options.min_objects = options.max_objects = 20;
  options.width = 1280;
  options.height = 960;
  options.odd_names = false;
  options.extras = false;
  vmrd::Annotation a;
  // A scene with plenty of relations (the generator draws the tree at random).
  for (int tries = 0; tries < 50; ++tries) {
    vmrd::Annotation candidate = vmrd::testing::random_annotation(rng, options);
    std::size_t relations = 0;
    for (const vmrd::Object& o : candidate.objects) relations += o.parents.size();
    if (a.objects.empty() || relations >= 15) a = std::move(candidate);
    if (relations >= 15) break;
  }
  const auto& classes = vmrd::vmrd_classes();
  for (std::size_t k = 0; k < a.objects.size(); ++k)
    a.objects[k].name = classes[k % classes.size()];
  return a;
}

double per_draw_ms(int draws, const std::function<void()>& draw) {
  const auto start = Clock::now();
  for (int k = 0; k < draws; ++k) draw();
  return seconds_since(start) * 1000 / draws;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const fs::path root = o.data_dir / ("vmrd_annotator_bench." + std::to_string(::getpid()));
    fs::create_directories(root);
    std::printf("writing %d annotations and images to %s ...\n", o.images, root.c_str());
    std::fflush(stdout);
    make_dataset(root, o.images);

    // Open to the first image drawn.
    cv::Mat out;
    (void)open_and_draw(root, out);  // warm the page cache
    (void)list_folder(root);
    std::vector<double> open_s, list_s;
    for (int r = 0; r < o.repetitions; ++r) {
      open_s.push_back(open_and_draw(root, out));
      list_s.push_back(list_folder(root));
    }
    const double open = median(open_s), list = median(list_s);

    // Redraw.
    const vmrd::Annotation scene = busy_scene();
    std::size_t relations = 0;
    for (const vmrd::Object& obj : scene.objects) relations += obj.parents.size();
    vmrd::annotator::Canvas canvas;
    canvas.set_image(picture(1280, 960, 5));
    vmrd::annotator::CanvasState state;
    state.selected = scene.objects[3].index;
    state.count = 1;
    state.id = "00001";
    state.mode = "select";
    state.message = "added 21 cup";
    const auto& classes = vmrd::vmrd_classes();
    const cv::Rect image_area(0, 0, canvas.viewport().width, canvas.viewport().height);
    out.create(canvas.size(), CV_8UC3);
    std::vector<double> draw_ms, help_ms, copy_ms;
    constexpr int kDraws = 200;
    for (int r = 0; r < o.repetitions; ++r) {
      state.show_help = false;
      draw_ms.push_back(per_draw_ms(kDraws, [&] { canvas.draw(scene, classes, state, out); }));
      state.show_help = true;
      help_ms.push_back(per_draw_ms(kDraws, [&] { canvas.draw(scene, classes, state, out); }));
      copy_ms.push_back(
          per_draw_ms(kDraws, [&] { canvas.scaled_image().copyTo(out(image_area)); }));
    }
    const double draw = median(draw_ms), help = median(help_ms), copy = median(copy_ms);

    std::printf(
        "open %d images to the first image drawn: %.1f ms (listing the folder: %.1f ms, ratio "
        "%.1f); target <= 1000 ms: %s\n",
        o.images, open * 1000, list * 1000, open / list, open <= 1.0 ? "met" : "NOT met");
    std::printf(
        "redraw 1280x960, %zu boxes, %zu relations: %.2f ms (copying the image: %.2f ms, ratio "
        "%.1f); with the help overlay: %.2f ms; target <= 16 ms: %s\n",
        scene.objects.size(), relations, draw, copy, draw / copy, help,
        std::max(draw, help) <= 16 ? "met" : "NOT met");
    if (!o.keep) fs::remove_all(root);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmrd_annotator_bench: %s\n", e.what());
    return 1;
  }
}

// vmrd_render_bench: what shadows cost the software renderer. Scenes of the builtin models
// (vmrd::SceneComposer, 15 objects by default, on a textured table), seen as `vmrd synth` sees
// them (from about 0.6 m, 30 degrees from the vertical, 640x480), each drawn with
//   plain   the key light without shadows,
//   shadow  the key light casting shadows (one shadow map: what `vmrd synth` draws),
//   both    the key and a fill light, both casting shadows (two shadow maps),
// on one thread, interleaved: per scene the best of the repetitions in processor time, then the
// median over the scenes, and the median of the per-scene ratios to plain.
//
// Run it from an optimised build:
//   cmake --build build --target vmrd_render_bench && build/tests/bench/vmrd_render_bench
// Options: --scenes=N (default 20), --objects=N (default 15), --repetitions=N (default 5),
// --png=DIR (also writes each scene, drawn plain and with shadows, as DIR/<n>-<variant>.png),
// --only=0|1|2 (draws that variant alone, for a profiler; the figures of the others are void).
// Target, printed and never enforced: shadow <= 25 ms per frame.
#include <opencv2/imgcodecs.hpp>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "vmrd/classes.hpp"
#include "vmrd/scene/raster.hpp"
#include "vmrd/scene/synth.hpp"

namespace {

// Processor time of this thread, ms: less disturbed than wall time where the machine is shared.
double thread_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

vmrd::Camera scene_camera(const Eigen::Vector3d& target, double distance, double tilt,
                          double azimuth) {
  vmrd::Camera cam;
  cam.fx = cam.fy = 580;
  const Eigen::Vector3d d(std::cos(azimuth), std::sin(azimuth), 0);
  const Eigen::Vector3d back = -std::sin(tilt) * d + std::cos(tilt) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d centre = target + distance * back;
  const Eigen::Vector3d z = -back, x(d.y(), -d.x(), 0), y = z.cross(x);
  Eigen::Matrix3d r;
  r << x.transpose(), y.transpose(), z.transpose();
  cam.world_to_camera.linear() = r;
  cam.world_to_camera.translation() = -r * centre;
  return cam;
}

cv::Mat wood(std::mt19937_64& rng) {
  cv::Mat tex(128, 128, CV_8UC3);
  const double phase = std::uniform_real_distribution<double>(0, 6.28)(rng);
  for (int v = 0; v < tex.rows; ++v) {
    for (int u = 0; u < tex.cols; ++u) {
      const double k = 0.85 + 0.15 * std::sin(2 * std::numbers::pi * (4 * v / 128.0) +
                                              0.6 * std::sin(6.28 * u / 128.0 + phase));
      tex.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<unsigned char>(70 * k),
                                          cv::saturate_cast<unsigned char>(120 * k),
                                          cv::saturate_cast<unsigned char>(170 * k));
    }
  }
  return tex;
}

struct Case {
  vmrd::Table table;
  vmrd::Camera camera;
  std::vector<vmrd::Mesh> meshes;
  std::size_t objects = 0, triangles = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int scenes = 20, objects = 15, repetitions = 5, only = -1;
  std::string png;
  for (int k = 1; k < argc; ++k) {
    if (std::strncmp(argv[k], "--scenes=", 9) == 0) {
      scenes = std::atoi(argv[k] + 9);
    } else if (std::strncmp(argv[k], "--objects=", 10) == 0) {
      objects = std::atoi(argv[k] + 10);
    } else if (std::strncmp(argv[k], "--repetitions=", 14) == 0) {
      repetitions = std::atoi(argv[k] + 14);
    } else if (std::strncmp(argv[k], "--only=", 7) == 0) {
      only = std::atoi(argv[k] + 7);
    } else if (std::strncmp(argv[k], "--png=", 6) == 0) {
      png = argv[k] + 6;
    } else {
      std::fprintf(
          stderr, "usage: %s [--scenes=N] [--objects=N] [--repetitions=N] [--only=V] [--png=DIR]\n",
          argv[0]);
      return 2;
    }
  }
  if (scenes < 1 || objects < 1 || repetitions < 1) return 2;
  const vmrd::SceneComposer composer(vmrd::synth_library(vmrd::SynthOptions{}));
  vmrd::SceneOptions options;
  options.pile_radius = 0.08;  // spread out: the frames show every object
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Case> cases(scenes);
  for (Case& c : cases) {
    const vmrd::Scene scene = composer.compose(rng, objects, options).scene;
    c.objects = scene.objects.size();
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const vmrd::PlacedObject& o = scene.objects[k];
      for (const vmrd::Part& part : composer.library()[o.model].parts) {
        c.meshes.push_back(vmrd::part_mesh(part, o.pose(), static_cast<int>(k)));
        c.triangles += c.meshes.back().triangles.size();
      }
    }
    c.table.texture = wood(rng);
    c.camera = scene_camera({0, 0, 0.03}, 0.55 + 0.15 * unit(rng), 30 * std::numbers::pi / 180,
                            2 * std::numbers::pi * unit(rng));
  }

  vmrd::Lighting plain;
  const double elevation = 55 * std::numbers::pi / 180;
  plain.key.direction = {std::cos(elevation), 0.3 * std::cos(elevation), std::sin(elevation)};
  plain.key.color = {0.66, 0.64, 0.6};
  plain.ambient = {0.3, 0.3, 0.3};
  plain.specular = 0.25;
  plain.key.shadows = false;
  vmrd::Lighting shadow = plain;
  shadow.key.shadows = true;
  vmrd::Lighting both = shadow;
  both.fill = {{-0.5, 0.2, 0.6}, {0.15, 0.15, 0.17}, true};
  const vmrd::Lighting* variants[] = {&plain, &shadow, &both};
  const char* names[] = {"plain", "shadow", "both"};

  // Per scene and variant the best of the repetitions (the least disturbed by other work on
  // the machine), in processor time of this thread; then the median over the scenes.
  std::vector<double> best[3], ratio[3];
  for (auto& b : best) b.assign(cases.size(), 1e30);
  for (int rep = 0; rep < repetitions; ++rep) {
    for (std::size_t s = 0; s < cases.size(); ++s) {
      for (int v = 0; v < 3; ++v) {
        if (only >= 0 && v != only) continue;
        const Case& c = cases[s];
        const double t0 = thread_ms();
        const vmrd::Frame frame = vmrd::render(c.table, c.meshes, c.camera, *variants[v]);
        best[v][s] = std::min(best[v][s], thread_ms() - t0);
        if (rep == 0 && !png.empty() && v < 2) {
          std::filesystem::create_directories(png);
          cv::imwrite(png + "/" + std::to_string(s + 1) + "-" + names[v] + ".png", frame.bgr);
        }
      }
    }
  }
  std::size_t placed = 0, triangles = 0;
  for (const Case& c : cases) placed += c.objects, triangles += c.triangles;
  std::printf("%d scenes of %.1f objects (%.0f triangles) on average, 640x480, best of %d\n",
              scenes, static_cast<double>(placed) / scenes, static_cast<double>(triangles) / scenes,
              repetitions);
  for (int v = 0; v < 3; ++v) {
    for (std::size_t s = 0; s < cases.size(); ++s) ratio[v].push_back(best[v][s] / best[0][s]);
    std::printf(
        "  %-7s %6.2f ms per frame (median over the scenes; slowest %6.2f ms), %.2f x "
        "plain\n",
        names[v], median(best[v]), *std::max_element(best[v].begin(), best[v].end()),
        median(ratio[v]));
  }
  std::printf("target: shadow <= 25 ms per frame: %s\n", median(best[1]) <= 25 ? "met" : "not met");
  return 0;
}

// One synthetic image: compose a scene, choose a camera that sees every object, render, read
// each object's tight box and visible fraction off the id buffer, and redraw the scene when an
// object is almost hidden. Every random choice comes from a generator seeded by (seed, image
// number), so an image does not depend on which thread made it or on the images before it.
#include "vmrd/scene/synth.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "random.hpp"
#include "scene_urdf.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/copy.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/parallel.hpp"
#include "vmrd/staged_folder.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {

namespace {

using scene_random::uniform;

constexpr double kMinVisible = 0.08;  // an object less visible than this: redraw the scene
constexpr double kDifficult = 0.25;   // an object less visible than this is `difficult`
constexpr int kMinPixels = 40;        // nor may an object show fewer pixels than this
constexpr int kMaxRedraws = 40;
constexpr int kCameras = 4;  // cameras tried on one scene before it is drawn again

std::mt19937_64 image_rng(std::uint64_t seed, std::size_t number) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(number), static_cast<std::uint32_t>(number >> 32),
                    0x766d7264u};
  return std::mt19937_64(seq);
}

// A camera looking at `target` from above: `tilt` from the vertical, from the side `azimuth`.
Camera look_at(const Eigen::Vector3d& target, double distance, double tilt, double azimuth,
               double focal, int width, int height) {
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.fx = cam.fy = focal;
  cam.cx = width / 2.0;
  cam.cy = height / 2.0;
  const Eigen::Vector3d d(std::cos(azimuth), std::sin(azimuth), 0);  // the way the camera faces
  const Eigen::Vector3d back = -std::sin(tilt) * d + std::cos(tilt) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d centre = target + distance * back;
  const Eigen::Vector3d z = -back;            // optical axis
  const Eigen::Vector3d x(d.y(), -d.x(), 0);  // image right
  const Eigen::Vector3d y = z.cross(x);       // image down
  Eigen::Matrix3d r;
  r.row(0) = x.transpose();
  r.row(1) = y.transpose();
  r.row(2) = z.transpose();
  cam.world_to_camera = Eigen::Isometry3d::Identity();
  cam.world_to_camera.linear() = r;
  cam.world_to_camera.translation() = -r * centre;
  return cam;
}

// A table texture: wood, cloth, or a plain noisy surface, 128 x 128, in BGR.
cv::Mat table_texture(std::mt19937_64& rng) {
  cv::Mat tex(128, 128, CV_8UC3);
  const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
  // One draw a statement: the order of a call's arguments is the compiler's choice.
  cv::Vec3d base;
  for (int c = 0; c < 3; ++c) base[c] = uniform(rng, 60, 200);
  const double f1 = uniform(rng, 2, 8), f2 = uniform(rng, 0.5, 3), phase = uniform(rng, 0, 6.28);
  std::normal_distribution<double> noise(0, 1);
  for (int v = 0; v < tex.rows; ++v) {
    for (int u = 0; u < tex.cols; ++u) {
      const double x = u / 128.0, y = v / 128.0;
      double shade = 1;
      if (kind == 0) {  // wood: stripes along x, wavy
        shade = 0.85 +
                0.15 * std::sin(2 * std::numbers::pi *
                                (f1 * y + 0.1 * std::sin(2 * std::numbers::pi * f2 * x + phase)));
      } else if (kind == 1) {  // cloth: a weave
        shade = 0.9 + 0.1 * std::sin(2 * std::numbers::pi * 16 * x) *
                          std::sin(2 * std::numbers::pi * 16 * y);
      }
      shade += 0.03 * noise(rng);
      cv::Vec3b& px = tex.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<unsigned char>(base[c] * shade);
    }
  }
  return tex;
}

}  // namespace

bool grasp_inside(const Grasp& grasp, const Box& box) {
  // The box covers the pixels xmin..xmax (1-based), that is [xmin - 1, xmax] in plain image
  // coordinates.
  for (const Point& p : grasp.corners) {
    if (p.x < box.xmin - 1 || p.x > box.xmax || p.y < box.ymin - 1 || p.y > box.ymax) return false;
  }
  return true;
}

namespace {

// Grasp rectangles on the graspable parts of object k, as image corners: p1 -> p2 across the
// part (the gripper's opening), p2 -> p3 along it (the fingers' width).
std::vector<Grasp> object_grasps(std::mt19937_64& rng, const ObjectModel& model,
                                 const Eigen::Isometry3d& pose, const Camera& camera, int index,
                                 const Box& box, bool any_part) {
  std::vector<Grasp> out;
  for (const Part& part : model.parts) {
    if (!part.graspable && !any_part) continue;
    const Eigen::Isometry3d world = pose * part.pose;
    const Eigen::Matrix3d r = world.linear();
    // The horizontal axes of the part and its half extents along them.
    Eigen::Vector3d across = Eigen::Vector3d::Zero(), along = Eigen::Vector3d::Zero();
    double half_across = 0, half_along = 0;
    switch (part.shape) {
      case Shape::box: {
        int best = -1, other = -1;
        for (int k = 0; k < 3; ++k) {
          if (std::abs(r(2, k)) > 0.5) continue;  // the vertical axis
          if (best < 0 || part.size[k] < part.size[best]) {
            other = best;
            best = k;
          } else {
            other = k;
          }
        }
        if (best < 0 || other < 0) continue;
        across = r.col(best);
        along = r.col(other);
        half_across = part.size[best] / 2;
        half_along = part.size[other] / 2;
        break;
      }
      case Shape::cylinder:
        if (std::abs(r(2, 2)) < 0.5) {  // lying: close across the axis
          along = r.col(2);
          across = Eigen::Vector3d::UnitZ().cross(along).normalized();
          half_across = part.size.x();
          half_along = part.size.z() / 2;
        } else {
          const double a = uniform(rng, 0, std::numbers::pi);
          across = {std::cos(a), std::sin(a), 0};
          along = {-std::sin(a), std::cos(a), 0};
          half_across = half_along = part.size.x();
        }
        break;
      case Shape::sphere: {
        const double a = uniform(rng, 0, std::numbers::pi);
        across = {std::cos(a), std::sin(a), 0};
        along = {-std::sin(a), std::cos(a), 0};
        half_across = half_along = part.size.x();
        break;
      }
    }
    across.z() = 0;
    along.z() = 0;
    if (across.norm() < 1e-9 || along.norm() < 1e-9) continue;
    across.normalize();
    along.normalize();
    // Up to two grasps spread along the part, each 2 cm wide, opening 1 cm beyond the part
    // (or 3 mm when that does not fit the visible box); candidates nearer the part's centre
    // first.
    int kept = 0;
    const double offsets[] = {0, 0.6, -0.6, 0.3, -0.3};
    const double shift = uniform(rng, -0.2, 0.2);
    for (double margin : {0.01, 0.003}) {
      for (double offset : offsets) {
        if (kept == 2 || (kept == 1 && half_along <= 0.03)) break;
        const double t = std::clamp(offset + shift, -0.8, 0.8) * std::max(0.0, half_along - 0.01);
        const Eigen::Vector3d c = world.translation() + along * t;
        const double wa = half_across + margin, wb = std::min(0.01, half_along);
        const Eigen::Vector3d corners[4] = {
            c - across * wa - along * wb, c + across * wa - along * wb,
            c + across * wa + along * wb, c - across * wa + along * wb};
        Grasp grasp;
        grasp.object_index = index;
        for (int k = 0; k < 4; ++k) {
          // Grasp corners are plain image coordinates (not shifted by one like boxes).
          const Eigen::Vector2d p = camera.project(corners[k]);
          grasp.corners[k] = {std::round(p.x() * 10) / 10, std::round(p.y() * 10) / 10};
        }
        if (!grasp_inside(grasp, box)) continue;
        if (std::find(out.begin(), out.end(), grasp) != out.end()) continue;
        out.push_back(grasp);
        ++kept;
      }
    }
  }
  return out;
}

}  // namespace

std::string synth_id(std::size_t number, std::size_t images) {
  std::string digits = std::to_string(number + 1);
  const std::size_t width = std::max<std::size_t>(5, std::to_string(images).size());
  return std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

namespace {

// The corners of the objects' bounding boxes, in the world.
std::vector<Eigen::Vector3d> object_corners(const Scene& scene,
                                            const std::vector<ObjectModel>& library) {
  std::vector<Eigen::Vector3d> corners;
  for (const PlacedObject& o : scene.objects) {
    const Eigen::AlignedBox3d& b = library[o.model].bounds;
    const Eigen::Isometry3d pose = o.pose();
    for (int c = 0; c < 8; ++c)
      corners.push_back(pose * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return corners;
}

// The camera, as VMRD's photographs were taken: from above, tilted up to 45 degrees from the
// vertical, from any side, aimed at the centre of the objects' bounding box, at the distance
// (0.3 to 1.2 m) where the objects span 35 to 75% of the image's shorter side; a focal length of
// 0.85 to 1 times the image width.
Camera choose_camera(std::mt19937_64& rng, const Scene& scene,
                     const std::vector<ObjectModel>& library, const SynthOptions& options) {
  const std::vector<Eigen::Vector3d> corners = object_corners(scene, library);
  Eigen::AlignedBox3d all;
  for (const Eigen::Vector3d& c : corners) all.extend(c);
  const Eigen::Vector3d target = all.center();
  const double focal = uniform(rng, 0.85, 1.0) * options.width;
  const double tilt = uniform(rng, 0, 45 * std::numbers::pi / 180);
  const double azimuth = uniform(rng, 0, 2 * std::numbers::pi);
  const double wanted = uniform(rng, 0.35, 0.75) * std::min(options.width, options.height);
  const auto camera = [&](double distance) {
    return look_at(target, distance, tilt, azimuth, focal, options.width, options.height);
  };
  // The larger side of the box of the corners in the image; infinite when one is not in front.
  const auto span = [&](double distance) {
    const Camera cam = camera(distance);
    Eigen::AlignedBox2d box;
    for (const Eigen::Vector3d& c : corners) {
      double depth = 0;
      const Eigen::Vector2d p = cam.project(c, &depth);
      if (!(depth > 0.05)) return std::numeric_limits<double>::infinity();
      box.extend(p);
    }
    return box.sizes().maxCoeff();
  };
  // The span shrinks about as 1 / distance: a few rounds of scaling the distance settle it.
  constexpr double kNearest = 0.3, kFarthest = 1.2;
  double distance = std::clamp(focal * all.sizes().norm() / wanted, kNearest, kFarthest);
  for (int round = 0; round < 4; ++round) {
    const double s = span(distance);
    if (!(s > 0)) break;
    distance =
        std::clamp(std::isfinite(s) ? distance * s / wanted : 2 * distance, kNearest, kFarthest);
  }
  return camera(distance);
}

// Whether every object lies inside the picture, with a margin.
bool framed(const Scene& scene, const std::vector<ObjectModel>& library, const Camera& camera,
            const SynthOptions& options) {
  bool framed = true;
  for (const PlacedObject& o : scene.objects) {
    const Eigen::AlignedBox3d& b = library[o.model].bounds;
    const Eigen::Isometry3d pose = o.pose();
    for (int c = 0; c < 8 && framed; ++c) {
      const Eigen::Vector3d corner =
          pose * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
      double depth = 0;
      const Eigen::Vector2d p = camera.project(corner, &depth);
      framed = depth > 0.05 && p.x() >= 4 && p.y() >= 4 && p.x() <= options.width - 4 &&
               p.y() <= options.height - 4;
    }
  }
  return framed;
}

// The meshes of the scene's parts, their colours jittered per object.
std::vector<Mesh> scene_meshes(std::mt19937_64& rng, const Scene& scene,
                               const std::vector<ObjectModel>& library) {
  const auto n = static_cast<int>(scene.objects.size());
  std::vector<Mesh> meshes;
  std::normal_distribution<double> jitter(0, 0.06);
  for (int k = 0; k < n; ++k) {
    const PlacedObject& o = scene.objects[k];
    const double gain = 1 + jitter(rng);
    for (const Part& part : library[o.model].parts) {
      Part p = part;
      for (int c = 0; c < 3; ++c)
        p.color[c] = std::clamp(part.color[c] * gain + jitter(rng) * 0.3, 0.0, 1.0);
      meshes.push_back(part_mesh(p, o.pose(), k));
    }
  }
  return meshes;
}

// A random table: its texture, size, texture period and background colour.
Table random_table(std::mt19937_64& rng) {
  Table table;
  table.texture = table_texture(rng);
  table.half_size = uniform(rng, 0.5, 0.8);
  table.texture_period = uniform(rng, 0.15, 0.5);
  for (int c = 0; c < 3; ++c) {
    table.background[c] = static_cast<unsigned char>(uniform(rng, 10, 90));
  }
  return table;
}

// The colour of a light of `kelvin` (3000 to 7000) as a camera whose white balance corrects
// half of it records it: warm to cool white, RGB of luminance 1.
Eigen::Vector3d light_tint(double kelvin) {
  // sRGB of black bodies at 3000, 4000, ..., 7000 K.
  static constexpr double kBlackBody[5][3] = {{1.0, 0.706, 0.420},
                                              {1.0, 0.820, 0.639},
                                              {1.0, 0.894, 0.808},
                                              {1.0, 0.953, 0.937},
                                              {0.961, 0.953, 1.0}};
  const double t = std::clamp((kelvin - 3000) / 1000, 0.0, 4.0);
  const int i = std::min(3, static_cast<int>(t));
  Eigen::Vector3d rgb;
  for (int c = 0; c < 3; ++c)
    rgb[c] = kBlackBody[i][c] + (t - i) * (kBlackBody[i + 1][c] - kBlackBody[i][c]);
  rgb = 0.5 * rgb + 0.5 * Eigen::Vector3d::Ones();
  return rgb / (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]);
}

// A light from `elevation` above the table, from the side `azimuth`.
Eigen::Vector3d from_above(double elevation, double azimuth) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

// Random lighting: a key light 35 to 80 degrees above the table from any side, 3000 to 7000 K,
// casting shadows with penumbrae of 6 to 15 mm; ambient 0.2 to 0.4, tinted halfway to the key
// light's colour; one time in three a weak fill light from the other side, without shadows.
Lighting random_lighting(std::mt19937_64& rng) {
  constexpr double kDegree = std::numbers::pi / 180;
  Lighting light;
  const double azimuth = uniform(rng, 0, 2 * std::numbers::pi);
  light.key.direction = from_above(uniform(rng, 35, 80) * kDegree, azimuth);
  const Eigen::Vector3d tint = light_tint(uniform(rng, 3000, 7000));
  light.key.color = uniform(rng, 0.5, 0.8) * tint;
  light.key.shadows = true;
  light.ambient = uniform(rng, 0.2, 0.4) * (0.5 * tint + 0.5 * Eigen::Vector3d::Ones());
  light.specular = uniform(rng, 0.15, 0.4);
  light.shadow_softness = uniform(rng, 0.006, 0.015);
  // The fill light's draws are made whether it shines or not (one draw per statement: the
  // order of a call's arguments is the compiler's).
  const bool fill = uniform(rng, 0, 1) < 1.0 / 3;
  const double fill_elevation = uniform(rng, 20, 60) * kDegree;
  const double fill_azimuth = azimuth + std::numbers::pi + uniform(rng, -1, 1);
  const double fill_strength = uniform(rng, 0.08, 0.2);
  const Eigen::Vector3d fill_tint = light_tint(uniform(rng, 4000, 7000));
  if (fill) {
    light.fill.direction = from_above(fill_elevation, fill_azimuth);
    light.fill.color = fill_strength * fill_tint;
    light.fill.shadows = false;
  }
  return light;
}

// Per object: its visible pixels and their tight box (umax -1 where none shows).
struct VisibleBoxes {
  std::vector<int> count, umin, vmin, umax, vmax;
};

// Tight boxes of the visible pixels of each of the `n` objects, off the id buffer.
VisibleBoxes visible_boxes(const Frame& frame, int n, const SynthOptions& options) {
  VisibleBoxes b{std::vector<int>(n, 0), std::vector<int>(n, options.width),
                 std::vector<int>(n, options.height), std::vector<int>(n, -1),
                 std::vector<int>(n, -1)};
  for (int v = 0; v < frame.ids.rows; ++v) {
    const int* row = frame.ids.ptr<int>(v);
    for (int u = 0; u < frame.ids.cols; ++u) {
      const int id = row[u];
      if (id < 0 || id >= n) continue;
      ++b.count[id];
      b.umin[id] = std::min(b.umin[id], u);
      b.umax[id] = std::max(b.umax[id], u);
      b.vmin[id] = std::min(b.vmin[id], v);
      b.vmax[id] = std::max(b.vmax[id], v);
    }
  }
  return b;
}

// The picture: sensor noise, then JPEG at a varied quality.
void encode_picture(std::mt19937_64& rng, const cv::Mat& rendered,
                    std::vector<unsigned char>& jpeg) {
  cv::Mat bgr = rendered;
  const double sigma = uniform(rng, 0, 4);
  if (sigma > 0.5) {
    cv::Mat noise(bgr.size(), CV_16SC3);
    cv::RNG cvrng(rng());
    cvrng.fill(noise, cv::RNG::NORMAL, 0, sigma);
    cv::Mat wide;
    bgr.convertTo(wide, CV_16SC3);
    wide += noise;
    wide.convertTo(bgr, CV_8UC3);
  }
  const int quality = std::uniform_int_distribution<int>(75, 95)(rng);
  cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
}

// The annotation: object k has <index> k + 1; its supports are its parents.
Annotation scene_annotation(const SynthImage& image, const std::vector<ObjectModel>& library,
                            const VisibleBoxes& b, const SynthOptions& options) {
  const auto n = static_cast<int>(image.scene.objects.size());
  Annotation ann{};
  ann.size = {options.width, options.height, 3};
  for (int k = 0; k < n; ++k) {
    Object obj;
    obj.name = library[image.scene.objects[k].model].class_name;
    obj.difficult = image.visible_fraction[k] < kDifficult;
    obj.box = {static_cast<double>(b.umin[k] + 1), static_cast<double>(b.vmin[k] + 1),
               static_cast<double>(b.umax[k] + 1), static_cast<double>(b.vmax[k] + 1)};
    obj.index = k + 1;
    for (int s : image.scene.objects[k].supports) obj.parents.push_back(s + 1);
    std::sort(obj.parents.begin(), obj.parents.end());
    ann.objects.push_back(obj);
  }
  for (int k = 0; k < n; ++k) {
    for (int s : image.scene.objects[k].supports) ann.objects[s].children.push_back(k + 1);
  }
  for (Object& obj : ann.objects) std::sort(obj.children.begin(), obj.children.end());
  return ann;
}

// Grasps: on the graspable parts; where none is visible, on any part. Whether every object got
// one (else the scene is drawn again: every object of a VMRD image has a grasp).
bool add_grasps(std::mt19937_64& rng, const std::vector<ObjectModel>& library, SynthImage& image) {
  const auto n = static_cast<int>(image.scene.objects.size());
  const Annotation& ann = image.annotation;
  image.grasps.clear();
  bool ungraspable = false;
  for (int k = 0; k < n && !ungraspable; ++k) {
    const PlacedObject& o = image.scene.objects[k];
    std::vector<Grasp> g = object_grasps(rng, library[o.model], o.pose(), image.camera, k + 1,
                                         ann.objects[k].box, false);
    if (g.empty()) {
      g = object_grasps(rng, library[o.model], o.pose(), image.camera, k + 1, ann.objects[k].box,
                        true);
    }
    ungraspable = g.empty();
    image.grasps.insert(image.grasps.end(), g.begin(), g.end());
  }
  return !ungraspable;
}

// Views the scene from up to kCameras cameras: the first whose picture frames every object,
// shows each enough and gives each a grasp makes the image (picture, annotation, grasps).
bool view_scene(std::mt19937_64& rng, const std::vector<ObjectModel>& library,
                const SynthOptions& options, SynthImage& image) {
  const auto n = static_cast<int>(image.scene.objects.size());
  const std::vector<Mesh> meshes = scene_meshes(rng, image.scene, library);
  const Table table = random_table(rng);
  const Lighting light = random_lighting(rng);
  for (int view = 0; view < kCameras; ++view) {
    image.camera = choose_camera(rng, image.scene, library, options);
    if (!framed(image.scene, library, image.camera, options)) continue;
    const Frame frame = render(table, meshes, image.camera, light);
    const std::vector<int> alone = unoccluded_pixel_counts(meshes, image.camera, n);
    const VisibleBoxes boxes = visible_boxes(frame, n, options);
    image.visible_fraction.assign(n, 0);
    bool hidden = false;
    for (int k = 0; k < n; ++k) {
      image.visible_fraction[k] = alone[k] > 0 ? static_cast<double>(boxes.count[k]) / alone[k] : 0;
      if (boxes.count[k] < kMinPixels || image.visible_fraction[k] < kMinVisible) hidden = true;
    }
    if (hidden) continue;
    image.annotation = scene_annotation(image, library, boxes, options);
    if (!add_grasps(rng, library, image)) continue;
    encode_picture(rng, frame.bgr, image.jpeg);
    return true;
  }
  return false;
}

}  // namespace

SynthImage synthesize_image(const SceneComposer& composer, const SynthOptions& options,
                            std::size_t number) {
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  std::mt19937_64 rng = image_rng(options.seed, number);
  const std::vector<ObjectModel>& library = composer.library();
  SynthImage image;
  // The count is drawn once: a scene drawn again keeps it, so every count stays as likely.
  const int count = std::uniform_int_distribution<int>(
      std::max(1, options.scene.min_objects),
      std::max(options.scene.min_objects, options.scene.max_objects))(rng);
  for (int attempt = 0;; ++attempt) {
    if (attempt > kMaxRedraws) {
      throw std::runtime_error("synth: image " + std::to_string(number + 1) + ": no scene of " +
                               std::to_string(count) + " objects with every object visible after " +
                               std::to_string(kMaxRedraws) + " tries");
    }
    auto t = Clock::now();
    const Composed composed = composer.compose(rng, count, options.scene);
    image.timing.physics_steps += composed.settle_steps + composed.relation_steps;
    // The support test's share of the time, by its share of the simulated steps.
    const double physics = seconds_since(t);
    const double steps = static_cast<double>(composed.settle_steps + composed.relation_steps);
    const double relation_share = steps > 0 ? composed.relation_steps / steps : 0;
    image.timing.relations += physics * relation_share;
    image.timing.settling += physics * (1 - relation_share);
    if (composed.status != ComposeStatus::ok) {
      ++(composed.status == ComposeStatus::unsettled ? image.unsettled : image.fell_off);
      continue;
    }
    image.scene = composed.scene;
    t = Clock::now();
    const bool made = view_scene(rng, library, options, image);
    image.timing.rendering += seconds_since(t);
    if (made) return image;
    ++image.redraws;
  }
}

std::vector<ObjectModel> synth_library(const SynthOptions& options) {
  if (options.variants < 0) throw std::invalid_argument("synth: variants must not be negative");
  return with_variants(load_object_library(options.objects, vmrd_classes(), options.objects_mode),
                       options.variants);
}

SynthSummary synthesize_dataset(const std::filesystem::path& out, const SynthOptions& options) {
  if (options.images < 1) throw std::invalid_argument("synth: --images must be at least 1");
  if (options.width < 64 || options.height < 64) {
    throw std::invalid_argument("synth: the image size must be at least 64x64");
  }
  if (options.scene.min_objects < 1 || options.scene.max_objects < options.scene.min_objects) {
    throw std::invalid_argument("synth: need 1 <= --min-objects <= --max-objects");
  }
  SceneComposer composer(synth_library(options));
  const std::vector<std::string> classes = library_classes(vmrd_classes(), composer.library());
  StagedFolder staged(out, options.objects, options.force, "synth");
  const std::filesystem::path& dir = staged.path();
  for (const char* sub : {"Annotations", "JPEGImages", "ImageSets/Main", "Grasps"}) {
    std::filesystem::create_directories(dir / sub);
  }
  if (options.urdf) std::filesystem::create_directories(dir / "Scenes");

  const auto total = static_cast<std::size_t>(options.images);
  std::vector<std::string> ids(total);
  for (std::size_t k = 0; k < total; ++k) ids[k] = synth_id(k, total);
  struct Counts {
    std::size_t objects = 0, relations = 0, difficult = 0, grasps = 0, redrawn = 0, unsettled = 0,
                fell_off = 0;
  };
  std::vector<Counts> counts(total);
  std::mutex error_mutex;
  std::exception_ptr error;
  std::atomic<std::size_t> error_at{total};
  parallel_for(
      total, options.threads,
      [&](std::size_t k) {
        // After a failure, the images past it are not made (the run is lost anyway); those
        // before it still are, so that the error thrown is the first image's, whatever the
        // threads.
        if (k > error_at.load()) return;
        try {
          if (options.cancelled && options.cancelled()) {
            throw Cancelled("synth: cancelled; " + out.string() + " left as it was");
          }
          const SynthImage image = synthesize_image(composer, options, k);
          Annotation ann = image.annotation;
          ann.filename = ids[k] + ".jpg";
          write_annotation(annotation_path(dir, ids[k]), ann, false);
          write_file_atomic(
              image_path(dir, ids[k]),
              std::string_view(reinterpret_cast<const char*>(image.jpeg.data()), image.jpeg.size()),
              false);
          write_grasps(grasp_path(dir, ids[k]), image.grasps, false);
          if (options.urdf) {
            write_file_atomic(dir / "Scenes" / (ids[k] + ".urdf"),
                              format_scene_urdf(ids[k], image, composer.library()), false);
            write_file_atomic(dir / "Scenes" / (ids[k] + ".camera.json"),
                              format_camera_json(image.camera), false);
          }
          Counts& c = counts[k];
          c.objects = ann.objects.size();
          for (const Object& o : ann.objects) {
            c.relations += o.parents.size();
            c.difficult += o.difficult ? 1 : 0;
          }
          c.grasps = image.grasps.size();
          c.redrawn = static_cast<std::size_t>(image.redraws);
          c.unsettled = static_cast<std::size_t>(image.unsettled);
          c.fell_off = static_cast<std::size_t>(image.fell_off);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (k < error_at.load()) {
            error_at = k;
            error = std::current_exception();
          }
        }
      },
      options.progress);
  if (error) std::rethrow_exception(error);  // `staged` removes the temporary

  // 9:1: every tenth image is a test image.
  std::vector<std::string> trainval, test;
  for (std::size_t k = 0; k < total; ++k) (k % 10 == 9 ? test : trainval).push_back(ids[k]);
  write_image_set(image_set_path(dir, "trainval"), trainval, false);
  write_image_set(image_set_path(dir, "test"), test, false);
  std::string class_file;
  for (const std::string& c : classes) class_file += c + "\n";
  write_file_atomic(dir / "classes.txt", class_file, false);
  sync_folder(dir);
  staged.commit();

  SynthSummary summary;
  summary.images = total;
  for (const Counts& c : counts) {
    summary.objects += c.objects;
    summary.relations += c.relations;
    summary.difficult += c.difficult;
    summary.grasps += c.grasps;
    summary.redrawn += c.redrawn;
    summary.unsettled += c.unsettled;
    summary.fell_off += c.fell_off;
  }
  summary.new_classes.assign(classes.begin() + static_cast<std::ptrdiff_t>(vmrd_classes().size()),
                             classes.end());
  summary.notes = staged.notes();
  return summary;
}

}  // namespace vmrd

// The software renderer: projection, meshes, exact coverage (pixel centres, the top-left rule),
// occlusion, the analytic table, near-plane clipping, shading, unoccluded counts, determinism.
// Expected pixel sets are worked out by hand from cameras whose projections land on whole pixels.
#include "vmrd/scene/raster.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <numbers>
#include <vector>

namespace vmrd {
namespace {

// world_to_camera of a camera at `eye` looking at `target` (x right, y down, z forward).
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                          const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ()) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d camera_to_world;
  camera_to_world << x, y, z;
  Eigen::Isometry3d world_to_camera = Eigen::Isometry3d::Identity();
  world_to_camera.linear() = camera_to_world.transpose();
  world_to_camera.translation() = -(camera_to_world.transpose() * eye);
  return world_to_camera;
}

// A 640x480 camera, fx = fy = 550, `height` metres straight above the origin, looking down:
// camera x = world x, camera y = -world y, depth = height - world z.
Camera camera_above(double height) {
  Camera camera;
  camera.fx = camera.fy = 550;
  camera.world_to_camera = look_at({0, 0, height}, {0, 0, 0}, Eigen::Vector3d::UnitY());
  return camera;
}

Part make_part(Shape shape, const Eigen::Vector3d& size, const Eigen::Vector3d& at,
               const Eigen::Vector3d& color = {0.8, 0.8, 0.8}) {
  Part part;
  part.shape = shape;
  part.size = size;
  part.pose.translation() = at;
  part.color = color;
  return part;
}

Mesh box_mesh(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, int id) {
  return part_mesh(make_part(Shape::box, size, centre), Eigen::Isometry3d::Identity(), id);
}

// A one-triangle mesh facing the camera at the origin of the camera frame (world = camera).
Mesh triangle_mesh(Eigen::Vector3f a, Eigen::Vector3f b, Eigen::Vector3f c, int id) {
  if ((b - a).cross(c - a).dot(a) > 0) std::swap(b, c);
  Mesh mesh;
  mesh.vertices = {a, b, c};
  const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
  mesh.normals = {n, n, n};
  mesh.triangles = {{0, 1, 2}};
  mesh.id = id;
  return mesh;
}

int count_id(const cv::Mat& ids, int id) {
  int n = 0;
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) n += ids.at<std::int32_t>(v, u) == id;
  }
  return n;
}

// A deterministic generator (not std distributions, whose results differ between libraries).
struct Lcg {
  std::uint64_t state;
  double uniform(double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

cv::Mat wood_texture() {
  cv::Mat texture(256, 256, CV_8UC3);
  for (int y = 0; y < texture.rows; ++y) {
    for (int x = 0; x < texture.cols; ++x) {
      const double plank = (x / 64) % 2 == 0 ? 1.0 : 0.85;
      const double grain = 0.5 + 0.5 * std::sin(y * 0.15 + 3 * std::sin(x * 0.05));
      const double seam = x % 64 < 2 ? 0.5 : 1.0;
      const double k = plank * seam * (0.8 + 0.2 * grain);
      texture.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<std::uint8_t>(70 * k), static_cast<std::uint8_t>(120 * k),
                    static_cast<std::uint8_t>(170 * k));
    }
  }
  return texture;
}

// The typical scene of the generator: a 1.2 m textured table, a camera 0.7 m above it tilted
// 30 degrees, fx = fy = 550, 6 objects of 5 parts (boxes, cylinders, spheres), segments 24.
struct TypicalScene {
  Table table;
  Camera camera;
  Lighting lighting;
  std::vector<Mesh> meshes;
  int objects = 6;
};

TypicalScene typical_scene() {
  TypicalScene scene;
  scene.table.half_size = 0.6;
  scene.table.texture = wood_texture();
  scene.camera.fx = scene.camera.fy = 550;
  const double tilt = 30 * std::numbers::pi / 180;
  scene.camera.world_to_camera = look_at({0, -0.7 * std::tan(tilt), 0.7}, {0, 0, 0});
  Lcg rng{42};
  for (int k = 0; k < scene.objects; ++k) {
    Eigen::Isometry3d object_to_world = Eigen::Isometry3d::Identity();
    object_to_world.translation() =
        Eigen::Vector3d(-0.2 + 0.2 * (k % 3) + rng.uniform(-0.03, 0.03),
                        -0.1 + 0.2 * (k / 3) + rng.uniform(-0.03, 0.03), 0);
    object_to_world.rotate(
        Eigen::AngleAxisd(rng.uniform(0, std::numbers::pi), Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d color(rng.uniform(0.2, 1), rng.uniform(0.2, 1), rng.uniform(0.2, 1));
    // A base box, then four parts on and around it, cycling through the shapes.
    const Eigen::Vector3d base(rng.uniform(0.06, 0.12), rng.uniform(0.06, 0.12),
                               rng.uniform(0.03, 0.07));
    std::vector<Part> parts = {make_part(Shape::box, base, {0, 0, base.z() / 2}, color)};
    for (int i = 1; i < 5; ++i) {
      const Shape shape = static_cast<Shape>((k + i) % 3);
      const double r = rng.uniform(0.012, 0.03);
      const Eigen::Vector3d at(rng.uniform(-0.5, 0.5) * base.x(), rng.uniform(-0.5, 0.5) * base.y(),
                               base.z() + r);
      const Eigen::Vector3d size = shape == Shape::box ? Eigen::Vector3d(2 * r, 1.5 * r, 2 * r)
                                   : shape == Shape::cylinder ? Eigen::Vector3d(r, r, 2 * r)
                                                              : Eigen::Vector3d(r, r, r);
      const Eigen::Vector3d tint = (color * rng.uniform(0.6, 1.2)).cwiseMin(1.0);
      parts.push_back(
          make_part(shape, size, at, i % 2 == 0 ? tint : Eigen::Vector3d(0.9, 0.9, 0.85)));
    }
    for (const Part& part : parts) scene.meshes.push_back(part_mesh(part, object_to_world, k, 24));
  }
  return scene;
}

// ---------------------------------------------------------------------------------------------

TEST(RasterCamera, ProjectsKnownPoints) {
  Camera camera;  // identity pose, fx = fy = 500, centre (320, 240)
  double depth = 0;
  Eigen::Vector2d p = camera.project({0.1, -0.2, 2}, &depth);
  EXPECT_DOUBLE_EQ(p.x(), 345);
  EXPECT_DOUBLE_EQ(p.y(), 190);
  EXPECT_DOUBLE_EQ(depth, 2);

  const Camera above = camera_above(1.0);  // fx = 550: world (0.1, 0.1, 0) is 55 px right, up
  p = above.project({0.1, 0.1, 0}, &depth);
  EXPECT_NEAR(p.x(), 375, 1e-9);
  EXPECT_NEAR(p.y(), 185, 1e-9);
  EXPECT_NEAR(depth, 1, 1e-12);
  above.project({0, 0, 2}, &depth);  // above the camera: behind it
  EXPECT_LT(depth, 0);
  EXPECT_NO_THROW(above.project({0, 0, 0}));  // the depth is optional
}

TEST(RasterPartMesh, ShapesHaveTheirTrianglesAndOutwardUnitNormals) {
  Eigen::Isometry3d object_to_world = Eigen::Isometry3d::Identity();
  object_to_world.translation() = Eigen::Vector3d(1, 2, 3);
  object_to_world.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  struct Case {
    Shape shape;
    Eigen::Vector3d size;
    std::size_t triangles;
  };
  const int segments = 10;
  for (const Case& c :
       {Case{Shape::box, {0.1, 0.2, 0.3}, 12},
        Case{Shape::cylinder, {0.05, 0.05, 0.2}, 4 * segments},
        Case{Shape::sphere, {0.07, 0.07, 0.07}, 2 * 2 * segments * (segments - 1)}}) {
    Part part = make_part(c.shape, c.size, {0.1, 0, 0.05}, {0.1, 0.2, 0.3});
    part.pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
    const Eigen::Isometry3d to_world = object_to_world * part.pose;
    const Mesh mesh = part_mesh(part, object_to_world, 7, segments);
    EXPECT_EQ(mesh.id, 7);
    EXPECT_EQ(mesh.color, Eigen::Vector3f(0.1f, 0.2f, 0.3f));
    ASSERT_EQ(mesh.triangles.size(), c.triangles);
    ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
    if (c.shape == Shape::box) {
      EXPECT_EQ(mesh.vertices.size(), 24u);  // flat: 4 per face
    }
    const Eigen::Vector3d centre = to_world.translation();
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3d local = to_world.inverse() * mesh.vertices[i].cast<double>();
      EXPECT_NEAR(mesh.normals[i].norm(), 1, 1e-6);
      if (c.shape == Shape::box) {
        EXPECT_NEAR(local.cwiseAbs().x(), 0.05, 1e-6);
        EXPECT_NEAR(local.cwiseAbs().y(), 0.1, 1e-6);
        EXPECT_NEAR(local.cwiseAbs().z(), 0.15, 1e-6);
      } else if (c.shape == Shape::cylinder) {
        EXPECT_LE(std::hypot(local.x(), local.y()), 0.05 + 1e-6);
        EXPECT_LE(std::abs(local.z()), 0.1 + 1e-6);
      } else {
        EXPECT_NEAR(local.norm(), 0.07, 1e-6);
        EXPECT_NEAR(
            (mesh.normals[i].cast<double>() - (mesh.vertices[i].cast<double>() - centre) / 0.07)
                .norm(),
            0, 1e-5);
      }
    }
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]],
                            d = mesh.vertices[t[2]];
      const Eigen::Vector3f face = (b - a).cross(d - a);
      ASSERT_GT(face.norm(), 0);
      // Counter-clockwise seen from outside: the winding agrees with the normals, and points
      // away from the centre.
      EXPECT_GT(face.dot(mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]]), 0);
      EXPECT_GT(face.cast<double>().dot((a + b + d).cast<double>() / 3 - centre), 0);
    }
  }
}

TEST(RasterCoverage, CubeSeenFromAboveCoversExactlyItsTopRectangle) {
  // Camera 0.6 m above a 0.1 m cube: the top face is 0.5 m away, its half-width 0.05 m is
  // 550 * 0.05 / 0.5 = 55 px, so it spans x in [265, 375], y in [185, 295]: pixel centres
  // u + 0.5 inside for u = 265..374, v = 185..294, 110 x 110 pixels. The sides face away.
  const Camera camera = camera_above(0.6);
  const std::vector<Mesh> meshes = {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0)};
  const Frame frame = render(Table{}, meshes, camera, Lighting{});
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const bool inside = u >= 265 && u < 375 && v >= 185 && v < 295;
      ASSERT_EQ(frame.ids.at<std::int32_t>(v, u), inside ? 0 : -1) << u << "," << v;
      if (inside) {
        ASSERT_NEAR(frame.depth.at<float>(v, u), 0.5f, 1e-6f);
      }
    }
  }
  EXPECT_EQ(count_id(frame.ids, 0), 110 * 110);
  EXPECT_EQ(unoccluded_pixel_counts(meshes, camera, 1), std::vector<int>{110 * 110});
}

TEST(RasterOcclusion, NearerBoxHidesTheFartherOne) {
  // A 28 mm box whose top is 0.35 m from the camera: 550 * 0.014 / 0.35 = 22 px each side of
  // the centre, so it covers u = 298..341, v = 218..261 (44 x 44) of the cube's 110 x 110.
  const Camera camera = camera_above(0.6);
  for (bool near_first : {true, false}) {
    std::vector<Mesh> meshes = {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0),
                                box_mesh({0.028, 0.028, 0.05}, {0, 0, 0.225}, 1)};
    if (near_first) std::swap(meshes[0], meshes[1]);  // the draw order does not matter
    const Frame frame = render(Table{}, meshes, camera, Lighting{});
    for (int v = 218; v < 262; ++v) {
      for (int u = 298; u < 342; ++u) ASSERT_EQ(frame.ids.at<std::int32_t>(v, u), 1);
    }
    EXPECT_EQ(count_id(frame.ids, 1), 44 * 44);
    EXPECT_EQ(count_id(frame.ids, 0), 110 * 110 - 44 * 44);
    EXPECT_NEAR(frame.depth.at<float>(240, 320), 0.35f, 1e-6f);
    EXPECT_NEAR(frame.depth.at<float>(240, 270), 0.5f, 1e-6f);
    EXPECT_EQ(unoccluded_pixel_counts(meshes, camera, 2), (std::vector<int>{110 * 110, 44 * 44}));
  }
}

// World = camera frame, fx = fy = 500, centre (320, 240): the plane z = 1 maps (X, Y) to pixel
// coordinates (500 X + 320, 500 Y + 240).
Eigen::Vector3f on_plane(double x, double y) {
  return Eigen::Vector3f(static_cast<float>((x - 320) / 500), static_cast<float>((y - 240) / 500),
                         1);
}

TEST(RasterCoverage, SharedEdgesCoverEachPixelCentreOnce) {
  // The square [100, 200]^2 split along either diagonal; the diagonals pass through 100 pixel
  // centres each, which the top-left rule gives to exactly one of the two triangles.
  const Camera camera;
  const Eigen::Vector3f p00 = on_plane(100, 100), p10 = on_plane(200, 100);
  const Eigen::Vector3f p01 = on_plane(100, 200), p11 = on_plane(200, 200);
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    const std::vector<Mesh> meshes =
        diagonal == 0
            ? std::vector<Mesh>{triangle_mesh(p00, p10, p11, 0), triangle_mesh(p00, p11, p01, 1)}
            : std::vector<Mesh>{triangle_mesh(p10, p11, p01, 0), triangle_mesh(p10, p01, p00, 1)};
    const Frame frame = render(Table{}, meshes, camera, Lighting{});
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const bool inside = u >= 100 && u < 200 && v >= 100 && v < 200;
        ASSERT_EQ(frame.ids.at<std::int32_t>(v, u) >= 0, inside) << u << "," << v;
      }
    }
    // The triangles are coplanar: a pixel of both would be counted twice here.
    const std::vector<int> counts = unoccluded_pixel_counts(meshes, camera, 2);
    EXPECT_EQ(counts[0] + counts[1], 100 * 100);
    EXPECT_EQ(counts[0], count_id(frame.ids, 0));
    EXPECT_EQ(counts[1], count_id(frame.ids, 1));
    EXPECT_EQ(std::abs(counts[0] - counts[1]), 100);  // the diagonal went to one side
  }
}

TEST(RasterCoverage, CentresOnTopAndLeftEdgesAreCovered) {
  // The square [100.5, 110.5]^2 has pixel centres on all four edges: those on its top and left
  // edges are in, those on its right and bottom edges out, so it covers u, v = 100..109.
  const Camera camera;
  const Eigen::Vector3f p00 = on_plane(100.5, 100.5), p10 = on_plane(110.5, 100.5);
  const Eigen::Vector3f p01 = on_plane(100.5, 110.5), p11 = on_plane(110.5, 110.5);
  const std::vector<Mesh> meshes = {triangle_mesh(p00, p10, p11, 0),
                                    triangle_mesh(p00, p11, p01, 0)};
  const Frame frame = render(Table{}, meshes, camera, Lighting{});
  for (int v = 90; v < 120; ++v) {
    for (int u = 90; u < 120; ++u) {
      const bool inside = u >= 100 && u < 110 && v >= 100 && v < 110;
      ASSERT_EQ(frame.ids.at<std::int32_t>(v, u), inside ? 0 : -1) << u << "," << v;
    }
  }
  EXPECT_EQ(count_id(frame.ids, 0), 100);
  EXPECT_EQ(unoccluded_pixel_counts(meshes, camera, 1), std::vector<int>{100});
}

TEST(RasterCoverage, JitteredGridCoversEachPixelCentreOnce) {
  // The square [100, 300] x [100, 260] as a grid of cells, two triangles each, whose inner
  // vertices are moved to random half-pixel positions, so that many edges and vertices lie
  // exactly on pixel centres. Every triangle is its own object. Cells of 20 px give wide
  // triangles, cells of 8 px narrow ones (the rasterizer finds their spans differently).
  const Camera camera;
  struct Grid {
    int cell, jitter;  // pixels, half-pixels
  };
  for (const Grid& g : {Grid{20, 12}, Grid{8, 4}}) {
    SCOPED_TRACE(g.cell);
    Lcg rng{7};
    const int nx = 200 / g.cell, ny = 160 / g.cell;
    std::vector<Eigen::Vector2d> grid((nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        double x = 100 + g.cell * i, y = 100 + g.cell * j;
        if (i > 0 && i < nx) x += std::round(rng.uniform(-g.jitter, g.jitter)) / 2 + 0.5;
        if (j > 0 && j < ny) y += std::round(rng.uniform(-g.jitter, g.jitter)) / 2 + 0.5;
        grid[j * (nx + 1) + i] = {x, y};
      }
    }
    std::vector<Mesh> meshes;
    const auto at = [&](int i, int j) {
      const Eigen::Vector2d& p = grid[j * (nx + 1) + i];
      return on_plane(p.x(), p.y());
    };
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int id = static_cast<int>(meshes.size());
        meshes.push_back(triangle_mesh(at(i, j), at(i + 1, j), at(i + 1, j + 1), id));
        meshes.push_back(triangle_mesh(at(i, j), at(i + 1, j + 1), at(i, j + 1), id + 1));
      }
    }
    const int n = static_cast<int>(meshes.size());
    const std::vector<int> counts = unoccluded_pixel_counts(meshes, camera, n);
    int total = 0;
    for (int c : counts) total += c;
    EXPECT_EQ(total, 200 * 160);  // with no holes below, no pixel went to two triangles
    const Frame frame = render(Table{}, meshes, camera, Lighting{});
    std::vector<int> shown(n, 0);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const int id = frame.ids.at<std::int32_t>(v, u);
        const bool inside = u >= 100 && u < 300 && v >= 100 && v < 260;
        ASSERT_EQ(id >= 0, inside) << u << "," << v;
        if (id >= 0) ++shown[id];
      }
    }
    EXPECT_EQ(shown, counts);
  }
}

TEST(RasterTable, PixelsHaveIdMinusOneAndTheAnalyticDepth) {
  Camera camera;
  camera.fx = camera.fy = 550;
  camera.world_to_camera = look_at({0.1, -0.9, 0.5}, {0, 0.2, 0});  // sees the far edge
  Table table;
  table.half_size = 0.5;
  const Lighting lighting;
  const Frame frame = render(table, {}, camera, lighting);
  const Eigen::Isometry3d to_world = camera.world_to_camera.inverse();
  const double shade =
      lighting.ambient.x() + lighting.key.color.x() * lighting.key.direction.normalized().z();
  const auto grey = static_cast<std::uint8_t>(std::lround(150 * shade));
  int on_table = 0, off_table = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      ASSERT_EQ(frame.ids.at<std::int32_t>(v, u), -1);
      const Eigen::Vector3d ray((u + 0.5 - camera.cx) / camera.fx,
                                (v + 0.5 - camera.cy) / camera.fy, 1);
      const Eigen::Vector3d d = to_world.linear() * ray, c = to_world.translation();
      const double t = -c.z() / d.z();
      const Eigen::Vector3d hit = c + t * d;
      const float depth = frame.depth.at<float>(v, u);
      const cv::Vec3b bgr = frame.bgr.at<cv::Vec3b>(v, u);
      const double margin = 1e-6;  // pixels this close to the table's border may go either way
      if (t > 0 && std::abs(hit.x()) < 0.5 - margin && std::abs(hit.y()) < 0.5 - margin) {
        ++on_table;
        ASSERT_NEAR(depth, t, 1e-6 * t) << u << "," << v;
        ASSERT_EQ(bgr, cv::Vec3b(grey, grey, grey));
      } else if (t <= 0 || std::abs(hit.x()) > 0.5 + margin || std::abs(hit.y()) > 0.5 + margin) {
        ++off_table;
        ASSERT_EQ(depth, std::numeric_limits<float>::infinity()) << u << "," << v;
        ASSERT_EQ(bgr, table.background);
      }
    }
  }
  EXPECT_GT(on_table, 50000);
  EXPECT_GT(off_table, 10000);
}

TEST(RasterTable, TextureRepeatsEveryPeriod) {
  // Straight down from 0.6 m with fx = 550, one texture period of 0.3 m is 275 px; a
  // nearest-looking (two-colour, coarse) texture repeats with that period.
  const Camera camera = camera_above(0.6);
  Table table;
  table.texture = cv::Mat(8, 8, CV_8UC3, cv::Scalar(200, 100, 50));
  table.texture(cv::Rect(0, 0, 4, 8)).setTo(cv::Scalar(20, 40, 60));
  table.texture_period = 0.3;
  const Frame frame = render(table, {}, camera, Lighting{});
  int compared = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u + 275 < camera.width; ++u) {
      ASSERT_NEAR(frame.bgr.at<cv::Vec3b>(v, u)[0], frame.bgr.at<cv::Vec3b>(v, u + 275)[0], 1)
          << u << "," << v;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
  // Both colours appear, shaded.
  double lo = 255, hi = 0;
  for (int u = 0; u < camera.width; ++u) {
    lo = std::min<double>(lo, frame.bgr.at<cv::Vec3b>(240, u)[0]);
    hi = std::max<double>(hi, frame.bgr.at<cv::Vec3b>(240, u)[0]);
  }
  EXPECT_LT(lo, 30);
  EXPECT_GT(hi, 150);
}

TEST(RasterClipping, TriangleThroughTheNearPlaneDrawsOnlyWhatIsInFront) {
  // A floor triangle 0.3 m below the camera (y down), from 2 m in front to 1 m behind it; near
  // the camera it projects hundreds of thousands of pixels down (and gets clipped there too).
  const Camera camera;  // world = camera frame
  const Eigen::Vector3f a(-0.5f, 0.3f, 2), b(0.5f, 0.3f, 2), c(0, 0.3f, -1);
  const std::vector<Mesh> meshes = {triangle_mesh(a, b, c, 0)};
  const Frame frame = render(Table{}, meshes, camera, Lighting{});
  int drawn = 0, checked = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      // The analytic hit of the pixel's ray with the plane y = 0.3, and its place in the triangle.
      const double rx = (u + 0.5 - camera.cx) / camera.fx, ry = (v + 0.5 - camera.cy) / camera.fy;
      const double t = ry > 0 ? 0.3 / ry : -1;
      const double x = t * rx, z = t;
      // Inside the triangle a, b, c projected on the floor (x, z): z <= 2, and |x| <= 0.5 (z + 1)
      // / 3.
      const double margin = std::min(2 - z, 0.5 * (z + 1) / 3 - std::abs(x));
      const bool inside = t > 0 && margin > 0;
      const bool ours = frame.ids.at<std::int32_t>(v, u) == 0;
      drawn += ours;
      if (std::abs(margin) < 1e-3 * std::max(1.0, t)) continue;  // too close to an edge to say
      ++checked;
      ASSERT_EQ(ours, inside) << u << "," << v;
      if (ours) {
        ASSERT_NEAR(frame.depth.at<float>(v, u), t, 1e-5 * t);
      }
    }
  }
  EXPECT_GT(drawn, 10000);
  EXPECT_GT(checked, 300000);
  EXPECT_EQ(unoccluded_pixel_counts(meshes, camera, 1), std::vector<int>{drawn});

  // Wholly behind the camera: nothing.
  const std::vector<Mesh> behind = {
      triangle_mesh({-0.5f, 0.3f, -2}, {0.5f, 0.3f, -2}, {0, 0.3f, -0.001f}, 0)};
  EXPECT_EQ(count_id(render(Table{}, behind, camera, Lighting{}).ids, 0), 0);
  EXPECT_EQ(unoccluded_pixel_counts(behind, camera, 1), std::vector<int>{0});

  // A huge triangle straddling the camera's plane, facing it: covers the whole image.
  const std::vector<Mesh> wall = {
      triangle_mesh({-1000, -1000, 2}, {1000, -1000, 2}, {0, 3000, -1}, 0)};
  EXPECT_EQ(count_id(render(Table{}, wall, camera, Lighting{}).ids, 0), 640 * 480);
}

TEST(RasterShading, FaceTowardsTheLightIsBrighter) {
  // Camera in front of and above a grey box; light from above and behind it, so the top faces
  // the light and the front (-y) face faces away from it: ambient only, 0.8 * 255 * 0.35 = 71.4.
  Camera camera;
  camera.fx = camera.fy = 550;
  camera.world_to_camera = look_at({0, -0.5, 0.5}, {0, 0, 0.05});
  Lighting lighting;
  lighting.key.direction = Eigen::Vector3d(0, 0.5, 1).normalized();
  const std::vector<Mesh> meshes = {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0)};
  const Frame frame = render(Table{}, meshes, camera, lighting);
  const Eigen::Vector2d top = camera.project({0, 0, 0.1});
  const Eigen::Vector2d front = camera.project({0, -0.05, 0.05});
  const cv::Vec3b lit =
      frame.bgr.at<cv::Vec3b>(static_cast<int>(top.y()), static_cast<int>(top.x()));
  const cv::Vec3b dark =
      frame.bgr.at<cv::Vec3b>(static_cast<int>(front.y()), static_cast<int>(front.x()));
  EXPECT_EQ(frame.ids.at<std::int32_t>(static_cast<int>(top.y()), static_cast<int>(top.x())), 0);
  EXPECT_EQ(frame.ids.at<std::int32_t>(static_cast<int>(front.y()), static_cast<int>(front.x())),
            0);
  EXPECT_EQ(dark, cv::Vec3b(71, 71, 71));
  EXPECT_GT(lit[0], 150);
  EXPECT_GT(lit[0], dark[0]);

  // Colour is RGB in, BGR out; the highlight has the light's colour (white here), not the
  // object's.
  std::vector<Mesh> red = meshes;
  red[0].color = {1, 0, 0};
  const auto top_of = [&](const Lighting& l) {
    return render(Table{}, red, camera, l)
        .bgr.at<cv::Vec3b>(static_cast<int>(top.y()), static_cast<int>(top.x()));
  };
  const cv::Vec3b shiny = top_of(lighting);
  Lighting matte = lighting;
  matte.specular = 0;
  const cv::Vec3b r = top_of(matte);
  EXPECT_EQ(r[0], 0);
  EXPECT_EQ(r[1], 0);
  EXPECT_GT(r[2], 150);
  EXPECT_GT(shiny[0], 0);
  EXPECT_EQ(shiny[0], shiny[1]);
  EXPECT_GE(shiny[2], r[2]);

  // Light colours are per channel: a blue light on a white top gives blue.
  Lighting blue = matte;
  blue.key.color = {0, 0, 0.65};
  blue.ambient = {0, 0, 0};
  const cv::Vec3b b = render(Table{}, meshes, camera, blue)
                          .bgr.at<cv::Vec3b>(static_cast<int>(top.y()), static_cast<int>(top.x()));
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(b[2], 0);
  EXPECT_GT(b[0], 90);
}

// ---------------------------------------------------------------------------------------------
// Shadows. A camera 1 m above a plain grey (150) table, fx = 550: the table point (x, y) is at
// pixel (320 + 550 x, 240 - 550 y), 1.8 mm per pixel. No highlights, so that equal surfaces
// under equal light have equal colours wherever they are.

cv::Vec3b table_pixel(const Frame& frame, double x, double y) {
  return frame.bgr.at<cv::Vec3b>(static_cast<int>(std::floor(240 - 550 * y)),
                                 static_cast<int>(std::floor(320 + 550 * x)));
}

Lighting slanted_light() {
  Lighting lighting;
  lighting.key.direction = {1, 0, 1};  // 45 degrees up, from +x: shadows fall towards -x
  lighting.specular = 0;
  return lighting;
}

std::uint8_t grey(double shade) {
  return static_cast<std::uint8_t>(std::lround(150 * shade));
}

TEST(RasterShadows, BoxShadowsTheTableWhereTheGeometrySays) {
  // A 10 cm cube on the table: its top edge x = -0.05 casts the shadow's far edge at x = -0.15,
  // so the visible shadow is [-0.15, -0.05] x [-0.05, 0.05] on the table.
  const Camera camera = camera_above(1.0);
  const Lighting lighting = slanted_light();
  const std::vector<Mesh> box = {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0)};
  const Frame with = render(Table{}, box, camera, lighting);
  const Frame without = render(Table{}, {}, camera, lighting);
  const std::uint8_t lit = grey(0.35 + 0.65 * std::sqrt(0.5)), dark = grey(0.35);
  EXPECT_EQ(table_pixel(without, -0.1, 0), cv::Vec3b(lit, lit, lit));
  EXPECT_EQ(table_pixel(with, -0.1, 0), cv::Vec3b(dark, dark, dark));  // ambient only
  EXPECT_EQ(table_pixel(with, -0.14, 0.04), cv::Vec3b(dark, dark, dark));
  // Beside the shadow and on the lit side, the table is as it is without the box.
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(-0.1, 0.07), Eigen::Vector2d(-0.1, -0.07), Eigen::Vector2d(-0.17, 0),
        Eigen::Vector2d(0.07, 0), Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(-0.4, -0.3)}) {
    EXPECT_EQ(table_pixel(with, p.x(), p.y()), cv::Vec3b(lit, lit, lit)) << p.transpose();
  }
  // Away from the box and its shadow, every pixel is exactly as without the box.
  int compared = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const double x = (u + 0.5 - 320) / 550, y = (240 - v - 0.5) / 550;
      if (x > -0.17 && x < 0.07 && std::abs(y) < 0.07) continue;
      ASSERT_EQ(with.bgr.at<cv::Vec3b>(v, u), without.bgr.at<cv::Vec3b>(v, u)) << u << "," << v;
      ++compared;
    }
  }
  EXPECT_GT(compared, 250000);

  // A fill light from the other side, which the box does not shadow, still reaches the shadow.
  Lighting filled = lighting;
  filled.fill = {{-1, 0, 1}, {0.2, 0.2, 0.2}, false};
  const Frame fill = render(Table{}, box, camera, filled);
  const std::uint8_t filled_dark = grey(0.35 + 0.2 * std::sqrt(0.5));
  EXPECT_EQ(table_pixel(fill, -0.1, 0), cv::Vec3b(filled_dark, filled_dark, filled_dark));
  // With shadows from the fill light too, its side gets a shadow of its own.
  filled.fill.shadows = true;
  const Frame both = render(Table{}, box, camera, filled);
  const std::uint8_t fill_only_dark = grey(0.35 + 0.65 * std::sqrt(0.5));
  EXPECT_EQ(table_pixel(both, 0.1, 0), cv::Vec3b(fill_only_dark, fill_only_dark, fill_only_dark));
  EXPECT_EQ(table_pixel(both, -0.1, 0), cv::Vec3b(filled_dark, filled_dark, filled_dark));
}

TEST(RasterShadows, PenumbraIsSoft) {
  // Across the shadow's far edge (x = -0.15) the table goes from lit to dark through
  // intermediate shades, never getting lighter on the way in, over about shadow_softness.
  const Camera camera = camera_above(1.0);
  const Lighting lighting = slanted_light();
  const Frame frame =
      render(Table{}, {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0)}, camera, lighting);
  const int v = 240;
  const std::uint8_t lit = grey(0.35 + 0.65 * std::sqrt(0.5)), dark = grey(0.35);
  int previous = 255, intermediate = 0;
  double first_dark = 0, last_lit = 0;
  for (int u = 320 - static_cast<int>(0.18 * 550); u <= 320 - static_cast<int>(0.12 * 550); ++u) {
    const int value = frame.bgr.at<cv::Vec3b>(v, u)[0];
    const double x = (u + 0.5 - 320) / 550;
    ASSERT_LE(value, previous) << u;
    ASSERT_GE(value, dark);
    ASSERT_LE(value, lit);
    previous = value;
    if (value > dark && value < lit) ++intermediate;
    if (value == lit) last_lit = x;
    if (value == dark && first_dark == 0) first_dark = x;
  }
  EXPECT_GE(intermediate, 3);
  EXPECT_EQ(previous, dark);
  // The ramp lies around the edge and is about as wide as the filter.
  EXPECT_LT(last_lit, -0.15);
  EXPECT_GT(first_dark, -0.15);
  EXPECT_LT(first_dark - last_lit, 2.5 * lighting.shadow_softness);
  EXPECT_GT(first_dark - last_lit, 0.5 * lighting.shadow_softness);

  // Harder shadows with a smaller filter: fewer intermediate shades.
  Lighting hard = lighting;
  hard.shadow_softness = 0.002;
  const Frame sharp = render(Table{}, {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0)}, camera, hard);
  int sharp_intermediate = 0;
  for (int u = 320 - static_cast<int>(0.18 * 550); u <= 320 - static_cast<int>(0.12 * 550); ++u) {
    const int value = sharp.bgr.at<cv::Vec3b>(v, u)[0];
    sharp_intermediate += value > dark && value < lit;
  }
  EXPECT_LT(sharp_intermediate, intermediate);
}

TEST(RasterShadows, LightStraightAboveHidesTheShadowUnderTheBox) {
  // The shadow is the box's footprint, which its top (nearer the camera, so larger) hides: the
  // table shows no shadow, every pixel of it as without the box.
  const Camera camera = camera_above(1.0);
  Lighting lighting = slanted_light();
  lighting.key.direction = {0, 0, 1};
  const std::vector<Mesh> box = {box_mesh({0.1, 0.1, 0.1}, {0, 0, 0.05}, 0)};
  const Frame with = render(Table{}, box, camera, lighting);
  const Frame without = render(Table{}, {}, camera, lighting);
  int table = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      if (with.ids.at<std::int32_t>(v, u) != -1) continue;
      ASSERT_EQ(with.bgr.at<cv::Vec3b>(v, u), without.bgr.at<cv::Vec3b>(v, u)) << u << "," << v;
      ++table;
    }
  }
  EXPECT_GT(table, 250000);
  // The top is lit in full: ambient + light, 0.8 * 255.
  const cv::Vec3b top = with.bgr.at<cv::Vec3b>(240, 320);
  EXPECT_EQ(top, cv::Vec3b(204, 204, 204));

  // Seen from the side (the camera 45 degrees over -x), the footprint's shadow still does not
  // show: the table right beside the box is lit.
  Camera side;
  side.fx = side.fy = 550;
  side.world_to_camera = look_at({-0.7, 0, 0.7}, {0, 0, 0});
  const Frame from_side = render(Table{}, box, side, lighting);
  const Frame bare = render(Table{}, {}, side, lighting);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(-0.06, 0, 0), Eigen::Vector3d(0, -0.06, 0), Eigen::Vector3d(0, 0.06, 0)}) {
    const Eigen::Vector2d q = side.project(p);
    const int u = static_cast<int>(q.x()), v = static_cast<int>(q.y());
    ASSERT_EQ(from_side.ids.at<std::int32_t>(v, u), -1) << p.transpose();
    EXPECT_EQ(from_side.bgr.at<cv::Vec3b>(v, u), bare.bgr.at<cv::Vec3b>(v, u)) << p.transpose();
  }
}

TEST(RasterShadows, UpperObjectShadowsTheLowerOne) {
  // A 4 x 4 x 6 cm box on a 20 x 20 x 5 cm slab, lit from 45 degrees over +x: its shadow on the
  // slab's top is [-0.08, -0.02] x [-0.02, 0.02]. The slab's top is 0.95 m from the camera:
  // the point (x, y) of it is at pixel (320 + 578.9 x, 240 - 578.9 y).
  const Camera camera = camera_above(1.0);
  const Lighting lighting = slanted_light();
  const std::vector<Mesh> lower = {box_mesh({0.2, 0.2, 0.05}, {0, 0, 0.025}, 0)};
  std::vector<Mesh> both = lower;
  both.push_back(box_mesh({0.04, 0.04, 0.06}, {0, 0, 0.08}, 1));
  const Frame frame = render(Table{}, both, camera, lighting);
  const Frame alone = render(Table{}, lower, camera, lighting);
  const auto at = [&](const Frame& f, double x, double y) {
    const Eigen::Vector2d p = camera.project({x, y, 0.05});
    const int u = static_cast<int>(p.x()), v = static_cast<int>(p.y());
    EXPECT_EQ(f.ids.at<std::int32_t>(v, u), 0) << x << "," << y;
    return f.bgr.at<cv::Vec3b>(v, u);
  };
  const auto lit = static_cast<std::uint8_t>(0.8 * 255 * (0.35 + 0.65 * std::sqrt(0.5)) + 0.5);
  const auto dark = static_cast<std::uint8_t>(0.8 * 255 * 0.35 + 0.5);
  EXPECT_EQ(at(frame, -0.05, 0), cv::Vec3b(dark, dark, dark));
  EXPECT_EQ(at(frame, -0.07, 0.01), cv::Vec3b(dark, dark, dark));
  EXPECT_EQ(at(alone, -0.05, 0), cv::Vec3b(lit, lit, lit));
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-0.05, 0.04), Eigen::Vector2d(-0.095, 0),
                                   Eigen::Vector2d(0.05, 0), Eigen::Vector2d(0.03, 0.03)}) {
    EXPECT_EQ(at(frame, p.x(), p.y()), cv::Vec3b(lit, lit, lit)) << p.transpose();
  }
  // The slab's shadow on the table, beyond its -x side, is the slab's alone there: the upper
  // box's shadow falls on the slab, not beyond it.
  EXPECT_EQ(table_pixel(frame, -0.13, 0), table_pixel(alone, -0.13, 0));
  EXPECT_EQ(table_pixel(frame, -0.13, 0), cv::Vec3b(grey(0.35), grey(0.35), grey(0.35)));
}

TEST(RasterShadows, IdsAndDepthDoNotDependOnShadows) {
  const TypicalScene scene = typical_scene();
  Lighting off = scene.lighting;
  off.key.shadows = false;
  Lighting twice = scene.lighting;
  twice.fill = {{-0.5, 0.4, 0.8}, {0.2, 0.18, 0.15}, true};
  const Frame a = render(scene.table, scene.meshes, scene.camera, off);
  const Frame b = render(scene.table, scene.meshes, scene.camera, scene.lighting);
  const Frame c = render(scene.table, scene.meshes, scene.camera, twice);
  const auto same = [](const cv::Mat& x, const cv::Mat& y) {
    return x.type() == y.type() && x.size() == y.size() &&
           std::memcmp(x.data, y.data, x.total() * x.elemSize()) == 0;
  };
  EXPECT_TRUE(same(a.ids, b.ids));
  EXPECT_TRUE(same(a.depth, b.depth));
  EXPECT_TRUE(same(a.ids, c.ids));
  EXPECT_TRUE(same(a.depth, c.depth));
  // Shadows darken, never lighten: every pixel of b is at most a's, and many are less.
  int darker = 0;
  for (int v = 0; v < a.bgr.rows; ++v) {
    for (int u = 0; u < a.bgr.cols; ++u) {
      const cv::Vec3b p = a.bgr.at<cv::Vec3b>(v, u), q = b.bgr.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k) ASSERT_LE(q[k], p[k]) << u << "," << v;
      darker += q != p;
    }
  }
  EXPECT_GT(darker, 2000);
  const std::vector<int> counts = unoccluded_pixel_counts(scene.meshes, scene.camera, 6);
  for (int id = 0; id < 6; ++id) EXPECT_GE(counts[id], count_id(b.ids, id));
  // And the same input gives the same bytes, with two shadow maps too.
  const Frame d = render(scene.table, scene.meshes, scene.camera, twice);
  EXPECT_TRUE(same(c.bgr, d.bgr));
}

TEST(RasterScene, UnoccludedCountsBoundTheVisiblePixels) {
  const TypicalScene scene = typical_scene();
  const Frame frame = render(scene.table, scene.meshes, scene.camera, scene.lighting);
  const std::vector<int> counts =
      unoccluded_pixel_counts(scene.meshes, scene.camera, scene.objects);
  ASSERT_EQ(counts.size(), 6u);
  for (int id = 0; id < scene.objects; ++id) {
    std::vector<Mesh> alone;
    for (const Mesh& mesh : scene.meshes) {
      if (mesh.id == id) alone.push_back(mesh);
    }
    const Frame single = render(scene.table, alone, scene.camera, scene.lighting);
    // Drawn alone, the object shows exactly the pixels counted; in the scene, a subset of them.
    EXPECT_EQ(count_id(single.ids, id), counts[id]) << id;
    EXPECT_EQ(unoccluded_pixel_counts(alone, scene.camera, id + 1)[id], counts[id]);
    int visible = 0;
    for (int v = 0; v < frame.ids.rows; ++v) {
      for (int u = 0; u < frame.ids.cols; ++u) {
        if (frame.ids.at<std::int32_t>(v, u) != id) continue;
        ++visible;
        ASSERT_EQ(single.ids.at<std::int32_t>(v, u), id) << u << "," << v;
      }
    }
    EXPECT_GT(visible, 500) << id;
    EXPECT_LE(visible, counts[id]) << id;
  }
  // Ids out of range are not counted; a count of 0 gives nothing.
  EXPECT_EQ(unoccluded_pixel_counts(scene.meshes, scene.camera, 2).size(), 2u);
  EXPECT_TRUE(unoccluded_pixel_counts(scene.meshes, scene.camera, 0).empty());
}

TEST(RasterScene, SameInputGivesTheSameBytes) {
  const TypicalScene scene = typical_scene();
  const Frame a = render(scene.table, scene.meshes, scene.camera, scene.lighting);
  const Frame b = render(scene.table, scene.meshes, scene.camera, scene.lighting);
  const auto same = [](const cv::Mat& x, const cv::Mat& y) {
    return x.type() == y.type() && x.size() == y.size() && x.isContinuous() && y.isContinuous() &&
           std::memcmp(x.data, y.data, x.total() * x.elemSize()) == 0;
  };
  EXPECT_TRUE(same(a.bgr, b.bgr));
  EXPECT_TRUE(same(a.depth, b.depth));
  EXPECT_TRUE(same(a.ids, b.ids));
  // Frames own their pixels: a later render neither shares nor overwrites a frame still held.
  EXPECT_NE(a.bgr.data, b.bgr.data);
  EXPECT_NE(a.depth.data, b.depth.data);
  EXPECT_NE(a.ids.data, b.ids.data);
  const cv::Mat kept = a.bgr.clone();
  for (int i = 0; i < 3; ++i) render(Table{}, {}, scene.camera, scene.lighting);
  EXPECT_TRUE(same(a.bgr, kept));
  EXPECT_EQ(a.bgr.type(), CV_8UC3);
  EXPECT_EQ(a.depth.type(), CV_32F);
  EXPECT_EQ(a.ids.type(), CV_32S);
}

// Prints (does not assert) the time of a typical frame, and saves it to /tmp/raster_scene.png.
TEST(RasterScene, TypicalSceneTiming) {
  const TypicalScene scene = typical_scene();
  std::size_t triangles = 0;
  for (const Mesh& mesh : scene.meshes) triangles += mesh.triangles.size();
  // Wall time, and processor time (less disturbed where the machine is shared).
  const int runs = 30;
  using clock = std::chrono::steady_clock;
  const auto cpu_ms = [] { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  double best_render = 1e9, best_counts = 1e9, best_cpu = 1e9, total = 0;
  Frame frame;
  std::vector<int> counts;
  for (int i = 0; i < runs; ++i) {
    const double c0 = cpu_ms();
    const auto t0 = clock::now();
    frame = render(scene.table, scene.meshes, scene.camera, scene.lighting);
    const auto t1 = clock::now();
    counts = unoccluded_pixel_counts(scene.meshes, scene.camera, scene.objects);
    const auto t2 = clock::now();
    const double c1 = cpu_ms();
    const double r = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double c = std::chrono::duration<double, std::milli>(t2 - t1).count();
    best_render = std::min(best_render, r);
    best_counts = std::min(best_counts, c);
    best_cpu = std::min(best_cpu, c1 - c0);
    total += r + c;
  }
  std::printf(
      "[ raster   ] %zu meshes, %zu triangles, %dx%d, best of %d: render %.2f ms + "
      "unoccluded_pixel_counts %.2f ms wall (mean of both %.2f ms); both %.2f ms of "
      "processor time\n",
      scene.meshes.size(), triangles, scene.camera.width, scene.camera.height, runs, best_render,
      best_counts, total / runs, best_cpu);
  EXPECT_EQ(counts.size(), 6u);
  EXPECT_TRUE(cv::imwrite("/tmp/raster_scene.png", frame.bgr));
}

}  // namespace
}  // namespace vmrd

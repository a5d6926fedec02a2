// A small software renderer for synthetic scenes: depth-buffered, shaded triangles, with an id
// buffer that says which object each pixel shows.
//
// Frames: world z up; the camera frame is OpenCV's (x right, y down, z forward). Pixel (u, v)
// has its centre at (u + 0.5, v + 0.5) in image coordinates; VMRD boxes are 1-based, so the
// pixel at column u is x = u + 1 in an annotation.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "vmrd/scene/object_model.hpp"

namespace vmrd {

struct Camera {
  int width = 640, height = 480;
  double fx = 500, fy = 500, cx = 320, cy = 240;
  Eigen::Isometry3d world_to_camera = Eigen::Isometry3d::Identity();
  // Image coordinates (x right, y down, in pixels) of a world point, and its depth (z in the
  // camera frame, metres; <= 0 when behind the camera).
  Eigen::Vector2d project(const Eigen::Vector3d& world, double* depth = nullptr) const;
};

// A triangle mesh in world coordinates, of one colour, belonging to object `id` (>= 0), or to
// the table (id -1).
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  // per vertex, unit length
  std::vector<std::array<int, 3>> triangles;
  Eigen::Vector3f color{0.5f, 0.5f, 0.5f};  // RGB in [0, 1]
  int id = -1;
};

// The mesh of one part placed in the world by `object_to_world`. `segments` is the number of
// sides of a cylinder and of a sphere's rings.
Mesh part_mesh(const Part& part, const Eigen::Isometry3d& object_to_world, int id,
               int segments = 24);

struct Lighting {
  Eigen::Vector3d direction{0.3, -0.2, 1.0};  // towards the light, world frame (normalised)
  double ambient = 0.35;
  double diffuse = 0.65;
  double specular = 0.15;
};

// The table: the square |x|, |y| <= half_size at z = 0, textured by `texture` (BGR, 8-bit),
// repeated every `texture_period` metres. Outside it, `background` (BGR, 8-bit).
struct Table {
  double half_size = 0.6;
  cv::Mat texture;  // empty: a plain grey table
  double texture_period = 0.3;
  cv::Vec3b background{40, 40, 40};
};

struct Frame {
  cv::Mat bgr;    // CV_8UC3
  cv::Mat depth;  // CV_32F, metres along the optical axis; +inf where nothing was drawn
  cv::Mat ids;    // CV_32S, the object id of each pixel; -1 table or background
};

// Draws the table and the meshes. Pixels are covered by a triangle when their centre is inside
// it; the nearest triangle wins.
Frame render(const Table& table, const std::vector<Mesh>& meshes, const Camera& camera,
             const Lighting& lighting);

// For each object id in 0..count-1, the number of pixels its meshes cover when drawn alone (no
// other object hides it): the denominator of the visible fraction.
std::vector<int> unoccluded_pixel_counts(const std::vector<Mesh>& meshes, const Camera& camera,
                                         int count);

}  // namespace vmrd

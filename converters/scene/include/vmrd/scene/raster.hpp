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

// A directional light: parallel rays, as from a lamp far away.
struct DirectionalLight {
  // Towards the light, world frame (normalised when drawn; the light is assumed to come from
  // above the table, direction.z() > 0, for the table to be lit by it).
  Eigen::Vector3d direction{0.3, -0.2, 1.0};
  // RGB intensity: what a white matte surface facing the light gets, on top of the ambient, as
  // a fraction of full scale (1 = 255). Zero: no light.
  Eigen::Vector3d color{0.65, 0.65, 0.65};
  // Whether the meshes cast this light's shadows, on the table and on each other (a shadow map
  // is drawn for it).
  bool shadows = true;
};

// The lights of a frame: a key light, an optional fill light and ambient light. Objects are
// Lambert plus a Blinn-Phong highlight of the lights' colour; the table is matte. Ambient light
// reaches everything; a shadowed point keeps the ambient and whatever other light reaches it.
struct Lighting {
  DirectionalLight key;  // the main light
  // A second light, usually weak and from another side; off (black) by default.
  DirectionalLight fill{{-0.4, 0.3, 1.0}, {0, 0, 0}, false};
  Eigen::Vector3d ambient{0.35, 0.35, 0.35};  // RGB, unshadowed, on everything
  // Strength of the highlights on objects (Blinn-Phong, exponent 32): a highlight is this times
  // the light's colour at its peak.
  double specular = 0.15;
  // Width of the penumbrae, metres across the light's rays: shadows are filtered over a square of
  // this side (percentage-closer filtering), so a straight shadow edge ramps from dark to lit
  // over about this distance.
  double shadow_softness = 0.008;
  // The most texels along a side of a shadow map. A shadow map covers the meshes as the light
  // sees them with texels of shadow_softness / 3; a scene too wide for this many gets larger
  // texels (and softer shadows).
  int shadow_map_size = 1024;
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

// Draws the table and the meshes, lit by `lighting` (shadows included). Pixels are covered by a
// triangle when their centre is inside it; the nearest triangle wins. Shadows change colours
// only: the depth and id buffers do not depend on the lighting. Meshes are taken as closed
// surfaces: a mesh casts shadows from its triangles that face away from the light.
Frame render(const Table& table, const std::vector<Mesh>& meshes, const Camera& camera,
             const Lighting& lighting);

// For each object id in 0..count-1, the number of pixels its meshes cover when drawn alone (no
// other object hides it): the denominator of the visible fraction.
std::vector<int> unoccluded_pixel_counts(const std::vector<Mesh>& meshes, const Camera& camera,
                                         int count);

}  // namespace vmrd

// Shadow maps of directional lights, for the software renderer (raster.cpp). Private to
// vmrd::scene.
//
// A map is the light's orthographic view of the meshes: the depth, along the light's rays, of
// the nearest triangle facing away from the light, per texel (+inf where there is none). Drawn
// with the renderer's exact coverage (coverage.hpp), it covers the meshes' extent as the light
// sees them, with a margin: a point outside it has no occluder between it and the light.
//
// Looking a point up is percentage-closer filtering over a square of (kKernel x kKernel) texels
// centred on the point, each texel weighted by the share of it the square covers, so that the
// lit fraction changes continuously as the point moves. Each texel is compared with the
// receiver's own plane extended under that texel (receiver-plane depth bias): a planar receiver
// never shadows itself, whatever its slope, and a small constant bias covers rounding and
// faceted curves. Back faces in the map (rather than front ones) keep the lit sides of closed
// meshes clear of acne: a convex part lies behind its tangent planes.
//
// Tiles of kTile x kTile texels hold the nearest and farthest depth of their neighbourhood, so
// that most points (lit table far from objects, the middle of a shadow) need one comparison.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "coverage.hpp"
#include "vmrd/scene/raster.hpp"

namespace vmrd::raster_detail {

class ShadowMap {
  static constexpr float kFar = std::numeric_limits<float>::infinity();
  // The meshes of some texels, up to two, each with its nearest depth; more: `several`.
  struct Neighbours {
    int mesh[2] = {-1, -1};
    float near[2] = {kFar, kFar};
    bool several = false;
    void add(int m, float depth) {
      if (several || m < 0) return;
      for (int k = 0; k < 2; ++k) {
        if (mesh[k] == m || mesh[k] < 0) {
          mesh[k] = m;
          near[k] = std::min(near[k], depth);
          return;
        }
      }
      several = true;
    }
    void add(const Neighbours& other) {
      several = several || other.several;
      for (int k = 0; k < 2; ++k) add(other.mesh[k], other.near[k]);
    }
    // The nearest depth of the meshes other than `m` (-inf if there may be more of them).
    float nearest_but(int m) const {
      if (several) return -kFar;
      float nearest = kFar;
      for (int k = 0; k < 2; ++k) {
        if (mesh[k] >= 0 && mesh[k] != m) nearest = std::min(nearest, near[k]);
      }
      return nearest;
    }
  };

 public:
  static constexpr int kKernel = 3;  // texels across the filter
  static constexpr int kTile = 3;    // texels along a side of a tile (>= kKernel / 2 + 1)
  // Texels from a point to its filter's edge, and a margin: no occluder is nearer the map's
  // border than this.
  static constexpr float kReach = kKernel / 2.0f + 1;

  // Draws the map of `meshes` for the light towards `towards` (world frame, unit length): texels
  // of softness / kKernel metres, larger when the meshes would need more than `max_size` along a
  // side. No meshes (or no light from above them): an empty map, where everything is lit.
  void build(const std::vector<Mesh>& meshes, const Eigen::Vector3d& towards, double softness,
             int max_size);
  bool empty() const { return width_ == 0; }

  // The light space of world points: x, y in texels of the map (texel centres at half
  // integers), z the depth along the light's rays in metres. `rotation` is the light frame's
  // (rows: the map's x and y axes, then the rays' direction), `scale` the texels per metre.
  const Eigen::Matrix3f& rotation() const { return rotation_; }
  float texels_per_metre() const { return scale_; }
  Eigen::Vector3f to_light(const Eigen::Vector3f& world) const {
    const Eigen::Vector3f r = rotation_ * world;
    return {r.x() * scale_ + offset_.x(), r.y() * scale_ + offset_.y(), r.z()};
  }

  // The lit fraction, 0 to 1, of a receiver on meshes[mesh] at light-space `p` whose normal, in
  // the light frame, is `normal` (facing the light: normal.z() < 0). A mesh does not shadow
  // itself (part meshes are convex).
  float visibility(const Eigen::Vector3f& p, const Eigen::Vector3f& normal, int mesh) const;
  // The same for a point of the table (z = 0) at light-space x, y: a look-up in a map of the
  // table's lit fraction, drawn with the map.
  float table_visibility(float x, float y) const {
    if (!inside(x, y) || table_.empty()) return 1;
    // Bilinear between texel centres: exactly the filter's weighting of partly covered texels.
    const float fx = x - 0.5f, fy = y - 0.5f;
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    const float ax = fx - static_cast<float>(i), ay = fy - static_cast<float>(j);
    const std::uint8_t* a = table_.data() + static_cast<std::size_t>(j) * width_ + i;
    const std::uint8_t* b = a + width_;
    if ((a[0] | a[1] | b[0] | b[1]) == 0) return 1;
    const float top = a[0] + ax * static_cast<float>(a[1] - a[0]);
    const float bottom = b[0] + ax * static_cast<float>(b[1] - b[0]);
    return 1 - (top + ay * (bottom - top)) * (1.0f / (kKernel * kKernel));
  }
  // Whether a receiver on meshes[mesh] at light-space `p` is lit in full for want of anything
  // else near it (the usual case, and cheaper than `visibility`).
  bool clear(const Eigen::Vector3f& p, int mesh) const {
    return !inside(p.x(), p.y()) || meshes_[tile(p.x(), p.y())].nearest_but(mesh) == kFar;
  }

 private:
  // Whether the filter of the point (x, y) lies within the map; beyond, there is no occluder
  // near it (and NaN is outside).
  bool inside(float x, float y) const {
    return x >= kReach && y >= kReach && x < static_cast<float>(width_) - kReach &&
           y < static_cast<float>(height_) - kReach;
  }
  std::size_t tile(float x, float y) const {
    return static_cast<std::size_t>(static_cast<int>(y) / kTile) * tiles_x_ +
           static_cast<std::size_t>(static_cast<int>(x) / kTile);
  }
  float filter(float x, float y, float depth, float gx, float gy) const;
  void draw(const Mesh& mesh, int index, const std::vector<Eigen::Vector3d>& light_vertices);
  void summarise_tiles();
  void prepare_table(const Eigen::Matrix3d& rotation, double texel);

  int width_ = 0, height_ = 0;  // texels, multiples of kTile
  int tiles_x_ = 0, tiles_y_ = 0;
  float scale_ = 1;
  float bias_ = 0;  // metres
  Eigen::Matrix3f rotation_ = Eigen::Matrix3f::Identity();
  Eigen::Vector2f offset_ = Eigen::Vector2f::Zero();  // texels
  // Per texel, row-major (with slack after the last row): the depth of the nearest triangle
  // facing away from the light, the mesh it belongs to (-1 none), and the table's lit fraction
  // at the texel's centre, as the number of texels of the filter that shut the light off it,
  // 0 to kKernel^2 (empty when the light is not above the table).
  std::vector<float> depth_;
  std::vector<int> ids_;
  std::vector<std::uint8_t> table_;

  // Per tile, over its 3 x 3 neighbourhood: the farthest depth, and the meshes there.
  std::vector<float> far_;
  std::vector<Neighbours> meshes_;
  // Scratch.
  std::vector<float> tile_far_;
  std::vector<Neighbours> tile_meshes_;
  std::vector<std::uint8_t> table_shut_, table_across_;
  std::vector<ScreenVertex> snapped_;
};

}  // namespace vmrd::raster_detail

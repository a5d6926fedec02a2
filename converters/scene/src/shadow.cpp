// Shadow maps: see shadow.hpp.
#include "shadow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vmrd::raster_detail {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kPad = ShadowMap::kKernel + 1;  // texels of margin around the meshes

int round_up(double x, int step) {
  return static_cast<int>(std::ceil(x / step)) * step;
}

}  // namespace

void ShadowMap::build(const std::vector<Mesh>& meshes, const Eigen::Vector3d& towards,
                      double softness, int max_size) {
  width_ = height_ = 0;
  const Eigen::Vector3d ray = -towards.normalized();
  if (!ray.allFinite()) return;
  // A right-handed light frame (x, y, ray), as the camera's (x right, y down, z forward): faces
  // towards the light have a negative area in the map, those away from it a positive one.
  const Eigen::Vector3d helper =
      std::abs(ray.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = helper.cross(ray).normalized(), y = ray.cross(x);
  Eigen::Matrix3d rotation;
  rotation << x.transpose(), y.transpose(), ray.transpose();

  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_y = min_x, max_y = max_x;
  for (const Mesh& mesh : meshes) {
    for (const Eigen::Vector3f& v : mesh.vertices) {
      const Eigen::Vector3d p = rotation * v.cast<double>();
      min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    }
  }
  if (!(min_x <= max_x && min_y <= max_y)) return;  // no vertices
  const double extent = std::max({max_x - min_x, max_y - min_y, 1e-6});
  const int usable = std::max(32, max_size - 2 * kPad - kTile);
  double texel = softness / kKernel;
  if (!(texel > 0) || extent / texel > usable) texel = extent / usable;
  if (!std::isfinite(extent / texel)) return;

  width_ = round_up((max_x - min_x) / texel + 2 * kPad, kTile);
  height_ = round_up((max_y - min_y) / texel + 2 * kPad, kTile);
  tiles_x_ = width_ / kTile;
  tiles_y_ = height_ / kTile;
  scale_ = static_cast<float>(1 / texel);
  rotation_ = rotation.cast<float>();
  offset_ = Eigen::Vector2f(static_cast<float>(kPad - min_x / texel),
                            static_cast<float>(kPad - min_y / texel));
  bias_ = static_cast<float>(0.5 * texel + 2e-4);
  depth_.assign(static_cast<std::size_t>(width_) * height_, kInfinity);

  ids_.assign(depth_.size(), -1);
  std::vector<Eigen::Vector3d> light_vertices;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m];
    light_vertices.clear();
    for (const Eigen::Vector3f& v : mesh.vertices) {
      const Eigen::Vector3d p = rotation * v.cast<double>();
      light_vertices.emplace_back(p.x() / texel + offset_.x(), p.y() / texel + offset_.y(), p.z());
    }
    draw(mesh, static_cast<int>(m), light_vertices);
  }
  summarise_tiles();
  if (ray.z() < -1e-3) prepare_table(rotation, texel);
}

void ShadowMap::draw(const Mesh& mesh, int index,
                     const std::vector<Eigen::Vector3d>& light_vertices) {
  std::vector<ScreenVertex>& snapped = snapped_;
  snapped.resize(light_vertices.size());
  for (std::size_t i = 0; i < light_vertices.size(); ++i) {
    snapped[i].x = std::llround(light_vertices[i].x() * kSubpixel);
    snapped[i].y = std::llround(light_vertices[i].y() * kSubpixel);
  }
  for (const auto& t : mesh.triangles) {
    const ScreenVertex &a = snapped[t[0]], &b = snapped[t[1]], &c = snapped[t[2]];
    if (signed_area2(a, b, c) <= 0) continue;  // faces the light, or edge-on
    // Depth is affine in the map (an orthographic view): a plane through the snapped vertices.
    const double x0 = static_cast<double>(a.x) / kSubpixel,
                 y0 = static_cast<double>(a.y) / kSubpixel;
    const double x1 = static_cast<double>(b.x - a.x) / kSubpixel;
    const double y1 = static_cast<double>(b.y - a.y) / kSubpixel;
    const double x2 = static_cast<double>(c.x - a.x) / kSubpixel;
    const double y2 = static_cast<double>(c.y - a.y) / kSubpixel;
    const double za = light_vertices[t[0]].z();
    const double d1 = light_vertices[t[1]].z() - za, d2 = light_vertices[t[2]].z() - za;
    const double inv_det = 1 / (x1 * y2 - x2 * y1);
    const double gx = (d1 * y2 - d2 * y1) * inv_det, gy = (d2 * x1 - d1 * x2) * inv_det;
    rasterize(a, b, c, width_, height_, [&](int v, int begin, int end) {
      float* row = depth_.data() + static_cast<std::size_t>(v) * width_;
      int* ids = ids_.data() + static_cast<std::size_t>(v) * width_;
      const double at_row = za + gy * (v + 0.5 - y0) + gx * (0.5 - x0);
      for (int u = begin; u < end; ++u) {
        const float d = static_cast<float>(at_row + gx * u);
        if (d < row[u]) {
          row[u] = d;
          ids[u] = index;
        }
      }
    });
  }
}

void ShadowMap::summarise_tiles() {
  const std::size_t tiles = static_cast<std::size_t>(tiles_x_) * tiles_y_;
  tile_far_.assign(tiles, -kInfinity);
  tile_meshes_.assign(tiles, Neighbours{});
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::size_t first = static_cast<std::size_t>(ty * kTile) * width_ + tx * kTile;
      float far = -kInfinity;
      Neighbours meshes;
      int last = -1;
      float last_near = kInfinity;
      for (int j = 0; j < kTile; ++j) {
        const float* depth = depth_.data() + first + static_cast<std::size_t>(j) * width_;
        const int* ids = ids_.data() + first + static_cast<std::size_t>(j) * width_;
        for (int i = 0; i < kTile; ++i) {
          far = std::max(far, depth[i]);
          if (ids[i] == last) {
            last_near = std::min(last_near, depth[i]);
            continue;
          }
          meshes.add(last, last_near);
          last = ids[i];
          last_near = depth[i];
        }
      }
      meshes.add(last, last_near);
      const std::size_t t = static_cast<std::size_t>(ty) * tiles_x_ + tx;
      tile_far_[t] = far;
      tile_meshes_[t] = meshes;
    }
  }
  far_.assign(tiles, -kInfinity);
  meshes_.assign(tiles, Neighbours{});
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::size_t t = static_cast<std::size_t>(ty) * tiles_x_ + tx;
      for (int j = std::max(0, ty - 1); j <= std::min(tiles_y_ - 1, ty + 1); ++j) {
        for (int i = std::max(0, tx - 1); i <= std::min(tiles_x_ - 1, tx + 1); ++i) {
          const std::size_t n = static_cast<std::size_t>(j) * tiles_x_ + i;
          far_[t] = std::max(far_[t], tile_far_[n]);
          meshes_[t].add(tile_meshes_[n]);
        }
      }
    }
  }
}

float ShadowMap::visibility(const Eigen::Vector3f& p, const Eigen::Vector3f& normal,
                            int mesh) const {
  const float x = p.x(), y = p.y();
  if (!inside(x, y)) return 1;
  const std::size_t t = tile(x, y);
  const float others = meshes_[t].nearest_but(mesh);
  if (others == kInfinity) return 1;  // nothing around but the receiver
  // The receiver's plane: its depth changes by gx, gy metres per texel. Steeper than about 75
  // degrees from the rays, the slope is held there (such a surface gets little light anyway).
  const float nz = std::min(normal.z(), -0.25f);
  const float gx = -normal.x() / (nz * scale_), gy = -normal.y() / (nz * scale_);
  const float spread = (std::abs(gx) + std::abs(gy)) * kReach;
  const float threshold = p.z() - bias_;
  if (others >= threshold + spread) return 1;  // no other mesh in front of the receiver's plane
  if (far_[t] < threshold - spread) return 0;  // everything is
  return filter(x, y, threshold, gx, gy);
}

void ShadowMap::prepare_table(const Eigen::Matrix3d& rotation, double texel) {
  // The table z = 0 in light space: depth d = -(r02 u + r12 v) / r22 at (u, v) metres across the
  // rays, that is a plane in the map's texels.
  const double r22 = rotation(2, 2);
  const double gx = -rotation(0, 2) * texel / r22, gy = -rotation(1, 2) * texel / r22;
  const double d0 =
      -(rotation(0, 2) * -offset_.x() * texel + rotation(1, 2) * -offset_.y() * texel) /
      r22;  // at map (0, 0)
  // Which texels shut the light off the table (1) ...
  const std::size_t size = static_cast<std::size_t>(width_) * height_;
  std::vector<std::uint8_t>& shut = table_shut_;
  shut.assign(size, 0);
  const float fx = static_cast<float>(gx);
  for (int v = 0; v < height_; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * width_;
    const float start = static_cast<float>(d0 + gx * 0.5 + gy * (v + 0.5)) - bias_;
    for (int u = 0; u < width_; ++u) {
      shut[row + u] = depth_[row + u] < start + fx * static_cast<float>(u) ? 1 : 0;
    }
  }
  // ... counted over kKernel x kKernel texels about each: the filter at texel centres.
  constexpr int h = kKernel / 2;
  std::vector<std::uint8_t>& across = table_across_;
  across.assign(size, 0);
  for (int v = 0; v < height_; ++v) {
    const std::uint8_t* in = shut.data() + static_cast<std::size_t>(v) * width_;
    std::uint8_t* out = across.data() + static_cast<std::size_t>(v) * width_;
    for (int u = h; u < width_ - h; ++u) {
      int count = 0;
      for (int i = -h; i <= h; ++i) count += in[u + i];
      out[u] = static_cast<std::uint8_t>(count);
    }
  }
  table_.assign(size, 0);
  std::vector<int> count(static_cast<std::size_t>(width_));
  for (int v = h; v < height_ - h; ++v) {
    std::fill(count.begin(), count.end(), 0);
    for (int j = -h; j <= h; ++j) {
      const std::uint8_t* in = across.data() + static_cast<std::size_t>(v + j) * width_;
      for (int u = 0; u < width_; ++u) count[u] += in[u];
    }
    std::uint8_t* out = table_.data() + static_cast<std::size_t>(v) * width_;
    for (int u = 0; u < width_; ++u) out[u] = static_cast<std::uint8_t>(count[u]);
  }
}

float ShadowMap::filter(float x, float y, float threshold, float gx, float gy) const {
  // The square [x - k/2, x + k/2] x [y - k/2, y + k/2] covers texels ix..ix+k by iy..iy+k, the
  // first and last of each only in part.
  constexpr int k = kKernel;
  const float ex = x - k / 2.0f, ey = y - k / 2.0f;
  const int ix = static_cast<int>(std::floor(ex)), iy = static_cast<int>(std::floor(ey));
  const float ax = ex - static_cast<float>(ix), ay = ey - static_cast<float>(iy);
  // The receiver's plane under the centre of texel (ix, iy).
  const float corner = threshold + gx * (static_cast<float>(ix) + 0.5f - x) +
                       gy * (static_cast<float>(iy) + 0.5f - y);
  float total = 0;
  for (int j = 0; j <= k; ++j) {
    const float* row = depth_.data() + static_cast<std::size_t>(iy + j) * width_ + ix;
    const float start = corner + gy * static_cast<float>(j);
    float inner = 0;
    for (int i = 1; i < k; ++i) inner += row[i] >= start + gx * static_cast<float>(i) ? 1.0f : 0.0f;
    const float first = row[0] >= start ? 1 - ax : 0;
    const float last = row[k] >= start + gx * static_cast<float>(k) ? ax : 0;
    const float weight = j == 0 ? 1 - ay : j == k ? ay : 1;
    total += weight * (first + inner + last);
  }
  return total * (1.0f / (k * k));
}

}  // namespace vmrd::raster_detail

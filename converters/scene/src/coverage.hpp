// The exact coverage core of the software renderer, shared by the camera's rasterizer
// (raster.cpp) and the shadow maps (shadow.cpp): fixed-point vertices, the pixel rectangle a
// triangle may cover, and `rasterize`, which hands on the covered pixel centres row by row.
// Private to vmrd::scene.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>

namespace vmrd::raster_detail {

constexpr int kSubpixelBits = 8;
constexpr std::int64_t kSubpixel = 1 << kSubpixelBits;  // fixed-point units per pixel

struct ScreenVertex {
  std::int64_t x = 0, y = 0;  // image coordinates in 1/kSubpixel pixels
  float w = 0;                // 1 / depth
  Eigen::Vector3f nw;         // normal / depth
};

// Pixels u0..u1 (inclusive) by v0..v1; empty when u0 > u1 or v0 > v1.
struct PixelRect {
  int u0, v0, u1, v1;
  bool empty() const { return u0 > u1 || v0 > v1; }
  void unite(const PixelRect& r) {
    if (r.empty()) return;
    if (empty()) {
      *this = r;
      return;
    }
    u0 = std::min(u0, r.u0), v0 = std::min(v0, r.v0), u1 = std::max(u1, r.u1);
    v1 = std::max(v1, r.v1);
  }
};
constexpr PixelRect kNoPixels{0, 0, -1, -1};

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
inline std::int64_t ceil_div(std::int64_t a, std::int64_t b) {  // b > 0
  const std::int64_t q = a / b;
  return (a % b != 0 && a > 0) ? q + 1 : q;
}

// The pixels whose centres (u * kSubpixel + kSubpixel / 2) lie in [min_x, max_x] x [min_y,
// max_y] (fixed point), within a width x height image.
inline PixelRect pixels_within(std::int64_t min_x, std::int64_t min_y, std::int64_t max_x,
                               std::int64_t max_y, int width, int height) {
  constexpr std::int64_t half = kSubpixel / 2;
  return {static_cast<int>(std::max<std::int64_t>(0, ceil_div(min_x - half, kSubpixel))),
          static_cast<int>(std::max<std::int64_t>(0, ceil_div(min_y - half, kSubpixel))),
          static_cast<int>(std::min<std::int64_t>(width - 1, floor_div(max_x - half, kSubpixel))),
          static_cast<int>(std::min<std::int64_t>(height - 1, floor_div(max_y - half, kSubpixel)))};
}

inline std::int64_t signed_area2(const ScreenVertex& a, const ScreenVertex& b,
                                 const ScreenVertex& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The smallest k in [0, last] with f + k s >= 0 (s > 0; f + last s >= 0 > f). Exact: the double
// quotient is at most one off, and the integers below say which way.
inline std::int64_t first_inside(std::int64_t f, std::int64_t s) {
  std::int64_t k = static_cast<std::int64_t>(static_cast<double>(-f) / static_cast<double>(s));
  while (f + k * s < 0) ++k;
  while (k > 0 && f + (k - 1) * s >= 0) --k;
  return k;
}
// The largest k in [0, last] with f + k s >= 0 (s < 0; f >= 0 > f + last s).
inline std::int64_t last_inside(std::int64_t f, std::int64_t s) {
  std::int64_t k = static_cast<std::int64_t>(static_cast<double>(f) / static_cast<double>(-s));
  while (f + k * s < 0) --k;
  while (f + (k + 1) * s >= 0) ++k;
  return k;
}

// Calls span(v, u_begin, u_end) for each row of pixels whose centres the triangle covers
// (signed_area2(a, b, c) > 0). A centre on an edge is covered when the edge is a top or a left
// edge: the top-left rule, which gives a centre on an edge shared by two triangles to exactly
// one of them, and a centre on a vertex shared by a fan to exactly one of its triangles.
template <class Span>
void rasterize(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int width,
               int height, Span&& span) {
  const PixelRect box =
      pixels_within(std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::max({a.x, b.x, c.x}),
                    std::max({a.y, b.y, c.y}), width, height);
  if (box.empty()) return;

  // Edge p -> q: E(x, y) = (q.x - p.x) (y - p.y) - (q.y - p.y) (x - p.x), positive inside.
  // f = E - bias >= 0 is the coverage test, bias 0 on top-left edges and 1 on the others.
  std::int64_t f[3], step_u[3], step_v[3];
  const ScreenVertex* vs[3] = {&a, &b, &c};
  const std::int64_t px = box.u0 * kSubpixel + kSubpixel / 2;
  const std::int64_t py = box.v0 * kSubpixel + kSubpixel / 2;
  for (int i = 0; i < 3; ++i) {
    const ScreenVertex& p = *vs[i];
    const ScreenVertex& q = *vs[(i + 1) % 3];
    const std::int64_t dx = q.x - p.x, dy = q.y - p.y;
    // With y down and this orientation, a top edge runs in +x and a left edge runs up.
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    f[i] = dx * (py - p.y) - dy * (px - p.x) - (top_left ? 0 : 1);
    step_u[i] = -dy * kSubpixel;
    step_v[i] = dx * kSubpixel;
  }
  const std::int64_t last = box.u1 - box.u0;
  if (last < 16) {
    // Narrow: test the pixels of the row; the covered ones are contiguous.
    for (int v = box.v0; v <= box.v1; ++v) {
      std::int64_t e0 = f[0], e1 = f[1], e2 = f[2];
      std::int64_t k = 0;
      for (; k <= last && (e0 | e1 | e2) < 0; ++k) {
        e0 += step_u[0];
        e1 += step_u[1];
        e2 += step_u[2];
      }
      const std::int64_t begin = k;
      for (; k <= last && (e0 | e1 | e2) >= 0; ++k) {
        e0 += step_u[0];
        e1 += step_u[1];
        e2 += step_u[2];
      }
      if (k > begin) span(v, static_cast<int>(box.u0 + begin), static_cast<int>(box.u0 + k));
      for (int i = 0; i < 3; ++i) f[i] += step_v[i];
    }
    return;
  }
  // Wide: solve each edge for the row's span.
  for (int v = box.v0; v <= box.v1; ++v) {
    std::int64_t lo = 0, hi = last;
    for (int i = 0; i < 3 && lo <= hi; ++i) {
      const std::int64_t s = step_u[i], at_end = f[i] + last * s;
      if (s > 0) {
        if (at_end < 0) hi = -1;
        if (f[i] < 0 && at_end >= 0) lo = std::max(lo, first_inside(f[i], s));
      } else if (s < 0) {
        if (f[i] < 0) hi = -1;
        if (f[i] >= 0 && at_end < 0) hi = std::min(hi, last_inside(f[i], s));
      } else if (f[i] < 0) {
        hi = -1;
      }
    }
    if (lo <= hi) span(v, static_cast<int>(box.u0 + lo), static_cast<int>(box.u0 + hi + 1));
    for (int i = 0; i < 3; ++i) f[i] += step_v[i];
  }
}

// An attribute that is affine in the image, f(x, y) = f0 + gx (x - x0) + gy (y - y0).
struct Plane {
  float f0, gx, gy;
};

}  // namespace vmrd::raster_detail

// The software renderer of synthetic scenes.
//
// Coverage is decided in exact integer arithmetic: projected vertices are snapped to 1/256 of a
// pixel and the edge functions are evaluated in 64-bit integers, so the edge function of a
// shared edge seen from its two triangles is exactly the negation of the other, and the
// top-left rule then gives every pixel centre on that edge to exactly one of them. Floating-point
// edge functions cannot promise that. Everything else (depth, normals, shading) is float.
//
// The same code (`for_each_front_triangle` and `rasterize`, coverage.hpp) decides coverage for
// `render` and for `unoccluded_pixel_counts`, so the pixels of an object in a frame are always a
// subset of the ones counted for it alone. Lighting and shadows only change colours: they are
// computed after a pixel has passed the depth test, from its position and normal.
//
// Shadows (shadow.hpp): each light that casts them gets a shadow map of the meshes, drawn with
// the same exact coverage, before anything else; a lit pixel looks itself up in it (the table in
// a precomputed map of the table's lit fraction). Looked-up shares scale that light's diffuse
// and specular terms; ambient light and the other light are untouched.
//
// Conventions the header leaves open: triangles are counter-clockwise seen from outside (their
// front), and only fronts are drawn; triangles are clipped at 1 cm in front of the camera (and
// far outside the image, to bound the integers); the table is matte (ambient and Lambert, no
// highlight); the specular exponent is 32, and highlights have the light's colour. The camera's
// fx and fy must be positive.
//
// Speed (a 640x480 frame of 30 parts): the table is one ray-plane intersection per pixel in
// float with a bilinear, fixed-point texture look-up; triangles are set up once and drawn as
// row spans, with narrow ones scanned and wide ones solved per row; frame buffers are reused.
#include "vmrd/scene/raster.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "coverage.hpp"
#include "shadow.hpp"

namespace vmrd {

Eigen::Vector2d Camera::project(const Eigen::Vector3d& world, double* depth) const {
  const Eigen::Vector3d p = world_to_camera * world;
  if (depth != nullptr) *depth = p.z();
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

// ---------------------------------------------------------------------------------------------
// Meshes

namespace {

struct MeshBuilder {
  Mesh mesh;
  Eigen::Isometry3d to_world;

  int add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    mesh.vertices.push_back((to_world * p).cast<float>());
    mesh.normals.push_back((to_world.linear() * n).normalized().cast<float>());
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  void triangle(int a, int b, int c) { mesh.triangles.push_back({a, b, c}); }
};

// Triangles are counter-clockwise seen from outside: (b - a) x (c - a) points outwards.
void build_box(MeshBuilder& b, const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      // Tangents with u x v = n; corners are built from exact +-h components, so a corner shared
      // by three faces has the same coordinates (to the bit) in each of them.
      int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      if (sign < 0) std::swap(ua, va);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const auto corner = [&](int su, int sv) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[ua] = su * h[ua];
        p[va] = sv * h[va];
        return b.add(p, n);
      };
      const int c0 = corner(-1, -1), c1 = corner(1, -1), c2 = corner(1, 1), c3 = corner(-1, 1);
      b.triangle(c0, c1, c2);
      b.triangle(c0, c2, c3);
    }
  }
}

void build_cylinder(MeshBuilder& b, double radius, double length, int segments) {
  const double h = length / 2;
  std::vector<Eigen::Vector2d> ring(segments);
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * std::numbers::pi * i / segments;
    ring[i] = {std::cos(a), std::sin(a)};
  }
  // Side: smooth normals.
  const int side = static_cast<int>(b.mesh.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const Eigen::Vector3d n(ring[i].x(), ring[i].y(), 0);
    b.add({radius * ring[i].x(), radius * ring[i].y(), -h}, n);
    b.add({radius * ring[i].x(), radius * ring[i].y(), h}, n);
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int bi = side + 2 * i, ti = bi + 1, bj = side + 2 * j, tj = bj + 1;
    b.triangle(bi, bj, tj);
    b.triangle(bi, tj, ti);
  }
  // Caps: flat normals, the same ring positions as the side.
  for (int sign : {1, -1}) {
    const Eigen::Vector3d n(0, 0, sign);
    const int centre = b.add({0, 0, sign * h}, n);
    for (int i = 0; i < segments; ++i)
      b.add({radius * ring[i].x(), radius * ring[i].y(), sign * h}, n);
    for (int i = 0; i < segments; ++i) {
      const int vi = centre + 1 + i, vj = centre + 1 + (i + 1) % segments;
      if (sign > 0) {
        b.triangle(centre, vi, vj);
      } else {
        b.triangle(centre, vj, vi);
      }
    }
  }
}

void build_sphere(MeshBuilder& b, double radius, int rings) {
  const int slices = 2 * rings;
  const auto add = [&](const Eigen::Vector3d& n) { return b.add(radius * n, n); };
  const int north = add({0, 0, 1});
  for (int i = 1; i < rings; ++i) {
    const double phi = std::numbers::pi * i / rings;
    for (int j = 0; j < slices; ++j) {
      const double theta = 2 * std::numbers::pi * j / slices;
      add({std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi)});
    }
  }
  const int south = add({0, 0, -1});
  const auto at = [&](int i, int j) { return north + 1 + (i - 1) * slices + j % slices; };
  for (int j = 0; j < slices; ++j) b.triangle(north, at(1, j), at(1, j + 1));
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < slices; ++j) {
      b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  for (int j = 0; j < slices; ++j) b.triangle(south, at(rings - 1, j + 1), at(rings - 1, j));
}

}  // namespace

Mesh part_mesh(const Part& part, const Eigen::Isometry3d& object_to_world, int id, int segments) {
  MeshBuilder b;
  b.to_world = object_to_world * part.pose;
  b.mesh.color = part.color.cast<float>();
  b.mesh.id = id;
  segments = std::max(segments, 3);
  switch (part.shape) {
    case Shape::box:
      build_box(b, part.size);
      break;
    case Shape::cylinder:
      build_cylinder(b, part.size.x(), part.size.z(), segments);
      break;
    case Shape::sphere:
      build_sphere(b, part.size.x(), segments);
      break;
  }
  return std::move(b.mesh);
}

// ---------------------------------------------------------------------------------------------
// Triangle setup: camera frame, clipping, projection, snapping, culling.

namespace {

using namespace raster_detail;  // NOLINT(google-build-using-namespace): our own private core

constexpr double kNear = 0.01;  // metres
// Projected coordinates are kept within this many pixels outside the image (triangles that go
// further are clipped): |coordinates| < 2^22 units, so edge functions stay below 2^46, exact in
// int64 and in double.
constexpr double kGuardBand = 8192;

struct CameraVertex {
  Eigen::Vector3d p;  // camera frame
  Eigen::Vector3f n;  // camera frame, unit
};

// The camera, the clip planes (a . p + d >= 0 inside) and the image size.
struct View {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  double fx, fy, cx, cy;
  int width, height;
  std::array<Eigen::Vector4d, 5> planes;

  explicit View(const Camera& c)
      : rotation(c.world_to_camera.linear()),
        translation(c.world_to_camera.translation()),
        fx(c.fx),
        fy(c.fy),
        cx(c.cx),
        cy(c.cy),
        width(c.width),
        height(c.height) {
    const double g = kGuardBand;
    planes[0] = {0, 0, 1, -kNear};
    planes[1] = {fx, 0, cx + g, 0};            // x >= -g
    planes[2] = {-fx, 0, width + g - cx, 0};   // x <= width + g
    planes[3] = {0, fy, cy + g, 0};            // y >= -g
    planes[4] = {0, -fy, height + g - cy, 0};  // y <= height + g
  }

  double distance(int plane, const Eigen::Vector3d& p) const {
    const Eigen::Vector4d& q = planes[plane];
    return q.x() * p.x() + q.y() * p.y() + q.z() * p.z() + q.w();
  }
  // Bit i set: outside plane i.
  unsigned outcode(const Eigen::Vector3d& p) const {
    unsigned code = 0;
    for (int i = 0; i < 5; ++i) code |= (distance(i, p) < 0 ? 1u : 0u) << i;
    return code;
  }
  ScreenVertex project(const CameraVertex& v) const {
    ScreenVertex s;
    const double iz = 1 / v.p.z();
    s.x = std::llround((fx * v.p.x() * iz + cx) * kSubpixel);
    s.y = std::llround((fy * v.p.y() * iz + cy) * kSubpixel);
    s.w = static_cast<float>(iz);
    s.nw = v.n * static_cast<float>(iz);
    return s;
  }
};

// The point of edge in-out on a plane. Always computed from the inside vertex, so that an edge
// shared by two triangles (traversed in opposite directions) is cut at the same point.
CameraVertex cut(const CameraVertex& in, double d_in, const CameraVertex& out, double d_out) {
  const double t = d_in / (d_in - d_out);
  CameraVertex v;
  v.p = in.p + t * (out.p - in.p);
  v.n = (in.n + static_cast<float>(t) * (out.n - in.n)).normalized();
  return v;
}

// A mesh's vertices in the camera frame, projected where they are inside every clip plane, and
// the pixels its triangles may cover.
struct PreparedMesh {
  std::vector<CameraVertex> camera;
  std::vector<ScreenVertex> screen;
  std::vector<unsigned> outcodes;
  PixelRect bounds = kNoPixels;
};

void prepare(const Mesh& mesh, const View& view, PreparedMesh& s) {
  const std::size_t n = mesh.vertices.size();
  s.camera.resize(n);
  s.screen.resize(n);
  s.outcodes.resize(n);
  const Eigen::Matrix3f rotation = view.rotation.cast<float>();
  std::int64_t min_x = std::numeric_limits<std::int64_t>::max(), max_x = -min_x;
  std::int64_t min_y = min_x, max_y = max_x;
  bool clipped = false;
  for (std::size_t i = 0; i < n; ++i) {
    CameraVertex& v = s.camera[i];
    v.p = view.rotation * mesh.vertices[i].cast<double>() + view.translation;
    v.n = (rotation * (i < mesh.normals.size() ? mesh.normals[i] : Eigen::Vector3f::UnitZ()))
              .normalized();
    s.outcodes[i] = view.outcode(v.p);
    if (s.outcodes[i] != 0) {
      clipped = true;
      continue;
    }
    const ScreenVertex& p = s.screen[i] = view.project(v);
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  if (clipped) {
    s.bounds = {0, 0, view.width - 1, view.height - 1};  // clipped triangles may go anywhere
  } else if (n > 0) {
    s.bounds = pixels_within(min_x, min_y, max_x, max_y, view.width, view.height);
  } else {
    s.bounds = kNoPixels;
  }
}

// Calls fn(a, b, c) for each triangle of a prepared mesh that faces the camera, after clipping,
// with a, b, c in the order that makes signed_area2 positive (image x right, y down).
template <class Fn>
void for_each_front_triangle(const Mesh& mesh, const View& view, const PreparedMesh& s, Fn&& fn) {
  // Faces towards the camera have a negative area in the image (the camera frame is
  // right-handed and its z points away from the viewer); they are handed on as (a, c, b).
  const auto emit = [&](const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
    if (signed_area2(a, b, c) < 0) fn(a, c, b);
  };
  for (const auto& t : mesh.triangles) {
    assert(t[0] >= 0 && t[1] >= 0 && t[2] >= 0);
    assert(static_cast<std::size_t>(std::max({t[0], t[1], t[2]})) < s.outcodes.size());
    const unsigned oa = s.outcodes[t[0]], ob = s.outcodes[t[1]], oc = s.outcodes[t[2]];
    if ((oa | ob | oc) == 0) {
      emit(s.screen[t[0]], s.screen[t[1]], s.screen[t[2]]);
      continue;
    }
    if ((oa & ob & oc) != 0) continue;  // wholly outside one plane
    // Sutherland-Hodgman against the planes the triangle crosses: at most 3 + 5 vertices.
    std::array<CameraVertex, 8> poly_a, poly_b;
    poly_a[0] = s.camera[t[0]];
    poly_a[1] = s.camera[t[1]];
    poly_a[2] = s.camera[t[2]];
    int count = 3;
    CameraVertex* src = poly_a.data();
    CameraVertex* dst = poly_b.data();
    const unsigned crossed = oa | ob | oc;
    for (int plane = 0; plane < 5 && count >= 3; ++plane) {
      if ((crossed & (1u << plane)) == 0) continue;
      int out = 0;
      for (int i = 0; i < count; ++i) {
        const CameraVertex& p = src[i];
        const CameraVertex& q = src[(i + 1) % count];
        const double dp = view.distance(plane, p.p), dq = view.distance(plane, q.p);
        if (dp >= 0) dst[out++] = p;
        if ((dp >= 0) != (dq >= 0)) dst[out++] = dp >= 0 ? cut(p, dp, q, dq) : cut(q, dq, p, dp);
      }
      count = out;
      std::swap(src, dst);
    }
    if (count < 3) continue;
    std::array<ScreenVertex, 8> proj;
    for (int i = 0; i < count; ++i) proj[i] = view.project(src[i]);
    for (int i = 1; i + 1 < count; ++i) emit(proj[0], proj[i], proj[i + 1]);
  }
}

// The buffers of frames, reused. A fresh 640x480 frame is 3.4 MB that the kernel hands out page
// by page (about 800 page faults, milliseconds on a virtual machine); a buffer is reused once
// whoever got it before has let go of it (only this cache still refers to it).
class BufferCache {
 public:
  cv::Mat get(int rows, int cols, int type) {
    for (cv::Mat& m : slots_) {
      if (!m.empty() && m.rows == rows && m.cols == cols && m.type() == type &&
          std::atomic_ref<int>(m.u->refcount).load(std::memory_order_acquire) == 1) {
        return m;
      }
    }
    cv::Mat& slot = slots_[next_++ % slots_.size()];
    slot = cv::Mat(rows, cols, type);
    return slot;
  }

 private:
  std::array<cv::Mat, 2> slots_;  // two: `frame = render(...)` holds the last one meanwhile
  std::size_t next_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Lights

// A light as a frame draws it.
struct FrameLight {
  Eigen::Vector3d world;           // towards the light, world frame, unit
  Eigen::Vector3f camera;          // the same in the camera frame
  Eigen::Vector3f rgb;             // its colour
  const ShadowMap* map = nullptr;  // null: unshadowed
  // From the camera frame to the map's light space: a point p goes to position p + offset, a
  // normal n to rotation n.
  Eigen::Matrix3f position, rotation;
  Eigen::Vector3f offset;
};

struct FrameLighting {
  std::array<FrameLight, 2> lights;
  int count = 0;
  Eigen::Vector3f ambient;
  float specular = 0;
};

// The lights that shine (a colour above 0 and a direction), key first, with the shadow maps of
// those that cast shadows drawn into `maps`.
FrameLighting frame_lighting(const Lighting& lighting, const std::vector<Mesh>& meshes,
                             const Camera& camera, std::array<ShadowMap, 2>& maps) {
  FrameLighting out;
  out.ambient = lighting.ambient.cast<float>().cwiseMax(0.0f);
  out.specular = static_cast<float>(std::max(0.0, lighting.specular));
  const Eigen::Matrix3d to_camera = camera.world_to_camera.linear();
  const Eigen::Matrix3f to_world = to_camera.transpose().cast<float>();
  const Eigen::Vector3f centre = camera.world_to_camera.inverse().translation().cast<float>();
  for (const DirectionalLight* source : {&lighting.key, &lighting.fill}) {
    const double norm = source->direction.norm();
    if (!(norm > 0) || !std::isfinite(norm) || !(source->color.maxCoeff() > 0)) continue;
    FrameLight& l = out.lights[out.count];
    l.world = source->direction / norm;
    l.camera = (to_camera * l.world).cast<float>();
    l.rgb = source->color.cast<float>().cwiseMax(0.0f);
    l.map = nullptr;
    if (source->shadows) {
      ShadowMap& map = maps[out.count];
      map.build(meshes, l.world, lighting.shadow_softness, lighting.shadow_map_size);
      if (!map.empty()) {
        l.map = &map;
        l.rotation = map.rotation() * to_world;
        const float s = map.texels_per_metre();
        l.position = Eigen::Vector3f(s, s, 1).asDiagonal() * l.rotation;
        l.offset = map.to_light(centre);
      }
    }
    ++out.count;
  }
  return out;
}

// The table

// Texel indices of the repeating texture, k mod n for k >= 0, by look-up where the table allows.
class Wrap {
 public:
  Wrap(int n, double span, int scale) : n_(n), scale_(scale) {
    const std::size_t size = static_cast<std::size_t>(std::min(span + n + 2, 65536.0));
    lut_.resize(size);
    for (std::size_t k = 0; k < size; ++k) lut_[k] = static_cast<int>(k % n) * scale;
  }
  int operator()(int k) const {
    return static_cast<std::size_t>(k) < lut_.size() ? lut_[k] : (k % n_) * scale_;
  }

 private:
  int n_, scale_;
  std::vector<int> lut_;
};

// The table's lighting: matte, its normal +z. Per channel, in 1/2^32: ambient plus the share of
// each light that reaches a point (1 where nothing shadows it).
class TableShade {
 public:
  TableShade(const Lighting& lighting, const FrameLighting& lights) {
    const Eigen::Vector3d ambient = lighting.ambient.cwiseMax(0.0);
    for (int c = 0; c < 3; ++c) ambient_[c] = ambient[c];
    for (int i = 0; i < lights.count; ++i) {
      const FrameLight& l = lights.lights[i];
      const double lambert = std::max(0.0, l.world.z());
      if (lambert == 0) continue;
      Light& t = lights_[count_++];
      // Colours in double, as given, for an unshadowed table to be exactly ambient + Lambert.
      const Eigen::Vector3d rgb = (i == 0 ? lighting.key.color : lighting.fill.color).cwiseMax(0.0);
      for (int c = 0; c < 3; ++c) {
        t.rgb[c] = rgb[c] * lambert;
        t.q[c] = static_cast<std::uint64_t>(std::llround(std::clamp(t.rgb[c], 0.0, 32.0) * 0x1p32));
      }
      t.map = l.map;
      if (t.map != nullptr) {
        const Eigen::Vector3f origin = t.map->to_light(Eigen::Vector3f::Zero());
        t.origin = origin.head<2>();
        t.dx = (t.map->to_light(Eigen::Vector3f::UnitX()) - origin).head<2>();
        t.dy = (t.map->to_light(Eigen::Vector3f::UnitY()) - origin).head<2>();
      }
    }
    for (int c = 0; c < 3; ++c) {
      double shade = ambient_[c];
      for (int i = 0; i < count_; ++i) shade += lights_[i].rgb[c];
      lit_[c] = static_cast<std::uint64_t>(std::llround(std::clamp(shade, 0.0, 64.0) * 0x1p32));
      ambient_q_[c] =
          static_cast<std::uint64_t>(std::llround(std::clamp(ambient_[c], 0.0, 32.0) * 0x1p32));
    }
  }
  // Blue, green, red of the point (x, y), in 1/2^32.
  void at(float x, float y, std::uint64_t* bgr) const {
    float share[2] = {1, 1};
    bool lit = true;
    for (int i = 0; i < count_; ++i) {
      const Light& t = lights_[i];
      if (t.map == nullptr) continue;
      const Eigen::Vector2f q = t.origin + x * t.dx + y * t.dy;
      share[i] = t.map->table_visibility(q.x(), q.y());
      lit = lit && share[i] == 1;
    }
    if (lit) {
      for (int c = 0; c < 3; ++c) bgr[c] = lit_[2 - c];
      return;
    }
    // Shares in 1/2^16.
    std::uint64_t q[2];
    for (int i = 0; i < 2; ++i) q[i] = static_cast<std::uint64_t>(share[i] * 65536.0f + 0.5f);
    for (int c = 0; c < 3; ++c) {
      std::uint64_t shade = ambient_q_[2 - c];
      for (int i = 0; i < count_; ++i) shade += (lights_[i].q[2 - c] * q[i]) >> 16;
      bgr[c] = shade;
    }
  }

 private:
  struct Light {
    double rgb[3] = {0, 0, 0};       // colour times Lambert
    std::uint64_t q[3] = {0, 0, 0};  // the same in 1/2^32
    const ShadowMap* map = nullptr;
    Eigen::Vector2f origin, dx, dy;  // map coordinates of the table's origin, +x, +y
  };
  double ambient_[3];
  Light lights_[2];
  int count_ = 0;
  std::uint64_t lit_[3], ambient_q_[3];  // red, green, blue
};

void draw_table(const Table& table, const Camera& camera, const TableShade& shade, Frame& frame) {
  const Eigen::Isometry3d to_world = camera.world_to_camera.inverse();
  const Eigen::Matrix3d r = to_world.linear();
  const Eigen::Vector3d centre = to_world.translation();
  if (!(table.half_size > 0) || centre.z() == 0) return;

  cv::Mat texture = table.texture;
  if (texture.empty()) {
    texture = cv::Mat(1, 1, CV_8UC3, cv::Scalar(150, 150, 150));
  } else {
    if (texture.depth() != CV_8U) {
      throw std::invalid_argument("render: the table texture is not 8-bit");
    }
    if (!(table.texture_period > 0)) {
      throw std::invalid_argument("render: the table's texture period is not positive");
    }
    if (texture.channels() == 1) cv::cvtColor(texture, texture, cv::COLOR_GRAY2BGR);
    if (texture.channels() == 4) cv::cvtColor(texture, texture, cv::COLOR_BGRA2BGR);
    if (texture.channels() != 3)
      throw std::invalid_argument("render: the table texture is not BGR");
    if (!texture.isContinuous()) texture = texture.clone();
  }
  const int tex_w = texture.cols, tex_h = texture.rows;
  const std::uint8_t* texels = texture.ptr<std::uint8_t>();

  // Texel coordinates of the table point (x, y), made positive: s = (x + half) * to_texel +
  // n - 0.5 (texel centres at half-integers, one period added), in 1/256 of a texel.
  const double half = table.half_size;
  const double to_texel_x = tex_w / table.texture_period, to_texel_y = tex_h / table.texture_period;
  const Wrap column(tex_w, 2 * half * to_texel_x, 3),
      row_offset(tex_h, 2 * half * to_texel_y, 3 * tex_w);
  const float sx_scale = static_cast<float>(to_texel_x * 256);
  const float sy_scale = static_cast<float>(to_texel_y * 256);
  const float sx_offset = static_cast<float>((half * to_texel_x + tex_w - 0.5) * 256);
  const float sy_offset = static_cast<float>((half * to_texel_y + tex_h - 0.5) * 256);
  const float half_f = static_cast<float>(half);

  // The ray of pixel (u, v), in the world, per unit of depth: d = d0 + u du + v dv. Float: the
  // depth comes out within a few 1e-7 of itself.
  const Eigen::Vector3d du = r.col(0) / camera.fx, dv = r.col(1) / camera.fy;
  const Eigen::Vector3d d0 = r.col(2) + (0.5 - camera.cx) * du + (0.5 - camera.cy) * dv;
  const Eigen::Vector3f duf = du.cast<float>();
  const float cx = static_cast<float>(centre.x()), cy = static_cast<float>(centre.y());
  const float cz = static_cast<float>(centre.z()), near = static_cast<float>(kNear);
  for (int v = 0; v < frame.bgr.rows; ++v) {
    std::uint8_t* bgr = frame.bgr.ptr<std::uint8_t>(v);
    float* depth = frame.depth.ptr<float>(v);
    const Eigen::Vector3f row = (d0 + v * dv).cast<float>();
    for (int u = 0; u < frame.bgr.cols; ++u) {
      const float uf = static_cast<float>(u);
      const float t = -cz / (row.z() + uf * duf.z());  // depth of the plane z = 0 on this ray
      if (!(t >= near)) continue;
      const float x = cx + t * (row.x() + uf * duf.x()), y = cy + t * (row.y() + uf * duf.y());
      if (!(std::abs(x) <= half_f && std::abs(y) <= half_f)) continue;
      // Bilinear, 8-bit weights.
      const int qx = static_cast<int>(x * sx_scale + sx_offset);
      const int qy = static_cast<int>(y * sy_scale + sy_offset);
      const int ax = qx & 255, ay = qy & 255;
      const int c0 = column(qx >> 8), c1 = column((qx >> 8) + 1);
      const int r0 = row_offset(qy >> 8), r1 = row_offset((qy >> 8) + 1);
      const std::uint8_t* t00 = texels + r0 + c0;
      const std::uint8_t* t01 = texels + r0 + c1;
      const std::uint8_t* t10 = texels + r1 + c0;
      const std::uint8_t* t11 = texels + r1 + c1;
      std::uint64_t shade_q[3];
      shade.at(x, y, shade_q);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t top = t00[k] * (256 - ax) + t01[k] * ax;
        const std::uint32_t bottom = t10[k] * (256 - ax) + t11[k] * ax;
        const std::uint64_t value = top * (256 - ay) + bottom * ay;  // texel * 2^16
        const std::uint64_t shaded = (value * shade_q[k] + (std::uint64_t{1} << 47)) >> 48;
        bgr[3 * u + k] = static_cast<std::uint8_t>(std::min<std::uint64_t>(255, shaded));
      }
      depth[u] = t;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The meshes

// The colour of a pixel of meshes[mesh] (BGR into `bgr`): albedo `rgb` (0 to 255), camera-frame
// position `p`, unit normal `n`, unit vector `e` towards the eye. Lambert and Blinn-Phong
// (exponent 32) per light, the share of the light that reaches p from its shadow map.
inline void shade_object(const FrameLighting& lights, int mesh, const Eigen::Vector3f& rgb,
                         const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                         const Eigen::Vector3f& e, std::uint8_t* bgr) {
  Eigen::Vector3f diffuse = lights.ambient, highlight = Eigen::Vector3f::Zero();
  for (int i = 0; i < lights.count; ++i) {
    const FrameLight& l = lights.lights[i];
    const float lambert = n.dot(l.camera);
    if (!(lambert > 0)) continue;
    float share = 1;
    if (l.map != nullptr) {
      const Eigen::Vector3f q = l.position.lazyProduct(p) + l.offset;
      if (!l.map->clear(q, mesh)) {
        share = l.map->visibility(q, l.rotation.lazyProduct(n), mesh);
        if (!(share > 0)) continue;
      }
    }
    const Eigen::Vector3f h = l.camera + e;
    const float hh = h.squaredNorm();
    float s = hh > 0 ? std::max(0.0f, n.dot(h) / std::sqrt(hh)) : 0.0f;
    s *= s;  // s^32
    s *= s;
    s *= s;
    s *= s;
    s *= s;
    diffuse += (lambert * share) * l.rgb;
    highlight += (lights.specular * s * share * 255.0f) * l.rgb;
  }
  const Eigen::Vector3f c = rgb.cwiseProduct(diffuse) + highlight;
  bgr[0] = static_cast<std::uint8_t>(std::min(255.0f, c.z()) + 0.5f);
  bgr[1] = static_cast<std::uint8_t>(std::min(255.0f, c.y()) + 0.5f);
  bgr[2] = static_cast<std::uint8_t>(std::min(255.0f, c.x()) + 0.5f);
}

void draw_meshes(const std::vector<Mesh>& meshes, const Camera& camera, const View& view,
                 const FrameLighting& lights, Frame& frame) {
  const float ifx = static_cast<float>(1 / camera.fx), ify = static_cast<float>(1 / camera.fy);
  const float cx = static_cast<float>(camera.cx), cy = static_cast<float>(camera.cy);
  PreparedMesh prepared;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m];
    const int index = static_cast<int>(m);
    const Eigen::Vector3f rgb = mesh.color.cwiseMax(0.0f) * 255.0f;
    const int id = mesh.id;
    prepare(mesh, view, prepared);
    if (prepared.bounds.empty()) continue;
    for_each_front_triangle(
        mesh, view, prepared,
        [&](const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
          // Attribute planes from the snapped vertices, relative to a.
          const double x0 = static_cast<double>(a.x) / kSubpixel;
          const double y0 = static_cast<double>(a.y) / kSubpixel;
          const double x1 = static_cast<double>(b.x - a.x) / kSubpixel;
          const double y1 = static_cast<double>(b.y - a.y) / kSubpixel;
          const double x2 = static_cast<double>(c.x - a.x) / kSubpixel;
          const double y2 = static_cast<double>(c.y - a.y) / kSubpixel;
          const double inv_det = 1 / (x1 * y2 - x2 * y1);
          const auto plane = [&](float f0, float f1, float f2) {
            const double d1 = f1 - f0, d2 = f2 - f0;
            return Plane{f0, static_cast<float>((d1 * y2 - d2 * y1) * inv_det),
                         static_cast<float>((d2 * x1 - d1 * x2) * inv_det)};
          };
          const Plane pw = plane(a.w, b.w, c.w);
          const Plane pnx = plane(a.nw.x(), b.nw.x(), c.nw.x());
          const Plane pny = plane(a.nw.y(), b.nw.y(), c.nw.y());
          const Plane pnz = plane(a.nw.z(), b.nw.z(), c.nw.z());
          const float fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0);

          rasterize(a, b, c, view.width, view.height, [&](int v, int begin, int end) {
            const float dy = static_cast<float>(v) + 0.5f - fy0;
            const float rw = pw.f0 + pw.gy * dy, rnx = pnx.f0 + pnx.gy * dy;
            const float rny = pny.f0 + pny.gy * dy, rnz = pnz.f0 + pnz.gy * dy;
            const float ray_y = (static_cast<float>(v) + 0.5f - cy) * ify;
            std::uint8_t* bgr = frame.bgr.ptr<std::uint8_t>(v);
            float* depth = frame.depth.ptr<float>(v);
            std::int32_t* ids = frame.ids.ptr<std::int32_t>(v);
            for (int u = begin; u < end; ++u) {
              const float dx = static_cast<float>(u) + 0.5f - fx0;
              const float w = rw + pw.gx * dx;
              if (!(w > 0)) continue;
              const float z = 1 / w;
              if (!(z < depth[u])) continue;
              depth[u] = z;
              ids[u] = id;
              // Normal / depth is affine in the image, and has the direction of the normal.
              const Eigen::Vector3f nw(rnx + pnx.gx * dx, rny + pny.gx * dx, rnz + pnz.gx * dx);
              const float nn = nw.squaredNorm();
              const Eigen::Vector3f n = nn > 0 ? Eigen::Vector3f(nw / std::sqrt(nn)) : nw;
              const Eigen::Vector3f ray((static_cast<float>(u) + 0.5f - cx) * ifx, ray_y, 1);
              shade_object(lights, index, rgb, z * ray, n, -ray / ray.norm(), bgr + 3 * u);
            }
          });
        });
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Frame render(const Table& table, const std::vector<Mesh>& meshes, const Camera& camera,
             const Lighting& lighting) {
  thread_local BufferCache bgr_cache, depth_cache, ids_cache;
  thread_local std::array<ShadowMap, 2> shadow_maps;
  Frame frame;
  if (camera.width <= 0 || camera.height <= 0) {
    frame.bgr = cv::Mat(0, 0, CV_8UC3);
    frame.depth = cv::Mat(0, 0, CV_32F);
    frame.ids = cv::Mat(0, 0, CV_32S);
    return frame;
  }
  frame.bgr = bgr_cache.get(camera.height, camera.width, CV_8UC3);
  frame.depth = depth_cache.get(camera.height, camera.width, CV_32F);
  frame.ids = ids_cache.get(camera.height, camera.width, CV_32S);
  frame.bgr.setTo(cv::Scalar(table.background[0], table.background[1], table.background[2]));
  frame.depth.setTo(cv::Scalar(std::numeric_limits<float>::infinity()));
  frame.ids.setTo(cv::Scalar(-1));

  assert(camera.fx > 0 && camera.fy > 0);
  const View view(camera);
  const FrameLighting lights = frame_lighting(lighting, meshes, camera, shadow_maps);
  draw_table(table, camera, TableShade(lighting, lights), frame);
  draw_meshes(meshes, camera, view, lights, frame);
  return frame;
}

std::vector<int> unoccluded_pixel_counts(const std::vector<Mesh>& meshes, const Camera& camera,
                                         int count) {
  std::vector<int> counts(std::max(count, 0), 0);
  if (count <= 0 || camera.width <= 0 || camera.height <= 0) return counts;
  std::vector<std::vector<const Mesh*>> by_id(count);
  for (const Mesh& mesh : meshes) {
    if (mesh.id >= 0 && mesh.id < count) by_id[mesh.id].push_back(&mesh);
  }
  assert(camera.fx > 0 && camera.fy > 0);
  // One object at a time: its meshes prepared, then drawn into a bitmap of the pixels they may
  // cover (a pixel its own parts cover twice is counted once).
  const View view(camera);
  std::vector<PreparedMesh> prepared;
  std::vector<std::uint8_t> bitmap;
  for (int id = 0; id < count; ++id) {
    const std::vector<const Mesh*>& parts = by_id[id];
    if (prepared.size() < parts.size()) prepared.resize(parts.size());
    PixelRect bounds = kNoPixels;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      prepare(*parts[i], view, prepared[i]);
      bounds.unite(prepared[i].bounds);
    }
    if (bounds.empty()) continue;
    const int stride = bounds.u1 - bounds.u0 + 1;
    bitmap.assign(static_cast<std::size_t>(stride) * (bounds.v1 - bounds.v0 + 1), 0);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      for_each_front_triangle(
          *parts[i], view, prepared[i],
          [&](const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
            rasterize(a, b, c, view.width, view.height, [&](int v, int begin, int end) {
              assert(v >= bounds.v0 && v <= bounds.v1 && begin >= bounds.u0 &&
                     end <= bounds.u1 + 1);
              std::memset(bitmap.data() + static_cast<std::size_t>(v - bounds.v0) * stride +
                              (begin - bounds.u0),
                          1, static_cast<std::size_t>(end - begin));
            });
          });
    }
    counts[id] = static_cast<int>(std::count(bitmap.begin(), bitmap.end(), std::uint8_t{1}));
  }
  return counts;
}

}  // namespace vmrd

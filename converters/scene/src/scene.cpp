// Placing objects: rejection sampling over a few kinds of placement (on the table, on another
// object, across two others, against another, just behind another). Each candidate is kept only
// when it is physically plausible: no volume overlap with any object (bounding boxes, which
// touching does not count as), its centre of mass over the hull of its contact patches, each
// support carrying a real patch, and no object touching it from below that is not a support.
#include "vmrd/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "vmrd/classes.hpp"

namespace vmrd {

namespace {

using Polygon = std::vector<Eigen::Vector2d>;

constexpr double kFlat = 1e-9;             // |cos| below this: an axis is horizontal
constexpr double kHeightTolerance = 1e-7;  // metres: faces at one height touch
constexpr double kMinPatch = 1.5e-4;       // m^2: the least contact a support must give (1.5 cm^2)
constexpr double kComMargin = 0.003;       // m: the centre of mass this far inside the contacts
constexpr double kOverlapArea = 1e-7;      // m^2: footprints sharing less than this only touch

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Polygon rectangle(const Eigen::Vector2d& centre, const Eigen::Vector2d& u, double half_u,
                  const Eigen::Vector2d& v, double half_v) {
  return {centre - u * half_u - v * half_v, centre + u * half_u - v * half_v,
          centre + u * half_u + v * half_v, centre - u * half_u + v * half_v};
}

Polygon disc(const Eigen::Vector2d& centre, double r, int sides = 16) {
  Polygon p;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides;
    p.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  return p;
}

// Counter-clockwise order (the intersection and containment tests rely on it).
Polygon ccw(Polygon p) {
  if (polygon_area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

// Half the extent of a part along world z.
double half_height(const Part& part) {
  const Eigen::Matrix3d r = part.pose.linear();
  switch (part.shape) {
    case Shape::box:
      return 0.5 * (std::abs(r(2, 0)) * part.size.x() + std::abs(r(2, 1)) * part.size.y() +
                    std::abs(r(2, 2)) * part.size.z());
    case Shape::cylinder: {
      const double c = std::abs(r(2, 2));
      return c * part.size.z() / 2 + std::sqrt(std::max(0.0, 1 - c * c)) * part.size.x();
    }
    case Shape::sphere:
      return part.size.x();
  }
  return 0;
}

// The horizontal face of a part (its top when `top`, else its bottom), when it has one.
std::optional<Polygon> horizontal_face(const Part& part, bool top) {
  const Eigen::Matrix3d r = part.pose.linear();
  const Eigen::Vector2d c = part.pose.translation().head<2>();
  switch (part.shape) {
    case Shape::box:
      for (int k = 0; k < 3; ++k) {
        if (std::abs(std::abs(r(2, k)) - 1) > kFlat) continue;
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const Eigen::Vector2d u = r.col(a).head<2>().normalized();
        const Eigen::Vector2d v = r.col(b).head<2>().normalized();
        return ccw(rectangle(c, u, part.size[a] / 2, v, part.size[b] / 2));
      }
      return std::nullopt;
    case Shape::cylinder:
      if (std::abs(std::abs(r(2, 2)) - 1) <= kFlat) return ccw(disc(c, part.size.x()));
      if (!top && std::abs(r(2, 2)) <= kFlat) {
        // Lying on its side: a line of contact, taken as a strip 4 mm wide.
        const Eigen::Vector2d u = r.col(2).head<2>().normalized();
        const Eigen::Vector2d v(-u.y(), u.x());
        return ccw(rectangle(c, u, part.size.z() / 2, v, 0.002));
      }
      return std::nullopt;
    case Shape::sphere:
      if (top) return std::nullopt;
      // A point of contact, taken as a small patch.
      return ccw(rectangle(c, {1, 0}, part.size.x() * 0.2, {0, 1}, part.size.x() * 0.2));
  }
  return std::nullopt;
}

Polygon transformed(const Polygon& p, const Eigen::Vector2d& t, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Polygon out;
  out.reserve(p.size());
  for (const Eigen::Vector2d& q : p) {
    out.emplace_back(c * q.x() - s * q.y() + t.x(), s * q.x() + c * q.y() + t.y());
  }
  return out;
}

// A candidate's shapes in the world.
struct Placed {
  Polygon footprint;
  std::vector<Polygon> tops, bases;
  double bottom = 0, top = 0;
  Eigen::Vector2d com;
};

Placed place(const ModelGeometry& g, const PlacedObject& o) {
  Placed p;
  const Eigen::Vector2d t = o.position.head<2>();
  p.footprint = transformed(g.footprint, t, o.yaw);
  for (const Polygon& f : g.top_faces) p.tops.push_back(transformed(f, t, o.yaw));
  for (const Polygon& f : g.base_faces) p.bases.push_back(transformed(f, t, o.yaw));
  p.bottom = o.position.z();
  p.top = o.position.z() + g.height;
  p.com = transformed({g.com_xy}, t, o.yaw)[0];
  return p;
}

// Contact area between the bases of `upper` and the tops of `lower` (0 unless at one height).
double contact_area(const Placed& upper, const Placed& lower, Polygon* points = nullptr) {
  if (std::abs(upper.bottom - lower.top) > kHeightTolerance) return 0;
  double area = 0;
  for (const Polygon& b : upper.bases) {
    for (const Polygon& t : lower.tops) {
      const Polygon patch = convex_intersection(b, t);
      const double a = std::abs(polygon_area(patch));
      if (a <= 0) continue;
      area += a;
      if (points) points->insert(points->end(), patch.begin(), patch.end());
    }
  }
  return area;
}

bool volumes_overlap(const Placed& a, const Placed& b) {
  if (std::min(a.top, b.top) - std::max(a.bottom, b.bottom) <= kHeightTolerance) return false;
  return std::abs(polygon_area(convex_intersection(a.footprint, b.footprint))) > kOverlapArea;
}

}  // namespace

double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return a / 2;
}

std::vector<Eigen::Vector2d> convex_intersection(const std::vector<Eigen::Vector2d>& a,
                                                 const std::vector<Eigen::Vector2d>& b) {
  // Sutherland-Hodgman: clip a by each edge of b (both counter-clockwise).
  Polygon out = a;
  for (std::size_t k = 0; k < b.size() && !out.empty(); ++k) {
    const Eigen::Vector2d p = b[k], q = b[(k + 1) % b.size()];
    const Eigen::Vector2d e = q - p;
    Polygon in = std::move(out);
    out.clear();
    for (std::size_t m = 0; m < in.size(); ++m) {
      const Eigen::Vector2d s = in[m], t = in[(m + 1) % in.size()];
      const double ds = cross(e, s - p), dt = cross(e, t - p);
      if (ds >= 0) out.push_back(s);
      if ((ds >= 0) != (dt >= 0)) out.push_back(s + (t - s) * (ds / (ds - dt)));
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  Polygon h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool inside_convex(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p,
                   double margin) {
  if (poly.size() < 3) return false;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d e = poly[(k + 1) % poly.size()] - poly[k];
    const double n = e.norm();
    if (n == 0) continue;
    if (cross(e, p - poly[k]) / n < margin) return false;
  }
  return true;
}

Eigen::Isometry3d PlacedObject::pose() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(position);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

ModelGeometry analyse_model(const ObjectModel& model) {
  ModelGeometry g;
  const Eigen::Vector3d lo = model.bounds.min(), hi = model.bounds.max();
  g.footprint = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  g.height = hi.z() - lo.z();
  g.com_xy = model.com.head<2>();
  for (const Part& part : model.parts) {
    const double z = part.pose.translation().z(), h = half_height(part);
    if (std::abs(z + h - hi.z()) <= kHeightTolerance) {
      if (auto f = horizontal_face(part, true)) g.top_faces.push_back(*f);
    }
    if (std::abs(z - h - lo.z()) <= kHeightTolerance) {
      if (auto f = horizontal_face(part, false)) g.base_faces.push_back(*f);
    }
  }
  return g;
}

SceneComposer::SceneComposer(std::vector<ObjectModel> library) : library_(std::move(library)) {
  std::vector<std::string> keys;
  for (std::size_t m = 0; m < library_.size(); ++m) {
    geometry_.push_back(analyse_model(library_[m]));
    const std::string key = class_key(library_[m].class_name);
    auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      models_of_class_.emplace_back();
      it = keys.end() - 1;
    }
    models_of_class_[it - keys.begin()].push_back(static_cast<int>(m));
  }
}

bool SceneComposer::rests_on(const Scene& scene, int child, int parent) const {
  const PlacedObject& c = scene.objects[child];
  const PlacedObject& p = scene.objects[parent];
  return contact_area(place(geometry_[c.model], c), place(geometry_[p.model], p)) > 0;
}

bool SceneComposer::overlap(const Scene& scene, int a, int b) const {
  const PlacedObject& x = scene.objects[a];
  const PlacedObject& y = scene.objects[b];
  return volumes_overlap(place(geometry_[x.model], x), place(geometry_[y.model], y));
}

namespace {

// One composition in progress: the composer's models, the random draws, and the objects placed so
// far (the scene's objects and their placed geometry, in step).
class Composition {
 public:
  Composition(const std::vector<ObjectModel>& library, const std::vector<ModelGeometry>& geometry,
              const std::vector<std::vector<int>>& models_of_class, std::mt19937_64& rng,
              const SceneOptions& options)
      : library_(library),
        geometry_(geometry),
        models_of_class_(models_of_class),
        rng_(rng),
        options_(options) {}

  // The composed scene, built by the steps below.
  Scene run() {
    const int target = std::uniform_int_distribution<int>(
        std::max(1, options_.min_objects),
        std::max(options_.min_objects, options_.max_objects))(rng_);
    // Sometimes first an object lying across two others (a notebook on two boxes).
    if (target >= 3 && unit_(rng_) < options_.bridge_chance) place_bridge();
    int failures = 0;
    while (static_cast<int>(scene_.objects.size()) < target && failures < 4) {
      if (!place_one()) ++failures;
    }
    return std::move(scene_);
  }

 private:
  static constexpr double kTwoPi = 2 * std::numbers::pi;

  // A uniform draw in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit_(rng_); }

  // A uniform draw of a position in [0, n).
  std::size_t pick(std::size_t n) {
    return static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_));
  }

  // A model of a random class (each class as likely), then a random model of that class.
  int random_model() {
    const std::vector<int>& models = models_of_class_[pick(models_of_class_.size())];
    return models[pick(models.size())];
  }

  // Whether `o` (with its supports set) fits among the objects placed so far.
  bool fits(const PlacedObject& o) const {
    const Placed p = place(geometry_[o.model], o);
    const double limit = options_.area_half_size + 0.15;
    for (const Eigen::Vector2d& q : p.footprint) {
      if (std::abs(q.x()) > limit || std::abs(q.y()) > limit) return false;
    }
    Polygon contacts;
    for (std::size_t k = 0; k < placed_.size(); ++k) {
      const bool support =
          std::find(o.supports.begin(), o.supports.end(), static_cast<int>(k)) != o.supports.end();
      if (volumes_overlap(p, placed_[k])) return false;
      const double below = contact_area(p, placed_[k], support ? &contacts : nullptr);
      if (support && below < kMinPatch) return false;
      if (!support && below > 0) return false;  // touching from below: it would be a parent
      if (contact_area(placed_[k], p) > 0) return false;  // something already resting on it
    }
    if (!o.supports.empty() && !inside_convex(convex_hull(contacts), p.com, kComMargin)) {
      return false;
    }
    return true;
  }

  // Adds `o` to the scene.
  void add(const PlacedObject& o) {
    placed_.push_back(place(geometry_[o.model], o));
    scene_.objects.push_back(o);
  }

  // Takes the last `count` objects off the scene.
  void remove_last(std::size_t count) {
    scene_.objects.resize(scene_.objects.size() - count);
    placed_.resize(placed_.size() - count);
  }

  // The model on the table at a random position and yaw.
  PlacedObject on_table(int model) {
    PlacedObject o;
    o.model = model;
    o.position = {uniform(-options_.area_half_size, options_.area_half_size),
                  uniform(-options_.area_half_size, options_.area_half_size), 0};
    o.yaw = uniform(0, kTwoPi);
    return o;
  }

  // Half extents of a model's footprint along its own x and y.
  Eigen::Vector2d half_extents(int model) const {
    const Eigen::AlignedBox3d& b = library_[model].bounds;
    return Eigen::Vector2d((b.max().x() - b.min().x()) / 2, (b.max().y() - b.min().y()) / 2);
  }

  // An object lying across two others of one model, tried up to options.attempts times.
  void place_bridge() {
    for (int attempt = 0; attempt < options_.attempts; ++attempt) {
      const int child = random_model();
      const int support = random_model();
      const Eigen::Vector2d hc = half_extents(child), hs = half_extents(support);
      const double length = 2 * std::max(hc.x(), hc.y());
      const bool along_x = hc.x() >= hc.y();
      if (geometry_[child].base_faces.empty() || geometry_[support].top_faces.empty() ||
          length < 0.12) {
        continue;
      }
      const double support_extent = 2 * (along_x ? hs.x() : hs.y());
      const double spacing = uniform(0.5, 0.8) * length;
      if (spacing - support_extent < 0.01) continue;  // the supports must stand apart
      PlacedObject c = on_table(child);
      const Eigen::Vector2d u(std::cos(c.yaw), std::sin(c.yaw));
      const Eigen::Vector2d axis = along_x ? u : Eigen::Vector2d(-u.y(), u.x());
      PlacedObject s1, s2;
      s1.model = s2.model = support;
      s1.yaw = s2.yaw = c.yaw;
      s1.position << c.position.head<2>() - axis * spacing / 2, 0;
      s2.position << c.position.head<2>() + axis * spacing / 2, 0;
      c.position.z() = geometry_[support].height;
      if (!fits(s1)) continue;
      add(s1);
      if (!fits(s2)) {
        remove_last(1);
        continue;
      }
      add(s2);
      c.supports = {0 + static_cast<int>(scene_.objects.size()) - 2,
                    static_cast<int>(scene_.objects.size()) - 1};
      if (!fits(c)) {
        remove_last(2);
        continue;
      }
      add(c);
      break;
    }
  }

  // On another object: its centre of mass over a point of one of the support's tops; none when
  // the draw misses.
  std::optional<PlacedObject> stacked(int model) {
    const int s = static_cast<int>(pick(scene_.objects.size()));
    const Placed& sp = placed_[s];
    if (sp.tops.empty()) return std::nullopt;
    const Polygon& face = sp.tops[pick(sp.tops.size())];
    Eigen::Vector2d lo = face[0], hi = face[0];
    for (const Eigen::Vector2d& q : face) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    Eigen::Vector2d p(uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()));
    if (!inside_convex(face, p)) return std::nullopt;
    PlacedObject o;
    o.model = model;
    o.yaw = uniform(0, kTwoPi);
    const double c = std::cos(o.yaw), sn = std::sin(o.yaw);
    const Eigen::Vector2d com = geometry_[model].com_xy;
    o.position << p.x() - (c * com.x() - sn * com.y()), p.y() - (sn * com.x() + c * com.y()),
        sp.top;
    o.supports = {s};
    return o;
  }

  // The positions of the objects standing on the table.
  std::vector<int> on_floor() const {
    std::vector<int> out;
    for (std::size_t k = 0; k < scene_.objects.size(); ++k) {
      if (scene_.objects[k].supports.empty()) out.push_back(static_cast<int>(k));
    }
    return out;
  }

  // Against one of the objects `on_floor` on the table, side by side (touching, when `touch`),
  // or a little behind it.
  PlacedObject beside(int model, bool touch, const std::vector<int>& on_floor) {
    PlacedObject o;
    const PlacedObject& a = scene_.objects[on_floor[pick(on_floor.size())]];
    const bool turned = unit_(rng_) < 0.5;
    o.model = model;
    o.yaw = a.yaw + (turned ? std::numbers::pi / 2 : 0);
    const int side = static_cast<int>(pick(4));
    const Eigen::Vector2d ua(std::cos(a.yaw), std::sin(a.yaw)), va(-ua.y(), ua.x());
    const Eigen::Vector2d dir = side == 0 ? ua : side == 1 ? -ua : side == 2 ? va : -va;
    const bool along_x = side < 2;
    const Eigen::Vector2d ha = half_extents(a.model), hb = half_extents(model);
    // The new object's half extent along dir: its x or y, depending on the turn.
    const double hb_dir = (along_x != turned) ? hb.x() : hb.y();
    const double hb_side = (along_x != turned) ? hb.y() : hb.x();
    const double ha_dir = along_x ? ha.x() : ha.y();
    const double ha_side = along_x ? ha.y() : ha.x();
    const double gap = touch ? 0.0 : uniform(0.01, 0.04);  // else: a gap of 1 to 4 cm
    const Eigen::Vector2d perp(-dir.y(), dir.x());
    const double shift = uniform(-1, 1) * 0.8 * std::min(ha_side, hb_side);
    // The footprints are centred on the object origins (normalised models).
    const Eigen::Vector2d centre =
        a.position.head<2>() + dir * (ha_dir + hb_dir + gap) + perp * shift;
    o.position << centre, 0;
    return o;
  }

  // One more object of a random model, by a random kind of placement, tried up to
  // options.attempts times; whether it was placed.
  bool place_one() {
    const int model = random_model();
    const double r = unit_(rng_);
    for (int attempt = 0; attempt < options_.attempts; ++attempt) {
      PlacedObject o;
      if (r < options_.stack_chance && !scene_.objects.empty() &&
          !geometry_[model].base_faces.empty()) {
        std::optional<PlacedObject> s = stacked(model);
        if (!s) continue;
        o = std::move(*s);
      } else if (r < options_.stack_chance + options_.touch_chance + options_.behind_chance &&
                 !scene_.objects.empty()) {
        const std::vector<int> floor = on_floor();
        if (floor.empty()) break;
        o = beside(model, r < options_.stack_chance + options_.touch_chance, floor);
      } else {
        o = on_table(model);
      }
      if (fits(o)) {
        add(o);
        return true;
      }
    }
    return false;
  }

  const std::vector<ObjectModel>& library_;
  const std::vector<ModelGeometry>& geometry_;
  const std::vector<std::vector<int>>& models_of_class_;
  std::mt19937_64& rng_;
  const SceneOptions& options_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  Scene scene_;
  std::vector<Placed> placed_;
};

}  // namespace

Scene SceneComposer::compose(std::mt19937_64& rng, const SceneOptions& options) const {
  if (library_.empty()) return Scene{};
  return Composition(library_, geometry_, models_of_class_, rng, options).run();
}

}  // namespace vmrd

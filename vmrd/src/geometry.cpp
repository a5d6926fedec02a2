#include "vmrd/geometry.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vmrd {

namespace {

int normalize(int q) {
  return ((q % 4) + 4) % 4;
}

void check_size(const Annotation& ann) {
  if (ann.size.width <= 0 || ann.size.height <= 0) {
    throw std::invalid_argument("annotation '" + ann.filename + "' has no image size (" +
                                std::to_string(ann.size.width) + "x" +
                                std::to_string(ann.size.height) + ")");
  }
}

// Maps a 1-based box through a function of 0-based points.
template <typename F>
Box map_box(const Box& b, F&& f) {
  Point p = f(Point{b.xmin - 1, b.ymin - 1});
  Point q = f(Point{b.xmax - 1, b.ymax - 1});
  return {std::min(p.x, q.x) + 1, std::min(p.y, q.y) + 1, std::max(p.x, q.x) + 1,
          std::max(p.y, q.y) + 1};
}

}  // namespace

Point rotate_point(Point p, ImageSize size, int q) {
  const double w = size.width, h = size.height;
  switch (normalize(q)) {
    case 1:
      return {p.y, w - 1 - p.x};
    case 2:
      return {w - 1 - p.x, h - 1 - p.y};
    case 3:
      return {h - 1 - p.y, p.x};
    default:
      return p;
  }
}

Box rotate_box(const Box& box, ImageSize size, int q) {
  return map_box(box, [&](Point p) { return rotate_point(p, size, q); });
}

ImageSize rotate_size(ImageSize size, int q) {
  if (normalize(q) % 2 == 1) std::swap(size.width, size.height);
  return size;
}

Annotation rotate(const Annotation& ann, int q) {
  check_size(ann);
  Annotation out = ann;
  for (Object& o : out.objects) o.box = rotate_box(o.box, ann.size, q);
  out.size = rotate_size(ann.size, q);
  return out;
}

std::vector<Grasp> rotate(const std::vector<Grasp>& grasps, ImageSize size, int q) {
  std::vector<Grasp> out = grasps;
  for (Grasp& g : out) {
    for (Point& p : g.corners) p = rotate_point(p, size, q);
  }
  return out;
}

Point flip_point(Point p, ImageSize size) {
  return {size.width - 1 - p.x, p.y};
}

Box flip_box(const Box& box, ImageSize size) {
  return map_box(box, [&](Point p) { return flip_point(p, size); });
}

Annotation flip_horizontal(const Annotation& ann) {
  check_size(ann);
  Annotation out = ann;
  for (Object& o : out.objects) o.box = flip_box(o.box, ann.size);
  return out;
}

std::vector<Grasp> flip_horizontal(const std::vector<Grasp>& grasps, ImageSize size) {
  std::vector<Grasp> out = grasps;
  for (Grasp& g : out) {
    for (Point& p : g.corners) p = flip_point(p, size);
  }
  return out;
}

}  // namespace vmrd

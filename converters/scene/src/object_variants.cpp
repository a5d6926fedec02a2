// Procedural variants of object models: the ranges of sizes and proportions and the palettes of
// each VMRD class.
#include "vmrd/scene/object_variants.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>
#include <utility>

#include "random.hpp"
#include "vmrd/classes.hpp"

namespace vmrd {

namespace {

using scene_random::uniform;

enum class Label { none, band, side };

struct Variation {
  std::string_view class_name;
  double size_lo, size_hi;      // s: all axes
  double height_lo, height_hi;  // h: z only, on top of s
  std::vector<Eigen::Vector3d> palette;
  bool blend = false;   // a colour between two neighbouring palette colours (ripening)
  bool accent = false;  // recolour the largest part not of the largest part's colour
  Label label = Label::none;
};

using C = Eigen::Vector3d;
const C kWhite{0.93, 0.93, 0.91}, kBlack{0.1, 0.1, 0.11}, kGrey{0.45, 0.45, 0.48},
    kSilver{0.72, 0.73, 0.75}, kRed{0.75, 0.12, 0.12}, kBlue{0.15, 0.3, 0.7},
    kGreen{0.2, 0.55, 0.25}, kYellow{0.95, 0.8, 0.15}, kOrange{0.92, 0.45, 0.1},
    kPink{0.9, 0.5, 0.65}, kPurple{0.5, 0.25, 0.6}, kBrown{0.42, 0.25, 0.12},
    kGold{0.83, 0.68, 0.32}, kNavy{0.1, 0.15, 0.35};

// How the main colour is chosen and which part has it.
enum class Colour {
  main,      // a palette colour, on the largest part's colour
  ripening,  // a colour between two neighbouring palette colours, on the largest part's colour
  covers,    // a palette colour, on the colour of the largest part not of the largest's colour
};
constexpr Colour kMain = Colour::main, kRipening = Colour::ripening, kCovers = Colour::covers;

Variation V(std::string_view name, std::pair<double, double> size, std::pair<double, double> height,
            Label label, Colour colour, std::vector<Eigen::Vector3d> palette) {
  return {name,          size.first,         size.second,         height.first,
          height.second, std::move(palette), colour == kRipening, colour == kCovers,
          label};
}

const std::vector<Variation>& variations() {
  static const std::vector<Variation> table = {
      V("box", {0.75, 1.2}, {0.75, 1.25}, Label::side, kMain,
        {{0.72, 0.55, 0.36}, kWhite, kRed, kBlue, kGreen, kYellow, kBlack}),
      V("banana", {0.85, 1.15}, {1, 1}, Label::none, kRipening,
        {{0.5, 0.65, 0.18}, {0.75, 0.8, 0.25}, {0.96, 0.84, 0.27}, {0.85, 0.68, 0.22}}),
      V("notebook", {0.8, 1.1}, {0.7, 1.5}, Label::side, kCovers,
        {kBlue, kRed, kGreen, kBlack, kYellow, kPurple, kOrange, kGrey}),
      V("screwdriver", {0.85, 1.2}, {1, 1}, Label::none, kMain,
        {kRed, kYellow, kBlue, kBlack, kOrange, kGreen}),
      V("toothpaste", {0.85, 1.15}, {1, 1}, Label::side, kMain,
        {kWhite, kRed, kBlue, kGreen, kSilver}),
      V("apple", {0.85, 1.15}, {1, 1}, Label::none, kMain,
        {{0.75, 0.1, 0.1},
         {0.55, 0.08, 0.1},
         {0.55, 0.75, 0.2},
         {0.9, 0.8, 0.3},
         {0.85, 0.35, 0.15}}),
      V("stapler", {0.9, 1.15}, {1, 1}, Label::none, kMain, {kBlack, kRed, kBlue, kGrey, kSilver}),
      V("mobile phone", {0.92, 1.1}, {1, 1.2}, Label::none, kMain,
        {kBlack, kWhite, kSilver, kBlue, kRed, kGold}),
      V("bottle", {0.85, 1.1}, {0.85, 1.15}, Label::band, kMain,
        {{0.62, 0.8, 0.9}, {0.85, 0.88, 0.88}, {0.15, 0.4, 0.2}, {0.4, 0.22, 0.1}, kRed, kBlue}),
      V("pen", {0.85, 1.1}, {1, 1}, Label::none, kMain,
        {kBlue, kBlack, kRed, kWhite, kYellow, kGreen, kSilver}),
      V("mouse", {0.9, 1.1}, {1, 1}, Label::none, kMain,
        {kBlack, kWhite, kGrey, kBlue, kRed, kSilver}),
      V("umbrella", {0.9, 1.1}, {1, 1}, Label::none, kMain,
        {kBlack, kNavy, kRed, {0.1, 0.3, 0.15}, kPurple, kGrey}),
      V("remote controller", {0.85, 1.15}, {0.9, 1.2}, Label::none, kMain,
        {kBlack, kGrey, kSilver, kWhite, kNavy}),
      V("cans", {0.9, 1.1}, {0.9, 1.1}, Label::band, kMain,
        {kRed, kBlue, kGreen, kSilver, kYellow, kBlack, kOrange}),
      V("tape", {0.8, 1.2}, {0.6, 1.5}, Label::none, kMain,
        {{0.8, 0.65, 0.4}, {0.85, 0.85, 0.8}, kBrown, kSilver, kBlack, kWhite, kRed, kBlue}),
      V("knife", {0.85, 1.15}, {1, 1}, Label::none, kMain, {kBlack, kBrown, kRed, kWhite, kSilver}),
      V("wrench", {0.8, 1.2}, {1, 1}, Label::none, kMain,
        {kSilver, {0.6, 0.6, 0.62}, {0.35, 0.35, 0.38}, kRed}),
      V("cup", {0.85, 1.2}, {0.85, 1.2}, Label::band, kMain,
        {kWhite, kRed, kBlue, kGreen, kYellow, kBlack, kOrange, kPink, kGrey, kPurple}),
      V("charger", {0.9, 1.15}, {1, 1}, Label::none, kMain, {kWhite, kBlack, kGrey}),
      V("badminton", {0.95, 1.05}, {1, 1}, Label::none, kMain, {kWhite, {0.93, 0.9, 0.8}, kYellow}),
      V("wallet", {0.9, 1.1}, {0.8, 1.3}, Label::none, kMain,
        {kBlack, kBrown, {0.7, 0.5, 0.3}, {0.45, 0.1, 0.12}, kNavy}),
      V("wrist developer", {0.9, 1.1}, {1, 1}, Label::none, kMain,
        {kBlack, kRed, kBlue, kOrange, kGrey, kGreen}),
      V("glasses", {0.92, 1.08}, {1, 1}, Label::none, kMain,
        {kBlack, kBrown, kRed, kBlue, kSilver, kGold}),
      V("pliers", {0.85, 1.15}, {1, 1}, Label::none, kMain,
        {kRed, kBlue, kYellow, kBlack, kOrange}),
      V("headset", {0.9, 1.1}, {1, 1}, Label::none, kMain,
        {kBlack, kWhite, kGrey, kBlue, kRed, kPink}),
      V("toothbrush", {0.9, 1.1}, {1, 1}, Label::none, kMain,
        {kBlue, kGreen, kPink, kWhite, kPurple, kOrange}),
      V("card", {0.97, 1.03}, {1, 1}, Label::none, kMain,
        {kWhite, kBlue, kRed, kGold, kGreen, kBlack, kSilver}),
      V("paper", {0.7, 1.05}, {1, 1}, Label::none, kMain,
        {{0.96, 0.96, 0.94},
         {0.93, 0.9, 0.8},
         {0.97, 0.93, 0.55},
         {0.7, 0.82, 0.95},
         {0.95, 0.75, 0.8},
         {0.75, 0.92, 0.7}}),
      V("towel", {0.8, 1.15}, {0.7, 1.4}, Label::none, kMain,
        {kWhite, {0.3, 0.5, 0.75}, kPink, kGreen, kGrey, kYellow, {0.85, 0.78, 0.65}}),
      V("shaver", {0.9, 1.1}, {1, 1}, Label::none, kMain,
        {kBlack, kSilver, kBlue, kWhite, {0.3, 0.3, 0.33}}),
      V("watch", {0.9, 1.1}, {1, 1}, Label::none, kMain, {kBlack, kBrown, kSilver, kGold, kNavy}),
  };
  return table;
}

const Variation& variation_of(const std::string& class_name) {
  static const Variation other{"", 0.9, 1.1, 1, 1, {}};
  const std::string key = class_key(class_name);
  for (const Variation& v : variations()) {
    if (v.class_name == key) return v;
  }
  return other;
}

std::size_t largest_part(const ObjectModel& model) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < model.parts.size(); ++k) {
    if (part_volume(model.parts[k]) > part_volume(model.parts[best])) best = k;
  }
  return best;
}

// Scales the geometry by diag(s, s, s h): positions exactly, each part's extents by how much the
// scale stretches its axes. A cylinder's radius follows its vertical extent when it stands or
// lies (so that what rests on the table or touches a face still does), else the geometric mean
// across its axis; a sphere's follows its height. The mass follows the parts' summed volume.
void scale_model(ObjectModel& model, double s, double h) {
  const Eigen::Vector3d factors(s, s, s * h);
  double before = 0, after = 0;
  for (Part& part : model.parts) {
    before += part_volume(part);
    const Eigen::Matrix3d r = part.pose.linear();
    Eigen::Vector3d f;
    for (int k = 0; k < 3; ++k) f[k] = factors.cwiseProduct(r.col(k)).norm();
    part.pose.translation() = factors.cwiseProduct(part.pose.translation());
    switch (part.shape) {
      case Shape::box:
        part.size = part.size.cwiseProduct(f);
        break;
      case Shape::cylinder: {
        const double axis_z = std::abs(r(2, 2));
        const double radial = axis_z > 1 - 1e-9 ? s
                              : axis_z < 1e-9   ? s * h
                                                : std::sqrt(f.x() * f.y());
        const double radius = part.size.x() * radial;
        part.size = Eigen::Vector3d(radius, radius, part.size.z() * f.z());
        break;
      }
      case Shape::sphere:
        part.size *= s * h;
        break;
    }
    after += part_volume(part);
  }
  model.com = factors.cwiseProduct(model.com);
  if (before > 0) model.mass *= after / before;
}

Eigen::Vector3d brighten(const Eigen::Vector3d& colour, double gain) {
  return (colour * gain).cwiseMax(0.0).cwiseMin(1.0);
}

void recolour(ObjectModel& model, const Variation& v, std::mt19937_64& rng) {
  if (model.parts.empty()) return;
  Eigen::Vector3d target = model.parts[largest_part(model)].color;
  if (v.accent) {
    double best = -1;
    for (const Part& part : model.parts) {
      if (part.color != model.parts[largest_part(model)].color && part_volume(part) > best) {
        best = part_volume(part);
        target = part.color;
      }
    }
  }
  Eigen::Vector3d colour = target;
  if (!v.palette.empty()) {
    const std::size_t n = v.palette.size();
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, n - (v.blend ? 2 : 1))(rng);
    colour = v.palette[k];
    if (v.blend) colour += uniform(rng, 0, 1) * (v.palette[k + 1] - v.palette[k]);
  }
  colour = brighten(colour, uniform(rng, 0.85, 1.1));
  const double spread = v.palette.empty() ? 0.1 : 0.05;
  for (Part& part : model.parts) {
    part.color =
        part.color == target ? colour : brighten(part.color, uniform(rng, 1 - spread, 1 + spread));
  }
}

// Adds `part` to the model as a thin printed layer of 700 kg/m3.
void add_layer(ObjectModel& model, Part part) {
  part.link = "label_variant";
  part.graspable = false;
  const double mass = 700 * part_volume(part);
  model.com = (model.com * model.mass + part.pose.translation() * mass) / (model.mass + mass);
  model.mass += mass;
  model.parts.push_back(std::move(part));
}

bool upright(const Part& part) {
  return std::abs(part.pose.linear().col(2).z()) > 1 - 1e-9;
}

// A band around the main upright cylinder, 25% to 45% of its length, 0.6 mm proud of it and of
// any other upright cylinder on its axis that it meets (a label of the design).
void add_band(ObjectModel& model, std::mt19937_64& rng) {
  const Part body = model.parts[largest_part(model)];
  if (body.shape != Shape::cylinder || !upright(body) || body.size.z() < 0.03) return;
  const double length = body.size.z() * uniform(rng, 0.25, 0.45);
  const double centre = body.size.z() * uniform(rng, -0.1, 0.15);  // from the body's middle
  const Eigen::Vector3d at = body.pose * Eigen::Vector3d(0, 0, centre);
  double radius = body.size.x();
  for (const Part& part : model.parts) {
    const Eigen::Vector3d d = part.pose.translation() - at;
    if (part.shape == Shape::cylinder && upright(part) && d.head<2>().norm() < 1e-9 &&
        std::abs(d.z()) < (part.size.z() + length) / 2 + 1e-4) {
      radius = std::max(radius, part.size.x());
    }
  }
  Part band = body;
  band.size = Eigen::Vector3d(radius + 0.0006, radius + 0.0006, length);
  band.pose.translation() = at;
  add_layer(model, band);
}

// A label on one side face of the main box (its z axis up), 40% to 70% of the face's width and
// 30% to 55% of its height, below the box's top.
void add_side_label(ObjectModel& model, std::mt19937_64& rng) {
  const Part body = model.parts[largest_part(model)];
  if (body.shape != Shape::box || !upright(body) || body.size.z() < 0.004) return;
  const int side = std::uniform_int_distribution<int>(0, 3)(rng);
  const int axis = side % 2;  // the face's normal: the body's x or y
  const double sign = side < 2 ? 1 : -1;
  constexpr double kThick = 0.0005, kInside = 0.0001;
  Part label = body;
  label.size[axis] = kThick;
  label.size[1 - axis] = body.size[1 - axis] * uniform(rng, 0.4, 0.7);
  label.size.z() = body.size.z() * uniform(rng, 0.3, 0.55);
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  offset[axis] = sign * (body.size[axis] / 2 + kThick / 2 - kInside);
  offset.z() = uniform(rng, -0.1, 0.1) * body.size.z();
  label.pose.translation() = body.pose * offset;
  add_layer(model, label);
}

}  // namespace

ObjectModel vary_model(const ObjectModel& base, std::mt19937_64& rng) {
  const Variation& v = variation_of(base.class_name);
  ObjectModel model = base;
  const double size = uniform(rng, v.size_lo, v.size_hi);  // one draw a statement
  const double height = uniform(rng, v.height_lo, v.height_hi);
  scale_model(model, size, height);
  recolour(model, v, rng);
  const bool label = v.label != Label::none && uniform(rng, 0, 1) < 0.5;
  if (label && !model.parts.empty()) {
    const std::size_t before = model.parts.size();
    if (v.label == Label::band) add_band(model, rng);
    if (v.label == Label::side) add_side_label(model, rng);
    if (model.parts.size() > before) {
      static const std::vector<Eigen::Vector3d> inks = {kWhite, kRed,   kBlue,  kYellow,
                                                        kGreen, kBlack, kOrange};
      const Eigen::Vector3d main = model.parts[largest_part(model)].color;
      Eigen::Vector3d ink =
          inks[std::uniform_int_distribution<std::size_t>(0, inks.size() - 1)(rng)];
      if ((ink - main).norm() < 0.3) ink = main.norm() > 0.9 ? kBlack : kWhite;  // visible
      model.parts.back().color = ink;
    }
  }
  normalise_frame(model);
  return model;
}

namespace {

// FNV-1a: a hash of a model's source that is the same on every platform.
std::uint64_t source_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

std::vector<ObjectModel> with_variants(const std::vector<ObjectModel>& library, int count,
                                       std::uint64_t seed) {
  std::vector<ObjectModel> out;
  for (const ObjectModel& model : library) {
    out.push_back(model);
    if (model.source.rfind("builtin:", 0) != 0) continue;
    const std::uint64_t h = source_hash(model.source);
    for (int k = 1; k <= count; ++k) {
      std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                        static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32),
                        static_cast<std::uint32_t>(k)};
      std::mt19937_64 rng(seq);
      out.push_back(vary_model(model, rng));
      out.back().source = model.source + "#" + std::to_string(k);
    }
  }
  return out;
}

}  // namespace vmrd

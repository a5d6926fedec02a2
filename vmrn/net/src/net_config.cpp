#include "vmrn/net/net_config.hpp"

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace vmrn {

namespace {

// compact's backbone (NetConfig::stride4_convs, stride8_convs, stride16_convs, patch_stem and
// stride8_channels).
constexpr int kCompactStride4Convs = 0, kCompactStride8Convs = 3, kCompactStride16Convs = 2;
constexpr bool kCompactPatchStem = false;
constexpr int kCompactStride8Channels = 64;

}  // namespace

std::vector<std::string> config_names() {
  return {"compact", "vgg16"};
}

NetConfig make_config(std::string_view name, int num_classes, int image_size) {
  if (num_classes < 1) throw std::invalid_argument("a network needs at least one class");
  NetConfig c;
  c.name = std::string(name);
  c.num_classes = num_classes;
  c.image_size = image_size;
  if (name == "vgg16") {
    // conv11_2 (3x3, no padding) needs a 3-cell map: 268 pixels is the smallest input.
    if (image_size < 268) throw std::invalid_argument("vgg16 needs images of at least 268 pixels");
    c.relation_branch_channels = 128;
    c.relation_fc = 2048;
  } else if (name == "compact") {
    if (image_size < 16) throw std::invalid_argument("compact needs images of at least 16 pixels");
    c.relation_branch_channels = 32;
    c.relation_fc = 256;
    c.top_down = true;
    c.stride4_convs = kCompactStride4Convs;
    c.stride8_convs = kCompactStride8Convs;
    c.stride16_convs = kCompactStride16Convs;
    c.patch_stem = kCompactPatchStem;
    c.stride8_channels = kCompactStride8Channels;
  } else {
    throw std::invalid_argument("unknown network config '" + std::string(name) +
                                "' (compact or vgg16)");
  }
  return c;
}

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// The fields other than name, num_classes and image_size, by key: how to print and parse each.
struct Field {
  std::function<std::string(const NetConfig&)> print;
  std::function<void(NetConfig&, std::istringstream&)> parse;
};

template <typename T>
Field scalar(T NetConfig::*member) {
  return {[member](const NetConfig& c) {
            if constexpr (std::is_same_v<T, bool>)
              return std::string(c.*member ? "1" : "0");
            else if constexpr (std::is_same_v<T, double>)
              return number(c.*member);
            else if constexpr (std::is_same_v<T, std::string>)
              return c.*member;  // one word
            else
              return std::to_string(c.*member);
          },
          [member](NetConfig& c, std::istringstream& in) {
            if constexpr (std::is_same_v<T, bool>) {
              int v = 0;
              if (in >> v && (v == 0 || v == 1))
                c.*member = v == 1;
              else
                in.setstate(std::ios::failbit);
            } else {
              in >> c.*member;
            }
          }};
}

Field list(std::vector<double> NetConfig::*member) {
  return {[member](const NetConfig& c) {
            std::string s;
            for (double v : c.*member) s += (s.empty() ? "" : " ") + number(v);
            return s;
          },
          [member](NetConfig& c, std::istringstream& in) {
            std::vector<double> values;
            double v = 0;
            while (in >> v) values.push_back(v);
            if (!in.eof()) return;  // failbit set by a word that is not a number
            in.clear(std::ios::eofbit);
            c.*member = values;
          }};
}

// Aspect ratios: each map's ratios separated by spaces and ended by ";" ("2;2 3;...;2;"), so that
// a map without ratios is an empty field.
Field ratios() {
  return {[](const NetConfig& c) {
            std::string s;
            for (const auto& map : c.aspect_ratios) {
              for (std::size_t k = 0; k < map.size(); ++k)
                s += (k > 0 ? " " : "") + std::to_string(map[k]);
              s += ";";
            }
            return s;
          },
          [](NetConfig& c, std::istringstream& in) {
            std::vector<std::vector<int>> maps;
            std::string part;
            while (std::getline(in, part, ';')) {
              std::istringstream p(part);
              std::vector<int> r;
              int v = 0;
              while (p >> v) r.push_back(v);
              if (!p.eof()) {
                in.setstate(std::ios::failbit);
                return;
              }
              maps.push_back(r);
            }
            in.clear(std::ios::eofbit);
            c.aspect_ratios = maps;
          }};
}

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> f{
      {"batch_norm", scalar(&NetConfig::batch_norm)},
      {"top_down", scalar(&NetConfig::top_down)},
      {"stride4_convs", scalar(&NetConfig::stride4_convs)},
      {"stride8_convs", scalar(&NetConfig::stride8_convs)},
      {"stride16_convs", scalar(&NetConfig::stride16_convs)},
      {"patch_stem", scalar(&NetConfig::patch_stem)},
      {"stride8_channels", scalar(&NetConfig::stride8_channels)},
      {"min_sizes", list(&NetConfig::min_sizes)},
      {"max_sizes", list(&NetConfig::max_sizes)},
      {"aspect_ratios", ratios()},
      {"variance_center", scalar(&NetConfig::variance_center)},
      {"variance_size", scalar(&NetConfig::variance_size)},
      {"match_iou", scalar(&NetConfig::match_iou)},
      {"negative_iou", scalar(&NetConfig::negative_iou)},
      {"negatives_per_positive", scalar(&NetConfig::negatives_per_positive)},
      {"assignment", scalar(&NetConfig::assignment)},
      {"atss_top_k", scalar(&NetConfig::atss_top_k)},
      {"score_threshold", scalar(&NetConfig::score_threshold)},
      {"nms_iou", scalar(&NetConfig::nms_iou)},
      {"top_k_per_class", scalar(&NetConfig::top_k_per_class)},
      {"max_detections", scalar(&NetConfig::max_detections)},
      {"detection_scores", scalar(&NetConfig::detection_scores)},
      {"classes_per_box", scalar(&NetConfig::classes_per_box)},
      {"roi_size", scalar(&NetConfig::roi_size)},
      {"roi_sampling", scalar(&NetConfig::roi_sampling)},
      {"relation_branch_channels", scalar(&NetConfig::relation_branch_channels)},
      {"relation_fc", scalar(&NetConfig::relation_fc)},
      {"relation_masks", scalar(&NetConfig::relation_masks)},
      {"relation_geometry", scalar(&NetConfig::relation_geometry)},
      {"relation_context", scalar(&NetConfig::relation_context)},
      {"class_head", scalar(&NetConfig::class_head)},
      {"class_score", scalar(&NetConfig::class_score)},
      {"class_max_detections", scalar(&NetConfig::class_max_detections)},
      {"class_head_maps", scalar(&NetConfig::class_head_maps)},
      {"class_head_convs", scalar(&NetConfig::class_head_convs)},
      {"mu", scalar(&NetConfig::mu)},
      {"lambda", scalar(&NetConfig::lambda)},
      {"lambda_by_pairs", scalar(&NetConfig::lambda_by_pairs)},
      {"relation_grad", scalar(&NetConfig::relation_grad)},
      {"online", scalar(&NetConfig::online)},
      {"offline", scalar(&NetConfig::offline)},
      {"online_score", scalar(&NetConfig::online_score)},
      {"online_min_iou", scalar(&NetConfig::online_min_iou)},
      {"online_max_detections", scalar(&NetConfig::online_max_detections)},
  };
  return f;
}

}  // namespace

std::string to_text(const NetConfig& c) {
  std::string s = "name " + c.name + "\nnum_classes " + std::to_string(c.num_classes) +
                  "\nimage_size " + std::to_string(c.image_size) + "\n";
  for (const auto& [key, field] : fields()) s += key + " " + field.print(c) + "\n";
  return s;
}

NetConfig config_from_text(std::string_view text) {
  std::map<std::string, std::pair<int, std::string>> lines;  // key -> (line number, value)
  std::istringstream in{std::string(text)};
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (key != "name" && key != "num_classes" && key != "image_size" && !fields().count(key))
      throw std::invalid_argument("config line " + std::to_string(number) + ": unknown key '" +
                                  key + "'");
    lines[key] = {number, value};
  }
  for (const char* key : {"name", "num_classes", "image_size"})
    if (!lines.count(key))
      throw std::invalid_argument(std::string("config: no '") + key + "' line");
  const auto integer = [&](const std::string& key) {
    try {
      return std::stoi(lines[key].second);
    } catch (const std::exception&) {
      throw std::invalid_argument("config line " + std::to_string(lines[key].first) + ": '" + key +
                                  "' is not an integer");
    }
  };
  NetConfig c = make_config(lines["name"].second, integer("num_classes"), integer("image_size"));
  // Written by every config since the masks and the geometry exist; a text without them is
  // older, and its head has neither.
  if (!lines.count("relation_masks")) c.relation_masks = false;
  if (!lines.count("relation_geometry")) c.relation_geometry = false;
  if (!lines.count("top_down")) c.top_down = false;
  // compact's backbone before these keys: one convolution after each downsampling one.
  if (c.name == "compact" && !lines.count("stride4_convs")) c.stride4_convs = 1;
  if (c.name == "compact" && !lines.count("stride8_convs")) c.stride8_convs = 1;
  // ... and none after the stride-16 one.
  if (!lines.count("stride16_convs")) c.stride16_convs = 0;
  // ... and a stem of two 3x3 convolutions, 64 channels at stride 8.
  if (!lines.count("patch_stem")) c.patch_stem = false;
  if (c.name == "compact" && !lines.count("stride8_channels")) c.stride8_channels = 64;
  for (const auto& [key, field] : fields()) {
    const auto it = lines.find(key);
    if (it == lines.end()) continue;
    std::istringstream value(it->second.second);
    field.parse(c, value);
    std::string rest;
    if (value.fail() || (value >> rest))
      throw std::invalid_argument("config line " + std::to_string(it->second.first) +
                                  ": bad value for '" + key + "': " + it->second.second);
  }
  if (c.assignment != "iou" && c.assignment != "atss")
    throw std::invalid_argument("config line " + std::to_string(lines["assignment"].first) +
                                ": 'assignment' is iou or atss, not '" + c.assignment + "'");
  if (c.detection_scores != "class" && c.detection_scores != "objectness")
    throw std::invalid_argument("config line " + std::to_string(lines["detection_scores"].first) +
                                ": 'detection_scores' is class or objectness, not '" +
                                c.detection_scores + "'");
  if (c.classes_per_box < 1)
    throw std::invalid_argument("config line " + std::to_string(lines["classes_per_box"].first) +
                                ": 'classes_per_box' is at least 1, not " +
                                std::to_string(c.classes_per_box));
  for (auto [key, value, low, high] : {std::tuple{"atss_top_k", c.atss_top_k, 1, 64},
                                       {"class_head_maps", c.class_head_maps, 1, 2},
                                       {"class_head_convs", c.class_head_convs, 0, 4},
                                       {"relation_context", c.relation_context, 0, 4}})
    if (value < low || value > high)
      throw std::invalid_argument("config line " + std::to_string(lines[key].first) + ": '" + key +
                                  "' is in [" + std::to_string(low) + ", " + std::to_string(high) +
                                  "], not " + std::to_string(value));
  // Older texts have no neutral zone: negatives start where the positives end.
  if (!lines.count("negative_iou")) c.negative_iou = c.match_iou;
  // The first class head trained on the online data's detections.
  if (!lines.count("class_score")) c.class_score = c.online_score;
  if (!lines.count("class_max_detections")) c.class_max_detections = c.online_max_detections;
  return c;
}

}  // namespace vmrn

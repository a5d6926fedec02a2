#include "vmrn/report/prediction_picture.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/number.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/utf8.hpp"
#include "vmrd/xml_io.hpp"
#include "vmrn/metrics/metrics.hpp"

namespace vmrn {

namespace fs = std::filesystem;

namespace {

// The graph of the predicted relations among the drawn detections, as an Annotation whose
// indices are detection positions (so that the pick-order functions apply to it).
vmrd::Annotation predicted_graph(const ImagePredictions& pred, const std::vector<int>& kept) {
  vmrd::Annotation g;
  for (int k : kept) {
    vmrd::Object o;
    o.index = k;
    g.objects.push_back(o);
  }
  for (std::size_t a = 0; a < kept.size(); ++a) {
    for (std::size_t b = a + 1; b < kept.size(); ++b) {
      const vmrd::Relation r = predicted_pair_label(pred.relations, kept[a], kept[b]);
      if (r == vmrd::Relation::parent) {  // b rests on a
        g.objects[b].parents.push_back(kept[a]);
        g.objects[a].children.push_back(kept[b]);
      } else if (r == vmrd::Relation::child) {  // a rests on b
        g.objects[a].parents.push_back(kept[b]);
        g.objects[b].children.push_back(kept[a]);
      }
    }
  }
  return g;
}

}  // namespace

vmrd::PredictionOverlay prediction_overlay(const vmrd::Annotation& annotation,
                                           const ImagePredictions& predictions,
                                           const std::vector<std::string>& class_list,
                                           double score_threshold) {
  vmrd::PredictionOverlay overlay;
  overlay.score_threshold = score_threshold;
  overlay.detections = predictions.detections.size();
  std::vector<std::string> classes = class_list.empty() ? vmrd::vmrd_classes() : class_list;
  const std::size_t known = classes.size();
  auto position_of = [&](const std::string& name) {
    int p = vmrd::class_position(classes, name);
    if (p < 0) {
      classes.push_back(vmrd::class_key(name));
      p = static_cast<int>(classes.size()) - 1;
    }
    return p;
  };
  std::vector<int> object_classes, detection_classes;
  for (const vmrd::Object& o : annotation.objects) object_classes.push_back(position_of(o.name));
  for (std::size_t k = 0; k < predictions.detections.size(); ++k) {
    const Detection& d = predictions.detections[k];
    const int p = position_of(d.label);
    if (static_cast<std::size_t>(p) >= known && d.score >= score_threshold) {
      overlay.warnings.push_back("detection d" + std::to_string(k) + ": class \"" + d.label +
                                 "\" is not in the class list");
    }
    detection_classes.push_back(p);
  }
  const ImageMatch match =
      match_relation_detections(predictions.detections, detection_classes, annotation.objects,
                                object_classes, score_threshold);
  std::map<int, int> matched;
  for (std::size_t k = 0; k < match.order.size(); ++k) matched[match.order[k]] = match.matched[k];
  std::vector<int> kept;
  for (const auto& [position, object] : matched) {
    const Detection& d = predictions.detections[static_cast<std::size_t>(position)];
    overlay.drawn.push_back({position, d.box, d.label, d.score, object});
    kept.push_back(position);
  }
  overlay.relations = predicted_graph(predictions, kept);
  return overlay;
}

RenderFileResult render_to_file(const RenderFileOptions& options) {
  vmrd::list_annotation_ids(options.root);  // a clear error when ROOT is not a dataset
  const fs::path annotation_file = vmrd::annotation_path(options.root, options.id);
  const vmrd::Annotation annotation = vmrd::read_annotation(annotation_file);
  const fs::path image_file = vmrd::image_path(options.root, options.id);

  std::error_code ec;
  for (const auto& [input, what] :
       {std::pair{image_file, "the input image"}, std::pair{annotation_file, "the annotation"},
        std::pair{options.predictions, "the predictions file"}}) {
    if (input.empty() || !fs::exists(options.output, ec) || !fs::exists(input, ec)) continue;
    if (fs::equivalent(options.output, input, ec)) {
      throw std::invalid_argument(options.output.string() + ": refusing to write over " + what);
    }
  }

  vmrd::check_png_name(options.output);
  if (!fs::exists(image_file, ec)) {
    throw vmrd::ParseError(image_file.string(), 0, 0,
                           "cannot read the image: No such file or directory");
  }
  const cv::Mat image = cv::imread(image_file.string(), cv::IMREAD_COLOR);
  if (image.empty()) {
    throw vmrd::ParseError(image_file.string(), 0, 0,
                           "cannot read the image: not a picture OpenCV decodes");
  }

  vmrd::RenderOptions render;
  const std::vector<std::string> classes = vmrd::load_class_list(options.root);
  render.title = options.id;
  RenderFileResult result;
  std::optional<Predictions> predictions;
  const ImagePredictions* entry = nullptr;
  double threshold = options.relation_score_threshold.value_or(kDefaultRelationThreshold);
  if (!options.predictions.empty()) {
    predictions = read_predictions(options.predictions);
    threshold = options.relation_score_threshold.value_or(
        predictions->relation_score_threshold.value_or(kDefaultRelationThreshold));
    for (const ImagePredictions& p : predictions->images) {
      if (p.id == options.id) {
        entry = &p;
        break;
      }
    }
    if (entry == nullptr) {
      const std::string note = options.predictions.string() + " has no image \"" + options.id +
                               "\": no predictions drawn";
      render.notes.push_back(note);
      result.warnings.push_back(note);
    }
  }
  vmrd::Rendering picture;
  try {
    std::optional<vmrd::PredictionOverlay> overlay;
    if (entry != nullptr) overlay = prediction_overlay(annotation, *entry, classes, threshold);
    picture = vmrd::render_annotation(image, annotation, render, overlay ? &*overlay : nullptr);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(annotation_file.string() + ": " + e.what());
  }
  vmrd::write_png(options.output, picture.image);
  result.width = picture.image.cols;
  result.height = picture.image.rows;
  result.relation_score_threshold = threshold;
  result.warnings.insert(result.warnings.begin(), picture.warnings.begin(), picture.warnings.end());
  return result;
}

std::string scene_object_label(const PredictedScene& scene, int index) {
  const auto& objects = scene.annotation.objects;
  if (index < 1 || static_cast<std::size_t>(index) > objects.size()) return std::to_string(index);
  return std::to_string(index) + " (" +
         vmrd::escape_invalid_utf8(objects[static_cast<std::size_t>(index) - 1].name) + ")";
}

vmrd::Rendering predicted_scene_picture(const cv::Mat& image, const PredictedScene& scene,
                                        const std::string& title) {
  vmrd::Annotation annotation = scene.annotation;
  annotation.size = {image.cols, image.rows, image.channels()};
  vmrd::RenderOptions options;
  options.title = title;
  options.source = "Predicted";
  const std::vector<int> sequence = vmrd::pick_sequence(annotation, std::nullopt);
  options.notes.push_back(sequence.empty()
                              ? "nothing detected"
                              : "pick first: " + scene_object_label(scene, sequence[0]));
  for (std::size_t k = 0; k < scene.scores.size(); ++k)
    options.notes.push_back(scene_object_label(scene, static_cast<int>(k) + 1) + ": score " +
                            vmrd::format_printf("%.2f", scene.scores[k]));
  for (const PredictedSupport& s : scene.supports)
    if (!s.kept)
      options.notes.push_back(
          "left out, would close a cycle: " + scene_object_label(scene, s.child) + " on " +
          scene_object_label(scene, s.parent) + " (" + vmrd::format_printf("%.2f", s.confidence) +
          ")");
  return vmrd::render_annotation(image, annotation, options);
}

void write_predicted_scene_picture(const std::filesystem::path& output,
                                   const std::filesystem::path& image, const PredictedScene& scene,
                                   const std::string& title) {
  const cv::Mat bgr = cv::imread(image.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw vmrd::ParseError(image.string(), 0, 0, "cannot decode the image");
  vmrd::write_png(output, predicted_scene_picture(bgr, scene, title).image);
}

}  // namespace vmrn

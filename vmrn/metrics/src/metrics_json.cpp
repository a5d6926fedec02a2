// The JSON object of `vmrd eval --json`.
#include <nlohmann/json.hpp>

#include <string>

#include "vmrd/utf8.hpp"
#include "vmrn/metrics/metrics.hpp"

namespace vmrn {

namespace {
using ordered_json = nlohmann::ordered_json;

ordered_json optional_number(const std::optional<double>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}
}  // namespace

std::string format_metrics_json(const Metrics& m, int indent) {
  ordered_json j;
  j["mAP"] = optional_number(m.map);
  ordered_json ap = ordered_json::object();
  // Class names come from classes.txt: keys are escaped (vmrd/utf8.hpp), so the text is JSON.
  for (const ClassAp& c : m.classes) ap[vmrd::escape_invalid_utf8(c.name)] = optional_number(c.ap);
  j["ap_per_class"] = ap;
  j["rel_accuracy"] = optional_number(m.rel_accuracy);
  j["obj_recall"] = m.obj_recall;
  j["obj_precision"] = m.obj_precision;
  j["img_accuracy"] = m.img_accuracy;
  ordered_json by_count = ordered_json::object();
  ordered_json images_by_count = ordered_json::object();
  for (const ObjectCountAccuracy& c : m.by_object_count) {
    by_count[std::to_string(c.objects)] = c.accuracy;
    images_by_count[std::to_string(c.objects)] = c.images;
  }
  j["img_accuracy_by_object_count"] = by_count;
  j["images"] = m.images;
  // What the fractions are made of, and how they were computed.
  j["images_by_object_count"] = images_by_count;
  j["ap_method"] = to_string(m.ap_method);
  j["relation_score_threshold"] = m.relation_score_threshold;
  ordered_json counts;
  counts["tp"] = m.tp;
  counts["fp"] = m.fp;
  counts["gt_pairs"] = m.gt_pairs;
  counts["images_correct"] = m.images_correct;
  counts["rel_correct"] = m.rel_correct;
  counts["rel_pairs"] = m.rel_pairs;
  ordered_json per_class = ordered_json::object();
  for (const ClassAp& c : m.classes) {
    per_class[vmrd::escape_invalid_utf8(c.name)] = {{"ground_truths", c.ground_truths},
                                                    {"difficult", c.difficult},
                                                    {"detections", c.detections}};
  }
  counts["per_class"] = per_class;
  j["counts"] = counts;
  return j.dump(indent);
}

}  // namespace vmrn

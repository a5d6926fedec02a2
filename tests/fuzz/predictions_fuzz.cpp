// libFuzzer target: vmrn::parse_predictions on arbitrary bytes, and vmrn::evaluate on what it
// accepts.
//
// A ParseError is an expected answer to bad input, from the reader and from evaluate (an id that
// is not an image of the small fixed dataset below, a label that is not a class, a gt_relations
// index that no object has or two objects share). Anything else is a bug and aborts: another
// exception, a crash or a sanitizer report, predictions that do not survive a rewrite
// (parse(format(p)) must equal p), metrics outside [0, 1] or not finite, evaluate giving other
// metrics for the rewritten predictions, or a metrics JSON that is not JSON-dumpable. Every input
// that parses is evaluated twice: with the reference's 11-point AP and with the area AP.
// Run with scripts/fuzz.sh.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vmrd/classes.hpp"
#include "vmrd/error.hpp"
#include "vmrd/types.hpp"
#include "vmrn/metrics/metrics.hpp"
#include "vmrn/metrics/predictions.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::string_view input, const std::string& detail) {
  std::fprintf(stderr, "predictions_fuzz: %s\n%s\n--- input (%zu bytes) ---\n%.*s\n--- end ---\n",
               what, detail.c_str(), input.size(), static_cast<int>(input.size()), input.data());
  std::abort();
}

vmrd::Object object(const char* name, int index, vmrd::Box box, std::vector<int> parents,
                    std::vector<int> children, bool difficult = false) {
  vmrd::Object o;
  o.name = name;
  o.index = index;
  o.box = box;
  o.parents = std::move(parents);
  o.children = std::move(children);
  o.difficult = difficult;
  return o;
}

// Three images: a stack of three (box under apple under pen); a notebook under a banana next to
// a difficult bottle; and two objects that share <index> 1 (a gt_relations entry naming it is an
// error). Relations are written on both sides.
const vmrd::Dataset& fixed_dataset() {
  static const vmrd::Dataset dataset = [] {
    vmrd::Dataset d;
    d.root = "fuzz";
    d.classes = vmrd::vmrd_classes();
    d.ids = {"00001", "00002", "a"};
    vmrd::Annotation a1;
    a1.size = {640, 480, 3};
    a1.objects = {object("box", 1, {10, 10, 200, 150}, {}, {2}),
                  object("apple", 2, {50, 20, 120, 80}, {1}, {3}),
                  object("Pen ", 3, {60, 30, 100, 50}, {2}, {})};
    vmrd::Annotation a2;
    a2.size = {640, 480, 3};
    a2.objects = {object("notebook", 7, {100, 100, 300, 260}, {}, {5}),
                  object("banana", 5, {120, 110, 220, 170}, {7}, {}),
                  object("bottle", 9, {400, 50, 450, 200}, {}, {}, /*difficult=*/true)};
    vmrd::Annotation a3;
    a3.size = {640, 480, 3};
    a3.objects = {object("mobile phone", 1, {1, 1, 60, 120}, {}, {}),
                  object("mouse", 1, {200, 200, 260, 240}, {}, {})};
    d.annotations = {a1, a2, a3};
    return d;
  }();
  return dataset;
}

// The first place where two predictions differ, in words.
std::string first_difference(const vmrn::Predictions& a, const vmrn::Predictions& b) {
  if (a.relation_score_threshold != b.relation_score_threshold) {
    return "relation_score_threshold differs";
  }
  if (a.images.size() != b.images.size()) return "the number of images differs";
  for (std::size_t k = 0; k < a.images.size(); ++k) {
    const vmrn::ImagePredictions& x = a.images[k];
    const vmrn::ImagePredictions& y = b.images[k];
    const std::string at = "images[" + std::to_string(k) + "]: ";
    if (x.id != y.id) return at + "id differs";
    if (x.detections.size() != y.detections.size()) return at + "the number of detections differs";
    for (std::size_t d = 0; d < x.detections.size(); ++d) {
      if (!(x.detections[d] == y.detections[d])) {
        return at + "detections[" + std::to_string(d) + "] differs";
      }
    }
    if (x.relations != y.relations) return at + "relations differ";
    if (x.gt_relations != y.gt_relations) return at + "gt_relations differ";
  }
  return "operator== says they differ, but no field does";
}

// In [0, 1], give or take rounding: the 11-point AP sums eleven p / 11 as the reference does, so a
// perfect class gets 1.0000000000000002.
bool fraction(double v) {
  return std::isfinite(v) && v >= 0 && v <= 1 + 1e-12;
}

// What must hold of any metrics, whatever the predictions.
void check_metrics(const vmrn::Metrics& m, const vmrd::Dataset& d, std::string_view input) {
  const std::size_t n = d.ids.size();
  if (m.images != n) fail("metrics: wrong image count", input, "");
  if (m.classes.size() != d.classes.size()) fail("metrics: wrong class count", input, "");
  if (m.map && !fraction(*m.map)) fail("metrics: mAP is not in [0, 1]", input, "");
  for (const vmrn::ClassAp& c : m.classes) {
    if (c.ap && !fraction(*c.ap)) fail("metrics: an AP is not in [0, 1]", input, c.name);
    if (c.ap.has_value() != (c.ground_truths > 0)) {
      fail("metrics: an AP is given without ground truth, or missing with it", input, c.name);
    }
  }
  for (double v : {m.obj_recall, m.obj_precision, m.img_accuracy}) {
    if (!fraction(v)) fail("metrics: Obj. Rec., Obj. Prec. or Img. is not in [0, 1]", input, "");
  }
  if (m.rel_accuracy && !fraction(*m.rel_accuracy)) {
    fail("metrics: Rel. is not in [0, 1]", input, "");
  }
  if (m.tp > m.gt_pairs || m.images_correct > n || m.rel_correct > m.rel_pairs) {
    fail("metrics: a count exceeds its total", input, "");
  }
  std::size_t images = 0;
  for (const vmrn::ObjectCountAccuracy& c : m.by_object_count) {
    images += c.images;
    if (c.correct > c.images || !fraction(c.accuracy)) {
      fail("metrics: Img. by object count is wrong", input, std::to_string(c.objects));
    }
  }
  if (images != n) fail("metrics: Img. by object count does not cover every image", input, "");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  vmrn::Predictions first;
  try {
    first = vmrn::parse_predictions(input, "fuzz");
  } catch (const vmrd::ParseError&) {
    return 0;  // bad input, rejected as it should be
  } catch (const std::exception& e) {
    fail("parse_predictions threw something other than ParseError", input, e.what());
  }

  std::string formatted;
  vmrn::Predictions second;
  try {
    formatted = vmrn::format_predictions(first);
    second = vmrn::parse_predictions(formatted, "formatted");
  } catch (const std::exception& e) {
    fail("the formatted predictions do not parse", input, e.what());
  }
  if (!(second == first)) {
    fail("parse(format(p)) != p", input,
         first_difference(first, second) + "\n--- format(p) ---\n" + formatted);
  }

  const vmrd::Dataset& dataset = fixed_dataset();
  for (vmrn::ApMethod method : {vmrn::ApMethod::voc07, vmrn::ApMethod::area}) {
    vmrn::EvalOptions options;
    options.ap = method;
    options.source = "fuzz";
    options.split = "test";
    options.threads = 1;
    vmrn::Metrics metrics;
    try {
      metrics = vmrn::evaluate(dataset, first, options);
    } catch (const vmrd::ParseError&) {
      return 0;  // predictions that do not fit the dataset; the other method would say the same
    } catch (const std::exception& e) {
      fail("evaluate threw something other than ParseError", input, e.what());
    }
    check_metrics(metrics, dataset, input);
    try {
      if (!(vmrn::evaluate(dataset, second, options) == metrics)) {
        fail("evaluate gives other metrics for the rewritten predictions", input, formatted);
      }
      const std::string json = vmrn::format_metrics_json(metrics);
      if (json.empty() || json.front() != '{')
        fail("format_metrics_json: not an object", input, json);
    } catch (const std::exception& e) {
      fail("evaluating the rewritten predictions or formatting the metrics threw", input, e.what());
    }
  }
  return 0;
}

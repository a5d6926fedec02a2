// The reference protocol (docs/evaluation.md). Where the reference code's arithmetic decides a
// boundary (the recall thresholds of the 11-point AP, the order of the IoU terms) it is followed
// literally, so that results agree with it to the last bit wherever its sort is stable.
#include "vmrn/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/geometry.hpp"
#include "vmrd/parallel.hpp"

namespace vmrn {

namespace {

using vmrd::in_quotes;
using vmrd::Relation;

constexpr double kMatchIou = 0.5;

RelationScores one_hot(Relation r) {
  switch (r) {
    case Relation::parent:
      return {1, 0, 0};
    case Relation::child:
      return {0, 1, 0};
    case Relation::none:
      break;
  }
  return {0, 0, 1};
}

RelationScores vector_of(const PairPrediction& p) {
  if (const auto* r = std::get_if<Relation>(&p.value)) return one_hot(*r);
  return std::get<RelationScores>(p.value);
}

// The pair seen from the other side: parent and child swap.
RelationScores swapped(const RelationScores& s) {
  return {s[1], s[0], s[2]};
}

Relation swapped(Relation r) {
  if (r == Relation::parent) return Relation::child;
  if (r == Relation::child) return Relation::parent;
  return r;
}

// The averaged label of a sum of `count` score vectors.
Relation label_of(const RelationScores& sum, int count) {
  if (count == 0) return Relation::none;
  RelationScores mean = sum;
  for (double& v : mean) v /= count;
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (mean[k] > mean[best]) best = k;
  }
  return static_cast<Relation>(best + 1);
}

// The prediction entries of one image gathered per unordered pair of `size` items (detections
// kept, or ground-truth objects): add(a, b, v) for the entry (a, b), label(a, b) for the pair
// read in the direction a -> b.
class PairTable {
 public:
  explicit PairTable(std::size_t size) : size_(size), sums_(size * size), counts_(size * size) {}

  void add(std::size_t a, std::size_t b, const RelationScores& v) {
    const bool flip = a > b;
    const std::size_t cell = flip ? b * size_ + a : a * size_ + b;
    const RelationScores w = flip ? swapped(v) : v;
    for (int k = 0; k < 3; ++k) sums_[cell][k] += w[k];
    ++counts_[cell];
  }

  Relation label(std::size_t a, std::size_t b) const {
    const bool flip = a > b;
    const std::size_t cell = flip ? b * size_ + a : a * size_ + b;
    const Relation r = label_of(sums_[cell], counts_[cell]);
    return flip ? swapped(r) : r;
  }

 private:
  std::size_t size_;
  std::vector<RelationScores> sums_;
  std::vector<int> counts_;
};

// What one image gives to Obj. Rec., Obj. Prec. and Img.
struct ImageResult {
  std::size_t objects = 0;
  std::size_t tp = 0, fp = 0, gt_pairs = 0;
  std::size_t rel_pairs = 0, rel_correct = 0;
  bool correct = false;
};

struct Detected {
  double score;
  std::uint32_t image;
  std::uint32_t position;
};

}  // namespace

const char* to_string(ApMethod method) {
  return method == ApMethod::area ? "area" : "voc07";
}

double average_precision(const std::vector<double>& recall, const std::vector<double>& precision,
                         ApMethod method) {
  if (method == ApMethod::voc07) {
    double ap = 0;
    for (int i = 0; i <= 10; ++i) {
      const double t = i * 0.1;  // as numpy.arange(0, 1.1, 0.1): 3 * 0.1 > 0.3
      double p = 0;
      bool reached = false;
      for (std::size_t k = 0; k < recall.size(); ++k) {
        if (recall[k] >= t) {
          p = reached ? std::max(p, precision[k]) : precision[k];
          reached = true;
        }
      }
      ap = ap + p / 11.0;
    }
    return ap;
  }
  // VOC 2010+: sentinels, the precision envelope from the right, then the area of the steps.
  std::vector<double> mrec(recall.size() + 2), mpre(recall.size() + 2);
  mrec.front() = 0;
  mrec.back() = 1;
  mpre.front() = 0;
  mpre.back() = 0;
  std::copy(recall.begin(), recall.end(), mrec.begin() + 1);
  std::copy(precision.begin(), precision.end(), mpre.begin() + 1);
  for (std::size_t i = mpre.size() - 1; i > 0; --i) mpre[i - 1] = std::max(mpre[i - 1], mpre[i]);
  double ap = 0;
  for (std::size_t i = 0; i + 1 < mrec.size(); ++i) {
    if (mrec[i + 1] != mrec[i]) ap += (mrec[i + 1] - mrec[i]) * mpre[i + 1];
  }
  return ap;
}

std::optional<RelationScores> predicted_pair_scores(const std::vector<PairPrediction>& entries,
                                                    int a, int b) {
  RelationScores sum{0, 0, 0};
  int count = 0;
  for (const PairPrediction& e : entries) {
    RelationScores v;
    if (e.subject == a && e.object == b) {
      v = vector_of(e);
    } else if (e.subject == b && e.object == a) {
      v = swapped(vector_of(e));
    } else {
      continue;
    }
    for (int k = 0; k < 3; ++k) sum[k] += v[k];
    ++count;
  }
  if (count == 0) return std::nullopt;
  for (double& v : sum) v /= count;
  return sum;
}

Relation predicted_pair_label(const std::vector<PairPrediction>& entries, int a, int b) {
  const std::optional<RelationScores> mean = predicted_pair_scores(entries, a, b);
  return mean ? label_of(*mean, 1) : Relation::none;
}

ImageMatch match_relation_detections(const std::vector<Detection>& detections,
                                     const std::vector<int>& detection_classes,
                                     const std::vector<vmrd::Object>& objects,
                                     const std::vector<int>& object_classes, double threshold) {
  ImageMatch m;
  for (std::size_t k = 0; k < detections.size(); ++k) {
    if (detections[k].score >= threshold) m.order.push_back(static_cast<int>(k));
  }
  std::stable_sort(m.order.begin(), m.order.end(), [&](int a, int b) {
    if (detection_classes[a] != detection_classes[b]) {
      return detection_classes[a] < detection_classes[b];
    }
    return detections[a].score > detections[b].score;
  });
  std::vector<char> taken(objects.size(), 0);
  m.matched.assign(m.order.size(), -1);
  for (std::size_t k = 0; k < m.order.size(); ++k) {
    const Detection& d = detections[m.order[k]];
    const int cls = detection_classes[m.order[k]];
    // The untaken same-class object of largest IoU above 0.5; the first in the file on ties.
    // (Taking the first untaken candidate in descending-IoU order is the same choice.)
    int best = -1;
    double best_iou = 0;
    for (std::size_t g = 0; g < objects.size(); ++g) {
      if (object_classes[g] != cls || taken[g]) continue;
      const double iou = vmrd::box_iou(d.box, objects[g].box);
      if (iou > kMatchIou && (best < 0 || iou > best_iou)) {
        best = static_cast<int>(g);
        best_iou = iou;
      }
    }
    if (best >= 0) {
      taken[best] = 1;
      m.matched[k] = best;
    }
  }
  return m;
}

namespace {

// Refused before anything is evaluated: an image too large for a relation matrix (n x n labels).
// Here, by its file, not inside the parallel loops (whose bodies must not throw).
void check_relation_matrix_sizes(const vmrd::Dataset& ground_truth) {
  for (std::size_t k = 0; k < ground_truth.ids.size(); ++k) {
    const std::size_t n = ground_truth.annotations[k].objects.size();
    if (n > vmrd::kMaxRelationGraphObjects) {
      throw vmrd::ParseError(
          vmrd::annotation_path(ground_truth.root, ground_truth.ids[k]).string(), 0, 0,
          "the image has " + std::to_string(n) +
              " objects: too many for a relation matrix of every pair (at most " +
              std::to_string(vmrd::kMaxRelationGraphObjects) + " objects)");
    }
  }
}

// Where each id is; an id listed twice is refused.
std::unordered_map<std::string, std::size_t> index_images(const vmrd::Dataset& ground_truth,
                                                          const EvalOptions& options) {
  const std::size_t n_images = ground_truth.ids.size();
  std::unordered_map<std::string, std::size_t> image_of;
  image_of.reserve(n_images);
  for (std::size_t k = 0; k < n_images; ++k) {
    if (auto [it, inserted] = image_of.emplace(ground_truth.ids[k], k); !inserted) {
      const std::string where =
          options.split.empty() ? ground_truth.root.string()
                                : vmrd::image_set_path(ground_truth.root, options.split).string();
      throw vmrd::ParseError(where, 0, 0,
                             "image " + in_quotes(ground_truth.ids[k]) +
                                 " is listed twice: each image is evaluated once");
    }
  }
  return image_of;
}

// The position of each class, by its key.
std::unordered_map<std::string, int> index_classes(const std::vector<std::string>& classes) {
  std::unordered_map<std::string, int> class_of;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    class_of.emplace(vmrd::class_key(classes[c]), static_cast<int>(c));
  }
  return class_of;
}

// What an unknown class is not in, for the error messages.
std::string class_list_label(const vmrd::Dataset& ground_truth) {
  return ground_truth.has_class_file ? std::string("not in the dataset's class list")
                                     : std::string("not one of the 31 VMRD classes");
}

// The class position of each ground-truth object, image by image.
std::vector<std::vector<int>> ground_truth_classes(
    const vmrd::Dataset& ground_truth, const std::unordered_map<std::string, int>& class_of) {
  const std::size_t n_images = ground_truth.ids.size();
  std::vector<std::vector<int>> object_classes(n_images);
  for (std::size_t k = 0; k < n_images; ++k) {
    const vmrd::Annotation& ann = ground_truth.annotations[k];
    object_classes[k].reserve(ann.objects.size());
    for (std::size_t o = 0; o < ann.objects.size(); ++o) {
      const auto it = class_of.find(vmrd::class_key(ann.objects[o].name));
      if (it == class_of.end()) {
        throw vmrd::ParseError(
            vmrd::annotation_path(ground_truth.root, ground_truth.ids[k]).string(), 0, 0,
            "object " + std::to_string(o + 1) + " (<index> " +
                std::to_string(ann.objects[o].index) + ") has class " +
                in_quotes(ann.objects[o].name) + ", " + class_list_label(ground_truth));
      }
      object_classes[k].push_back(it->second);
    }
  }
  return object_classes;
}

// The ground truth and the predictions resolved to positions.
struct Resolved {
  std::vector<std::vector<int>> object_classes;     // per image, per object
  std::vector<const ImagePredictions*> predicted;   // per image; null where none
  std::vector<std::vector<int>> detection_classes;  // per image, per detection
  bool has_gt_relations = false;
};

// The class position of each detection of one predicted image; an unknown class is refused.
std::vector<int> prediction_classes(const ImagePredictions& image, const std::string& label,
                                    const std::unordered_map<std::string, int>& class_of,
                                    const vmrd::Dataset& ground_truth, const EvalOptions& options) {
  std::vector<int> cls;
  cls.reserve(image.detections.size());
  for (std::size_t d = 0; d < image.detections.size(); ++d) {
    const auto c = class_of.find(vmrd::class_key(image.detections[d].label));
    if (c == class_of.end()) {
      throw vmrd::ParseError(options.source, 0, 0,
                             label + ", detections[" + std::to_string(d) + "]: unknown class " +
                                 in_quotes(image.detections[d].label) + ": " +
                                 class_list_label(ground_truth));
    }
    cls.push_back(c->second);
  }
  return cls;
}

// Positions and values were checked by the reader; a structure built in code may not have been,
// so the relations' detection positions are checked again where they index.
void check_relation_positions(const ImagePredictions& image, const std::string& label,
                              const EvalOptions& options) {
  for (std::size_t r = 0; r < image.relations.size(); ++r) {
    const PairPrediction& pr = image.relations[r];
    const auto n = static_cast<int>(image.detections.size());
    if (pr.subject < 0 || pr.subject >= n || pr.object < 0 || pr.object >= n) {
      throw vmrd::ParseError(
          options.source, 0, 0,
          label + ", relations[" + std::to_string(r) + "]: a detection position is out of range");
    }
  }
}

// Each <index> of the image's gt_relations must name exactly one ground-truth object.
void check_gt_relation_indices(const ImagePredictions& image, const std::string& label,
                               const vmrd::Annotation& ann, const EvalOptions& options) {
  for (std::size_t r = 0; r < image.gt_relations->size(); ++r) {
    const PairPrediction& pr = (*image.gt_relations)[r];
    for (int index : {pr.subject, pr.object}) {
      const auto count = std::count_if(ann.objects.begin(), ann.objects.end(),
                                       [&](const vmrd::Object& o) { return o.index == index; });
      if (count != 1) {
        throw vmrd::ParseError(
            options.source, 0, 0,
            label + ", gt_relations[" + std::to_string(r) + "]: " +
                (count == 0 ? "no ground-truth object has <index> " + std::to_string(index)
                            : std::to_string(count) + " ground-truth objects share <index> " +
                                  std::to_string(index) + ": the pair is ambiguous"));
      }
    }
  }
}

// The predictions of each image, and their classes, checked in file order.
void resolve_predictions(const vmrd::Dataset& ground_truth, const Predictions& predictions,
                         const EvalOptions& options,
                         const std::unordered_map<std::string, std::size_t>& image_of,
                         const std::unordered_map<std::string, int>& class_of,
                         const std::string& split_label, Resolved& resolved) {
  const std::size_t n_images = ground_truth.ids.size();
  resolved.predicted.assign(n_images, nullptr);
  resolved.detection_classes.assign(n_images, {});
  resolved.has_gt_relations = false;
  for (std::size_t p = 0; p < predictions.images.size(); ++p) {
    const ImagePredictions& image = predictions.images[p];
    const std::string label =
        "image " + in_quotes(image.id) + " (images[" + std::to_string(p) + "])";
    const auto it = image_of.find(image.id);
    if (it == image_of.end()) {
      throw vmrd::ParseError(options.source, 0, 0, label + ": not an image of " + split_label);
    }
    if (resolved.predicted[it->second]) {
      throw vmrd::ParseError(options.source, 0, 0, label + ": the id is given twice");
    }
    resolved.predicted[it->second] = &image;
    resolved.has_gt_relations = resolved.has_gt_relations || image.gt_relations.has_value();
    resolved.detection_classes[it->second] =
        prediction_classes(image, label, class_of, ground_truth, options);
    check_relation_positions(image, label, options);
    if (image.gt_relations) {
      check_gt_relation_indices(image, label, ground_truth.annotations[it->second], options);
    }
  }
}

// One class's AP: its detections (sorted here, stably, by descending score) matched greedily to
// the unclaimed ground truths of their image. `claimed` is this class's share of the flags.
void class_average_precision(std::size_t c, ClassAp& ca, std::vector<Detected>& dets,
                             const vmrd::Dataset& ground_truth, const Resolved& resolved,
                             const std::vector<std::size_t>& claimed_offset,
                             std::vector<char>& claimed, ApMethod method) {
  if (ca.ground_truths == 0) return;  // left out of the mean, as the reference does
  std::stable_sort(dets.begin(), dets.end(),
                   [](const Detected& a, const Detected& b) { return a.score > b.score; });
  std::vector<double> recall, precision;
  recall.reserve(dets.size());
  precision.reserve(dets.size());
  double tp = 0, fp = 0;
  const auto npos = static_cast<double>(ca.ground_truths);
  for (const Detected& det : dets) {
    const vmrd::Box& box = resolved.predicted[det.image]->detections[det.position].box;
    const auto& objects = ground_truth.annotations[det.image].objects;
    const auto& cls = resolved.object_classes[det.image];
    double best = -std::numeric_limits<double>::infinity();
    std::size_t best_object = 0;
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (cls[o] != static_cast<int>(c)) continue;
      const double iou = vmrd::box_iou(box, objects[o].box);
      if (iou > best) {
        best = iou;
        best_object = o;
      }
    }
    if (best > kMatchIou) {
      if (!objects[best_object].difficult) {
        char& taken = claimed[claimed_offset[det.image] + best_object];
        if (!taken) {
          taken = 1;
          tp += 1;
        } else {
          fp += 1;
        }
      }
      // A difficult ground truth: neither a true nor a false positive, but the curve still
      // gets a point, as in the reference (its tp and fp arrays keep a zero there).
    } else {
      fp += 1;
    }
    recall.push_back(tp / npos);
    precision.push_back(tp / std::max(tp + fp, std::numeric_limits<double>::epsilon()));
  }
  ca.ap = average_precision(recall, precision, method);
}

// mAP: per class, the detections of every image by descending score (stable: image order, then
// position, on ties); fills metrics.classes and metrics.map.
void mean_average_precision(const vmrd::Dataset& ground_truth, const Resolved& resolved,
                            const EvalOptions& options, Metrics& metrics) {
  const std::vector<std::string>& classes = ground_truth.classes;
  const std::size_t n_images = ground_truth.ids.size();
  std::vector<std::vector<Detected>> by_class(classes.size());
  for (std::size_t k = 0; k < n_images; ++k) {
    if (!resolved.predicted[k]) continue;
    for (std::size_t d = 0; d < resolved.predicted[k]->detections.size(); ++d) {
      by_class[resolved.detection_classes[k][d]].push_back(
          {resolved.predicted[k]->detections[d].score, static_cast<std::uint32_t>(k),
           static_cast<std::uint32_t>(d)});
    }
  }
  std::vector<std::size_t> claimed_offset(n_images + 1, 0);
  for (std::size_t k = 0; k < n_images; ++k) {
    claimed_offset[k + 1] = claimed_offset[k] + ground_truth.annotations[k].objects.size();
  }
  std::vector<char> claimed(claimed_offset.back(), 0);
  metrics.classes.resize(classes.size());
  for (std::size_t c = 0; c < classes.size(); ++c) {
    metrics.classes[c].name = classes[c];
    metrics.classes[c].detections = by_class[c].size();
  }
  for (std::size_t k = 0; k < n_images; ++k) {
    const auto& objects = ground_truth.annotations[k].objects;
    for (std::size_t o = 0; o < objects.size(); ++o) {
      ClassAp& ca = metrics.classes[resolved.object_classes[k][o]];
      ++(objects[o].difficult ? ca.difficult : ca.ground_truths);
    }
  }
  vmrd::parallel_for(classes.size(), options.threads, [&](std::size_t c) {
    class_average_precision(c, metrics.classes[c], by_class[c], ground_truth, resolved,
                            claimed_offset, claimed, options.ap);
  });
  double sum = 0;
  std::size_t counted = 0;
  for (const ClassAp& ca : metrics.classes) {
    if (!ca.ap) continue;
    sum += *ca.ap;
    ++counted;
  }
  if (counted > 0) metrics.map = sum / static_cast<double>(counted);
}

// Obj. Rec., Obj. Prec. and Img. of one image: every pair of its kept detections, right where
// both are matched and the predicted label is the ground truth's.
void score_relation_detections(const ImagePredictions& image, const std::vector<int>& det_classes,
                               const vmrd::Annotation& ann, const std::vector<int>& obj_classes,
                               const vmrd::RelationGraph& graph, double threshold, ImageResult& r) {
  const ImageMatch m =
      match_relation_detections(image.detections, det_classes, ann.objects, obj_classes, threshold);
  if (m.order.size() < 2) return;
  // The entries among kept detections, by their rank in the evaluation order.
  std::vector<int> rank(image.detections.size(), -1);
  for (std::size_t q = 0; q < m.order.size(); ++q) rank[m.order[q]] = static_cast<int>(q);
  PairTable table(m.order.size());
  for (const PairPrediction& e : image.relations) {
    const int a = rank[e.subject], b = rank[e.object];
    if (a >= 0 && b >= 0) table.add(a, b, vector_of(e));
  }
  for (std::size_t a = 0; a < m.order.size(); ++a) {
    for (std::size_t b = a + 1; b < m.order.size(); ++b) {
      if (m.matched[a] >= 0 && m.matched[b] >= 0 &&
          table.label(a, b) == graph.at(m.matched[a], m.matched[b])) {
        ++r.tp;
      } else {
        ++r.fp;
      }
    }
  }
}

// Rel. of one image: every pair of its ground-truth objects, right where the labels given on
// ground-truth boxes (none: every pair reads "none") agree with the ground truth.
void score_gt_relations(const ImagePredictions* image, const vmrd::Annotation& ann,
                        const vmrd::RelationGraph& graph, ImageResult& r) {
  const std::size_t n = ann.objects.size();
  PairTable table(n);
  if (image && image->gt_relations) {
    // Indices were checked above: each names exactly one object.
    auto position = [&](int index) {
      for (std::size_t o = 0; o < n; ++o) {
        if (ann.objects[o].index == index) return o;
      }
      return n;
    };
    for (const PairPrediction& e : *image->gt_relations) {
      table.add(position(e.subject), position(e.object), vector_of(e));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      ++r.rel_pairs;
      if (table.label(i, j) == graph.at(i, j)) ++r.rel_correct;
    }
  }
}

// What one image gives to Obj. Rec., Obj. Prec., Img. and Rel.
ImageResult image_result(std::size_t k, const vmrd::Dataset& ground_truth, const Resolved& resolved,
                         double threshold) {
  const vmrd::Annotation& ann = ground_truth.annotations[k];
  const vmrd::RelationGraph graph = vmrd::build_relation_graph(ann);
  ImageResult r;
  const std::size_t n = ann.objects.size();
  r.objects = n;
  r.gt_pairs = n < 2 ? 0 : n * (n - 1) / 2;
  const ImagePredictions* image = resolved.predicted[k];
  if (image) {
    score_relation_detections(*image, resolved.detection_classes[k], ann,
                              resolved.object_classes[k], graph, threshold, r);
  }
  r.correct = r.fp == 0 && r.tp == r.gt_pairs;
  if (resolved.has_gt_relations) score_gt_relations(image, ann, graph, r);
  return r;
}

// The images' results summed into the totals, the accuracy by object count and the ratios.
void add_up(const std::vector<ImageResult>& results, bool has_gt_relations, Metrics& metrics) {
  std::vector<ObjectCountAccuracy> by_count;
  for (const ImageResult& r : results) {
    metrics.tp += r.tp;
    metrics.fp += r.fp;
    metrics.gt_pairs += r.gt_pairs;
    metrics.images_correct += r.correct ? 1 : 0;
    metrics.rel_pairs += r.rel_pairs;
    metrics.rel_correct += r.rel_correct;
    if (by_count.size() <= r.objects) by_count.resize(r.objects + 1);
    by_count[r.objects].objects = r.objects;
    ++by_count[r.objects].images;
    by_count[r.objects].correct += r.correct ? 1 : 0;
  }
  for (ObjectCountAccuracy& c : by_count) {
    if (c.images == 0) continue;
    c.accuracy = static_cast<double>(c.correct) / static_cast<double>(c.images);
    metrics.by_object_count.push_back(c);
  }
  auto ratio = [](std::size_t a, std::size_t b) {
    return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
  };
  metrics.obj_recall = ratio(metrics.tp, metrics.gt_pairs);
  metrics.obj_precision = ratio(metrics.tp, metrics.tp + metrics.fp);
  metrics.img_accuracy = ratio(metrics.images_correct, results.size());
  if (has_gt_relations) metrics.rel_accuracy = ratio(metrics.rel_correct, metrics.rel_pairs);
}

}  // namespace

Metrics evaluate(const vmrd::Dataset& ground_truth, const Predictions& predictions,
                 const EvalOptions& options) {
  const std::size_t n_images = ground_truth.ids.size();
  if (ground_truth.annotations.size() != n_images) {
    throw std::invalid_argument("evaluate: the dataset's ids and annotations differ in number");
  }
  Metrics metrics;
  metrics.ap_method = options.ap;
  metrics.images = n_images;
  metrics.relation_score_threshold = options.relation_score_threshold.value_or(
      predictions.relation_score_threshold.value_or(kDefaultRelationThreshold));
  if (!std::isfinite(metrics.relation_score_threshold)) {
    throw std::invalid_argument("the relation score threshold must be a finite number");
  }
  const std::string split_label = options.split.empty() ? std::string("the images evaluated")
                                                        : "split " + in_quotes(options.split);
  check_relation_matrix_sizes(ground_truth);

  // Where each id is, each class, and the classes and predictions of each image.
  const std::unordered_map<std::string, std::size_t> image_of = index_images(ground_truth, options);
  const std::unordered_map<std::string, int> class_of = index_classes(ground_truth.classes);
  Resolved resolved;
  resolved.object_classes = ground_truth_classes(ground_truth, class_of);
  resolve_predictions(ground_truth, predictions, options, image_of, class_of, split_label,
                      resolved);

  mean_average_precision(ground_truth, resolved, options, metrics);

  // --- Obj. Rec., Obj. Prec., Img. and Rel., per image.
  std::vector<ImageResult> results(n_images);
  vmrd::parallel_for(n_images, options.threads, [&](std::size_t k) {
    results[k] = image_result(k, ground_truth, resolved, metrics.relation_score_threshold);
  });
  add_up(results, resolved.has_gt_relations, metrics);
  return metrics;
}

}  // namespace vmrn

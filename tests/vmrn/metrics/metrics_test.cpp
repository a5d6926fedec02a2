// The reference protocol, rule by rule, on small hand-made scenes; the golden fixture; and the
// evaluator against a literal re-implementation of the reference on random predictions.
#include "vmrn/metrics/metrics.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "support/json_near.hpp"
#include "support/random_annotation.hpp"
#include "support/random_predictions.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/geometry.hpp"
#include "vmrd/relation_graph.hpp"

namespace vmrn {
namespace {

using vmrd::box_iou;

using vmrd::Relation;

// --- building scenes ----------------------------------------------------------------------------

vmrd::Object object(const std::string& name, int index, vmrd::Box box,
                    std::vector<int> parents = {}, std::vector<int> children = {},
                    bool difficult = false) {
  vmrd::Object o;
  o.name = name;
  o.index = index;
  o.box = box;
  o.parents = std::move(parents);
  o.children = std::move(children);
  o.difficult = difficult;
  return o;
}

struct Scene {
  vmrd::Dataset dataset;
  Predictions predictions;

  Scene() { dataset.classes = vmrd::vmrd_classes(); }

  // Adds a ground-truth image; returns its prediction entry (created, empty).
  ImagePredictions& image(const std::string& id, std::vector<vmrd::Object> objects) {
    vmrd::Annotation ann;
    ann.filename = id + ".jpg";
    ann.size = {640, 480, 3};
    ann.objects = std::move(objects);
    dataset.ids.push_back(id);
    dataset.annotations.push_back(std::move(ann));
    ImagePredictions p;
    p.id = id;
    predictions.images.push_back(p);
    return predictions.images.back();
  }

  Metrics evaluate(EvalOptions options = {}) const {
    return vmrn::evaluate(dataset, predictions, options);
  }
};

Detection det(const std::string& label, double score, vmrd::Box box) {
  return Detection{label, score, box};
}

const vmrd::Box kA{1, 1, 100, 100};
const vmrd::Box kB{201, 1, 300, 100};
const vmrd::Box kC{1, 201, 100, 300};

const ClassAp& class_ap(const Metrics& m, const std::string& name) {
  for (const ClassAp& c : m.classes) {
    if (c.name == name) return c;
  }
  throw std::invalid_argument("no class " + name);
}

// --- box overlap and AP -------------------------------------------------------------------------

TEST(BoxIou, CountsBothEndPixels) {
  EXPECT_EQ(box_iou({1, 1, 10, 10}, {1, 1, 10, 10}), 1.0);
  // 5 x 10 pixels shared, 100 + 100 - 50 in the union.
  EXPECT_DOUBLE_EQ(box_iou({1, 1, 10, 10}, {6, 1, 15, 10}), 50.0 / 150.0);
  // Touching in one column still shares that column.
  EXPECT_DOUBLE_EQ(box_iou({1, 1, 10, 10}, {10, 1, 19, 10}), 10.0 / 190.0);
  EXPECT_EQ(box_iou({1, 1, 10, 10}, {11, 1, 20, 10}), 0.0);
  EXPECT_EQ(box_iou({1, 1, 10, 10}, {50, 50, 60, 60}), 0.0);
  // A one-pixel box on itself.
  EXPECT_EQ(box_iou({5, 5, 5, 5}, {5, 5, 5, 5}), 1.0);
  // Exactly one half: 100 pixels inside a 200-pixel box.
  EXPECT_EQ(box_iou({1, 1, 10, 20}, {1, 1, 10, 10}), 0.5);
}

TEST(AveragePrecision, ElevenPointThresholdsAreComputedAsTheReferenceDoes) {
  // A recall of exactly 0.3 does not reach the threshold 3 * 0.1 = 0.30000000000000004: three
  // points (0, 0.1, 0.2), not four.
  EXPECT_DOUBLE_EQ(average_precision({0.3}, {1.0}, ApMethod::voc07), 3.0 / 11.0);
  EXPECT_DOUBLE_EQ(average_precision({0.5}, {1.0}, ApMethod::voc07), 6.0 / 11.0);  // 5 * 0.1 == 0.5
  EXPECT_DOUBLE_EQ(average_precision({1.0}, {1.0}, ApMethod::voc07), 1.0);
  // The best precision at any recall at or beyond the threshold.
  EXPECT_DOUBLE_EQ(average_precision({0.5, 0.5, 1.0}, {1.0, 0.5, 2.0 / 3.0}, ApMethod::voc07),
                   (6 * 1.0 + 5 * (2.0 / 3.0)) / 11.0);
  EXPECT_EQ(average_precision({}, {}, ApMethod::voc07), 0.0);
}

TEST(AveragePrecision, AreaUnderTheEnvelope) {
  EXPECT_DOUBLE_EQ(average_precision({0.5, 1.0}, {1.0, 0.5}, ApMethod::area), 0.75);
  // The envelope lifts the dip: precision 1/2 at recall 1/2 becomes 2/3.
  EXPECT_DOUBLE_EQ(average_precision({0.5, 0.5, 1.0}, {1.0, 0.5, 2.0 / 3.0}, ApMethod::area),
                   0.5 * 1.0 + 0.5 * (2.0 / 3.0));
  EXPECT_EQ(average_precision({}, {}, ApMethod::area), 0.0);
}

// --- mAP ----------------------------------------------------------------------------------------

TEST(MeanAp, TheHalfBoundaryIsStrict) {
  Scene s;
  // IoU exactly 0.5 (100 of 200 pixels) is not a match; 100 of 190 is.
  s.image("1", {object("cup", 1, {1, 1, 10, 10})}).detections = {det("cup", 0.9, {1, 1, 10, 20})};
  s.image("2", {object("cup", 1, {1, 1, 10, 10})}).detections = {det("cup", 0.8, {1, 1, 10, 19})};
  const Metrics m = s.evaluate();
  // Detections in score order: FP then TP: recall 0 then 1/2, precision 0 then 1/2.
  EXPECT_DOUBLE_EQ(*class_ap(m, "cup").ap, 6 * 0.5 / 11.0);
}

TEST(MeanAp, NoFallbackToTheNextBestGroundTruth) {
  Scene s;
  // Two cups overlapping each other; the second detection's best match is the first cup, already
  // claimed: VOC counts it as a false positive even though it overlaps the second cup by 0.79.
  const vmrd::Box a{1, 1, 100, 100}, b{21, 1, 120, 100};
  s.image("1", {object("cup", 1, a), object("cup", 2, b)}).detections = {
      det("cup", 0.9, a), det("cup", 0.8, {9, 1, 108, 100})};
  ASSERT_GT(box_iou({9, 1, 108, 100}, a), box_iou({9, 1, 108, 100}, b));
  ASSERT_GT(box_iou({9, 1, 108, 100}, b), 0.5);
  const Metrics m = s.evaluate();
  EXPECT_DOUBLE_EQ(*class_ap(m, "cup").ap, 6.0 / 11.0);  // recall stops at 1/2
  // The relationship matching does fall back: both cups are matched and their NONE pair is
  // right.
  EXPECT_EQ(m.tp, 1u);
  EXPECT_EQ(m.fp, 0u);
  EXPECT_EQ(m.images_correct, 1u);
}

TEST(MeanAp, DifficultObjectsAreNeitherTrueNorFalse) {
  Scene s;
  s.image("1", {object("cup", 1, kA, {}, {}, true), object("cup", 2, kB)}).detections = {
      det("cup", 0.9, kA), det("cup", 0.8, kB), det("cup", 0.7, kA)};
  const Metrics m = s.evaluate();
  const ClassAp& cup = class_ap(m, "cup");
  EXPECT_EQ(cup.ground_truths, 1u);
  EXPECT_EQ(cup.difficult, 1u);
  EXPECT_EQ(cup.detections, 3u);
  // Curve: (0, 0) for the difficult one (0 / eps), then (1, 1), then (1, 1) again: the second
  // detection on the difficult cup is ignored too, it is not a duplicate.
  EXPECT_DOUBLE_EQ(*cup.ap, 1.0);
  // In the relationship metrics a difficult object is an object like any other.
  EXPECT_EQ(m.gt_pairs, 1u);
}

TEST(MeanAp, AClassWithNoGroundTruthIsLeftOutOfTheMean) {
  Scene s;
  s.image("1", {object("cup", 1, kA), object("knife", 2, kB, {}, {}, true)}).detections = {
      det("cup", 0.9, kA), det("apple", 0.8, kC), det("knife", 0.7, kB)};
  const Metrics m = s.evaluate();
  EXPECT_FALSE(class_ap(m, "apple").ap.has_value());  // detections but no ground truth
  EXPECT_FALSE(class_ap(m, "knife").ap.has_value());  // only a difficult ground truth
  EXPECT_FALSE(class_ap(m, "box").ap.has_value());    // nothing at all
  EXPECT_EQ(class_ap(m, "apple").detections, 1u);
  EXPECT_DOUBLE_EQ(*class_ap(m, "cup").ap, 1.0);
  ASSERT_TRUE(m.map.has_value());
  EXPECT_DOUBLE_EQ(*m.map, 1.0);  // the mean over "cup" alone
  const auto j = nlohmann::json::parse(format_metrics_json(m));
  EXPECT_TRUE(j["ap_per_class"]["apple"].is_null());
  // Eleven times 1/11 in floating point, as the reference adds them: 1 + 2^-52.
  EXPECT_EQ(j["ap_per_class"]["cup"].get<double>(), 1.0000000000000002);
  EXPECT_EQ(j["ap_per_class"].size(), 31u);
}

TEST(MeanAp, NoGroundTruthAtAll) {
  Scene s;
  s.image("1", {}).detections = {det("cup", 0.9, kA)};
  const Metrics m = s.evaluate();
  EXPECT_FALSE(m.map.has_value());
  EXPECT_TRUE(nlohmann::json::parse(format_metrics_json(m))["mAP"].is_null());
}

TEST(MeanAp, DuplicateDetectionsAreFalsePositivesAndTiesKeepFileOrder) {
  Scene s;
  // Equal scores: the order is the images' order, then the position: the first detection of
  // image 1 claims the cup, the second is a duplicate; image 2's is a miss.
  s.image("1", {object("cup", 1, kA)}).detections = {det("cup", 0.5, kA), det("cup", 0.5, kA)};
  s.image("2", {object("cup", 1, kA)}).detections = {det("cup", 0.5, kB)};
  const Metrics m = s.evaluate();
  // recall 1/2, 1/2, 1/2; precision 1, 1/2, 1/3.
  EXPECT_DOUBLE_EQ(*class_ap(m, "cup").ap, 6.0 / 11.0);
  EvalOptions area;
  area.ap = ApMethod::area;
  EXPECT_DOUBLE_EQ(*class_ap(s.evaluate(area), "cup").ap, 0.5);
}

TEST(MeanAp, ClassNamesAreComparedAsClassKeys) {
  Scene s;
  s.image("1", {object(" Mobile Phone ", 1, kA)}).detections = {det("mobile phone", 0.9, kA)};
  EXPECT_DOUBLE_EQ(*class_ap(s.evaluate(), "mobile phone").ap, 1.0);
}

// --- predicted labels of pairs ------------------------------------------------------------------

TEST(PairLabel, ScoresLabelsAndBothDirections) {
  using P = PairPrediction;
  const RelationScores s{0.2, 0.5, 0.3};
  EXPECT_EQ(predicted_pair_label({P{0, 1, s}}, 0, 1), Relation::child);
  EXPECT_EQ(predicted_pair_label({P{1, 0, s}}, 0, 1), Relation::parent);  // seen from 1
  EXPECT_EQ(predicted_pair_label({P{0, 1, Relation::none}}, 0, 1), Relation::none);
  EXPECT_EQ(predicted_pair_label({P{1, 0, Relation::child}}, 0, 1), Relation::parent);
  EXPECT_EQ(predicted_pair_label({}, 0, 1), Relation::none);  // no entry
  EXPECT_EQ(predicted_pair_label({P{0, 2, Relation::parent}}, 0, 1), Relation::none);
  // A label and scores for the same pair, from both sides: [1, 0, 0] + [0.5, 0.2, 0.3] (the
  // scores [0.2, 0.5, 0.3] of (1, 0) seen from 0), averaged: parent.
  EXPECT_EQ(predicted_pair_label({P{0, 1, Relation::parent}, P{1, 0, s}}, 0, 1), Relation::parent);
  // child (0 -> 1) and child (1 -> 0) average to [0.5, 0.5, 0]: the tie goes to parent.
  EXPECT_EQ(predicted_pair_label({P{0, 1, Relation::child}, P{1, 0, Relation::child}}, 0, 1),
            Relation::parent);
  EXPECT_EQ(predicted_pair_label({P{0, 1, Relation::child}, P{1, 0, Relation::child}}, 1, 0),
            Relation::parent);
  // Ties between child and none go to child; all three equal: parent.
  EXPECT_EQ(predicted_pair_label({P{0, 1, RelationScores{0.1, 0.45, 0.45}}}, 0, 1),
            Relation::child);
  EXPECT_EQ(predicted_pair_label({P{0, 1, RelationScores{0.3, 0.3, 0.3}}}, 0, 1), Relation::parent);
  // Three entries: none, none, parent -> [1/3, 0, 2/3]: none.
  EXPECT_EQ(
      predicted_pair_label(
          {P{0, 1, Relation::none}, P{1, 0, Relation::none}, P{0, 1, Relation::parent}}, 0, 1),
      Relation::none);
}

// --- the relationship metrics on detections -----------------------------------------------------

// A cup (index 1) resting on a box (index 2), and a knife (index 3) beside them.
std::vector<vmrd::Object> stack_scene() {
  return {object("cup", 1, kA, {2}, {}), object("box", 2, kB, {}, {1}), object("knife", 3, kC)};
}

TEST(RelationMetrics, AllRight) {
  Scene s;
  ImagePredictions& p = s.image("1", stack_scene());
  p.detections = {det("box", 0.9, kB), det("cup", 0.8, kA), det("knife", 0.7, kC)};
  p.relations = {{0, 1, Relation::parent}, {1, 2, Relation::none}};  // (0, 2) omitted: none
  const Metrics m = s.evaluate();
  EXPECT_EQ(m.tp, 3u);
  EXPECT_EQ(m.fp, 0u);
  EXPECT_EQ(m.gt_pairs, 3u);
  EXPECT_EQ(m.obj_recall, 1.0);
  EXPECT_EQ(m.obj_precision, 1.0);
  EXPECT_EQ(m.img_accuracy, 1.0);
}

TEST(RelationMetrics, AWrongPairAndAMissedObject) {
  Scene s;
  ImagePredictions& p = s.image("1", stack_scene());
  p.detections = {det("box", 0.9, kB), det("cup", 0.8, kA)};  // the knife is missed
  p.relations = {{1, 0, Relation::parent}};                   // the cup holds the box: wrong
  const Metrics m = s.evaluate();
  EXPECT_EQ(m.tp, 0u);
  EXPECT_EQ(m.fp, 1u);
  EXPECT_EQ(m.gt_pairs, 3u);
  EXPECT_EQ(m.img_accuracy, 0.0);
}

TEST(RelationMetrics, PairsWithAnUnmatchedDetectionAreFalse) {
  Scene s;
  ImagePredictions& p = s.image("1", stack_scene());
  p.detections = {det("box", 0.9, kB), det("cup", 0.8, kA), det("knife", 0.7, kC),
                  det("apple", 0.6, {400, 400, 450, 450})};  // spurious
  p.relations = {{0, 1, Relation::parent}};
  const Metrics m = s.evaluate();
  EXPECT_EQ(m.tp, 3u);
  EXPECT_EQ(m.fp, 3u);  // the apple with each of the three others, whatever their labels
  EXPECT_EQ(m.obj_precision, 0.5);
  EXPECT_EQ(m.images_correct, 0u);
  // A detection of the wrong class overlaps but matches nothing.
  Scene t;
  ImagePredictions& q = t.image("1", stack_scene());
  q.detections = {det("box", 0.9, kB), det("knife", 0.8, kA), det("knife", 0.7, kC)};
  q.relations = {{0, 1, Relation::parent}};
  const Metrics n = t.evaluate();
  EXPECT_EQ(n.tp, 1u);  // box-knife(kC): none, right
  EXPECT_EQ(n.fp, 2u);  // both pairs with the knife on the cup
}

TEST(RelationMetrics, DetectionsUnderTheThreshold) {
  Scene s;
  ImagePredictions& p = s.image("1", stack_scene());
  p.detections = {det("box", 0.9, kB), det("cup", 0.8, kA), det("knife", 0.49, kC),
                  det("apple", 0.3, {400, 400, 450, 450})};
  p.relations = {{0, 1, Relation::parent}};
  Metrics m = s.evaluate();  // 0.5: the knife and the apple are left out
  EXPECT_EQ(m.relation_score_threshold, 0.5);
  EXPECT_EQ(m.tp, 1u);
  EXPECT_EQ(m.fp, 0u);
  EXPECT_EQ(m.images_correct, 0u);  // 1 of 3 pairs
  // ... but count for the mAP, where they are right.
  EXPECT_DOUBLE_EQ(*class_ap(m, "knife").ap, 1.0);
  // The file's threshold, and the option over it. A score equal to the threshold is kept.
  s.predictions.relation_score_threshold = 0.49;
  m = s.evaluate();
  EXPECT_EQ(m.relation_score_threshold, 0.49);
  EXPECT_EQ(m.tp, 3u);
  EXPECT_EQ(m.fp, 0u);
  EvalOptions low;
  low.relation_score_threshold = 0.3;
  m = s.evaluate(low);
  EXPECT_EQ(m.relation_score_threshold, 0.3);
  EXPECT_EQ(m.tp, 3u);
  EXPECT_EQ(m.fp, 3u);
}

TEST(RelationMetrics, FewerThanTwoDetectionsGiveNothing) {
  Scene s;
  s.image("1", stack_scene()).detections = {det("cup", 0.9, kA)};
  const Metrics m = s.evaluate();
  EXPECT_EQ(m.tp, 0u);
  EXPECT_EQ(m.fp, 0u);
  EXPECT_EQ(m.gt_pairs, 3u);
}

TEST(RelationMetrics, ImagesWithZeroOneAndEightObjects) {
  Scene s;
  s.image("empty", {});                                                            // right: nothing
  s.image("empty-2", {}).detections = {det("cup", 0.9, kA), det("cup", 0.9, kB)};  // one fp
  s.image("one", {object("cup", 1, kA)}).detections = {det("cup", 0.9, kA)};       // right
  s.image("one-2", {object("cup", 1, kA)}).detections = {det("cup", 0.9, kA), det("cup", 0.8, kA)};
  // Eight objects: a tower 1 on 2 on 3 on 4, and 5..8 side by side. All 28 pairs given right.
  std::vector<vmrd::Object> eight;
  for (int k = 1; k <= 8; ++k) {
    const double x = 1 + (k - 1) * 70;
    std::vector<int> parents, children;
    if (k < 4) parents = {k + 1};
    if (k > 1 && k <= 4) children = {k - 1};
    eight.push_back(object(vmrd::vmrd_classes()[k], k, {x, 1, x + 60, 60}, parents, children));
  }
  ImagePredictions& p = s.image("eight", eight);
  const vmrd::RelationGraph g = vmrd::build_relation_graph(s.dataset.annotations.back());
  for (int k = 0; k < 8; ++k) {
    p.detections.push_back(det(eight[k].name, 0.9 - 0.01 * k, eight[k].box));
  }
  for (int a = 0; a < 8; ++a) {
    for (int b = a + 1; b < 8; ++b) {
      if (g.at(a, b) != Relation::none) p.relations.push_back({a, b, g.at(a, b)});
    }
  }
  s.image("eight-missed", eight);  // not detected at all: 28 pairs missed
  const Metrics m = s.evaluate();
  EXPECT_EQ(m.images, 6u);
  EXPECT_EQ(m.gt_pairs, 56u);
  EXPECT_EQ(m.tp, 28u);
  EXPECT_EQ(m.fp, 2u);
  ASSERT_EQ(m.by_object_count.size(), 3u);
  EXPECT_EQ(m.by_object_count[0], (ObjectCountAccuracy{0, 2, 1, 0.5}));
  EXPECT_EQ(m.by_object_count[1], (ObjectCountAccuracy{1, 2, 1, 0.5}));
  EXPECT_EQ(m.by_object_count[2], (ObjectCountAccuracy{8, 2, 1, 0.5}));
  EXPECT_EQ(m.img_accuracy, 0.5);
  const auto j = nlohmann::json::parse(format_metrics_json(m));
  EXPECT_EQ(j["img_accuracy_by_object_count"],
            (nlohmann::json{{"0", 0.5}, {"1", 0.5}, {"8", 0.5}}));
}

TEST(RelationMetrics, MatchingIsGreedyInScoreOrderWithFallback) {
  // Two cups; the better-scored detection sits exactly on cup 2 and is listed second. It takes
  // cup 2 first; the other detection's best cup is then taken and it falls back to cup 1.
  const vmrd::Box a{1, 1, 100, 100}, b{41, 1, 140, 100}, d0{31, 1, 130, 100};
  const std::vector<vmrd::Object> cups = {object("cup", 1, a), object("cup", 2, b)};
  const std::vector<Detection> dets = {det("cup", 0.6, d0), det("cup", 0.9, b)};
  ASSERT_GT(box_iou(d0, b), box_iou(d0, a));
  ASSERT_GT(box_iou(d0, a), 0.5);
  const ImageMatch m = match_relation_detections(dets, {8, 8}, cups, {8, 8}, 0.5);
  EXPECT_EQ(m.order, (std::vector<int>{1, 0}));
  EXPECT_EQ(m.matched, (std::vector<int>{1, 0}));
  // Equal IoUs: the ground truth that comes first in the file.
  const vmrd::Box mid{21, 1, 120, 100};  // as far into a as into b
  const std::vector<vmrd::Object> twins = {object("cup", 1, {1, 1, 100, 100}),
                                           object("cup", 2, {41, 1, 140, 100})};
  ASSERT_EQ(box_iou(mid, twins[0].box), box_iou(mid, twins[1].box));
  EXPECT_EQ(match_relation_detections({det("cup", 0.9, mid)}, {8}, twins, {8, 8}, 0.5).matched,
            (std::vector<int>{0}));
  // Class-major order, then score, then position; under the threshold: left out.
  const std::vector<Detection> mixed = {det("cup", 0.7, a), det("box", 0.6, b), det("cup", 0.7, b),
                                        det("box", 0.2, a)};
  EXPECT_EQ(match_relation_detections(mixed, {8, 0, 8, 0}, {}, {}, 0.5).order,
            (std::vector<int>{1, 0, 2}));
}

TEST(RelationMetrics, ThePairIsReadInClassOrder) {
  // A relation written on one side only: the box lists the cup as its child, the cup lists no
  // parent. Reading the pair box -> cup it is PARENT; cup -> box, NONE. The class list decides
  // which detection comes first.
  Scene s;
  ImagePredictions& p = s.image("1", {object("cup", 1, kA), object("box", 2, kB, {}, {1})});
  p.detections = {det("cup", 0.9, kA), det("box", 0.8, kB)};
  p.relations = {{1, 0, Relation::parent}};  // the box holds the cup
  EXPECT_EQ(s.evaluate().tp, 1u);            // "box" comes before "cup" in the VMRD classes
  s.dataset.classes = {"cup", "box"};
  const Metrics m = s.evaluate();  // now cup -> box: predicted child, truth none
  EXPECT_EQ(m.tp, 0u);
  EXPECT_EQ(m.fp, 1u);
  ASSERT_EQ(m.classes.size(), 2u);
  EXPECT_EQ(m.classes[0].name, "cup");
}

TEST(RelationMetrics, AnImageWithoutPredictionsHasNoDetections) {
  Scene s;
  s.image("1", stack_scene());
  s.predictions.images.clear();
  const Metrics m = s.evaluate();
  EXPECT_EQ(m.images, 1u);
  EXPECT_EQ(m.gt_pairs, 3u);
  EXPECT_EQ(m.tp + m.fp, 0u);
  EXPECT_EQ(m.obj_precision, 0.0);
  EXPECT_EQ(m.img_accuracy, 0.0);
  EXPECT_FALSE(m.rel_accuracy.has_value());
}

// --- Rel. ---------------------------------------------------------------------------------------

TEST(RelAccuracy, OnGroundTruthBoxes) {
  Scene s;
  ImagePredictions& p = s.image("1", stack_scene());
  // (cup, box): child, given from the box's side as parent: right. (cup, knife): parent: wrong.
  // (box, knife): no entry: none, right.
  p.gt_relations =
      std::vector<PairPrediction>{{2, 1, Relation::parent}, {1, 3, RelationScores{0.6, 0.1, 0.3}}};
  s.image("2", {object("cup", 1, kA)});  // no pairs
  ImagePredictions& q = s.image("3", stack_scene());
  (void)q;  // no gt_relations for this image: every pair predicted none (2 of 3 right)
  const Metrics m = s.evaluate();
  ASSERT_TRUE(m.rel_accuracy.has_value());
  EXPECT_EQ(m.rel_pairs, 6u);
  EXPECT_EQ(m.rel_correct, 4u);
  EXPECT_DOUBLE_EQ(*m.rel_accuracy, 4.0 / 6.0);
}

TEST(RelAccuracy, AbsentWithoutGtRelations) {
  Scene s;
  s.image("1", stack_scene());
  const Metrics m = s.evaluate();
  EXPECT_FALSE(m.rel_accuracy.has_value());
  EXPECT_TRUE(nlohmann::json::parse(format_metrics_json(m))["rel_accuracy"].is_null());
  s.predictions.images[0].gt_relations.emplace();  // given, empty: all none
  EXPECT_DOUBLE_EQ(*s.evaluate().rel_accuracy, 2.0 / 3.0);
}

// --- errors -------------------------------------------------------------------------------------

std::string error_of(const Scene& s, EvalOptions options = {}) {
  options.source = "pred.json";
  options.split = "test";
  try {
    s.evaluate(options);
  } catch (const vmrd::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(EvaluateErrors, NameTheFileTheImageAndTheEntry) {
  {
    Scene s;
    s.image("1", stack_scene()).detections = {det("cup", 0.9, kA), det("cupp", 0.8, kB)};
    EXPECT_EQ(error_of(s),
              "pred.json: image \"1\" (images[0]), detections[1]: unknown class "
              "\"cupp\": not one of the 31 VMRD classes");
    s.dataset.has_class_file = true;
    EXPECT_EQ(error_of(s),
              "pred.json: image \"1\" (images[0]), detections[1]: unknown class "
              "\"cupp\": not in the dataset's class list");
  }
  {
    Scene s;
    s.image("1", stack_scene());
    s.predictions.images.push_back({"7", {}, {}, std::nullopt});
    EXPECT_EQ(error_of(s), "pred.json: image \"7\" (images[1]): not an image of split \"test\"");
  }
  {
    Scene s;
    s.image("1", stack_scene()).gt_relations =
        std::vector<PairPrediction>{{1, 2, Relation::none}, {1, 9, Relation::none}};
    EXPECT_EQ(error_of(s),
              "pred.json: image \"1\" (images[0]), gt_relations[1]: no "
              "ground-truth object has <index> 9");
  }
  {
    Scene s;
    s.image("1", {object("cup", 1, kA), object("box", 1, kB)}).gt_relations =
        std::vector<PairPrediction>{{1, 2, Relation::none}};
    EXPECT_EQ(error_of(s),
              "pred.json: image \"1\" (images[0]), gt_relations[0]: 2 "
              "ground-truth objects share <index> 1: the pair is ambiguous");
  }
  {
    Scene s;
    s.dataset.root = "data";
    s.image("1", {object("cup", 1, kA), object("spoon", 2, kB)});
    EXPECT_EQ(error_of(s),
              "data/Annotations/1.xml: object 2 (<index> 2) has class \"spoon\", "
              "not one of the 31 VMRD classes");
  }
  {
    Scene s;
    s.dataset.root = "data";
    s.image("1", {});
    s.image("1", {});
    s.predictions.images.pop_back();
    EXPECT_EQ(error_of(s),
              "data/ImageSets/Main/test.txt: image \"1\" is listed twice: each "
              "image is evaluated once");
  }
  {
    Scene s;
    s.image("1", {});
    s.predictions.images.push_back(s.predictions.images[0]);
    EXPECT_EQ(error_of(s), "pred.json: image \"1\" (images[1]): the id is given twice");
  }
  {
    Scene s;
    s.image("1", {});
    EvalOptions o;
    o.relation_score_threshold = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(s.evaluate(o), std::invalid_argument);
  }
}

// --- the golden fixture -------------------------------------------------------------------------

using vmrd::testing::expect_near_json;

TEST(Golden, ReproducesTheExpectedMetrics) {
  const auto root = vmrd::testing::fixtures_dir() / "eval-golden";
  vmrd::LoadOptions lo;
  lo.split = "test";
  const vmrd::Dataset gt = vmrd::load_dataset(root, lo);
  const Predictions p = read_predictions(root / "predictions.json");
  const Metrics m = evaluate(gt, p);
  const auto expected = nlohmann::json::parse(vmrd::read_file(root / "expected-metrics.json"));
  const auto actual = nlohmann::json::parse(format_metrics_json(m));
  expect_near_json(actual, expected, "");
  EXPECT_EQ(m.images, 200u);
  // The same on one thread, and the area AP is another number in [0, 1].
  EvalOptions one;
  one.threads = 1;
  EXPECT_EQ(evaluate(gt, p, one), m);
  EvalOptions area;
  area.ap = ApMethod::area;
  const Metrics a = evaluate(gt, p, area);
  ASSERT_TRUE(a.map.has_value());
  EXPECT_NE(*a.map, *m.map);
  EXPECT_GT(*a.map, 0.0);
  EXPECT_LT(*a.map, 1.0);
  EXPECT_EQ(a.obj_recall, m.obj_recall);
}

// --- against a literal re-implementation of the reference --------------------------------------

// The reference's VOC evaluation of one class, written as directly as it reads.
double literal_voc_ap(const vmrd::Dataset& gt, const Predictions& p, const std::string& cls,
                      bool* has_gt) {
  struct Det {
    double score;
    std::size_t image;
    vmrd::Box box;
  };
  std::vector<Det> dets;
  std::size_t npos = 0;
  std::vector<std::vector<char>> claimed(gt.ids.size());
  for (std::size_t k = 0; k < gt.ids.size(); ++k) {
    for (const vmrd::Object& o : gt.annotations[k].objects) {
      if (vmrd::class_key(o.name) == cls && !o.difficult) ++npos;
    }
    claimed[k].assign(gt.annotations[k].objects.size(), 0);
    for (const ImagePredictions& im : p.images) {
      if (im.id != gt.ids[k]) continue;
      for (const Detection& d : im.detections) {
        if (vmrd::class_key(d.label) == cls) dets.push_back({d.score, k, d.box});
      }
    }
  }
  *has_gt = npos > 0;
  std::stable_sort(dets.begin(), dets.end(),
                   [](const Det& a, const Det& b) { return a.score > b.score; });
  std::vector<double> tp(dets.size(), 0), fp(dets.size(), 0);
  for (std::size_t d = 0; d < dets.size(); ++d) {
    const auto& objects = gt.annotations[dets[d].image].objects;
    double ovmax = -std::numeric_limits<double>::infinity();
    std::size_t jmax = 0;
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (vmrd::class_key(objects[o].name) != cls) continue;
      const vmrd::Box& bb = dets[d].box;
      const vmrd::Box& g = objects[o].box;
      const double iw = std::max(std::min(bb.xmax, g.xmax) - std::max(bb.xmin, g.xmin) + 1., 0.);
      const double ih = std::max(std::min(bb.ymax, g.ymax) - std::max(bb.ymin, g.ymin) + 1., 0.);
      const double inters = iw * ih;
      const double uni = (bb.xmax - bb.xmin + 1.) * (bb.ymax - bb.ymin + 1.) +
                         (g.xmax - g.xmin + 1.) * (g.ymax - g.ymin + 1.) - inters;
      const double ov = inters / uni;
      if (ov > ovmax) {
        ovmax = ov;
        jmax = o;
      }
    }
    if (ovmax > 0.5) {
      if (!objects[jmax].difficult) {
        if (!claimed[dets[d].image][jmax]) {
          tp[d] = 1;
          claimed[dets[d].image][jmax] = 1;
        } else {
          fp[d] = 1;
        }
      }
    } else {
      fp[d] = 1;
    }
  }
  std::partial_sum(tp.begin(), tp.end(), tp.begin());
  std::partial_sum(fp.begin(), fp.end(), fp.begin());
  std::vector<double> rec(dets.size()), prec(dets.size());
  for (std::size_t d = 0; d < dets.size(); ++d) {
    rec[d] = tp[d] / static_cast<double>(npos);
    prec[d] = tp[d] / std::max(tp[d] + fp[d], std::numeric_limits<double>::epsilon());
  }
  double ap = 0;
  for (int i = 0; i <= 10; ++i) {
    const double t = i * 0.1;
    double pm = 0;
    bool any = false;
    for (std::size_t d = 0; d < rec.size(); ++d) {
      if (rec[d] >= t) {
        pm = any ? std::max(pm, prec[d]) : prec[d];
        any = true;
      }
    }
    ap += pm / 11.;
  }
  return ap;
}

// The relationship metrics of one image, written as the protocol reads: candidates sorted by
// descending IoU, every pair's label from all of its entries.
void literal_relations(const vmrd::Annotation& ann, const ImagePredictions* im,
                       const std::vector<std::string>& classes, double threshold, std::size_t& tp,
                       std::size_t& fp, bool& correct) {
  tp = fp = 0;
  const std::size_t n = ann.objects.size();
  const std::size_t ngt = n * (n > 0 ? n - 1 : 0) / 2;
  std::vector<int> kept;
  if (im) {
    for (std::size_t d = 0; d < im->detections.size(); ++d) {
      if (im->detections[d].score >= threshold) kept.push_back(static_cast<int>(d));
    }
    auto cls = [&](int d) { return vmrd::class_position(classes, im->detections[d].label); };
    std::stable_sort(kept.begin(), kept.end(), [&](int a, int b) {
      if (cls(a) != cls(b)) return cls(a) < cls(b);
      return im->detections[a].score > im->detections[b].score;
    });
  }
  if (kept.size() >= 2) {
    const vmrd::RelationGraph g = vmrd::build_relation_graph(ann);
    std::vector<int> gt_of(kept.size(), -1);
    std::vector<char> taken(n, 0);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const Detection& d = im->detections[kept[k]];
      std::vector<std::pair<double, std::size_t>> cand;
      for (std::size_t o = 0; o < n; ++o) {
        if (vmrd::class_key(ann.objects[o].name) == vmrd::class_key(d.label)) {
          cand.push_back({box_iou(d.box, ann.objects[o].box), o});
        }
      }
      std::stable_sort(cand.begin(), cand.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      for (const auto& [iou, o] : cand) {
        if (iou > 0.5 && !taken[o]) {
          taken[o] = 1;
          gt_of[k] = static_cast<int>(o);
          break;
        }
      }
    }
    for (std::size_t a = 0; a < kept.size(); ++a) {
      for (std::size_t b = a + 1; b < kept.size(); ++b) {
        if (gt_of[a] >= 0 && gt_of[b] >= 0 &&
            predicted_pair_label(im->relations, kept[a], kept[b]) == g.at(gt_of[a], gt_of[b])) {
          ++tp;
        } else {
          ++fp;
        }
      }
    }
  }
  correct = fp == 0 && tp == ngt;
}

TEST(AgainstTheLiteralReference, RandomPredictions) {
  std::mt19937_64 rng(2026);
  const std::vector<std::string>& classes = vmrd::vmrd_classes();
  for (int round = 0; round < 6; ++round) {
    vmrd::Dataset gt;
    gt.classes = classes;
    vmrd::testing::RandomOptions ro;
    ro.min_objects = 0;
    ro.max_objects = 8;
    ro.odd_names = false;  // class names from the VMRD list, as the generator writes them
    ro.one_sided = round % 2 == 1;
    for (int k = 0; k < 150; ++k) {
      vmrd::Annotation a = vmrd::testing::random_annotation(rng, ro);
      // Few classes, so that same-class objects overlap and compete.
      for (vmrd::Object& o : a.objects) o.name = classes[(o.index + round) % 4];
      gt.ids.push_back(std::to_string(k));
      gt.annotations.push_back(std::move(a));
    }
    vmrd::testing::RandomPredictionOptions po;
    po.decimals = round % 3 != 0;  // rounded scores give ties
    po.jitter = 0.12;
    po.spurious = 1.0;
    const std::vector<std::string> four(classes.begin(), classes.begin() + 4);
    Predictions p = vmrd::testing::random_predictions(gt.ids, gt.annotations, four, round, po);
    p.images.erase(p.images.begin() + 3);  // an image with no entry
    const Metrics m = evaluate(gt, p);

    double sum = 0;
    int counted = 0;
    for (const std::string& c : classes) {
      bool has_gt = false;
      const double ap = literal_voc_ap(gt, p, c, &has_gt);
      const ClassAp& got = class_ap(m, c);
      ASSERT_EQ(got.ap.has_value(), has_gt) << c;
      if (!has_gt) continue;
      EXPECT_EQ(*got.ap, ap) << c;
      sum += ap;
      ++counted;
    }
    EXPECT_DOUBLE_EQ(*m.map, sum / counted);

    std::size_t tp = 0, fp = 0, correct = 0;
    for (std::size_t k = 0; k < gt.ids.size(); ++k) {
      const ImagePredictions* im = nullptr;
      for (const ImagePredictions& x : p.images) {
        if (x.id == gt.ids[k]) im = &x;
      }
      std::size_t t = 0, f = 0;
      bool ok = false;
      literal_relations(gt.annotations[k], im, classes, 0.5, t, f, ok);
      tp += t;
      fp += f;
      correct += ok ? 1 : 0;
    }
    EXPECT_EQ(m.tp, tp);
    EXPECT_EQ(m.fp, fp);
    EXPECT_EQ(m.images_correct, correct);
    EXPECT_GT(tp, 100u);
    EXPECT_GT(fp, 100u);
  }
}

}  // namespace
}  // namespace vmrn

// From an image's predictions to its tree and pick order (vmrn/metrics/pick.hpp): the kept
// detections, the label of each pair, cycles broken at their least confident support, and the
// order that vmrd::pick_layers gives on the result.
#include "vmrn/metrics/pick.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "vmrd/relation_graph.hpp"

namespace vmrn {

void PrintTo(const PredictedSupport& s, std::ostream* os) {
  *os << s.child << " on " << s.parent << " (" << s.confidence << (s.kept ? ")" : ", left out)");
}

namespace {

Detection detection(const std::string& label, double score, double x) {
  return Detection{label, score, vmrd::Box{x, 10, x + 40, 50}};
}

PairPrediction scores(int subject, int object, double parent, double child, double none) {
  return PairPrediction{subject, object, RelationScores{parent, child, none}};
}

// A pen on a book; a box below the threshold, with a relation of its own that does not count.
TEST(PredictedScene, KeepsTheDetectionsAboveTheThresholdAndTheirSupports) {
  ImagePredictions image;
  image.id = "00042";
  image.detections = {detection("book", 0.9, 10), detection("pen", 0.8, 20),
                      detection("box", 0.3, 30)};
  image.relations = {scores(0, 1, 0.85, 0.05, 0.10),   // the pen rests on the book
                     scores(1, 2, 0.10, 0.80, 0.10)};  // the pen on the box: not kept
  const PredictedScene scene = predicted_scene(image, 0.5);
  ASSERT_EQ(scene.annotation.objects.size(), 2u);
  EXPECT_EQ(scene.annotation.filename, "00042.jpg");
  EXPECT_EQ(scene.detections, (std::vector<int>{0, 1}));
  EXPECT_EQ(scene.scores, (std::vector<double>{0.9, 0.8}));
  const vmrd::Object& book = scene.annotation.objects[0];
  const vmrd::Object& pen = scene.annotation.objects[1];
  EXPECT_EQ(book.name, "book");
  EXPECT_EQ(book.index, 1);
  EXPECT_EQ(book.box, image.detections[0].box);
  EXPECT_EQ(pen.index, 2);
  EXPECT_EQ(pen.parents, (std::vector<int>{1}));
  EXPECT_EQ(book.children, (std::vector<int>{2}));
  EXPECT_TRUE(book.parents.empty());
  EXPECT_EQ(scene.supports, (std::vector<PredictedSupport>{{2, 1, 0.85, true}}));
  EXPECT_EQ(vmrd::pick_layers(scene.annotation), (std::vector<std::vector<int>>{{2}, {1}}));
  EXPECT_EQ(vmrd::pick_sequence(scene.annotation, 1), (std::vector<int>{2, 1}));
}

// Entries of either direction, and labels as well as scores: a label counts as certain, both
// directions of a pair are averaged, none wins where it is largest.
TEST(PredictedScene, ReadsEitherDirectionAndLabels) {
  ImagePredictions image;
  image.detections = {detection("cup", 0.9, 10), detection("plate", 0.9, 20),
                      detection("apple", 0.9, 30), detection("knife", 0.9, 40)};
  image.relations = {scores(1, 0, 0.7, 0.2, 0.1),    // (plate, cup): the cup rests on the plate
                     {2, 1, vmrd::Relation::child},  // the apple rests on the plate, certain
                     scores(0, 3, 0.3, 0.3, 0.4),    // none
                     scores(2, 3, 0.2, 0.6, 0.2),
                     scores(3, 2, 0.2, 0.1, 0.7)};  // averaged: none (0.45)
  const PredictedScene scene = predicted_scene(image, 0.5);
  EXPECT_EQ(scene.supports, (std::vector<PredictedSupport>{{3, 2, 1.0, true}, {1, 2, 0.7, true}}));
  EXPECT_EQ(scene.annotation.objects[1].children, (std::vector<int>{1, 3}));
  EXPECT_EQ(vmrd::pick_layers(scene.annotation), (std::vector<std::vector<int>>{{1, 3, 4}, {2}}));
}

// Three supports in a ring: the least confident is left out, so the pick order exists.
TEST(PredictedScene, BreaksACycleAtItsLeastConfidentSupport) {
  ImagePredictions image;
  image.detections = {detection("a", 0.9, 10), detection("b", 0.9, 20), detection("c", 0.9, 30)};
  image.relations = {scores(0, 1, 0.05, 0.90, 0.05),   // a rests on b
                     scores(1, 2, 0.10, 0.80, 0.10),   // b rests on c
                     scores(0, 2, 0.70, 0.20, 0.10)};  // c rests on a: closes the ring
  const PredictedScene scene = predicted_scene(image, 0.5);
  EXPECT_EQ(scene.supports, (std::vector<PredictedSupport>{
                                {1, 2, 0.90, true}, {2, 3, 0.80, true}, {3, 1, 0.70, false}}));
  EXPECT_TRUE(vmrd::find_cycle(scene.annotation).empty());
  EXPECT_EQ(vmrd::pick_layers(scene.annotation), (std::vector<std::vector<int>>{{1}, {2}, {3}}));
}

// Random scores over 60 detections: the tree is acyclic, every support the network predicted is
// there or would close a cycle with the more confident ones kept, and most confident come first.
TEST(PredictedScene, RandomScoresGiveATreeThatLeavesOutOnlyCycles) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  ImagePredictions image;
  const int n = 60;
  for (int k = 0; k < n; ++k) image.detections.push_back(detection("box", 1.0 - k * 0.001, k));
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double p = u(rng), c = u(rng), none = 1.5 * u(rng);
      image.relations.push_back(scores(a, b, p, c, none));
    }
  const PredictedScene scene = predicted_scene(image, 0.5);
  EXPECT_TRUE(vmrd::find_cycle(scene.annotation).empty());
  std::size_t left_out = 0;
  vmrd::Annotation growing = scene.annotation;
  for (vmrd::Object& o : growing.objects) {
    o.parents.clear();
    o.children.clear();
  }
  for (std::size_t k = 0; k < scene.supports.size(); ++k) {
    const PredictedSupport& s = scene.supports[k];
    if (k > 0) {
      EXPECT_GE(scene.supports[k - 1].confidence, s.confidence);
    }
    vmrd::Annotation with = growing;
    with.objects[static_cast<std::size_t>(s.child - 1)].parents.push_back(s.parent);
    with.objects[static_cast<std::size_t>(s.parent - 1)].children.push_back(s.child);
    EXPECT_EQ(s.kept, vmrd::find_cycle(with).empty()) << k;
    if (s.kept) {
      growing = with;
    } else {
      ++left_out;
    }
  }
  EXPECT_GT(left_out, 0u);
  EXPECT_LT(left_out, scene.supports.size());
  EXPECT_EQ(vmrd::pick_layers(growing), vmrd::pick_layers(scene.annotation));
}

}  // namespace
}  // namespace vmrn

#include "vmrd/relation_graph.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/random_annotation.hpp"

namespace vmrd {
namespace {

Object obj(int index, std::vector<int> parents, std::vector<int> children,
           std::string name = "box") {
  Object o;
  o.name = std::move(name);
  o.index = index;
  o.parents = std::move(parents);
  o.children = std::move(children);
  return o;
}

Annotation scene(std::vector<Object> objects) {
  Annotation a;
  a.objects = std::move(objects);
  return a;
}

// A book (3) lying across two boxes (1, 2); a pen (4) on the book; a cup (5) alone.
// Indices are listed out of order in the file on purpose.
Annotation book_on_two_boxes() {
  return scene({obj(3, {1, 2}, {4}, "notebook"), obj(1, {}, {3}), obj(5, {}, {}, "cup"),
                obj(2, {}, {3}), obj(4, {3}, {}, "pen")});
}

TEST(RelationGraph, LabelsFromOwnLists) {
  const RelationGraph g = build_relation_graph(book_on_two_boxes());
  ASSERT_EQ(g.size(), 5u);
  EXPECT_EQ(g.indices, (std::vector<int>{3, 1, 5, 2, 4}));
  // Position 0 is the book (index 3): child of the boxes, parent of the pen.
  EXPECT_EQ(g.at(0, 1), Relation::child);
  EXPECT_EQ(g.at(0, 3), Relation::child);
  EXPECT_EQ(g.at(0, 4), Relation::parent);
  EXPECT_EQ(g.at(1, 0), Relation::parent);
  EXPECT_EQ(g.at(4, 0), Relation::child);
  EXPECT_EQ(g.at(2, 0), Relation::none);
  EXPECT_EQ(g.at(1, 3), Relation::none);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g.at(i, i), Relation::none);
}

TEST(RelationGraph, ManyGraphsOnThreadsAreTheGraphsInOrder) {
  std::mt19937_64 rng(3);
  std::vector<Annotation> annotations;
  for (int k = 0; k < 1500; ++k) annotations.push_back(testing::random_annotation(rng));
  for (unsigned threads : {0u, 1u, 3u}) {
    const auto graphs = build_relation_graphs(annotations, threads);
    ASSERT_EQ(graphs.size(), annotations.size());
    for (std::size_t k = 0; k < annotations.size(); ++k) {
      ASSERT_EQ(graphs[k], build_relation_graph(annotations[k])) << k;
    }
  }
  EXPECT_TRUE(build_relation_graphs({}).empty());
}

TEST(RelationGraph, AsymmetricFileGivesDisagreeingPairs) {
  // 1 lists 2 as a child, but 2 does not list 1 as a father.
  const RelationGraph g = build_relation_graph(scene({obj(1, {}, {2}), obj(2, {}, {})}));
  EXPECT_EQ(g.at(0, 1), Relation::parent);
  EXPECT_EQ(g.at(1, 0), Relation::none);
}

TEST(RelationGraph, ChildrenWinOverParentsInOwnLists) {
  // Contradictory lists: j in both of i's lists. The rule checks children first.
  const RelationGraph g = build_relation_graph(scene({obj(1, {2}, {2}), obj(2, {}, {})}));
  EXPECT_EQ(g.at(0, 1), Relation::parent);
}

TEST(RelationGraph, SupportEdgesAreDistinctAndFromEitherSide) {
  const Annotation a = scene({obj(1, {}, {2}), obj(2, {1}, {}), obj(3, {2}, {9}), obj(4, {4}, {})});
  // (1,2) named twice counts once; (2,3) named by 3 only; 9 does not exist; 4 names itself.
  EXPECT_EQ(support_edges(a), (std::vector<std::pair<int, int>>{{1, 2}, {2, 3}}));
}

TEST(RelationGraph, PickLayers) {
  EXPECT_EQ(pick_layers(book_on_two_boxes()), (std::vector<std::vector<int>>{{4, 5}, {3}, {1, 2}}));
  EXPECT_TRUE(pick_layers(Annotation{}).empty());
  EXPECT_EQ(pick_layers(scene({obj(7, {}, {})})), (std::vector<std::vector<int>>{{7}}));
}

TEST(RelationGraph, LayerWaitsForEveryObjectRestingOnIt) {
  // 1 supports 2 directly and 3 through 2 and also directly: 1 comes after 3.
  const Annotation a = scene({obj(1, {}, {2, 3}), obj(2, {1}, {3}), obj(3, {1, 2}, {})});
  EXPECT_EQ(pick_layers(a), (std::vector<std::vector<int>>{{3}, {2}, {1}}));
}

TEST(RelationGraph, PickSequence) {
  const Annotation a = book_on_two_boxes();
  EXPECT_EQ(pick_sequence(a), (std::vector<int>{4, 5, 3, 1, 2}));
  EXPECT_EQ(pick_sequence(a, 1), (std::vector<int>{4, 3, 1}));
  EXPECT_EQ(pick_sequence(a, 3), (std::vector<int>{4, 3}));
  EXPECT_EQ(pick_sequence(a, 5), (std::vector<int>{5}));
  EXPECT_THROW(pick_sequence(a, 42), std::invalid_argument);
}

TEST(RelationGraph, FindCycle) {
  EXPECT_TRUE(find_cycle(book_on_two_boxes()).empty());
  // 5 rests on 2, 2 rests on 8, 8 rests on 5; 1 is unrelated.
  const Annotation a =
      scene({obj(1, {}, {}), obj(8, {5}, {2}), obj(5, {2}, {8}), obj(2, {8}, {5})});
  EXPECT_EQ(find_cycle(a), (std::vector<int>{2, 8, 5}));
  EXPECT_EQ(format_cycle(find_cycle(a)), "2 -> 8 -> 5 -> 2");
  // A cycle written on one side only is still a cycle.
  EXPECT_EQ(find_cycle(scene({obj(1, {}, {2}), obj(2, {}, {1})})), (std::vector<int>{1, 2}));
  // Naming oneself is not taken as a cycle here (the validator reports it on its own).
  EXPECT_TRUE(find_cycle(scene({obj(1, {1}, {})})).empty());
}

TEST(RelationGraph, PickOrderOfACycleThrowsWithTheCycle) {
  const Annotation a =
      scene({obj(1, {3}, {2}), obj(2, {1}, {3}), obj(3, {2}, {1}), obj(4, {}, {})});
  try {
    pick_layers(a);
    FAIL();
  } catch (const CycleError& e) {
    EXPECT_EQ(e.cycle(), (std::vector<int>{1, 3, 2}));
    EXPECT_EQ(std::string(e.what()),
              "the relations form a cycle (each rests on the next): 1 -> 3 -> 2 -> 1");
  }
  EXPECT_THROW(pick_sequence(a), CycleError);
}

TEST(RelationGraph, RandomScenesHaveAValidPickOrder) {
  std::mt19937_64 rng(99);
  for (int k = 0; k < 500; ++k) {
    const Annotation a = testing::random_annotation(rng);
    const std::vector<int> seq = pick_sequence(a);
    ASSERT_EQ(seq.size(), a.objects.size());
    // Every object comes after everything resting on it.
    auto pos = [&](int idx) { return std::find(seq.begin(), seq.end(), idx) - seq.begin(); };
    for (auto [parent, child] : support_edges(a)) EXPECT_LT(pos(child), pos(parent));
    EXPECT_TRUE(find_cycle(a).empty());
  }
}

}  // namespace
}  // namespace vmrd

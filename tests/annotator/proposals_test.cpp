// Model proposals and the label-error ranking, on a copy of the sample. Its 00001: 3 pen
// [150 220 360 245] rests on 1 notebook [120 140 380 330]; 2 apple [440 200 530 290]; no
// classes.txt, so the class list is the 31 VMRD classes (no "spoon").
#include "vmrd/annotator/proposals.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "annotator/session_support.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/annotator/disagreements.hpp"
#include "vmrd/annotator/script.hpp"
#include "vmrd/error.hpp"

namespace vmrd::annotator {
namespace {

using test_support::copy_sample;
using test_support::refusal;

vmrn::Detection proposed(const std::string& label, double score, Box box) {
  return {label, score, box};
}

vmrn::PairPrediction pair(int subject, int object, vmrd::Relation r) {
  return {subject, object, r};
}

vmrn::PairPrediction pair(int subject, int object, vmrn::RelationScores s) {
  return {subject, object, s};
}

// 00001's detections: d0 notebook and d4 pen on the labelled boxes (not proposed), d1 cup,
// d2 spoon and d5 apple (proposals 1, 2, 3 by score), d3 knife below 0.5. Relations: d1 on d0
// (label), d0 on d4 (scores: a cycle with the labels), d1 on d5 (0.7), d2 on d0 (label), d3 on
// d0 (not confident).
vmrn::Predictions sample_predictions() {
  vmrn::ImagePredictions p;
  p.id = "00001";
  p.detections = {proposed("notebook", 0.95, {121, 141, 380, 330}),
                  proposed("cup", 0.9, {20, 20, 100, 100}),
                  proposed("spoon", 0.8, {500, 50, 600, 150}),
                  proposed("knife", 0.3, {200, 380, 300, 450}),
                  proposed("Pen", 0.7, {150, 220, 360, 245}),
                  proposed("apple", 0.6, {30, 300, 100, 400})};
  p.relations = {pair(1, 0, vmrd::Relation::child),
                 pair(0, 4, vmrn::RelationScores{0.1, 0.85, 0.05}),
                 pair(5, 1, vmrn::RelationScores{0.7, 0.2, 0.1}), pair(2, 0, vmrd::Relation::child),
                 pair(3, 0, vmrd::Relation::child)};
  vmrn::Predictions all;
  all.images.push_back(p);
  return all;
}

std::string run_proposals(Session& s, Proposals& p, const std::string& script,
                          int* status = nullptr) {
  std::ostringstream out, err;
  ScriptOptions options;
  options.proposals = &p;
  options.keep_going = true;
  const int rc = run_script(s, parse_script(script, "s.txt"), "s.txt", options, out, err);
  if (status) *status = rc;
  return out.str() + err.str();
}

const std::string kNotInList =
    "\"spoon\" is not in the class list (31 classes); add it to the list first";

TEST(Proposals, MatchingAndNumbering) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  const std::vector<BoxProposal> boxes = p.boxes(s);
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0].number, 1);
  EXPECT_EQ(boxes[0].detection, 1u);
  EXPECT_EQ(boxes[1].detection, 2u);
  EXPECT_EQ(boxes[2].detection, 5u);
  EXPECT_EQ(p.lines(s), (std::vector<std::string>{
                            "1 box cup 0.9 20 20 100 100", "2 box spoon 0.8 500 50 600 150",
                            "3 box apple 0.6 30 300 100 400", "r1 rel box 1 rests on 1 1",
                            "r2 rel box 2 rests on 1 1", "r3 rel 1 rests on 3 0.85",
                            "r4 rel box 1 rests on box 3 0.7"}));
  // A lower minimum score proposes the knife too, numbered by score among the others.
  Proposals low(sample_predictions(), 0.2);
  EXPECT_EQ(low.boxes(s).size(), 4u);
  EXPECT_EQ(low.boxes(s)[3].label, "knife");
  // Another image of the dataset has no proposals.
  s.go_to("00002");
  EXPECT_EQ(p.lines(s), std::vector<std::string>{"00002: no proposals"});
}

TEST(Proposals, BestMatchNeedsTheClassAndHalfTheBox) {
  Annotation a;
  a.objects.push_back({});
  a.objects[0].name = "cup";
  a.objects[0].index = 5;
  a.objects[0].box = {1, 1, 10, 10};
  const std::string cup = " CUP", apple = "apple";
  EXPECT_EQ(best_match(a, {1, 1, 10, 5}, &cup), 0u);            // IoU exactly 0.5
  EXPECT_EQ(best_match(a, {1, 1, 10, 4}, &cup), std::nullopt);  // 0.4
  EXPECT_EQ(best_match(a, {1, 1, 10, 10}, &apple), std::nullopt);
  EXPECT_EQ(best_match(a, {1, 1, 10, 10}, nullptr), 0u);
}

TEST(Proposals, AcceptedOnceAndShownAgainAfterUndo) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  EXPECT_EQ(p.accept(s, "1"), "4");
  const Object* cup = s.annotation().find(4);
  ASSERT_NE(cup, nullptr);
  EXPECT_EQ(cup->name, "cup");
  EXPECT_EQ(cup->box, (Box{20, 20, 100, 100}));
  // Not shown twice: accepted, it matches the new object.
  EXPECT_EQ(p.boxes(s).size(), 2u);
  EXPECT_EQ(refusal([&] { p.accept(s, "1"); }),
            "proposal 1 is not shown: it is in the annotation already");
  s.undo();
  EXPECT_EQ(s.annotation().find(4), nullptr);
  EXPECT_EQ(p.boxes(s).size(), 3u);
  s.redo();
  EXPECT_EQ(p.boxes(s).size(), 2u);
}

TEST(Proposals, RelationsAppearOnceBothEndsAreObjects) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  EXPECT_EQ(refusal([&] { p.accept(s, "r1"); }), "accept box proposal 1 first");
  EXPECT_EQ(refusal([&] { p.accept(s, "r4"); }), "accept box proposal 1 first");
  p.accept(s, "1");
  p.accept(s, "3");  // apple: 5
  EXPECT_EQ(p.lines(s),
            (std::vector<std::string>{"2 box spoon 0.8 500 50 600 150", "r1 rel 4 rests on 1 1",
                                      "r2 rel box 2 rests on 1 1", "r3 rel 1 rests on 3 0.85",
                                      "r4 rel 4 rests on 5 0.7"}));
  EXPECT_EQ(p.accept(s, "r1"), "4 rests on 1");
  EXPECT_EQ(s.annotation().find(4)->parents, std::vector<int>{1});
  // In the annotation now: no longer listed.
  EXPECT_EQ(p.relations(s).size(), 3u);
  EXPECT_EQ(refusal([&] { p.accept(s, "r1"); }),
            "proposal r1 is not shown: it is in the annotation already");
  s.undo();
  EXPECT_EQ(p.relations(s).size(), 4u);
}

TEST(Proposals, CyclesAndUnknownClassesAreRefusedWithTheSessionsMessage) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  const Annotation before = s.annotation();
  EXPECT_EQ(refusal([&] { p.accept(s, "r3"); }),
            "1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1");
  EXPECT_EQ(refusal([&] { p.accept(s, "2"); }), kNotInList);
  EXPECT_EQ(s.annotation(), before);
  EXPECT_FALSE(s.can_undo());
  EXPECT_EQ(refusal([&] { p.accept(s, "9"); }), "no proposal 9 in 00001");
  EXPECT_EQ(refusal([&] { p.accept(s, "x"); }),
            "\"x\" is not a proposal (a box proposal's number, or rN)");
}

TEST(Proposals, RejectHidesForTheSession) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  p.reject(s, "3");
  p.reject(s, "r2");
  EXPECT_EQ(p.lines(s), (std::vector<std::string>{
                            "1 box cup 0.9 20 20 100 100", "2 box spoon 0.8 500 50 600 150",
                            "r1 rel box 1 rests on 1 1", "r3 rel 1 rests on 3 0.85"}));
  EXPECT_EQ(refusal([&] { p.accept(s, "3"); }), "proposal 3 was rejected");
  EXPECT_EQ(refusal([&] { p.reject(s, "3"); }), "no proposal 3 is shown in 00001");
  s.next();
  s.prev();
  EXPECT_EQ(p.boxes(s).size(), 2u);
}

TEST(Proposals, AcceptAllReportsWhatWasRefusedAndUndoesStepByStep) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  const Annotation before = s.annotation();
  EXPECT_EQ(p.accept_all(s),
            (std::vector<std::string>{
                "1: added 4", "2: refused: " + kNotInList, "3: added 5", "r1: 4 rests on 1",
                "r2: refused: accept box proposal 2 first",
                "r3: refused: 1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1",
                "r4: 4 rests on 5", "accepted 4, refused 3"}));
  EXPECT_EQ(s.annotation().find(4)->parents, (std::vector<int>{1, 5}));
  for (int k = 0; k < 4; ++k) s.undo();
  EXPECT_EQ(s.annotation(), before);
  EXPECT_FALSE(s.can_undo());
}

TEST(Proposals, ScriptCommandsPrintExactly) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  Proposals p(sample_predictions());
  int status = 0;
  EXPECT_EQ(run_proposals(s, p,
                          "proposals\naccept 2\naccept 1\naccept r1\nreject r4\nproposals\nundo\n"
                          "accept-all\n",
                          &status),
            "1 box cup 0.9 20 20 100 100\n2 box spoon 0.8 500 50 600 150\n"
            "3 box apple 0.6 30 300 100 400\nr1 rel box 1 rests on 1 1\n"
            "r2 rel box 2 rests on 1 1\nr3 rel 1 rests on 3 0.85\n"
            "r4 rel box 1 rests on box 3 0.7\n"
            "4\n4 rests on 1\n"
            "2 box spoon 0.8 500 50 600 150\n3 box apple 0.6 30 300 100 400\n"
            "r2 rel box 2 rests on 1 1\nr3 rel 1 rests on 3 0.85\n"
            "2: refused: " +
                kNotInList +
                "\n3: added 5\nr1: 4 rests on 1\n"
                "r2: refused: accept box proposal 2 first\n"
                "r3: refused: 1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1\n"
                "accepted 2, refused 3\n"
                "s.txt:2: accept 2: " +
                kNotInList + "\n");
  EXPECT_EQ(status, 1);
}

TEST(Proposals, ScriptSyntaxAndNoPredictions) {
  try {
    parse_script("accept 1\naccept r0\n", "s.txt");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(),
                 "s.txt:2:8: \"r0\" is not a proposal: expected a box proposal's number (accept "
                 "3) or a relation proposal's (accept r1)");
  }
  testing::TempDir dir;
  Session s(copy_sample(dir));
  std::ostringstream out, err;
  EXPECT_EQ(run_script(s, parse_script("proposals\n", "s.txt"), "s.txt", {}, out, err), 1);
  EXPECT_EQ(err.str(),
            "s.txt:1: proposals: no model proposals (vmrd annotate ROOT --pred "
            "PRED.json)\n");
}

// The ranking on hand-made predictions for 00001, 00002 and 00003 of the sample.
vmrn::Predictions disagreeing_predictions() {
  vmrn::Predictions all;
  vmrn::ImagePredictions a;  // 00001: no label 0.9, class 0.8, no detection 1, relation 0.6
  a.id = "00001";
  a.detections = {proposed("notebook", 0.95, {121, 141, 380, 330}),
                  proposed("cup", 0.9, {20, 20, 100, 100}),
                  proposed("knife", 0.8, {150, 220, 360, 245})};
  a.relations = {pair(2, 0, vmrn::RelationScores{0.1, 0.3, 0.6})};
  vmrn::ImagePredictions b;  // 00002: the mobile phone seen at 0.05 only: 0.95
  b.id = "00002";
  b.detections = {proposed("notebook", 0.99, {150, 120, 440, 300}),
                  proposed("box", 0.99, {60, 180, 250, 400}),
                  proposed("mobile phone", 0.05, {250, 150, 330, 260}),
                  proposed("box", 0.99, {330, 170, 540, 410})};
  vmrn::ImagePredictions c;  // 00003: wallet rests on tape, the labels say the reverse: 1
  c.id = "00003";
  c.detections = {
      proposed("tape", 0.99, {290, 230, 360, 300}), proposed("wallet", 0.99, {250, 200, 400, 330}),
      proposed("box", 0.99, {200, 150, 460, 420}), proposed("cup", 0.99, {500, 60, 600, 180})};
  c.relations = {pair(0, 1, vmrd::Relation::parent), pair(1, 2, vmrd::Relation::child),
                 pair(0, 2, vmrd::Relation::none)};
  vmrn::ImagePredictions d;  // not in the dataset
  d.id = "99999";
  all.images = {a, b, c, d};
  return all;
}

TEST(Disagreements, RankingExactScoresAndOrder) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  const DisagreementQueue q(s, disagreeing_predictions(), 0.5);
  ASSERT_EQ(q.ranking().size(), 3u);
  EXPECT_EQ(q.ranking()[0].id, "00001");
  EXPECT_DOUBLE_EQ(q.ranking()[0].score, 0.9 + 0.8 + 1 + 0.6);
  EXPECT_EQ(q.ranking()[0].count, 4u);
  EXPECT_EQ(q.ranking()[1].id, "00003");
  EXPECT_DOUBLE_EQ(q.ranking()[1].score, 1);
  EXPECT_EQ(q.ranking()[2].id, "00002");
  EXPECT_DOUBLE_EQ(q.ranking()[2].score, 0.95);
  EXPECT_EQ(q.notes(), std::vector<std::string>{
                           "1 image of the predictions file not in this dataset (99999)"});
  EXPECT_EQ(q.first(), s.find("00001"));
}

TEST(Disagreements, ScriptCommandsVisitWorstFirst) {
  testing::TempDir dir;
  Session s(copy_sample(dir));
  const DisagreementQueue q(s, disagreeing_predictions(), 0.5);
  s.go_to(*q.first());
  std::ostringstream out, err;
  ScriptOptions options;
  options.disagreements = &q;
  const int rc = run_script(s,
                            parse_script("disagreements\nnext-disagreement\nunlink 3 2\nlink 2 3\n"
                                         "disagreements\nnext-disagreement\nnext-disagreement\n",
                                         "s.txt"),
                            "s.txt", options, out, err);
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(out.str(),
            "00001: 4 disagreements, score 3.3 (rank 1 of 3)\n"
            "  0.9 no label: cup 0.9 at 20 20 100 100\n"
            "  0.8 class: object 3 pen, the model says knife 0.8\n"
            "  1 no detection: object 2 apple\n"
            "  0.6 relation: the model says no relation between 1 and 3 0.6, the labels say 3 "
            "rests on 1\n"
            "00003: score 1: relation: the model says 2 rests on 3 1, the labels say 3 rests on 2\n"
            "00003: 0 disagreements, score 0 (rank 2 of 3)\n"
            "00002: score 0.95: no detection: object 4 mobile phone (best overlapping score "
            "0.05)\n");
  EXPECT_EQ(err.str(), "s.txt:7: next-disagreement: no image is ranked after 00002 (3 ranked)\n");
}

}  // namespace
}  // namespace vmrd::annotator

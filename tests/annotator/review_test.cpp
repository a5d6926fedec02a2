// The review queue: the validator's findings as the annotator's to-do list. A copy of the sample
// with three errors made by editing its XML: 00002's object 4 gets a class not in the list,
// 00005's object 9 a box past the image's right edge, 00007's object 1 a <father> naming index
// 42, which no object has. The findings file is what `vmrd validate --json` prints for it.
#include "vmrd/annotator/review.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "annotator/session_support.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/annotator/script.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/validators/validate.hpp"

namespace vmrd::annotator {
namespace {

namespace fs = std::filesystem;
using test_support::copy_sample;

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_file(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << file;
  text.replace(at, from.size(), to);
  write_file_atomic(file, text);
}

fs::path faulty_copy(const testing::TempDir& dir) {
  const fs::path root = copy_sample(dir);
  replace_in(root / "Annotations/00002.xml", "<name>mobile phone</name>", "<name>spoon</name>");
  replace_in(root / "Annotations/00005.xml", "<xmax>280</xmax>", "<xmax>700</xmax>");
  replace_in(root / "Annotations/00007.xml", "<father></father>", "<father><num>42</num></father>");
  return root;
}

std::string findings_file(const fs::path& root) {
  return validators::format_report_json(validators::validate_dataset(root));
}

const std::string kSpoon = "class 'spoon' is not in the class list";
const std::string kOutside =
    "box (120, 200, 700, 270) reaches beyond the 640x480 image (1-based: 1..640, 1..480)";
const std::string kMissing = "<father> of object 1 (towel) names index 42, which no object has";

std::vector<std::string> ids(const ReviewQueue& q) {
  std::vector<std::string> out;
  for (const ReviewImage& image : q.images()) out.push_back(image.id);
  return out;
}

std::string queue_error(const std::string& text, const Session& s) {
  try {
    ReviewQueue::parse(text, "f.json", s);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReviewQueue, HoldsEachImagesFindingsInIdOrder) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  const ReviewQueue q = ReviewQueue::parse(findings_file(root), "f.json", s);
  EXPECT_EQ(ids(q), (std::vector<std::string>{"00002", "00005", "00007"}));
  EXPECT_TRUE(q.notes().empty());
  ASSERT_EQ(q.images()[0].findings.size(), 1u);
  EXPECT_EQ(q.images()[0].findings[0],
            (ReviewFinding{"unknown-class", validators::Severity::error, 4, 40, kSpoon}));
  EXPECT_EQ(q.images()[0].position, 1u);
  EXPECT_EQ(q.images()[1].findings[0],
            (ReviewFinding{"box-outside-image", validators::Severity::error, 9, 14, kOutside}));
  EXPECT_EQ(
      q.images()[2].findings[0],
      (ReviewFinding{"missing-relation-target", validators::Severity::error, 1, 36, kMissing}));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.open_count(), 3u);
  EXPECT_EQ(q.resolved_count(), 0u);
  EXPECT_EQ(q.find("00001"), nullptr);
  EXPECT_EQ(q.open_findings("00005").size(), 1u);
  EXPECT_EQ(q.first_open(), 1u);
  EXPECT_EQ(open_findings_line(q, "00002"), "00002: 1 open: unknown-class object 4: " + kSpoon);
}

TEST(ReviewQueue, StepsBetweenImagesWithOpenFindings) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  ReviewQueue q = ReviewQueue::parse(findings_file(root), "f.json", s);
  EXPECT_EQ(q.next_open(s), 1u);  // from 00001
  EXPECT_EQ(q.previous_open(s), std::nullopt);
  s.go_to("00005");
  EXPECT_EQ(q.next_open(s), 6u);
  EXPECT_EQ(q.previous_open(s), 1u);
  s.go_to("00007");
  EXPECT_EQ(q.next_open(s), std::nullopt);
}

TEST(ReviewQueue, AFixingEditResolvesOnSaveAndNextSkipsTheImage) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  ReviewQueue q = ReviewQueue::parse(findings_file(root), "f.json", s);
  s.go_to("00005");
  s.resize(9, Box{120, 200, 600, 270});
  EXPECT_EQ(q.open_count(), 3u);  // not saved yet: nothing re-checked
  save_and_recheck(s, &q);
  EXPECT_TRUE(q.images()[1].findings[0].resolved);
  EXPECT_EQ(q.open_count(), 2u);
  EXPECT_EQ(q.resolved_count(), 1u);
  EXPECT_EQ(q.images_open(), 2u);
  s.go_to("00002");
  EXPECT_EQ(q.next_open(s), 6u);  // 00005 is done: straight to 00007
  EXPECT_EQ(findings_lines(q, "00005"),
            (std::vector<std::string>{"00005: 1 finding, 0 open",
                                      "  resolved: box-outside-image object 9: " + kOutside}));

  // The class fixed, and the relation (the session cannot unlink an index no object has: the
  // object naming it goes): every finding resolved.
  s.set_class(4, "mobile phone");
  s.go_to("00007");
  s.remove(1);
  save_and_recheck(s, &q);
  EXPECT_EQ(q.open_count(), 0u);
  EXPECT_EQ(q.resolved_count(), 3u);
  EXPECT_EQ(q.first_open(), std::nullopt);
}

TEST(ReviewQueue, AnEditThatFixesNothingLeavesTheFindingOpen) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  ReviewQueue q = ReviewQueue::parse(findings_file(root), "f.json", s);
  s.go_to("00005");
  s.set_difficult(9, true);  // the object found, but not its box
  s.move(6, 1, 1);           // another object
  save_and_recheck(s, &q);
  ASSERT_EQ(q.images()[1].findings.size(), 1u);
  const ReviewFinding& f = q.images()[1].findings[0];
  EXPECT_FALSE(f.resolved);
  EXPECT_EQ(f.message, kOutside);
  EXPECT_EQ(q.open_count(), 3u);
  s.go_to("00002");
  EXPECT_EQ(q.next_open(s), 4u);  // 00005 is still to do
  // An on-demand re-check of an image that was not edited changes nothing.
  EXPECT_EQ(q.recheck(s, "00002"), 1u);
  EXPECT_EQ(q.open_count(), 3u);
}

TEST(ReviewQueue, WhatAnEditBreaksIsAddedAndAFixUndoneOpensAgain) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  ReviewQueue q = ReviewQueue::parse(findings_file(root), "f.json", s);
  // 00003 had no findings: a box repeating object 1's joins the queue with its findings.
  s.go_to("00003");
  const Object first = s.annotation().objects.front();
  const int added = s.add_box(first.name, first.box);
  save_and_recheck(s, &q);
  EXPECT_EQ(ids(q), (std::vector<std::string>{"00002", "00003", "00005", "00007"}));
  const ReviewImage* image = q.find("00003");
  ASSERT_NE(image, nullptr);
  ASSERT_EQ(image->findings.size(), 2u);
  EXPECT_EQ(image->findings[0].code, "duplicate-object");
  EXPECT_EQ(image->findings[0].object, added);
  EXPECT_TRUE(image->findings[0].added);
  EXPECT_EQ(image->findings[1].code, "object-without-grasp");  // the sample has grasp files
  EXPECT_EQ(image->findings[1].message, "object " + std::to_string(added) + " (" + first.name +
                                            ") has no grasp in Grasps/00003.txt");
  s.go_to("00002");
  EXPECT_EQ(q.next_open(s), 2u);

  // 00005 fixed, then unfixed: the finding is open again.
  s.go_to("00005");
  s.resize(9, Box{120, 200, 600, 270});
  save_and_recheck(s, &q);
  EXPECT_TRUE(q.find("00005")->findings[0].resolved);
  s.undo();
  save_and_recheck(s, &q);
  EXPECT_FALSE(q.find("00005")->findings[0].resolved);
  EXPECT_EQ(q.find("00005")->findings.size(), 1u);
}

TEST(ReviewQueue, FindingsItCannotQueueAreNoted) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  const std::string entry =
      R"({"code": "%C", "severity": "warning", "file": "%F", "line": null, "column": null,)"
      R"( "object": null, "message": "m"})";
  const auto finding = [&](const std::string& code, const std::string& file) {
    std::string e = entry;
    e.replace(e.find("%C"), 2, code);
    e.replace(e.find("%F"), 2, file);
    return e;
  };
  const std::string text = "{\"findings\": [" + finding("class-list-malformed", "classes.txt") +
                           ", " + finding("image-missing", "JPEGImages/00002.jpg") + ", " +
                           finding("no-objects", "Annotations/00099.xml") + ", " +
                           finding("not-in-split", "Annotations/00003.xml") + ", " +
                           finding("no-objects", "Annotations/00004.xml") + "]}";
  const ReviewQueue q = ReviewQueue::parse(text, "f.json", s);
  EXPECT_EQ(ids(q), std::vector<std::string>{"00004"});
  EXPECT_EQ(q.images()[0].findings[0].severity, validators::Severity::warning);
  EXPECT_EQ(q.notes(),
            (std::vector<std::string>{
                "f.json: 2 findings not queued: not on an annotation file (classes.txt, "
                "JPEGImages/00002.jpg)",
                "f.json: 1 finding not queued: no such image in this dataset (00099)",
                "f.json: 1 finding not queued: the annotator cannot change what they are about "
                "(not-in-split)"}));
}

TEST(ReviewQueue, BadFindingsFilesAreRefusedWithWhereAndWhy) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root);
  EXPECT_EQ(queue_error("{\"findings\": [\n  {\"code\": }\n]}", s),
            "f.json:2:12: syntax error while parsing value - unexpected '}'; expected '[', '{', "
            "or a literal");
  EXPECT_EQ(queue_error("[]", s),
            "f.json: not a findings file: expected an object with \"findings\" (what vmrd "
            "validate --json prints)");
  EXPECT_EQ(queue_error("{\"findings\": 3}", s), "f.json: \"findings\" is not an array");
  const std::string good =
      R"({"code": "no-objects", "severity": "error", "file": "Annotations/00001.xml", )"
      R"("line": 1, "column": 1, "object": null, "message": "the image has no objects"})";
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string e = good;
    e.replace(e.find(from), from.size(), to);
    return "{\"findings\": [" + good + ", " + good + ", " + e + "]}";
  };
  EXPECT_EQ(queue_error(with("\"file\": \"Annotations/00001.xml\"", "\"file\": 7"), s),
            "f.json: findings[2]: \"file\" is not a string");
  EXPECT_EQ(queue_error(with("\"code\": \"no-objects\", ", ""), s),
            "f.json: findings[2]: no \"code\"");
  EXPECT_EQ(queue_error(with("\"severity\": \"error\"", "\"severity\": \"fatal\""), s),
            "f.json: findings[2]: \"severity\" is \"fatal\", not \"error\" or \"warning\"");
  EXPECT_EQ(queue_error(with("\"object\": null", "\"object\": 1.5"), s),
            "f.json: findings[2]: \"object\" is not a whole number or null");
  EXPECT_EQ(queue_error("{\"findings\": [" + good + ", 4]}", s),
            "f.json: findings[1] is not an object");
  EXPECT_EQ(queue_error("{\"findings\": [" + good + "]}", s), "no error");
}

TEST(ReviewQueue, ReadsAFileAndNamesItInErrors) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  write_file_atomic(dir / "f.json", findings_file(root));
  EXPECT_EQ(ReviewQueue::read(dir / "f.json", s).size(), 3u);
  write_file_atomic(dir / "bad.json", "{\"findings\": [}");
  try {
    ReviewQueue::read(dir / "bad.json", s);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.path(), (dir / "bad.json").string());
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 15);
  }
}

// --- script mode --------------------------------------------------------------------------------

struct ReviewRun {
  int status;
  std::string out, err;
};

ReviewRun run_review(Session& s, ReviewQueue* q, const std::string& text) {
  std::ostringstream out, err;
  ScriptOptions o;
  o.review = q;
  const int status = run_script(s, parse_script(text, "s.txt"), "s.txt", o, out, err);
  return {status, out.str(), err.str()};
}

TEST(ReviewScript, NextFindingFindingsAndSave) {
  testing::TempDir dir;
  const fs::path root = faulty_copy(dir);
  Session s(root);
  ReviewQueue q = ReviewQueue::parse(findings_file(root), "f.json", s);
  const ReviewRun r = run_review(s, &q,
                                 "findings\n"
                                 "next-finding\n"
                                 "class 4 mobile phone\n"
                                 "findings\n"
                                 "save\n"
                                 "findings\n"
                                 "next-finding\n"
                                 "next-finding\n");
  EXPECT_EQ(r.out,
            "00001: no findings\n"
            "00002: 1 open: unknown-class object 4: " +
                kSpoon +
                "\n"
                "00002: 1 finding, 1 open\n"
                "  open: unknown-class object 4: " +
                kSpoon +
                "\n"
                "00002: 1 finding, 0 open\n"
                "  resolved: unknown-class object 4: " +
                kSpoon +
                "\n"
                "00005: 1 open: box-outside-image object 9: " +
                kOutside +
                "\n"
                "00007: 1 open: missing-relation-target object 1: " +
                kMissing + "\n");
  EXPECT_EQ(r.status, 0) << r.err;
  const ReviewRun last = run_review(s, &q, "next-finding\n");
  EXPECT_EQ(last.status, 1);
  EXPECT_EQ(last.err,
            "s.txt:1: next-finding: no image after 00007 has open findings (2 open, 1 resolved)\n");
  EXPECT_EQ(s.current_id(), "00007");
}

TEST(ReviewScript, TheCommandsWithoutAQueueAreRefusedAndParsedStrictly) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root);
  const ReviewRun r = run_review(s, nullptr, "findings\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "s.txt:1: findings: no review queue (vmrd annotate ROOT --review FINDINGS.json)\n");
  try {
    parse_script("next-finding 2\n", "s.txt");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "s.txt:1:1: expected \"next-finding\"");
  }
}

}  // namespace
}  // namespace vmrd::annotator

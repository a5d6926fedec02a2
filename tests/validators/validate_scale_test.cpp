// Validation at scale: one annotation of 100,000 objects each resting on the next (a 32 MB
// file), 20,000 objects with no relations, the duplicate-object check on identical and gridded
// boxes, and the cap on repeated findings. Exact results only; the times are in the benchmark
// (tests/bench/scale_bench.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "support/big_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/geometry.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/number.hpp"
#include "vmrd/validators/fix.hpp"
#include "vmrd/validators/validate.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::validators {
namespace {

namespace fs = std::filesystem;

ValidationReport validate_one(const fs::path& root, std::size_t max_per_code = 20) {
  ValidateOptions options;
  options.check_images = false;
  options.max_per_code = max_per_code;
  return validate_dataset(root, options);
}

std::string describe(const std::vector<Finding>& findings, std::size_t at_most = 5) {
  std::string s;
  for (std::size_t k = 0; k < findings.size() && k < at_most; ++k) {
    s += format_finding(findings[k]) + "\n";
  }
  return s;
}

// The chain with <father> written and <children> left out: every relation one-sided.
Annotation one_sided_chain(int n) {
  Annotation a = testing::chain_annotation(n);
  for (Object& o : a.objects) o.children.clear();
  return a;
}

TEST(ValidateScale, ChainOf100000ObjectsHasNoFindings) {
  testing::TempDir dir;
  testing::write_single_image_dataset(dir.path(), testing::chain_annotation(100000));
  const ValidationReport r = validate_one(dir.path());
  EXPECT_EQ(r.annotations, 1u);
  EXPECT_TRUE(r.findings.empty()) << describe(r.findings);
  EXPECT_TRUE(r.suppressed.empty());
}

TEST(ValidateScale, ClosedChainOf100000ObjectsIsOneCycle) {
  testing::TempDir dir;
  testing::write_single_image_dataset(dir.path(), testing::chain_annotation(100000, true));
  const ValidationReport r = validate_one(dir.path());
  ASSERT_EQ(r.findings.size(), 1u) << describe(r.findings);
  const Finding& f = r.findings[0];
  EXPECT_EQ(f.code, "relation-cycle");
  EXPECT_EQ(f.file, "Annotations/00001.xml");
  EXPECT_EQ(f.line, 9);  // the first object, index 1
  EXPECT_EQ(f.object, 1);
  // A line, not megabytes: the cycle is named by its ends.
  EXPECT_EQ(f.message,
            "the relations form a cycle, each resting on the next: 1 (box) -> 2 (box) -> 3 (box) "
            "-> 4 (box) -> ... (99994 more) -> 99999 (box) -> 100000 (box) -> 1 (box) (100000 "
            "objects)");
}

TEST(ValidateScale, FlatFileOf20000ObjectsHasNoFindings) {
  testing::TempDir dir;
  testing::write_single_image_dataset(dir.path(), testing::flat_annotation(20000));
  const ValidationReport r = validate_one(dir.path());
  EXPECT_TRUE(r.findings.empty()) << describe(r.findings);
}

// --- The cap on repeated findings.

TEST(ValidateScale, OneSidedChainOf100000ObjectsKeepsTheFirst20) {
  testing::TempDir dir;
  testing::write_single_image_dataset(dir.path(), one_sided_chain(100000));
  const ValidationReport r = validate_one(dir.path());
  ASSERT_EQ(r.findings.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(r.findings[k].code, "relation-one-sided");
    EXPECT_EQ(r.findings[k].object, static_cast<int>(k) + 1);
    EXPECT_EQ(r.findings[k].line, static_cast<int>(21 + 15 * k));  // its <father>
  }
  EXPECT_EQ(format_finding(r.findings[19]),
            "Annotations/00001.xml:306:3: warning: [relation-one-sided] object 20 (box) rests on "
            "21 (box), but 21 does not list 20 in <children>");
  ASSERT_EQ(r.suppressed.size(), 1u);
  EXPECT_EQ(r.suppressed[0], (SuppressedFindings{"relation-one-sided", Severity::warning,
                                                 "Annotations/00001.xml", 99979, 19}));
  EXPECT_EQ(format_suppressed(r.suppressed[0]),
            "Annotations/00001.xml: warning: [relation-one-sided] ... and 99979 more");
  // The totals count every finding.
  EXPECT_EQ(r.warnings(), 99999u);
  EXPECT_EQ(r.errors(), 0u);
  EXPECT_EQ(r.by_code(), (std::map<std::string, std::size_t>{{"relation-one-sided", 99999}}));
}

TEST(ValidateScale, CapIsPerCodeAndFileAndZeroKeepsEveryFinding) {
  testing::TempDir dir;
  // 00001: 29 one-sided relations and 3 unknown classes; 00002: 25 one-sided relations.
  Annotation a = one_sided_chain(30);
  for (int k : {4, 10, 25}) a.objects[static_cast<std::size_t>(k)].name = "spaceship";
  testing::write_single_image_dataset(dir.path(), a);
  Annotation b = one_sided_chain(26);
  b.filename = "00002.jpg";
  write_annotation(annotation_path(dir.path(), "00002"), b, false);
  // The split lists 00001, 00002 and 24 ids with no annotation.
  std::vector<std::string> ids = {"00001", "00002"};
  for (int k = 0; k < 24; ++k) ids.push_back("x" + std::to_string(k));
  write_image_set(image_set_path(dir.path(), "trainval"), ids, false);

  ValidationReport r = validate_one(dir.path(), 5);
  EXPECT_EQ(r.by_code(),
            (std::map<std::string, std::size_t>{
                {"relation-one-sided", 54}, {"split-unknown-id", 24}, {"unknown-class", 3}}));
  EXPECT_EQ(r.errors(), 27u);
  EXPECT_EQ(r.warnings(), 54u);
  // The split file's 5, then 00001's 5 + 3, then 00002's 5.
  ASSERT_EQ(r.findings.size(), 18u) << describe(r.findings, 100);
  EXPECT_EQ(r.findings[4].code, "split-unknown-id");
  EXPECT_EQ(r.findings[4].line, 7);
  const std::vector<SuppressedFindings> expected = {
      {"split-unknown-id", Severity::error, "ImageSets/Main/trainval.txt", 19, 4},
      {"relation-one-sided", Severity::warning, "Annotations/00001.xml", 24, r.findings.size()},
      {"relation-one-sided", Severity::warning, "Annotations/00002.xml", 20, 17},
  };
  // Where 00001's last one-sided finding kept is depends on the order of its findings.
  std::size_t last_one_sided = 0;
  for (std::size_t k = 5; k < 13; ++k) {
    if (r.findings[k].code == "relation-one-sided") last_one_sided = k;
  }
  ASSERT_EQ(r.suppressed.size(), 3u);
  EXPECT_EQ(r.suppressed[0], expected[0]);
  EXPECT_EQ(r.suppressed[1].file, expected[1].file);
  EXPECT_EQ(r.suppressed[1].count, expected[1].count);
  EXPECT_EQ(r.suppressed[1].after, last_one_sided);
  EXPECT_EQ(r.suppressed[2], expected[2]);
  EXPECT_EQ(r.findings[17].file, "Annotations/00002.xml");
  EXPECT_EQ(r.findings[17].object, 5);

  r = validate_one(dir.path(), 0);
  EXPECT_EQ(r.findings.size(), 81u);
  EXPECT_TRUE(r.suppressed.empty());
  EXPECT_EQ(r.errors(), 27u);
  EXPECT_EQ(r.warnings(), 54u);

  r = validate_one(dir.path());  // the default, 20
  EXPECT_EQ(r.findings.size(), 20u + 20u + 3u + 20u);
  ASSERT_EQ(r.suppressed.size(), 3u);
  EXPECT_EQ(r.suppressed[0].count, 4u);
  EXPECT_EQ(r.suppressed[1].count, 9u);
  EXPECT_EQ(r.suppressed[2].count, 5u);
}

// --- duplicate-object: once per object, against the first object in file order it repeats.

struct Boxed {
  std::string name;
  Box box;
};

// The duplicate-object findings of an annotation of these objects (indices 1, 2, ...), as
// (object, message) pairs.
std::vector<std::pair<int, std::string>> duplicates(const std::vector<Boxed>& objects) {
  Annotation a;
  a.filename = "00001.jpg";
  a.size = {100000, 100000, 3};
  for (std::size_t k = 0; k < objects.size(); ++k) {
    Object o;
    o.name = objects[k].name;
    o.box = objects[k].box;
    o.index = static_cast<int>(k) + 1;
    a.objects.push_back(o);
  }
  static const std::vector<std::string> classes = {"box", "pen"};
  AnnotationContext ctx;
  ctx.id = "00001";
  ctx.file = "Annotations/00001.xml";
  ctx.classes = &classes;
  std::vector<std::pair<int, std::string>> out;
  for (const Finding& f : validate_annotation_text(format_annotation(a), ctx)) {
    if (f.code == "duplicate-object") out.emplace_back(*f.object, f.message);
  }
  return out;
}

// The rule checked on every pair, as it reads in docs/validation.md.
std::vector<std::pair<int, std::string>> every_pair(const std::vector<Boxed>& objects) {
  std::vector<std::pair<int, std::string>> out;
  for (std::size_t j = 0; j < objects.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const Box &a = objects[i].box, &b = objects[j].box;
      if (!std::isfinite(a.xmin + a.ymin + a.xmax + a.ymax + b.xmin + b.ymin + b.xmax + b.ymax))
        continue;
      if (class_key(objects[i].name) != class_key(objects[j].name)) continue;
      const double v = box_iou(a, b);
      if (v > 0.95) {
        const std::string name = class_key(objects[j].name);
        out.emplace_back(static_cast<int>(j) + 1,
                         "object " + std::to_string(j + 1) + " (" + name +
                             ") has nearly the same box as object " + std::to_string(i + 1) + " (" +
                             name + ") (IoU " + format_number(std::round(v * 1000) / 1000) + ")");
        break;
      }
    }
  }
  return out;
}

std::string msg(int object, int first, const std::string& iou, const std::string& name = "box") {
  return "object " + std::to_string(object) + " (" + name + ") has nearly the same box as object " +
         std::to_string(first) + " (" + name + ") (IoU " + iou + ")";
}

TEST(DuplicateObject, Table) {
  struct Case {
    const char* what;
    std::vector<Boxed> objects;
    std::vector<std::pair<int, std::string>> expected;
  };
  const Box b10{10, 10, 50, 50};
  const std::vector<Case> cases = {
      {"three identical boxes: the second and third against the first",
       {{"box", b10}, {"box", b10}, {"box", b10}},
       {{2, msg(2, 1, "1")}, {3, msg(3, 1, "1")}}},
      {"each repeats the one before but not the first: against the one before",
       {{"box", {1, 1, 100, 100}}, {"box", {3, 1, 102, 100}}, {"box", {5, 1, 104, 100}}},
       {{2, msg(2, 1, "0.961")}, {3, msg(3, 2, "0.961")}}},
      {"repeats two: against the first in file order, not the closer",
       {{"box", {1, 1, 100, 100}}, {"box", {2, 1, 101, 100}}, {"box", {3, 1, 102, 100}}},
       {{2, msg(2, 1, "0.98")}, {3, msg(3, 1, "0.961")}}},
      {"another class is not a duplicate",
       {{"box", b10}, {"pen", b10}, {" Box", b10}},
       {{3, msg(3, 1, "1")}}},
      {"one pixel apart at 20 pixels: IoU 0.905",
       {{"box", {1, 1, 20, 20}}, {"box", {2, 1, 21, 20}}},
       {}},
      {"half a pixel apart at 40 pixels: IoU 0.975",
       {{"box", {1, 1, 40, 40}}, {"box", {1.5, 1, 40.5, 40}}},
       {{2, msg(2, 1, "0.975")}}},
      {"widths on either side of a power of two (63.5 and 64.6)",
       {{"box", {1, 1, 63.5, 100}}, {"box", {1, 1, 64.6, 100}}},
       {{2, msg(2, 1, "0.983")}}},
      {"heights on either side of a power of two, corners apart",
       {{"box", {10, 10.5, 500, 73}}, {"box", {10, 9, 500, 74.2}}},
       {{2, msg(2, 1, "0.959")}}},
      {"one pixel wide, the same pixel",
       {{"box", {7, 7, 7, 7}}, {"box", {7, 7, 7, 7}}},
       {{2, msg(2, 1, "1")}}},
      {"inverted boxes have no area: never duplicates",
       {{"box", {50, 50, 10, 10}}, {"box", {50, 50, 10, 10}}},
       {}},
      {"far from the origin",
       {{"box", {1e15, 1e15, 1e15 + 99, 1e15 + 99}},
        {"box", {1e15 + 1, 1e15, 1e15 + 100, 1e15 + 99}}},
       {{2, msg(2, 1, "0.98")}}},
      {"negative coordinates across zero",
       {{"box", {-50, -50, 50, 50}}, {"box", {-49, -50, 51, 50}}},
       {{2, msg(2, 1, "0.98")}}},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(duplicates(c.objects), c.expected) << c.what;
    EXPECT_EQ(every_pair(c.objects), c.expected) << c.what;
  }
}

TEST(DuplicateObject, TwentyThousandIdenticalBoxesAgainstTheFirst) {
  std::vector<Boxed> objects(20000, {"box", {10, 10, 50, 50}});
  const auto found = duplicates(objects);
  ASSERT_EQ(found.size(), 19999u);
  for (std::size_t k = 0; k < found.size(); ++k) {
    ASSERT_EQ(found[k], (std::pair<int, std::string>{static_cast<int>(k) + 2,
                                                     msg(static_cast<int>(k) + 2, 1, "1")}));
  }
  // Through validate_dataset: the first 20, then the count.
  testing::TempDir dir;
  Annotation a = testing::flat_annotation(20000);
  for (Object& o : a.objects) o.box = {10, 10, 50, 50};
  testing::write_single_image_dataset(dir.path(), a);
  const ValidationReport r = validate_one(dir.path());
  ASSERT_EQ(r.findings.size(), 20u);
  EXPECT_EQ(r.findings[19].message, msg(21, 1, "1"));
  ASSERT_EQ(r.suppressed.size(), 1u);
  EXPECT_EQ(format_suppressed(r.suppressed[0]),
            "Annotations/00001.xml: warning: [duplicate-object] ... and 19979 more");
  EXPECT_EQ(r.warnings(), 19999u);
}

TEST(DuplicateObject, DenseGridsAsEveryPairChecked) {
  struct Grid {
    int side;       // side x side boxes
    double stride;  // between neighbours, in pixels
    double size;    // width and height
  };
  // One pixel apart at 31 pixels (IoU 0.94: none), half a pixel apart at 40 (each repeats its
  // neighbours), one pixel apart at 200 (each repeats many) and at 20 (none).
  for (const Grid g : {Grid{40, 1, 31}, Grid{30, 0.5, 40}, Grid{40, 1, 200}, Grid{40, 1, 20}}) {
    std::vector<Boxed> objects;
    for (int y = 0; y < g.side; ++y) {
      for (int x = 0; x < g.side; ++x) {
        const double x0 = 1 + x * g.stride, y0 = 1 + y * g.stride;
        objects.push_back({"box", {x0, y0, x0 + g.size - 1, y0 + g.size - 1}});
      }
    }
    const auto expected = every_pair(objects);
    EXPECT_EQ(duplicates(objects), expected) << g.side << " " << g.stride << " " << g.size;
    if (g.size == 31 || g.size == 20) {
      EXPECT_TRUE(expected.empty());
    }
    if (g.size == 200) {
      EXPECT_EQ(expected.size(), objects.size() - 1);
    }
  }
  // The 20,000-object flat file of the benchmark: a grid 600 wide, one pixel apart at 31.
  std::vector<Boxed> flat;
  for (int k = 0; k < 20000; ++k) flat.push_back({"box", testing::scale_box(k)});
  EXPECT_TRUE(duplicates(flat).empty());
}

TEST(DuplicateObject, RandomClustersAsEveryPairChecked) {
  std::mt19937_64 rng(95);
  std::size_t found = 0;
  for (int round = 0; round < 300; ++round) {
    std::vector<Boxed> objects;
    const int n = std::uniform_int_distribution<int>(2, 60)(rng);
    // A few seeds, and boxes near them: moved and resized by a few percent, sometimes decimals,
    // sometimes tiny or huge, sometimes another class.
    std::vector<Box> seeds;
    for (int s = 0; s < 3; ++s) {
      const double scale = std::pow(2.0, std::uniform_int_distribution<int>(-3, 20)(rng));
      const double x = std::uniform_real_distribution<double>(-1e3, 1e3)(rng) * scale;
      const double y = std::uniform_real_distribution<double>(-1e3, 1e3)(rng) * scale;
      const double w = std::uniform_real_distribution<double>(0.5, 4)(rng) * scale;
      const double h = std::uniform_real_distribution<double>(0.5, 4)(rng) * scale;
      seeds.push_back({x, y, x + w - 1, y + h - 1});
    }
    std::uniform_real_distribution<double> jitter(-0.04, 0.04);
    for (int k = 0; k < n; ++k) {
      const Box& s = seeds[static_cast<std::size_t>(k % 3)];
      const double w = s.width(), h = s.height();
      Box b{s.xmin + jitter(rng) * w, s.ymin + jitter(rng) * h, 0, 0};
      b.xmax = b.xmin + w * (1 + jitter(rng)) - 1;
      b.ymax = b.ymin + h * (1 + jitter(rng)) - 1;
      if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) {
        b = {std::round(b.xmin), std::round(b.ymin), std::round(b.xmax), std::round(b.ymax)};
      }
      objects.push_back({std::uniform_int_distribution<int>(0, 5)(rng) == 0 ? "pen" : "box", b});
    }
    const auto expected = every_pair(objects);
    ASSERT_EQ(duplicates(objects), expected) << round;
    found += expected.size();
  }
  EXPECT_GT(found, 1000u);  // the clusters do repeat boxes
}

// --- fix at scale.

TEST(FixScale, OneSidedChainOf100000ObjectsGetsItsOtherSide) {
  const Annotation broken = one_sided_chain(100000);
  const std::vector<std::string> classes = vmrd_classes();
  FixContext ctx;
  ctx.classes = &classes;
  ctx.file = "Annotations/00001.xml";
  std::vector<Repair> repairs;
  const Annotation fixed = fix_annotation(broken, ctx, repairs);
  EXPECT_EQ(fixed, testing::chain_annotation(100000));
  ASSERT_EQ(repairs.size(), 99999u);
  EXPECT_EQ(repairs.front().code, "relation-one-sided");
  EXPECT_EQ(repairs.front().object, 2);
  EXPECT_EQ(repairs.front().message, "added 1 to <children>: 1 lists 2 in <father>");
  EXPECT_EQ(repairs.back().object, 100000);
}

TEST(FixScale, FixedCopyOfAOneSidedChainValidatesClean) {
  // fix_dataset and validate_dataset on a chain of 20,000 (the CLI test takes 100,000).
  testing::TempDir dir;
  testing::write_single_image_dataset(dir / "in", one_sided_chain(20000));
  EXPECT_EQ(validate_one(dir / "in").warnings(), 19999u);
  FixOptions options;
  options.out = dir / "out";
  const FixReport report = fix_dataset(dir / "in", options);
  EXPECT_EQ(report.files_changed, 1u);
  EXPECT_EQ(report.repairs.size(), 19999u);
  EXPECT_EQ(read_annotation(annotation_path(dir / "out", "00001")),
            testing::chain_annotation(20000));
  EXPECT_TRUE(validate_one(dir / "out").findings.empty());
}

}  // namespace
}  // namespace vmrd::validators

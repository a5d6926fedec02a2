// vmrd fix: each repair, what it must not touch, and fix-then-validate.
#include "vmrd/validators/fix.hpp"

#include <gtest/gtest.h>

#include <set>

#include "support/jpeg_stub.hpp"
#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/validators/validate.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::validators {
namespace {

namespace fs = std::filesystem;

Object obj(int index, std::string name, Box box, std::vector<int> parents,
           std::vector<int> children) {
  Object o;
  o.name = std::move(name);
  o.index = index;
  o.box = box;
  o.parents = std::move(parents);
  o.children = std::move(children);
  return o;
}

Annotation scene(std::vector<Object> objects, const std::string& id = "00001") {
  Annotation a;
  a.filename = id + ".jpg";
  a.size = {640, 480, 3};
  a.objects = std::move(objects);
  return a;
}

std::vector<std::string> codes(const std::vector<Finding>& findings) {
  std::vector<std::string> c;
  for (const Finding& f : findings) c.push_back(f.code);
  return c;
}

TEST(FixAnnotation, EachRepair) {
  const Annotation a = scene({
      obj(1, " PEN", Box{0, 10, 50, 700}, {2, 1}, {}),  // rests on 2; names itself
      obj(2, "box", Box{5, 5, 200, 200}, {}, {9}),      // 9 does not exist; does not list 1
  });
  FixContext ctx;
  ctx.classes = &vmrd_classes();
  ctx.image_size = std::pair{640, 480};
  ctx.file = "Annotations/00001.xml";
  std::vector<Repair> repairs;
  const Annotation f = fix_annotation(a, ctx, repairs);
  ASSERT_EQ(repairs.size(), 5u);
  EXPECT_EQ(repairs[0], (Repair{"class-name", ctx.file, 1, "class ' PEN' written as 'pen'"}));
  EXPECT_EQ(repairs[1],
            (Repair{"box-outside-image", ctx.file, 1,
                    "box clamped to the 640x480 image: (0, 10, 50, 700) -> (1, 10, 50, 480)"}));
  EXPECT_EQ(repairs[2],
            (Repair{"self-relation", ctx.file, 1, "removed its own index 1 from <father>"}));
  EXPECT_EQ(repairs[3], (Repair{"missing-relation-target", ctx.file, 2,
                                "removed 9 from <children>: no object has that index"}));
  EXPECT_EQ(repairs[4], (Repair{"relation-one-sided", ctx.file, 2,
                                "added 1 to <children>: 1 lists 2 in <father>"}));
  EXPECT_EQ(f.objects[0].name, "pen");
  EXPECT_EQ(f.objects[0].box, (Box{1, 10, 50, 480}));
  EXPECT_EQ(f.objects[0].parents, std::vector<int>{2});
  EXPECT_EQ(f.objects[1].children, std::vector<int>{1});
}

TEST(FixAnnotation, LeavesWhatNeedsAPerson) {
  // A cycle, an unknown class, a box entirely outside the image, two objects with one index.
  const Annotation cycle = scene({obj(1, "spoon", Box{700, 10, 800, 50}, {2}, {2}),
                                  obj(2, "box", Box{5, 5, 200, 200}, {1}, {1})});
  FixContext ctx;
  ctx.classes = &vmrd_classes();
  ctx.image_size = std::pair{640, 480};
  std::vector<Repair> repairs;
  EXPECT_EQ(fix_annotation(cycle, ctx, repairs), cycle);
  EXPECT_TRUE(repairs.empty());
  const Annotation dup =
      scene({obj(1, "pen", Box{1, 1, 5, 5}, {}, {7}), obj(1, "box", Box{1, 1, 9, 9}, {}, {})});
  EXPECT_EQ(fix_annotation(dup, ctx, repairs), dup);
  EXPECT_TRUE(repairs.empty());
}

class FixDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path root = dir_ / "ds";
    fs::create_directories(root / "Annotations");
    write_annotation(annotation_path(root, "00001"),
                     scene({obj(1, "Pen ", Box{0, 10, 50, 50}, {2}, {}),
                            obj(2, "box", Box{5, 5, 200, 200}, {}, {3})}));
    write_annotation(annotation_path(root, "00002"),
                     scene({obj(1, "pen", Box{10, 10, 50, 50}, {2}, {2}),
                            obj(2, "box", Box{5, 5, 200, 200}, {1}, {1})},
                           "00002"));
    testing::write_text(annotation_path(root, "00003"), "<annotation>\n<object>\n</annotation>\n");
    write_annotation(annotation_path(root, "00004"),
                     scene({obj(1, "pen", Box{10, 10, 50, 50}, {}, {})}, "00004"));
    for (const char* id : {"00001", "00002", "00003", "00004"}) {
      testing::write_text(image_path(root, id), testing::jpeg_header_stub(640, 480));
    }
    testing::write_text(root / "ImageSets/Main/trainval.txt", "00001\n00002\n00003\n00004\n");
    original_ = read_file(annotation_path(root, "00001"));
  }
  fs::path root() const { return dir_ / "ds"; }
  testing::TempDir dir_;
  std::string original_;
};

TEST_F(FixDataset, FixedCopyThenValidateHasNoneOfTheFixedFindings) {
  const auto before = codes(validate_dataset(root()).findings);
  EXPECT_EQ(before, (std::vector<std::string>{"box-outside-image", "relation-one-sided",
                                              "missing-relation-target", "relation-cycle",
                                              "xml-malformed"}));
  FixOptions options;
  options.out = dir_ / "fixed";
  const FixReport r = fix_dataset(root(), options);
  EXPECT_EQ(r.annotations, 4u);
  EXPECT_EQ(r.files_changed, 1u);
  ASSERT_EQ(r.repairs.size(), 4u);
  EXPECT_EQ(r.repairs[0].code, "class-name");
  EXPECT_EQ(r.repairs[3].code, "relation-one-sided");
  ASSERT_EQ(r.not_fixed.size(), 1u);
  EXPECT_EQ(r.not_fixed[0].first, "Annotations/00003.xml");
  // The cycle and the broken file are still there, for a person; the rest is gone.
  EXPECT_EQ(codes(validate_dataset(dir_ / "fixed").findings),
            (std::vector<std::string>{"relation-cycle", "xml-malformed"}));
  // The input was not touched; the copy has everything.
  EXPECT_EQ(read_file(annotation_path(root(), "00001")), original_);
  EXPECT_EQ(read_file(annotation_path(dir_ / "fixed", "00003")),
            read_file(annotation_path(root(), "00003")));
  EXPECT_TRUE(fs::exists(image_path(dir_ / "fixed", "00004")));
  EXPECT_TRUE(fs::exists(dir_ / "fixed/ImageSets/Main/trainval.txt"));
}

TEST_F(FixDataset, DryRunWritesNothing) {
  FixOptions options;
  options.in_place = true;
  options.dry_run = true;
  const FixReport r = fix_dataset(root(), options);
  EXPECT_EQ(r.repairs.size(), 4u);
  EXPECT_EQ(read_file(annotation_path(root(), "00001")), original_);
  options.in_place = false;
  options.out = dir_ / "fixed";
  fix_dataset(root(), options);
  EXPECT_FALSE(fs::exists(dir_ / "fixed"));
}

TEST_F(FixDataset, InPlaceRewritesOnlyWhatChanges) {
  testing::write_text(annotation_path(root(), "00004"),
                      "<annotation><object><name>pen</name><bndbox><xmin>10.0</xmin><ymin>10</ymin>"
                      "<xmax>50</xmax><ymax>50</ymax></bndbox><index>1</index><father/><children/>"
                      "</object></annotation>");
  const std::string untouched = read_file(annotation_path(root(), "00002"));
  FixOptions options;
  options.in_place = true;
  const FixReport r = fix_dataset(root(), options);
  EXPECT_EQ(r.files_changed, 2u);
  EXPECT_EQ(r.repairs.back(), (Repair{"canonical-form", "Annotations/00004.xml", std::nullopt,
                                      "rewritten in canonical form"}));
  EXPECT_EQ(read_file(annotation_path(root(), "00002")), untouched);
  EXPECT_EQ(codes(validate_dataset(root()).findings),
            (std::vector<std::string>{"relation-cycle", "xml-malformed"}));
  // A second run has nothing left to do.
  EXPECT_EQ(fix_dataset(root(), options).files_changed, 0u);
}

TEST_F(FixDataset, RefusesBadOutputs) {
  FixOptions options;
  EXPECT_THROW(fix_dataset(root(), options), std::runtime_error);  // neither -o nor --in-place
  options.out = root() / "inside";
  EXPECT_THROW(fix_dataset(root(), options), std::runtime_error);
  testing::write_text(dir_ / "full/x", "x");
  options.out = dir_ / "full";
  EXPECT_THROW(fix_dataset(root(), options), std::runtime_error);
  options.force = true;
  EXPECT_NO_THROW(fix_dataset(root(), options));
  EXPECT_EQ(read_file(dir_ / "full/x"), "x");
}

TEST(FixRandom, OneSidedRelationsAreAllRepaired) {
  testing::TempDir dir;
  testing::RandomOptions random;
  random.one_sided = true;
  random.extras = false;
  testing::write_random_dataset(dir / "ds", 400, 21, random);
  ValidateOptions no_images;
  no_images.check_images = false;
  std::set<std::string> before;
  for (const Finding& f : validate_dataset(dir / "ds", no_images).findings) before.insert(f.code);
  ASSERT_TRUE(before.count("relation-one-sided"));
  FixOptions options;
  options.in_place = true;
  fix_dataset(dir / "ds", options);
  for (const Finding& f : validate_dataset(dir / "ds", no_images).findings) {
    EXPECT_NE(f.code, "relation-one-sided") << format_finding(f);
    EXPECT_NE(f.code, "box-outside-image") << format_finding(f);
  }
}

}  // namespace
}  // namespace vmrd::validators

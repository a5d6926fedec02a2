// The annotation session: each operation, undo/redo, cycle refusal, class list protection,
// saving and the recovery journal. Runs on copies of the bundled sample (tests/data/sample).
#include "vmrd/annotator/session.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <map>
#include <random>
#include <thread>
#include <tuple>

#include "annotator/session_support.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd::annotator {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using test_support::copy_sample;
using test_support::refusal;

// Every file under `root` and its bytes.
std::map<fs::path, std::string> files(const fs::path& root) {
  std::map<fs::path, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out[e.path()] = read_file(e.path());
  }
  return out;
}

SessionOptions no_autosave() {
  SessionOptions o;
  o.autosave_interval = std::chrono::hours(1);
  return o;
}

TEST(Session, OpensWithoutReadingAndListsImagesWithoutAnnotations) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  fs::copy_file(root / "JPEGImages" / "00001.jpg", root / "JPEGImages" / "00100.jpg");
  // An unreadable annotation is only an error once it is visited.
  testing::write_text(root / "Annotations" / "00050.xml", "<annotation><object>");
  Session s(root, no_autosave());
  ASSERT_EQ(s.size(), 10u);
  EXPECT_EQ(s.id(0), "00001");
  EXPECT_EQ(s.id(8), "00050");
  EXPECT_EQ(s.id(9), "00100");
  EXPECT_EQ(s.current_id(), "00001");
  EXPECT_EQ(s.classes(), vmrd_classes());
  EXPECT_TRUE(s.skipped_images().empty());
  EXPECT_EQ(skipped_images_note(s), "");

  s.go_to("00100");
  EXPECT_EQ(s.position(), 9u);
  const Annotation& fresh = s.annotation();
  EXPECT_TRUE(fresh.objects.empty());
  EXPECT_EQ(fresh.size, (ImageSize{640, 480, 3}));
  EXPECT_EQ(fresh.filename, "00100.jpg");
  EXPECT_FALSE(s.modified());
  EXPECT_EQ(s.image_file(), root / "JPEGImages" / "00100.jpg");

  s.go_to("00050");
  EXPECT_THROW(s.annotation(), ParseError);
}

// The rule itself: image_id undoes image_path, and names nothing else.
TEST(ImageRule, ImageIdIsTheInverseOfImagePath) {
  for (const std::string id : {"00001", "a b", "x.y", "00001.jpg"}) {
    EXPECT_EQ(image_id(image_path("ROOT", id).filename().string()), id);
  }
  for (const char* name : {"00001.png", "00001.jpeg", "00001.JPG", "00001.Jpg", ".00001.jpg",
                           ".jpg", "jpg", "", "00001.jpg.tmp.AbC123", "a/b.jpg"}) {
    EXPECT_EQ(image_id(name), std::nullopt) << name;
  }
}

// One rule for the whole toolkit (vmrd::image_id): the image of id X is JPEGImages/X.jpg. The
// session offers those, and names the files it skipped.
TEST(Session, OffersOnlyTheImagesTheToolkitReads) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  const fs::path jpg = root / "JPEGImages" / "00001.jpg";
  for (const char* name : {"00200.JPG", "00300.png", "00400.jpeg", "00004.png", ".00500.jpg"}) {
    fs::copy_file(jpg, root / "JPEGImages" / name);
  }
  fs::create_directories(root / "JPEGImages" / "00600.jpg");  // a folder, not an image
  fs::copy_file(jpg, root / "JPEGImages" / "00700.jpg");
  Session s(root, no_autosave());
  ASSERT_EQ(s.size(), 9u);
  EXPECT_EQ(s.id(8), "00700");
  EXPECT_EQ(s.skipped_images(), (std::vector<std::string>{"00004.png", "00200.JPG", "00300.png",
                                                          "00400.jpeg", "00600.jpg/"}));
  EXPECT_EQ(skipped_images_note(s),
            "5 images skipped: only JPEGImages/<id>.jpg are read (00004.png, 00200.JPG, "
            "00300.png, 00400.jpeg, 00600.jpg/)");
  EXPECT_FALSE(s.find("00300"));
  EXPECT_FALSE(s.find("00600"));
  // 00004 has an annotation: its image is the one the toolkit reads, whatever else is there.
  s.go_to("00004");
  EXPECT_EQ(s.image_file(), image_path(root, "00004"));
  s.go_to("00700");
  EXPECT_EQ(s.image_file(), image_path(root, "00700"));
  EXPECT_EQ(s.annotation().filename, "00700.jpg");

  for (int k = 0; k < 12; ++k) {
    fs::copy_file(jpg, root / "JPEGImages" / ("1" + std::to_string(k + 10) + ".png"));
  }
  s.close(true);
  const Session many(root, no_autosave());
  EXPECT_EQ(skipped_images_note(many),
            "17 images skipped: only JPEGImages/<id>.jpg are read (00004.png, 00200.JPG, "
            "00300.png, 00400.jpeg, 00600.jpg/, 110.png, 111.png, 112.png, 113.png, 114.png, "
            "...)");
}

TEST(Session, RefusesWhatIsNotADataset) {
  testing::TempDir dir;
  try {
    Session s(dir / "missing");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "missing").string() + ": not a folder");
  }
  try {
    Session s(dir.path());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.path().string() + ": has neither Annotations/ nor JPEGImages/");
  }
}

TEST(Session, Navigation) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  EXPECT_EQ(refusal([&] { s.prev(); }), "already at the first image");
  s.go_to(s.size() - 1);
  EXPECT_EQ(refusal([&] { s.next(); }), "already at the last image");
  EXPECT_EQ(refusal([&] { s.go_to(8); }), "there is no image 9 (the dataset has 8)");
  EXPECT_EQ(refusal([&] { s.go_to("nope"); }), "no image has the id \"nope\"");
  s.prev();
  EXPECT_EQ(s.current_id(), "00007");
}

TEST(Session, AddBoxTakesTheNextIndexAndTheListsSpelling) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  EXPECT_EQ(s.add_box("  Mobile Phone ", {10, 20, 30, 40}), 4);
  const Object& o = s.annotation().objects.back();
  EXPECT_EQ(o.name, "mobile phone");
  EXPECT_EQ(o.box, (Box{10, 20, 30, 40}));
  EXPECT_EQ(o.index, 4);
  EXPECT_TRUE(o.parents.empty());
  EXPECT_TRUE(o.children.empty());
  EXPECT_EQ(s.add_box("cup", {1, 1, 640, 480}), 5);  // the whole image is inside
  EXPECT_TRUE(s.modified());

  EXPECT_EQ(refusal([&] {
              s.add_box("unicorn", {1, 1, 2, 2});
            }),
            "\"unicorn\" is not in the class list (31 classes); add it to the list first");
  EXPECT_EQ(refusal([&] {
              s.add_box("cup", {0, 5, 10, 20});
            }),
            "new box: box 0 5 10 20 is outside the image (x 1..640, y 1..480)");
  EXPECT_EQ(refusal([&] {
              s.add_box("cup", {5, 5, 641, 20});
            }),
            "new box: box 5 5 641 20 is outside the image (x 1..640, y 1..480)");
  EXPECT_EQ(refusal([&] {
              s.add_box("cup", {20, 5, 10, 20});
            }),
            "new box: box 20 5 10 20 has xmin > xmax or ymin > ymax");
  EXPECT_EQ(s.annotation().objects.size(), 5u);  // refusals changed nothing
}

TEST(Session, SetClassMoveResize) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  s.set_class(2, "Banana");
  EXPECT_EQ(s.annotation().find(2)->name, "banana");
  s.move(3, 10.5, -20);
  EXPECT_EQ(s.annotation().find(3)->box, (Box{160.5, 200, 370.5, 225}));
  EXPECT_EQ(refusal([&] { s.move(3, 300, 0); }),
            "moving 3 by 300 0: box 460.5 200 670.5 225 is outside the image (x 1..640, y 1..480)");
  s.resize(1, {1, 1, 100, 100});
  EXPECT_EQ(s.annotation().find(1)->box, (Box{1, 1, 100, 100}));
  EXPECT_EQ(refusal([&] { s.resize(9, {1, 1, 2, 2}); }), "no object has index 9 in 00001");
  EXPECT_EQ(refusal([&] { s.set_class(1, "dragon"); }),
            "\"dragon\" is not in the class list (31 classes); add it to the list first");
  // Relations are untouched by geometry.
  EXPECT_EQ(s.annotation().find(3)->parents, std::vector<int>{1});
}

TEST(Session, RemoveTakesTheObjectOutOfEveryRelationList) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  s.link(2, 1);  // the apple also rests on the notebook
  s.remove(1);
  const Annotation& a = s.annotation();
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_EQ(a.find(1), nullptr);
  EXPECT_TRUE(a.find(3)->parents.empty());
  EXPECT_TRUE(a.find(2)->parents.empty());
  EXPECT_EQ(refusal([&] { s.remove(1); }), "no object has index 1 in 00001");
}

TEST(Session, LinkWritesBothSidesAndRefusesCycles) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  s.link(1, 2);  // the notebook rests on the apple: 3 -> 1 -> 2
  const Annotation& a = s.annotation();
  EXPECT_EQ(a.find(1)->parents, std::vector<int>{2});
  EXPECT_EQ(a.find(2)->children, std::vector<int>{1});
  EXPECT_EQ(refusal([&] { s.link(2, 3); }),
            "2 cannot rest on 3: that would make the cycle 2 -> 3 -> 1 -> 2");
  EXPECT_EQ(refusal([&] { s.link(1, 3); }),
            "1 cannot rest on 3: that would make the cycle 1 -> 3 -> 1");
  EXPECT_EQ(refusal([&] { s.link(3, 3); }), "an object cannot rest on itself");
  EXPECT_EQ(refusal([&] { s.link(3, 1); }), "3 already rests on 1");
  EXPECT_EQ(refusal([&] { s.link(3, 7); }), "no object has index 7 in 00001");
  // Two supports (multi-parent) are fine.
  s.link(3, 2);
  EXPECT_EQ(a.find(3)->parents, (std::vector<int>{1, 2}));
  EXPECT_EQ(a.find(2)->children, (std::vector<int>{1, 3}));
}

TEST(Session, LinkCompletesAOneSidedRelationAndUnlinkClearsBothSides) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Annotation a = read_annotation(annotation_path(root, "00001"));
  a.find(1)->children.clear();  // 3 rests on 1 written on the pen's side only
  write_annotation(annotation_path(root, "00001"), a);
  Session s(root, no_autosave());
  s.link(3, 1);
  EXPECT_EQ(s.annotation().find(1)->children, std::vector<int>{3});
  s.undo();
  s.unlink(3, 1);
  EXPECT_TRUE(s.annotation().find(3)->parents.empty());
  EXPECT_TRUE(s.annotation().find(1)->children.empty());
  EXPECT_EQ(refusal([&] { s.unlink(3, 1); }), "3 does not rest on 1");
}

TEST(Session, VerifiedIsLabelImgsAttribute) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root, no_autosave());
  EXPECT_FALSE(s.verified());
  s.set_verified(true);
  EXPECT_TRUE(s.verified());
  s.save();
  const std::string xml = read_file(annotation_path(root, "00001"));
  EXPECT_EQ(xml.substr(0, xml.find('\n')), "<annotation verified=\"yes\">");
  s.set_verified(false);
  s.save();
  EXPECT_EQ(read_file(annotation_path(root, "00001")).substr(0, 13), "<annotation>\n");
}

TEST(Session, DifficultAndTruncatedAreTheObjectsFields) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root, no_autosave());
  s.set_difficult(3, true);
  s.set_truncated(1, true);
  EXPECT_TRUE(s.annotation().find(3)->difficult);
  EXPECT_EQ(s.annotation().find(1)->truncated, 1);
  s.save();
  const Annotation a = read_annotation(annotation_path(root, "00001"));
  EXPECT_TRUE(a.find(3)->difficult);
  EXPECT_EQ(a.find(1)->truncated, 1);
  s.undo();
  EXPECT_EQ(s.annotation().find(1)->truncated, 0);
  s.set_difficult(3, false);
  EXPECT_FALSE(s.annotation().find(3)->difficult);
  EXPECT_EQ(refusal([&] { s.set_truncated(9, true); }), "no object has index 9 in 00001");
}

TEST(Session, DuplicateCopiesAnObjectWithoutItsRelations) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  s.set_difficult(3, true);
  EXPECT_EQ(s.duplicate(3), 4);
  const Annotation& a = s.annotation();
  ASSERT_EQ(a.objects.size(), 4u);
  const Object& copy = a.objects.back();
  EXPECT_EQ(copy.index, 4);
  EXPECT_EQ(copy.name, "pen");
  EXPECT_TRUE(copy.difficult);
  EXPECT_EQ(copy.box, (Box{160, 230, 370, 255}));
  EXPECT_TRUE(copy.parents.empty());
  EXPECT_EQ(a.find(1)->children, std::vector<int>{3});
  // At the image's right and bottom edges the copy moves less, down to not at all.
  s.resize(2, {600, 440, 640, 480});
  s.resize(1, {100, 100, 635, 200});
  EXPECT_EQ(s.duplicate(2), 5);
  EXPECT_EQ(a.find(5)->box, (Box{600, 440, 640, 480}));
  EXPECT_EQ(s.duplicate(1), 6);
  EXPECT_EQ(a.find(6)->box, (Box{105, 110, 640, 210}));
  s.undo();
  EXPECT_EQ(a.find(6), nullptr);
  EXPECT_EQ(refusal([&] { s.duplicate(9); }), "no object has index 9 in 00001");
}

TEST(Session, CopyPreviousBringsTheObjectsAndTheirRelations) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  for (const auto& [id, width, height] : {std::tuple{"00003", 340, 250}, {"00004", 100, 100}}) {
    Annotation smaller = read_annotation(annotation_path(root, id));
    smaller.size.width = width;
    smaller.size.height = height;
    write_annotation(annotation_path(root, id), smaller);
  }
  Session s(root, no_autosave());
  EXPECT_EQ(refusal([&] { s.copy_previous(); }), "no previous image: 00001 is the first");
  s.next();  // 00002: indices 1 to 4
  const std::size_t had = s.annotation().objects.size();
  EXPECT_EQ(s.copy_previous(), (std::vector<int>{5, 6, 7}));
  const Annotation& a = s.annotation();
  ASSERT_EQ(a.objects.size(), had + 3);
  const Annotation first = read_annotation(annotation_path(root, "00001"));
  for (std::size_t k = 0; k < 3; ++k) {
    const Object& copy = a.objects[had + k];
    EXPECT_EQ(copy.name, first.objects[k].name);
    EXPECT_EQ(copy.box, first.objects[k].box);
  }
  EXPECT_EQ(a.find(5)->parents, std::vector<int>{6});  // the pen rests on the notebook
  EXPECT_EQ(a.find(6)->children, std::vector<int>{5});
  s.undo();  // one step
  EXPECT_EQ(s.annotation().objects.size(), had);
  // 00003 is smaller (340 x 250): the boxes are cut to it.
  s.next();
  EXPECT_EQ(s.copy_previous(), (std::vector<int>{5, 6, 7, 8}));
  EXPECT_EQ(s.annotation().find(5)->box, (Box{150, 120, 340, 250}));  // 150 120 440 300
  EXPECT_EQ(s.annotation().find(8)->box, (Box{330, 170, 340, 250}));  // 330 170 540 410
  // 00004 (100 x 100) holds none of 00003's tape.
  s.next();
  EXPECT_EQ(refusal([&] { s.copy_previous(); }),
            "object 3 of 00003 (290 230 360 300) lies outside this image (x 1..100, y 1..100)");
  EXPECT_FALSE(s.modified());
  // The previous image as it is now, unsaved edits included: emptied, nothing to copy.
  s.go_to("00002");
  for (const int index : {1, 2, 3, 4}) s.remove(index);
  s.next();
  EXPECT_EQ(refusal([&] { s.copy_previous(); }), "the previous image 00002 has no objects");
}

TEST(Session, NextUnverifiedSkipsTheVerifiedImages) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  s.go_to("00002");
  s.set_verified(true);  // unsaved: counts all the same
  s.next();
  s.set_verified(true);
  s.go_to("00001");
  EXPECT_EQ(s.next_unverified(), s.find("00004"));
  s.go_to(s.size() - 1);
  EXPECT_EQ(s.next_unverified(), std::nullopt);
}

TEST(Session, UndoAndRedoWithoutLimitAcrossSavesAndImages) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root, no_autosave());
  const Annotation original = s.annotation();
  std::vector<Annotation> states{original};
  for (int k = 0; k < 200; ++k) {
    s.move(2, k % 2 == 0 ? 1 : -0.5, 0);
    states.push_back(s.annotation());
    if (k == 100) s.save();
  }
  // Another image's edits keep their own history.
  s.go_to("00002");
  const Annotation second = s.annotation();
  s.remove(1);
  s.go_to("00001");
  for (int k = 200; k > 0; --k) {
    ASSERT_EQ(s.annotation(), states[static_cast<std::size_t>(k)]) << k;
    s.undo();
  }
  EXPECT_EQ(s.annotation(), original);
  EXPECT_TRUE(s.modified());  // the file holds state 101 since the save
  EXPECT_EQ(refusal([&] { s.undo(); }), "nothing to undo in 00001");
  for (int k = 1; k <= 150; ++k) s.redo();
  EXPECT_EQ(s.annotation(), states[150]);
  s.set_class(1, "box");  // a new edit drops the redo steps
  EXPECT_FALSE(s.can_redo());
  EXPECT_EQ(refusal([&] { s.redo(); }), "nothing to redo in 00001");
  s.go_to("00002");
  s.undo();
  EXPECT_EQ(s.annotation(), second);
  EXPECT_FALSE(s.modified());
}

// An undo step keeps only the objects an edit changed (and the annotation's other fields): over
// random edits (with undos among them), undo and redo give back every state exactly.
TEST(Session, UndoAndRedoGiveBackEveryStateExactly) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  std::mt19937 rng(5);
  const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::vector<Annotation> states{s.annotation()};
  for (int k = 0; k < 400; ++k) {
    const Annotation& a = s.annotation();
    const int n = static_cast<int>(a.objects.size());
    const auto some = [&] { return n ? a.objects[static_cast<std::size_t>(pick(n))].index : 1; };
    try {
      switch (pick(n < 3 ? 2 : 9)) {
        case 0:
        case 1: {
          const double x = 1 + pick(600), y = 1 + pick(440);
          s.add_box(vmrd_classes()[static_cast<std::size_t>(pick(31))],
                    {x, y, x + pick(40), y + pick(40)});
          break;
        }
        case 2:
          s.remove(some());
          break;
        case 3:
          s.move(some(), pick(5) - 2, pick(5) - 2);
          break;
        case 4:
        case 5:
          s.link(some(), some());
          break;
        case 6: {
          const int child = some();
          const std::vector<int>& parents = a.find(child)->parents;
          if (!parents.empty())
            s.unlink(child,
                     parents[static_cast<std::size_t>(pick(static_cast<int>(parents.size())))]);
          break;
        }
        case 7:
          s.set_verified(pick(2) == 0);
          break;
        default:
          if (s.can_undo()) {
            s.undo();
            states.pop_back();
            ASSERT_EQ(s.annotation(), states.back()) << "step " << k;
          }
          continue;
      }
    } catch (const Refused&) {
      continue;
    }
    if (s.annotation() != states.back()) states.push_back(s.annotation());
  }
  ASSERT_GT(states.size(), 50u);
  for (std::size_t k = states.size() - 1; k > 0; --k) {
    s.undo();
    ASSERT_EQ(s.annotation(), states[k - 1]) << "undo to state " << k - 1;
  }
  EXPECT_FALSE(s.can_undo());
  EXPECT_FALSE(s.modified());
  for (std::size_t k = 1; k < states.size(); ++k) {
    s.redo();
    ASSERT_EQ(s.annotation(), states[k]) << "redo to state " << k;
  }
  EXPECT_FALSE(s.can_redo());
}

TEST(Session, TheClassListChangesOnlyWhenAsked) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root, no_autosave());
  EXPECT_EQ(refusal([&] { s.add_class(" Cup "); }), "\"cup\" is already in the class list");
  EXPECT_EQ(refusal([&] { s.add_class("  "); }), "a class needs a name");
  s.add_class(" Rubber Duck ");
  EXPECT_TRUE(s.classes_changed());
  EXPECT_EQ(s.classes().back(), "Rubber Duck");
  EXPECT_FALSE(fs::exists(root / "classes.txt"));
  s.add_box("rubber duck", {1, 1, 5, 5});
  EXPECT_EQ(s.annotation().objects.back().name, "Rubber Duck");
  s.save();
  std::vector<std::string> expected = vmrd_classes();
  expected.push_back("Rubber Duck");
  EXPECT_EQ(read_class_file(root / "classes.txt"), expected);
  EXPECT_FALSE(s.classes_changed());
  // A class in a file but not in the list is kept as it is until the user changes it.
  Annotation a = read_annotation(annotation_path(root, "00002"));
  a.objects[0].name = "gizmo";
  write_annotation(annotation_path(root, "00002"), a);
  s.go_to("00002");
  EXPECT_EQ(s.annotation().objects[0].name, "gizmo");
  s.move(s.annotation().objects[0].index, 1, 0);
  EXPECT_EQ(s.annotation().objects[0].name, "gizmo");
}

TEST(Session, SaveWritesOnlyWhatChangedAtomically) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  const std::string before = read_file(annotation_path(root, "00003"));
  Session s(root, no_autosave());
  EXPECT_EQ(s.save(), 0u);
  s.move(2, 1, 1);
  s.go_to("00005");
  s.add_box("cup", {1, 1, 10, 10});
  s.go_to("00003");
  s.move(1, 1, 1);
  s.undo();  // back to the file: not modified
  EXPECT_EQ(s.modified_ids(), (std::vector<std::string>{"00001", "00005"}));
  EXPECT_EQ(s.save(), 2u);
  EXPECT_TRUE(s.modified_ids().empty());
  EXPECT_EQ(read_file(annotation_path(root, "00003")), before);
  EXPECT_EQ(read_annotation(annotation_path(root, "00005")).objects.back().box,
            (Box{1, 1, 10, 10}));
  // No temporaries are left beside the files.
  for (const auto& e : fs::directory_iterator(root / "Annotations")) {
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  }
}

TEST(Session, SavingAnImageWithoutAnnotationCreatesTheFile) {
  testing::TempDir dir;
  const fs::path root = dir / "images-only";
  fs::create_directories(root / "JPEGImages");
  fs::copy_file(testing::test_data_dir() / "sample" / "JPEGImages" / "00001.jpg",
                root / "JPEGImages" / "a.jpg");
  Session s(root, no_autosave());
  s.add_box("cup", {10, 10, 50, 50});
  s.save();
  const Annotation a = read_annotation(root / "Annotations" / "a.xml");
  EXPECT_EQ(a.filename, "a.jpg");
  EXPECT_EQ(a.size, (ImageSize{640, 480, 3}));
  ASSERT_EQ(a.objects.size(), 1u);
  EXPECT_EQ(a.objects[0].index, 1);
}

fs::path journal_file(const fs::path& root, const std::string& id) {
  return root / ".vmrd-annotate" / "journal" / (id + ".xml");
}

TEST(Session, JournalsOnSwitchingImagesAndRecoversAfterACrash) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  const std::string saved = read_file(annotation_path(root, "00001"));
  Annotation edited;
  {
    Session s(root, no_autosave());
    s.move(2, 5, 5);
    s.link(2, 1);
    EXPECT_FALSE(fs::exists(journal_file(root, "00001")));
    s.go_to("00002");  // switching journals 00001
    EXPECT_TRUE(fs::exists(journal_file(root, "00001")));
    edited = read_annotation(journal_file(root, "00001"));
    s.go_to("00001");
    EXPECT_EQ(s.annotation(), edited);
  }  // the destructor journals too (here: nothing new)
  EXPECT_EQ(read_file(annotation_path(root, "00001")), saved);  // the file is untouched

  Session s(root, no_autosave());
  ASSERT_EQ(s.recovery().size(), 1u);
  EXPECT_EQ(s.recovery()[0].id, "00001");
  EXPECT_EQ(s.recovery()[0].annotation, edited);
  EXPECT_TRUE(s.recovery()[0].had_file);
  const std::string pending =
      "the recovery journal holds unsaved edits of an earlier session (1 images): restore or "
      "discard them first";
  EXPECT_EQ(refusal([&] { s.move(2, 1, 1); }), pending);
  EXPECT_EQ(refusal([&] { s.save(); }), pending);
  s.restore();
  EXPECT_TRUE(s.recovery().empty());
  EXPECT_EQ(s.annotation(), edited);
  EXPECT_TRUE(s.modified());
  s.undo();  // back to the file
  EXPECT_FALSE(s.modified());
  s.redo();
  s.save();
  EXPECT_FALSE(fs::exists(journal_file(root, "00001")));
  EXPECT_EQ(read_annotation(annotation_path(root, "00001")), edited);
}

TEST(Session, DiscardDropsTheRecoveredEdits) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  {
    Session s(root, no_autosave());
    s.remove(1);
    s.add_class("widget");
    s.write_journal();
  }
  Session s(root, no_autosave());
  ASSERT_EQ(s.recovery().size(), 1u);
  s.discard();
  EXPECT_FALSE(fs::exists(journal_file(root, "00001")));
  EXPECT_FALSE(fs::exists(root / ".vmrd-annotate" / "journal" / "classes.txt"));
  EXPECT_EQ(s.annotation().objects.size(), 3u);
  EXPECT_EQ(s.classes(), vmrd_classes());
  s.move(2, 1, 1);  // edits work again
}

TEST(Session, RecoveredClassesComeBackWithTheEdits) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  {
    Session s(root, no_autosave());
    s.add_class("widget");
    s.add_box("widget", {1, 1, 9, 9});
    s.close();
  }
  Session s(root, no_autosave());
  s.restore();
  EXPECT_EQ(s.classes().back(), "widget");
  EXPECT_TRUE(s.classes_changed());
  EXPECT_EQ(s.annotation().objects.back().name, "widget");
}

TEST(Session, AJournalEntryEqualToTheFileIsDroppedOnOpen) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  fs::create_directories(root / ".vmrd-annotate" / "journal");
  fs::copy_file(annotation_path(root, "00004"), journal_file(root, "00004"));
  Session s(root, no_autosave());
  EXPECT_TRUE(s.recovery().empty());
  EXPECT_FALSE(fs::exists(journal_file(root, "00004")));
}

// A session removes what a dead session left of its saves, and nothing another program may be
// writing: write_file_atomic's `.<name>.tmp.XXXXXX` in Annotations/ is also what `vmrd fix
// --in-place` makes while it runs.
TEST(Session, RemovesOnlyWhatADeadSessionLeft) {
  for (const bool journal : {true, false}) {
    testing::TempDir dir;
    const fs::path root = copy_sample(dir);
    const fs::path a = root / "Annotations", j = root / ".vmrd-annotate" / "journal";
    const std::vector<fs::path> dead = {a / ".00004.xml.vmrd-annotate",  // staged, not yet renamed
                                        a / "..00004.xml.vmrd-annotate.tmp.AbC123",  // being staged
                                        root / ".classes.txt.vmrd-annotate",  // classes.txt's
                                        root / "..classes.txt.vmrd-annotate.tmp.q1W2e3"};
    const std::vector<fs::path> others = {
        a / ".00004.xml.tmp.XyZ789",  // vmrd fix's write in progress
        root / ".classes.txt.tmp.Zz9Yy8", a / ".vmrd-annotate", a / "notes.vmrd-annotate",
        a / ".00004.xml.vmrd-annotate.bak"};
    for (const fs::path& p : dead) testing::write_text(p, "<annot");
    for (const fs::path& p : others) testing::write_text(p, "<annot");
    testing::write_text(j / ".00004.xml.tmp.AbC123", "<annot");  // only sessions write here
    SessionOptions o = no_autosave();
    o.journal = journal;
    Session s(root, o);
    for (const fs::path& p : dead) EXPECT_FALSE(fs::exists(p)) << p;
    for (const fs::path& p : others) EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_EQ(fs::exists(j / ".00004.xml.tmp.AbC123"), !journal);
  }
}

TEST(Session, SavesThroughItsOwnNamesAndKeepsTheFilesMode) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  const fs::path file = annotation_path(root, "00001");
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  Session s(root, no_autosave());
  s.move(2, 1, 1);
  s.add_class("widget");
  EXPECT_EQ(s.save(), 1u);
  EXPECT_EQ(read_annotation(file), s.annotation());
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(read_class_file(root / "classes.txt").back(), "widget");
  // Nothing is left beside the files.
  for (const fs::path& folder : {root, root / "Annotations"}) {
    for (const auto& e : fs::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == ".vmrd-annotate" || name[0] != '.') << name;
    }
  }
}

TEST(Session, AutosaveEveryIntervalAndAfterEveryChange) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  {
    SessionOptions o;
    o.autosave_interval = milliseconds(50);
    Session s(root, o);
    s.move(2, 1, 1);
    EXPECT_FALSE(s.tick());  // too soon
    EXPECT_FALSE(fs::exists(journal_file(root, "00001")));
    std::this_thread::sleep_for(milliseconds(60));
    EXPECT_TRUE(s.tick());
    EXPECT_EQ(read_annotation(journal_file(root, "00001")), s.annotation());
    EXPECT_FALSE(s.tick());  // nothing new
    s.undo();                // back to the file: the entry goes
    std::this_thread::sleep_for(milliseconds(60));
    EXPECT_TRUE(s.tick());
    EXPECT_FALSE(fs::exists(journal_file(root, "00001")));
    s.close(true);
  }
  SessionOptions every;
  every.autosave_interval = milliseconds(0);
  Session s(root, every);
  s.move(2, 1, 1);
  EXPECT_EQ(read_annotation(journal_file(root, "00001")), s.annotation());
  s.close(true);  // discards: the entry goes
  EXPECT_FALSE(fs::exists(journal_file(root, "00001")));
}

// The lock is taken first, journal or not; a refused session reads, writes and removes nothing.
// (tests/apps/annotate_cli_test.cpp: the same with two vmrd processes and a kill.)
TEST(Session, ASecondSessionOnTheSameDatasetIsRefused) {
  for (const bool first_journal : {true, false}) {
    for (const bool second_journal : {true, false}) {
      testing::TempDir dir;
      const fs::path root = copy_sample(dir);
      SessionOptions first_options = no_autosave(), second_options = no_autosave();
      first_options.journal = first_journal;
      second_options.journal = second_journal;
      auto first = std::make_unique<Session>(root, first_options);
      first->move(2, 1, 1);
      // Left by a dead session before the first opened, or being written by another program:
      // not the second session's to remove.
      testing::write_text(root / "Annotations" / ".00004.xml.vmrd-annotate", "<annot");
      testing::write_text(root / "Annotations" / ".00004.xml.tmp.XyZ789", "<annot");
      testing::write_text(root / ".vmrd-annotate" / "journal" / ".00004.xml.tmp.AbC123", "<a");
      const std::map<fs::path, std::string> before = files(root);
      try {
        Session second(root, second_options);
        ADD_FAILURE() << "not refused";
      } catch (const SessionLocked& e) {
        EXPECT_EQ(std::string(e.what()), root.string() + ": another vmrd annotate session (pid " +
                                             std::to_string(::getpid()) +
                                             ") has this dataset open");
        EXPECT_EQ(e.holder(), ::getpid());
      }
      EXPECT_EQ(files(root), before);
      EXPECT_EQ(first->save(), 1u);  // the first session goes on as if nothing happened
      first.reset();
      Session again(root, second_options);  // the lock went with the first session
    }
  }
}

TEST(Session, ALockThatCannotBeCreatedIsAnError) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  testing::write_text(root / ".vmrd-annotate", "a file where the folder goes");
  SessionOptions o = no_autosave();
  o.journal = false;
  try {
    Session s(root, o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (root / ".vmrd-annotate").string() +
                                         ": cannot create the session lock: Not a "
                                         "directory");
  }
}

TEST(Session, ExportTensorsNeedsSavedData) {
  testing::TempDir dir;
  const fs::path root = copy_sample(dir);
  Session s(root, no_autosave());
  s.move(2, 1, 1);
  EXPECT_EQ(refusal([&] { s.export_tensors(dir / "t.h5", 32); }),
            "save first: 1 images have unsaved changes");
  s.save();
  s.export_tensors(dir / "t.h5", 32);
  TensorFile file(dir / "t.h5");
  EXPECT_EQ(file.size(), 8u);
  EXPECT_EQ(file.image_size(), 32);
  EXPECT_EQ(refusal([&] { s.export_tensors(dir / "t.h5", 32); }),
            "export: " + (dir / "t.h5").string() + ": exists (use --force to replace it)");
}

TEST(Session, OnChangeIsCalledForEveryChange) {
  testing::TempDir dir;
  Session s(copy_sample(dir), no_autosave());
  int calls = 0;
  s.on_change([&] { ++calls; });
  s.move(2, 1, 1);
  s.undo();
  s.next();
  s.save();
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(refusal([&] { s.move(99, 1, 1); }), "no object has index 99 in 00002");
  EXPECT_EQ(calls, 4);
}

}  // namespace
}  // namespace vmrd::annotator

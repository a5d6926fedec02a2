// `vmrd fix` and `vmrd copy` as a user runs them: nothing the files hold is lost (comments,
// processing instructions, the declaration, mixed content), symbolic links are written through
// or refused with nothing changed, every mode of fix lists the same repairs, and a UTF-16 file is
// named for what it is.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "apps/cli_data.hpp"
#include "program.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"

namespace vmrd {
namespace {

using testing::q;
using testing::vmrd;

namespace fs = std::filesystem;

using Result = testing::CommandResult;

using testing::kSample;

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// The sample's 00001.xml (canonical form), with a node of every kind the model keeps: before
// and after the root, among the annotation's children, inside <size>, <object>, <bndbox>, inside
// a known value, in <father>, and mixed content in an unknown element.
std::string with_every_node(std::string xml) {
  replace_once(xml, "<annotation>\n",
               "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE annotation>\n"
               "<!-- checked by hand -- twice -->\n<annotation>\n");
  replace_once(xml, "\t<filename>00001.jpg</filename>\n",
               "\t<filename>00001.jpg</filename>\n\t<!-- from camera 2 -->\n"
               "\t<note>check <b>me</b> later</note>\n");
  replace_once(xml, "\t\t<depth>3</depth>\n", "\t\t<depth>3</depth>\n\t\t<?unit px?>\n");
  replace_once(xml, "<name>pen</name>", "<name>pen<!-- or pencil --></name>");
  replace_once(xml, "\t\t\t<ymin>220</ymin>\n",
               "\t\t\t<ymin>220</ymin>\n\t\t\t<![CDATA[<measured> & rounded]]>\n");
  replace_once(xml, "<father><num>1</num></father>",
               "<father><num>1</num><!-- the notebook --></father>");
  replace_once(xml, "\t\t<index>3</index>\n", "\t\t<index>3</index>\n\t\tleft of the apple\n");
  return xml + "<!-- end -->\n<?done yes?>\n";
}

fs::path sample_copy(const testing::TempDir& dir, const std::string& name) {
  const fs::path root = dir / name;
  fs::copy(kSample, root, fs::copy_options::recursive);
  return root;
}

TEST(FixCopyCli, CopyOfACanonicalFileWithEveryNodeIsByteIdentical) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  const std::string xml = with_every_node(read_file(root / "Annotations/00001.xml"));
  testing::write_text(root / "Annotations/00001.xml", xml);
  testing::write_text(root / "Annotations/00002.xml",
                      "\xEF\xBB\xBF" + read_file(root / "Annotations/00002.xml"));
  const Result r = vmrd("copy " + q(root) + " -o " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& id : list_annotation_ids(root)) {
    EXPECT_EQ(read_file(annotation_path(dir / "out", id)), read_file(annotation_path(root, id)))
        << id;
  }
  // Nothing to repair, nothing to rewrite.
  const Result fix = vmrd("fix " + q(root) + " --in-place");
  EXPECT_EQ(fix.exit_code, 0) << fix.err;
  EXPECT_EQ(fix.out, "0 repairs in 0 files of 8 annotations, rewritten in place\n");
  EXPECT_EQ(read_file(root / "Annotations/00001.xml"), xml);
}

TEST(FixCopyCli, FixKeepsEveryNodeAndChangesOnlyTheRepairedElement) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  const std::string good = with_every_node(read_file(root / "Annotations/00001.xml"));
  std::string broken = good;  // one side of a relation missing
  replace_once(broken, "<children><num>3</num></children>", "<children></children>");
  testing::write_text(root / "Annotations/00001.xml", broken);

  Result r = vmrd("fix " + q(root) + " -o " + q(dir / "fixed"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "fixed/Annotations/00001.xml"), good);
  r = vmrd("fix " + q(root) + " --in-place");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "Annotations/00001.xml: object 1: [relation-one-sided] added 3 to <children>: 3 lists "
            "1 in <father>\n"
            "1 repair in 1 file of 8 annotations, rewritten in place\n");
  EXPECT_EQ(read_file(root / "Annotations/00001.xml"), good);
}

// The lines a run of fix prints, without its mode's words ("would be: ", the last line's end).
std::string repairs_listed(const Result& r) {
  std::string out = r.out;
  for (std::size_t at = 0; (at = out.find("would be: ", at)) != std::string::npos;) {
    out.erase(at, 10);
  }
  return out.substr(0, out.find(" annotations") + 12);
}

TEST(FixCopyCli, EveryModeOfFixListsTheSameRepairs) {
  // Issue 37: -o listed 29 changes where --in-place --dry-run listed 71, leaving out the files
  // that are only rewritten in canonical form. Here: two repairs, and two files that are only
  // not in canonical form.
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  std::string xml = read_file(root / "Annotations/00001.xml");
  replace_once(xml, "<xmax>380</xmax>", "<xmax>700</xmax>");
  replace_once(xml, "<children><num>3</num></children>", "<children></children>");
  testing::write_text(root / "Annotations/00001.xml", xml);
  std::string spaced = read_file(root / "Annotations/00003.xml");
  for (std::size_t at = 0; (at = spaced.find('\t', at)) != std::string::npos;) {
    spaced.replace(at, 1, "  ");
  }
  testing::write_text(root / "Annotations/00003.xml", spaced);
  std::string decimal = read_file(root / "Annotations/00005.xml");
  replace_once(decimal, "</xmin>", ".0</xmin>");
  testing::write_text(root / "Annotations/00005.xml", decimal);

  const std::string expected =
      "Annotations/00001.xml: object 1: [box-outside-image] box clamped to the 640x480 image: "
      "(120, 140, 700, 330) -> (120, 140, 640, 330)\n"
      "Annotations/00001.xml: object 1: [relation-one-sided] added 3 to <children>: 3 lists 1 in "
      "<father>\n"
      "Annotations/00003.xml: [canonical-form] rewritten in canonical form\n"
      "Annotations/00005.xml: [canonical-form] rewritten in canonical form\n"
      "4 repairs in 3 files of 8 annotations";
  const std::map<std::string, std::string> modes = {
      {"-o", "-o " + q(dir / "a")},
      {"-o --dry-run", "-o " + q(dir / "b") + " --dry-run"},
      {"--in-place --dry-run", "--in-place --dry-run"},
      {"--in-place", "--in-place"},  // last: it changes the data
  };
  for (const char* mode : {"-o", "-o --dry-run", "--in-place --dry-run", "--in-place"}) {
    const Result r = vmrd("fix " + q(root) + " " + modes.at(mode));
    ASSERT_EQ(r.exit_code, 0) << mode << ": " << r.err;
    EXPECT_EQ(repairs_listed(r), expected) << mode << "\n" << r.out;
  }
  EXPECT_EQ(read_file(dir / "a/Annotations/00003.xml"), read_file(root / "Annotations/00003.xml"));
}

TEST(FixCopyCli, FixInPlaceWritesThroughASymbolicLink) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  std::string xml = read_file(root / "Annotations/00001.xml");
  const std::string good = xml;
  replace_once(xml, "<children><num>3</num></children>", "<children></children>");
  testing::write_text(dir / "store/00001.xml", xml);
  fs::remove(root / "Annotations/00001.xml");
  fs::create_symlink("../../store/00001.xml", root / "Annotations/00001.xml");

  const Result r = vmrd("fix " + q(root) + " --in-place");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(root / "Annotations/00001.xml"));
  EXPECT_EQ(fs::read_symlink(root / "Annotations/00001.xml"), "../../store/00001.xml");
  EXPECT_EQ(read_file(dir / "store/00001.xml"), good);
  EXPECT_EQ(vmrd("validate " + q(root)).exit_code, 0);
}

TEST(FixCopyCli, FixInPlaceRefusesADanglingLinkAndChangesNothing) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  std::string xml = read_file(root / "Annotations/00001.xml");
  replace_once(xml, "<children><num>3</num></children>", "<children></children>");
  testing::write_text(root / "Annotations/00001.xml", xml);  // a repair waiting
  fs::create_symlink("../elsewhere/00009.xml", root / "Annotations/00009.xml");
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(root / "Annotations")) {
    before[e.path().filename().string()] = fs::is_symlink(e.path()) ? "link" : read_file(e.path());
  }

  const Result r = vmrd("fix " + q(root) + " --in-place");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  const std::string link = (root / "Annotations/00009.xml").string();
  EXPECT_EQ(r.err, link + ": cannot write: a symbolic link to a file that does not exist (" + link +
                       " -> ../elsewhere/00009.xml)\n");
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(root / "Annotations")) {
    after[e.path().filename().string()] = fs::is_symlink(e.path()) ? "link" : read_file(e.path());
  }
  EXPECT_EQ(after, before);
}

// A fixed copy is whole or nothing: an annotation that cannot be read (a folder of that name)
// after others were fixed stops the copy and leaves no half of it, and no temporary folder.
TEST(FixCopyCli, AFixedCopyThatFailsMidwayLeavesNothing) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  fs::remove(root / "Annotations/00005.xml");
  fs::create_directory(root / "Annotations/00005.xml");
  const Result r = vmrd("fix " + q(root) + " -o " + q(dir / "fixed"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, (root / "Annotations/00005.xml").string() + ": cannot read: is a directory\n");
  EXPECT_EQ(testing::names_in(dir.path()), std::vector<std::string>{"ds"});
}

TEST(FixCopyCli, AUtf16FileIsNamedForWhatItIs) {
  testing::TempDir dir;
  const fs::path root = sample_copy(dir, "ds");
  const std::string xml = read_file(root / "Annotations/00002.xml");
  std::string utf16 = "\xFF\xFE";
  for (char c : xml) {
    utf16 += c;
    utf16 += '\0';
  }
  testing::write_text(root / "Annotations/00002.xml", utf16);
  const std::string what =
      "Annotations/00002.xml:1:1: the file is UTF-16 little-endian (byte-order mark FF FE): vmrd "
      "reads UTF-8; convert it, e.g. iconv -f UTF-16 -t UTF-8";
  Result r = vmrd("validate " + q(root));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("Annotations/00002.xml:1:1: error: [xml-malformed] the file is UTF-16 "
                       "little-endian (byte-order mark FF FE): vmrd reads UTF-8; convert it, e.g. "
                       "iconv -f UTF-16 -t UTF-8\n"),
            std::string::npos)
      << r.out;
  r = vmrd("fix " + q(root) + " --in-place --dry-run");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Annotations/00002.xml: not fixed, it does not parse (" + what + ")"),
            std::string::npos)
      << r.out;
  r = vmrd("copy " + q(root) + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (root / "Annotations/00002.xml").string() +
                       ":1:1: the file is UTF-16 little-endian (byte-order mark FF FE): vmrd "
                       "reads UTF-8; convert it, e.g. iconv -f UTF-16 -t UTF-8\n");
}

}  // namespace
}  // namespace vmrd

// Training tensors: what export_tensors writes reads back through TensorFile to equal values.
#include "vmrd/tensors/tensors.hpp"

#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/random_annotation.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {
namespace {

namespace fs = std::filesystem;

// A random dataset with grasps and a plain-colour JPEG per image (colour from the id, so that
// images can be told apart after resizing).
std::vector<std::string> write_dataset(const fs::path& root, int count) {
  testing::RandomOptions options;
  options.min_objects = 0;
  options.max_objects = 6;
  const std::vector<std::string> ids = testing::write_random_dataset(root, count, 7, options);
  std::mt19937_64 rng(11);
  fs::create_directories(root / "JPEGImages");
  fs::create_directories(root / "Grasps");
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Annotation a = read_annotation(annotation_path(root, ids[k]));
    write_grasps(grasp_path(root, ids[k]), testing::random_grasps(rng, a), false);
    // BGR on disk: blue 200, green 10 * k, red 30.
    cv::Mat image(a.size.height, a.size.width, CV_8UC3,
                  cv::Scalar(200, static_cast<double>(10 * k % 250), 30));
    cv::imwrite(image_path(root, ids[k]).string(), image);
  }
  return ids;
}

TEST(Tensors, WrittenFileReadsBackToEqualValues) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  write_dataset(root, 12);
  const std::vector<std::string> ids = read_image_set(image_set_path(root, "trainval"));
  TensorExportOptions options;
  options.split = "trainval";
  options.size = 32;
  options.batch = 4;  // several flushes
  const fs::path out = dir / "t.h5";
  const TensorExportSummary summary = export_tensors(root, out, options);
  ASSERT_EQ(summary.images, ids.size());

  TensorFile file(out);
  ASSERT_EQ(file.size(), ids.size());
  EXPECT_EQ(file.image_size(), 32);
  EXPECT_EQ(file.split(), "trainval");
  const std::vector<std::string> classes = load_class_list(root);
  EXPECT_EQ(file.classes(), classes);
  std::size_t objects = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    SCOPED_TRACE(ids[k]);
    const TensorSample s = file.sample(k);
    const Annotation a = read_annotation(annotation_path(root, ids[k]));
    const std::vector<Grasp> grasps = read_grasps(grasp_path(root, ids[k]));
    EXPECT_EQ(s.id, ids[k]);
    EXPECT_EQ(s.width, a.size.width);
    EXPECT_EQ(s.height, a.size.height);
    ASSERT_EQ(s.image.rows, 32);
    ASSERT_EQ(s.image.cols, 32);
    ASSERT_EQ(s.image.type(), CV_8UC3);
    const cv::Vec3b pixel = s.image.at<cv::Vec3b>(16, 16);  // RGB
    EXPECT_NEAR(pixel[0], 30, 3);
    EXPECT_NEAR(pixel[2], 200, 3);
    ASSERT_EQ(s.objects(), a.objects.size());
    objects += s.objects();
    const double w = a.size.width, h = a.size.height;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const Object& o = a.objects[i];
      EXPECT_EQ(s.boxes[i][0], static_cast<float>((o.box.xmin - 1) / w));
      EXPECT_EQ(s.boxes[i][1], static_cast<float>((o.box.ymin - 1) / h));
      EXPECT_EQ(s.boxes[i][2], static_cast<float>(o.box.xmax / w));
      EXPECT_EQ(s.boxes[i][3], static_cast<float>(o.box.ymax / h));
      EXPECT_EQ(s.classes[i], class_position(classes, o.name));
      EXPECT_EQ(s.indices[i], o.index);
      EXPECT_EQ(s.difficult[i], o.difficult ? 1 : 0);
    }
    const RelationGraph g = build_relation_graph(a);
    for (std::size_t i = 0; i < g.size(); ++i) {
      for (std::size_t j = 0; j < g.size(); ++j) {
        EXPECT_EQ(s.relation(i, j), i == j ? 0 : static_cast<std::int8_t>(g.at(i, j)));
      }
    }
    ASSERT_EQ(s.grasps.size(), grasps.size());
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(s.grasps[i][2 * c], static_cast<float>(grasps[i].corners[c].x / w));
        EXPECT_EQ(s.grasps[i][2 * c + 1], static_cast<float>(grasps[i].corners[c].y / h));
      }
      EXPECT_EQ(s.grasp_indices[i], grasps[i].object_index);
      const int position = s.grasp_objects[i];
      if (position >= 0) {
        EXPECT_EQ(a.objects[position].index, grasps[i].object_index);
      }
    }
  }
  EXPECT_EQ(objects, summary.objects);

  // A batch holds the same samples as reading them one at a time.
  const TensorBatch batch = file.batch(2, 5);
  ASSERT_EQ(batch.samples.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const TensorSample one = file.sample(2 + k);
    const TensorSample& b = batch.samples[k];
    EXPECT_EQ(b.id, one.id);
    EXPECT_EQ(b.boxes, one.boxes);
    EXPECT_EQ(b.relations, one.relations);
    EXPECT_EQ(b.grasps, one.grasps);
    EXPECT_EQ(cv::norm(b.image, one.image, cv::NORM_INF), 0);
  }
  EXPECT_THROW(file.batch(ids.size() - 1, 2), std::out_of_range);
  EXPECT_TRUE(file.batch(ids.size(), 0).samples.empty());
}

TEST(Tensors, BorderBoxesGiveExactlyZeroAndOne) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  Annotation a;
  a.filename = "00001.jpg";
  a.size = {40, 30, 3};
  Object o;
  o.name = "box";
  o.box = {1, 1, 40, 30};
  o.index = 1;
  a.objects.push_back(o);
  fs::create_directories(root / "Annotations");
  write_annotation(annotation_path(root, "00001"), a);
  fs::create_directories(root / "JPEGImages");
  cv::imwrite(image_path(root, "00001").string(), cv::Mat(30, 40, CV_8UC3, cv::Scalar(0, 0, 0)));
  export_tensors(root, dir / "t.h5", {});
  const TensorSample s = TensorFile(dir / "t.h5").sample(0);
  ASSERT_EQ(s.boxes.size(), 1u);
  EXPECT_EQ(s.boxes[0], (std::array<float, 4>{0.f, 0.f, 1.f, 1.f}));
  EXPECT_EQ(s.classes[0], 0);
  EXPECT_EQ(s.relations, std::vector<std::int8_t>{0});
  EXPECT_EQ(s.image.rows, 300);
}

TEST(Tensors, CompressedFileReadsTheSame) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  write_dataset(root, 5);
  TensorExportOptions options;
  options.size = 16;
  export_tensors(root, dir / "plain.h5", options);
  options.compress = true;
  export_tensors(root, dir / "z.h5", options);
  TensorFile plain(dir / "plain.h5"), z(dir / "z.h5");
  ASSERT_EQ(plain.size(), 5u);
  ASSERT_EQ(z.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(z.sample(k).boxes, plain.sample(k).boxes);
    EXPECT_EQ(cv::norm(z.sample(k).image, plain.sample(k).image, cv::NORM_INF), 0);
  }
}

TEST(Tensors, RefusesToOverwriteUnlessForced) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  write_dataset(root, 2);
  testing::write_text(dir / "t.h5", "keep me");
  TensorExportOptions options;
  options.size = 8;
  try {
    export_tensors(root, dir / "t.h5", options);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "t.h5").string() + ": exists (use --force to replace it)");
  }
  EXPECT_EQ(read_file(dir / "t.h5"), "keep me");
  options.force = true;
  export_tensors(root, dir / "t.h5", options);
  EXPECT_EQ(TensorFile(dir / "t.h5").size(), 2u);
  // No temporary left behind.
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 1u);
}

TEST(Tensors, MissingImageIsAnErrorNamingItAndLeavesNoFile) {
  testing::TempDir dir;
  const fs::path root = dir / "ds";
  write_dataset(root, 3);
  fs::remove(image_path(root, "00002"));
  TensorExportOptions options;
  options.size = 8;
  try {
    export_tensors(root, dir / "t.h5", options);
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), image_path(root, "00002").string() +
                                         ": cannot read the image: No such file or directory");
  }
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 0u);
}

TEST(Tensors, ReaderRefusesFilesThatAreNotOurs) {
  testing::TempDir dir;
  testing::write_text(dir / "text.h5", "not hdf5");
  try {
    TensorFile f(dir / "text.h5");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "text.h5").string() + ": not a vmrd-tensors file (not HDF5)");
  }
  try {
    TensorFile f(dir / "missing.h5");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "missing.h5").string() + ": cannot open: No such file or directory");
  }
}

// A file we wrote, then edited: its format attribute removed or changed, or its version raised.
TEST(Tensors, ReaderRefusesOtherFormatsAndVersions) {
  testing::TempDir dir;
  write_dataset(dir / "ds", 2);
  const fs::path good = dir / "good.h5";
  export_tensors(dir / "ds", good, {});
  const auto edited = [&](const std::string& name, const auto& edit) {
    const fs::path path = dir / (name + ".h5");
    fs::copy_file(good, path);
    H5::H5File file(path.string(), H5F_ACC_RDWR);
    edit(file);
    file.close();
    return path;
  };
  const auto refusal = [](const fs::path& path) -> std::string {
    try {
      TensorFile f(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no exception";
  };
  const fs::path no_format = edited("no-format", [](H5::H5File& f) { f.removeAttr("format"); });
  EXPECT_EQ(refusal(no_format),
            no_format.string() + ": not a vmrd-tensors file: no format attribute");

  const fs::path other = edited("other", [](H5::H5File& f) {
    f.removeAttr("format");
    const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    f.createAttribute("format", type, H5::DataSpace(H5S_SCALAR)).write(type, std::string("coco"));
  });
  EXPECT_EQ(refusal(other), other.string() + ": not a vmrd-tensors file: format is \"coco\"");

  const fs::path no_version =
      edited("no-version", [](H5::H5File& f) { f.removeAttr("format_version"); });
  EXPECT_EQ(refusal(no_version),
            no_version.string() + ": not a vmrd-tensors file: no format_version attribute");

  const fs::path v2 = edited("v2", [](H5::H5File& f) {
    const std::int32_t version = 2;
    f.openAttribute("format_version").write(H5::PredType::NATIVE_INT32, &version);
  });
  EXPECT_EQ(refusal(v2), v2.string() +
                             ": vmrd-tensors format version 2 is not supported (this reader "
                             "reads version 1)");

  const fs::path no_boxes = edited("no-boxes", [](H5::H5File& f) { f.unlink("boxes"); });
  EXPECT_EQ(refusal(no_boxes), no_boxes.string() + ": not a vmrd-tensors file: no dataset boxes");

  // The original still reads.
  EXPECT_EQ(TensorFile(good).size(), 2u);
}

}  // namespace
}  // namespace vmrd

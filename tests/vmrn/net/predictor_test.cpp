// The predictor: a predictions file (docs/evaluation.md) for every image of a tensor file, boxes
// back in VMRD pixels, relations among confident detections, gt_relations by <index>.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sample_tensors.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/data_loader.hpp"
#include "vmrn/net/detection_output.hpp"
#include "vmrn/net/op2l.hpp"
#include "vmrn/net/predictor.hpp"

namespace vmrn {
namespace {

TEST(Predictor, PixelBoxesInvertTheTensorConvention) {
  const vmrd::Box whole = to_pixel_box({0.0f, 0.0f, 1.0f, 1.0f}, 640, 480);
  EXPECT_EQ(whole, (vmrd::Box{1, 1, 640, 480}));
  // A VMRD box 11..20 x 31..40 of a 100 x 50 image is stored as 10/100 .. 20/100, 30/50 .. 40/50.
  const vmrd::Box b = to_pixel_box({0.1f, 0.6f, 0.2f, 0.8f}, 100, 50);
  EXPECT_NEAR(b.xmin, 11, 1e-5);
  EXPECT_NEAR(b.ymin, 31, 1e-5);
  EXPECT_NEAR(b.xmax, 20, 1e-5);
  EXPECT_NEAR(b.ymax, 40, 1e-5);
  const vmrd::Box thin = to_pixel_box({0.5f, 0.5f, 0.5f, 0.5f}, 100, 50);  // under a pixel
  EXPECT_EQ(thin.xmax, thin.xmin);
  EXPECT_EQ(thin.ymax, thin.ymin);
}

TEST(Predictor, PredictsEveryImageInTheFileFormat) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  const vmrd::TensorFile file(dir / "t.h5");
  torch::manual_seed(0);
  NetConfig config = make_config("compact", static_cast<int>(file.classes().size()), 64);
  config.max_detections = 5;  // an untrained net passes 0.01 everywhere: keep the pairs few
  Vmrn net(config);
  PredictOptions options;
  options.batch_size = 3;
  options.relation_threshold = 0.02;  // an untrained net: let some detections through
  std::size_t calls = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(total, file.size());
    EXPECT_LE(done, total);
  };
  const Predictions p = predict(*net, file, options);
  EXPECT_EQ(calls, (file.size() + 2) / 3);
  EXPECT_EQ(p.relation_score_threshold, 0.02);
  ASSERT_EQ(p.images.size(), file.size());
  std::size_t relations = 0;
  for (std::size_t k = 0; k < file.size(); ++k) {
    const vmrd::TensorSample s = file.sample(k);
    const ImagePredictions& image = p.images[k];
    SCOPED_TRACE(image.id);
    EXPECT_EQ(image.id, s.id);
    EXPECT_LE(image.detections.size(), 5u);
    std::size_t confident = 0;
    for (std::size_t i = 0; i < image.detections.size(); ++i) {
      const Detection& d = image.detections[i];
      EXPECT_GE(d.score, 0.01);
      if (i > 0) {
        EXPECT_LE(d.score, image.detections[i - 1].score);  // best first
      }
      EXPECT_GE(d.box.xmin, 1);
      EXPECT_LE(d.box.xmax, s.width);
      EXPECT_LE(d.box.xmin, d.box.xmax);
      confident += d.score >= 0.02 ? 1 : 0;
    }
    ASSERT_EQ(image.relations.size(), confident * (confident - (confident > 0 ? 1 : 0)) / 2);
    relations += image.relations.size();
    for (const PairPrediction& r : image.relations) {
      EXPECT_LT(r.subject, r.object);
      EXPECT_GE(image.detections[static_cast<std::size_t>(r.object)].score, 0.02);
    }
    // Ground truth: every unordered pair, named by <index>, scores as relation_scores gives them.
    ASSERT_TRUE(image.gt_relations.has_value());
    const std::size_t n = s.objects();
    ASSERT_EQ(image.gt_relations->size(), n * (n - 1) / 2);
    if (n >= 2) {
      const PairPrediction& first = image.gt_relations->front();
      EXPECT_EQ(first.subject, s.indices[0]);
      EXPECT_EQ(first.object, s.indices[1]);
      const auto& scores = std::get<RelationScores>(first.value);
      EXPECT_NEAR(scores[0] + scores[1] + scores[2], 1.0, 1e-5);
    }
  }
  EXPECT_GT(relations, 0u);
  // The file reads back: the format's checks (boxes, positions, scores) all pass.
  EXPECT_EQ(parse_predictions(format_predictions(p), "p.json"), p);
  EXPECT_TRUE(net->is_training());  // the mode is given back

  Vmrn other(make_config("compact", static_cast<int>(file.classes().size()) + 1, 64));
  EXPECT_THROW(predict(*other, file), std::invalid_argument);
}

// Plain pictures go through the tensor file's conversion: the sample's JPEGs as pictures give the
// predictions of its tensor file, to the bit, but without gt_relations (no annotations). A PNG of
// another size is read too; a picture that cannot be read is named with why, and the others go
// on.
TEST(Predictor, PicturesArePredictedAsTheirTensorsAndFailuresAreNamed) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  const vmrd::TensorFile file(dir / "t.h5");
  torch::manual_seed(0);
  NetConfig config = make_config("compact", static_cast<int>(file.classes().size()), 64);
  config.max_detections = 5;
  Vmrn net(config);
  PredictOptions options;
  options.batch_size = 3;
  options.relation_threshold = 0.02;
  const Predictions from_tensors = predict(*net, file, options);

  const std::filesystem::path pictures = dir / "pictures";
  std::filesystem::create_directories(pictures);
  const std::filesystem::path sample = vmrd::testing::test_data_dir() / "sample" / "JPEGImages";
  for (std::size_t k = 0; k < file.size(); ++k)
    std::filesystem::copy_file(sample / (file.sample(k).id + ".jpg"),
                               pictures / (file.sample(k).id + ".JPG"));
  const cv::Mat first = cv::imread((sample / (file.sample(0).id + ".jpg")).string());
  cv::Mat small;
  cv::resize(first, small, cv::Size(123, 77));
  cv::imwrite((pictures / "small.png").string(), small);
  cv::imwrite((pictures / (file.sample(1).id + ".png")).string(), small);  // a second id
  vmrd::write_file_atomic(pictures / "broken.jpg", "not a picture");
  vmrd::write_file_atomic(pictures / "empty.png", "");
  cv::imwrite((pictures / "caf\xE9.png").string(), small);  // a name that is not UTF-8
  vmrd::write_file_atomic(pictures / "notes.txt", "not a picture's name");
  std::filesystem::create_directories(pictures / "sub.png");

  const std::vector<std::filesystem::path> files = picture_files(pictures);
  ASSERT_EQ(files.size(), file.size() + 5);  // not notes.txt, not the folder
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
  std::size_t calls = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(total, files.size());
    EXPECT_EQ(done, calls);
  };
  const PicturePredictions p = predict_pictures(*net, file.classes(), files, options);
  EXPECT_EQ(calls, files.size());
  ASSERT_EQ(p.predictions.images.size(), file.size() + 1);
  EXPECT_EQ(p.predictions.relation_score_threshold, 0.02);
  ASSERT_EQ(p.paths.size(), p.predictions.images.size());
  for (const ImagePredictions& image : from_tensors.images) {
    const auto it = std::find_if(p.predictions.images.begin(), p.predictions.images.end(),
                                 [&](const ImagePredictions& q) { return q.id == image.id; });
    ASSERT_NE(it, p.predictions.images.end()) << image.id;
    EXPECT_EQ(it->detections, image.detections) << image.id;
    EXPECT_EQ(it->relations, image.relations) << image.id;
    EXPECT_FALSE(it->gt_relations.has_value());
  }
  const auto small_it = std::find_if(p.predictions.images.begin(), p.predictions.images.end(),
                                     [](const ImagePredictions& q) { return q.id == "small"; });
  ASSERT_NE(small_it, p.predictions.images.end());
  for (const Detection& d : small_it->detections) {  // in the picture's own pixels
    EXPECT_GE(d.box.xmin, 1 - 1e-3);
    EXPECT_LE(d.box.xmax, 123 + 1e-3);
    EXPECT_LE(d.box.ymax, 77 + 1e-3);
  }
  ASSERT_EQ(p.failures.size(), 4u);
  EXPECT_EQ(p.failures[2].path.filename(), "caf\xE9.png");  // sorted by bytes
  EXPECT_EQ(p.failures[2].reason,
            "its name is not valid UTF-8, and a predictions file (JSON) cannot hold its id");
  EXPECT_EQ(p.failures[0].path.filename(), file.sample(1).id + ".png");
  EXPECT_EQ(p.failures[0].reason,
            "its id '" + file.sample(1).id + "' is that of " + file.sample(1).id + ".JPG");
  EXPECT_EQ(p.failures[1].path.filename(), "broken.jpg");
  EXPECT_EQ(p.failures[1].reason, "cannot decode it as a JPEG or PNG picture");
  EXPECT_EQ(p.failures[3].path.filename(), "empty.png");
  EXPECT_EQ(p.failures[3].reason, "an empty file");
  EXPECT_THROW(picture_files(pictures / "notes.txt"), std::runtime_error);
  calls = 0;  // refused before any picture is read
  EXPECT_THROW(predict_pictures(*net, {"one"}, files, options), std::invalid_argument);
  EXPECT_EQ(calls, 0u);
}

// predict with flip: the detections are those of the two passes averaged per default box (the
// flipped one mirrored back), and the relation scores the mean of the two passes', the boxes
// mirrored on the flipped map; both differ from the plain prediction's.
TEST(Predictor, FlipAveragesThePassesOfTheImageAndOfItsMirrorImage) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  const vmrd::TensorFile file(dir / "t.h5");
  torch::manual_seed(0);
  NetConfig config = make_config("compact", static_cast<int>(file.classes().size()), 64);
  config.max_detections = 6;
  Vmrn net(config);
  PredictOptions options;
  options.relation_threshold = 0.02;
  options.batch_size = 1;  // the images one at a time, as below
  const Predictions plain = predict(*net, file, options);
  options.flip = true;
  const Predictions flipped = predict(*net, file, options);
  ASSERT_EQ(flipped.images.size(), file.size());

  net->eval();
  torch::NoGradGuard no_grad;
  const vmrd::TensorSample s = file.sample(0);
  const at::Tensor image = make_batch({s}).images;
  const VmrnOutput out = net->forward(image), mirror = net->forward(image.flip({3}));
  const Detections d = select_detections(
      average_mirrored(decode_output(out.loc, out.conf, net->priors(), config),
                       decode_output(mirror.loc, mirror.conf, net->priors(), config),
                       mirror_permutation(net->priors())),
      config, config.score_threshold, config.max_detections)[0];
  const ImagePredictions& got = flipped.images[0];
  ASSERT_EQ(got.detections.size(), static_cast<std::size_t>(d.scores.size(0)));
  for (std::size_t i = 0; i < got.detections.size(); ++i) {
    const auto k = static_cast<std::int64_t>(i);
    EXPECT_FLOAT_EQ(static_cast<float>(got.detections[i].score), d.scores[k].item<float>());
    EXPECT_EQ(got.detections[i].label,
              file.classes()[static_cast<std::size_t>(d.labels[k].item<std::int64_t>())]);
    const vmrd::Box b = to_pixel_box({d.boxes[k][0].item<float>(), d.boxes[k][1].item<float>(),
                                      d.boxes[k][2].item<float>(), d.boxes[k][3].item<float>()},
                                     s.width, s.height);
    EXPECT_EQ(got.detections[i].box, b);
  }
  std::vector<float> gt;
  for (const auto& box : s.boxes) gt.insert(gt.end(), box.begin(), box.end());
  const at::Tensor gt_boxes = at::tensor(gt).view({-1, 4});
  ASSERT_GE(gt_boxes.size(0), 2);
  const at::Tensor expected = (net->relation_scores(out.shared(), {gt_boxes})[0] +
                               net->relation_scores(mirror.shared(), {mirror_boxes(gt_boxes)})[0]) /
                              2;
  ASSERT_TRUE(got.gt_relations.has_value());
  ASSERT_EQ(got.gt_relations->size(), static_cast<std::size_t>(expected.size(0)));
  for (std::size_t r = 0; r < got.gt_relations->size(); ++r) {
    const auto& scores = std::get<RelationScores>((*got.gt_relations)[r].value);
    for (std::int64_t c = 0; c < 3; ++c)
      EXPECT_NEAR(scores[static_cast<std::size_t>(c)],
                  expected[static_cast<std::int64_t>(r)][c].item<double>(), 1e-6);
  }
  EXPECT_NE(format_predictions(flipped), format_predictions(plain));
  EXPECT_NE(std::get<RelationScores>(got.gt_relations->front().value),
            std::get<RelationScores>(plain.images[0].gt_relations->front().value));
  EXPECT_EQ(parse_predictions(format_predictions(flipped), "p.json"), flipped);
}

// A network with the class head: predict writes the detections that rescore makes of detect's,
// scores and order, and relations among those of the rescored scores.
TEST(Predictor, ClassHeadRescoresTheDetections) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  const vmrd::TensorFile file(dir / "t.h5");
  torch::manual_seed(0);
  NetConfig config = make_config("compact", static_cast<int>(file.classes().size()), 64);
  config.max_detections = 6;
  config.class_head = true;
  Vmrn net(config);
  PredictOptions options;
  options.relation_threshold = 0.02;
  options.batch_size = 1;
  const Predictions got = predict(*net, file, options);
  net->eval();
  torch::NoGradGuard no_grad;
  const vmrd::TensorSample s = file.sample(0);
  const VmrnOutput out = net->forward(make_batch({s}).images);
  const Detections plain = net->detect(out)[0];
  const Detections d = net->rescore(out.maps, {}, {plain})[0];
  const ImagePredictions& image = got.images[0];
  ASSERT_EQ(image.detections.size(), static_cast<std::size_t>(d.scores.size(0)));
  std::size_t kept = 0;
  for (std::size_t i = 0; i < image.detections.size(); ++i) {
    const auto k = static_cast<std::int64_t>(i);
    EXPECT_FLOAT_EQ(static_cast<float>(image.detections[i].score), d.scores[k].item<float>());
    EXPECT_EQ(image.detections[i].label,
              file.classes()[static_cast<std::size_t>(d.labels[k].item<std::int64_t>())]);
    if (image.detections[i].score >= options.relation_threshold) ++kept;
  }
  EXPECT_FALSE(torch::allclose(d.scores, plain.scores));  // the second look changed them
  EXPECT_EQ(image.relations.size(), kept * (kept - 1) / 2);
}

// The tensor file's ground truth is the dataset's: the same objects, relations and boxes (to
// float32 rounding), so the dataset's own boxes as predictions score perfectly against it.
TEST(Predictor, GroundTruthOfATensorFileIsTheDatasets) {
  vmrd::testing::TempDir dir;
  const auto root = vmrd::testing::test_data_dir() / "sample";
  vmrd::testing::sample_tensors(dir);
  const vmrd::TensorFile file(dir / "t.h5");
  const vmrd::Dataset truth = ground_truth_of(file);
  const vmrd::Dataset original = vmrd::load_dataset(root);
  EXPECT_EQ(truth.classes, file.classes());
  ASSERT_EQ(truth.ids.size(), file.size());
  Predictions perfect;
  std::size_t objects = 0, relations = 0;
  for (std::size_t k = 0; k < truth.ids.size(); ++k) {
    SCOPED_TRACE(truth.ids[k]);
    const auto at = std::find(original.ids.begin(), original.ids.end(), truth.ids[k]);
    ASSERT_NE(at, original.ids.end());
    const vmrd::Annotation& a =
        original.annotations[static_cast<std::size_t>(at - original.ids.begin())];
    const vmrd::Annotation& t = truth.annotations[k];
    ASSERT_EQ(t.objects.size(), a.objects.size());
    ImagePredictions image;
    image.id = truth.ids[k];
    std::vector<PairPrediction> pairs;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const vmrd::Object& o = a.objects[i];
      const vmrd::Object& g = t.objects[i];
      EXPECT_EQ(g.name, o.name);
      EXPECT_EQ(g.index, o.index);
      EXPECT_EQ(g.difficult, o.difficult);
      EXPECT_NEAR(g.box.xmin, o.box.xmin, 1e-3);
      EXPECT_NEAR(g.box.ymin, o.box.ymin, 1e-3);
      EXPECT_NEAR(g.box.xmax, o.box.xmax, 1e-3);
      EXPECT_NEAR(g.box.ymax, o.box.ymax, 1e-3);
      auto parents = o.parents, children = o.children;
      std::sort(parents.begin(), parents.end());
      std::sort(children.begin(), children.end());
      auto got_parents = g.parents, got_children = g.children;
      std::sort(got_parents.begin(), got_parents.end());
      std::sort(got_children.begin(), got_children.end());
      EXPECT_EQ(got_parents, parents);
      EXPECT_EQ(got_children, children);
      relations += parents.size();
      image.detections.push_back({o.name, 1.0, o.box});
      for (std::size_t j = i + 1; j < a.objects.size(); ++j) {
        const vmrd::Object& p = a.objects[j];
        const auto has = [](const std::vector<int>& v, int x) {
          return std::find(v.begin(), v.end(), x) != v.end();
        };
        const vmrd::Relation r = has(o.children, p.index)  ? vmrd::Relation::parent
                                 : has(o.parents, p.index) ? vmrd::Relation::child
                                                           : vmrd::Relation::none;
        image.relations.push_back({static_cast<int>(i), static_cast<int>(j), r});
        pairs.push_back({o.index, p.index, r});
      }
    }
    image.gt_relations = pairs;
    objects += a.objects.size();
    perfect.images.push_back(std::move(image));
  }
  EXPECT_GT(objects, 10u);
  EXPECT_GT(relations, 3u);
  const Metrics m = evaluate(truth, perfect);
  ASSERT_TRUE(m.map.has_value());
  EXPECT_DOUBLE_EQ(*m.map, 1.0);
  EXPECT_DOUBLE_EQ(m.obj_recall, 1.0);
  EXPECT_DOUBLE_EQ(m.obj_precision, 1.0);
  EXPECT_DOUBLE_EQ(m.img_accuracy, 1.0);
  ASSERT_TRUE(m.rel_accuracy.has_value());
  EXPECT_DOUBLE_EQ(*m.rel_accuracy, 1.0);
}

// Validation during training: evaluate_on gives the metrics of every image of the file.
TEST(Predictor, EvaluateOnScoresEveryImage) {
  vmrd::testing::TempDir dir;
  vmrd::testing::sample_tensors(dir);
  const vmrd::TensorFile file(dir / "t.h5");
  torch::manual_seed(0);
  NetConfig config = make_config("compact", static_cast<int>(file.classes().size()), 64);
  config.max_detections = 5;
  Vmrn net(config);
  const Metrics m = evaluate_on(*net, file);
  EXPECT_EQ(m.images, file.size());
  ASSERT_TRUE(m.rel_accuracy.has_value());  // gt_relations on every image
  EXPECT_GT(m.rel_pairs, 0u);
  EXPECT_TRUE(net->is_training());
}

}  // namespace
}  // namespace vmrn

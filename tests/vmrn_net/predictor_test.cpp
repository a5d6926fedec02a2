// The predictor: a predictions file (docs/evaluation.md) for every image of a tensor file, boxes
// back in VMRD pixels, relations among confident detections, gt_relations by <index>.
#include <cmath>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "support/temp_dir.hpp"
#include "vmrd/tensors.hpp"
#include "vmrn/op2l.hpp"
#include "vmrn/predictor.hpp"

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
  vmrd::TensorExportOptions tensors;
  tensors.size = 64;
  vmrd::export_tensors(vmrd::testing::test_data_dir() / "sample", dir / "t.h5", tensors);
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

}  // namespace
}  // namespace vmrn

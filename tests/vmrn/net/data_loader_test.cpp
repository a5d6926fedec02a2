// The data loader over the bundled sample's training tensors: tensors equal the file's values,
// augmentation leaves relations and classes alone, seek() replays batches exactly, and prefetching
// changes nothing the caller sees.
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "sample_tensors.hpp"
#include "support/temp_dir.hpp"
#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/data_loader.hpp"

namespace vmrn {
namespace {

TEST(DataLoader, BatchesHoldTheFilesValues) {
  vmrd::testing::TempDir dir;
  const auto path = vmrd::testing::sample_tensors(dir);
  DataLoaderOptions options;
  options.batch_size = 3;
  options.shuffle = false;
  DataLoader loader(path, options);
  const vmrd::TensorFile file(path);
  EXPECT_EQ(loader.batches_per_epoch(), (file.size() + 2) / 3);
  const Batch batch = loader.next();
  ASSERT_EQ(batch.size(), 3u);
  EXPECT_EQ(batch.images.sizes(), (std::vector<std::int64_t>{3, 3, 64, 64}));
  for (std::size_t k = 0; k < 3; ++k) {
    const vmrd::TensorSample s = file.sample(k);
    EXPECT_EQ(batch.ids[k], s.id);
    EXPECT_EQ(batch.indices[k], k);
    const auto n = static_cast<std::int64_t>(s.objects());
    ASSERT_EQ(batch.boxes[k].sizes(), (std::vector<std::int64_t>{n, 4}));
    for (std::int64_t i = 0; i < n; ++i) {
      EXPECT_EQ(batch.classes[k][i].item<std::int64_t>(), s.classes[static_cast<std::size_t>(i)]);
      EXPECT_EQ(batch.boxes[k][i][2].item<float>(), s.boxes[static_cast<std::size_t>(i)][2]);
      for (std::int64_t j = 0; j < n; ++j)
        EXPECT_EQ(batch.relations[k][i][j].item<std::int64_t>(),
                  s.relation(static_cast<std::size_t>(i), static_cast<std::size_t>(j)));
    }
    // Pixel (row 5, column 7), green channel: (value / 255 - mean) / std.
    const double green = s.image.at<cv::Vec3b>(5, 7)[1];
    EXPECT_NEAR(batch.images[k][1][5][7].item<double>(),
                (green / 255 - kImageMean[1]) / kImageStd[1], 1e-5);
  }
  // The last batch of the epoch is smaller, then the next epoch starts.
  Batch last;
  for (std::size_t b = 1; b < loader.batches_per_epoch(); ++b) last = loader.next();
  EXPECT_EQ(last.size(), file.size() - 3 * (loader.batches_per_epoch() - 1));
  loader.next();
  EXPECT_EQ(loader.epoch(), 1u);
}

TEST(DataLoader, AugmentationKeepsRelationsClassesAndObjects) {
  vmrd::testing::TempDir dir;
  const auto path = vmrd::testing::sample_tensors(dir);
  DataLoaderOptions plain;
  plain.batch_size = 4;
  plain.seed = 3;
  DataLoaderOptions augmented = plain;
  augmented.augment = true;
  DataLoader a(path, plain), b(path, augmented);
  int moved = 0;
  for (int k = 0; k < 4; ++k) {
    const Batch x = a.next(), y = b.next();
    EXPECT_EQ(x.ids, y.ids);  // the same order: shuffling does not depend on augmentation
    EXPECT_EQ(y.images.sizes(), x.images.sizes());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_TRUE(torch::equal(x.relations[i], y.relations[i]));
      EXPECT_TRUE(torch::equal(x.classes[i], y.classes[i]));
      ASSERT_EQ(x.boxes[i].sizes(), y.boxes[i].sizes());
      if (!torch::allclose(x.boxes[i], y.boxes[i])) ++moved;
    }
  }
  EXPECT_GT(moved, 0);
}

// Augmented batches of 2 from seed 8: what the seek and prefetch tests replay.
DataLoaderOptions augmented_pairs() {
  DataLoaderOptions o;
  o.batch_size = 2;
  o.augment = true;
  o.seed = 8;
  return o;
}

void expect_same_batch(const Batch& got, const Batch& want) {
  EXPECT_EQ(got.ids, want.ids);
  EXPECT_EQ(got.indices, want.indices);
  EXPECT_TRUE(torch::equal(got.images, want.images));
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_TRUE(torch::equal(got.boxes[i], want.boxes[i]));
    EXPECT_TRUE(torch::equal(got.classes[i], want.classes[i]));
    EXPECT_TRUE(torch::equal(got.relations[i], want.relations[i]));
  }
}

TEST(DataLoader, SeekReplaysTheSameBatches) {
  vmrd::testing::TempDir dir;
  const auto path = vmrd::testing::sample_tensors(dir);
  DataLoaderOptions options = augmented_pairs();
  DataLoader first(path, options);
  std::vector<Batch> seen;
  for (int k = 0; k < 6; ++k) seen.push_back(first.next());  // crosses into epoch 1
  DataLoader again(path, options);
  again.seek(1, 1);
  const Batch replay = again.next();
  expect_same_batch(replay, seen[static_cast<std::size_t>(first.batches_per_epoch()) + 1]);
  EXPECT_NE(first.epoch_order(0), first.epoch_order(1));
}

TEST(DataLoader, PrefetchingGivesTheSameBatchesEpochsAndPositions) {
  vmrd::testing::TempDir dir;
  const auto path = vmrd::testing::sample_tensors(dir);
  DataLoaderOptions options = augmented_pairs();
  DataLoader plain(path, options);
  options.prefetch = true;
  DataLoader ahead(path, options);
  ASSERT_GE(plain.batches_per_epoch(), 2u);
  // Across two epoch ends: the positions are those of the batches given, not of the one loading.
  const std::size_t steps = 2 * plain.batches_per_epoch() + 1;
  for (std::size_t k = 0; k < steps; ++k) {
    const Batch want = plain.next();
    const Batch got = ahead.next();
    SCOPED_TRACE("batch " + std::to_string(k));
    expect_same_batch(got, want);
    EXPECT_EQ(ahead.epoch(), plain.epoch());
    EXPECT_EQ(ahead.position(), plain.position());
  }
  EXPECT_EQ(ahead.epoch(), 2u);
  EXPECT_EQ(ahead.position(), 1u);
  // A seek drops the batch loading meanwhile; the end of an epoch replays as after a checkpoint.
  for (const auto& [epoch, position] : std::vector<std::pair<std::size_t, std::size_t>>{
           {1, 1}, {0, plain.batches_per_epoch()}, {0, 0}}) {
    plain.seek(epoch, position);
    ahead.seek(epoch, position);
    EXPECT_EQ(ahead.epoch(), epoch);
    EXPECT_EQ(ahead.position(), position);
    for (int k = 0; k < 2; ++k) {
      SCOPED_TRACE("after seek(" + std::to_string(epoch) + ", " + std::to_string(position) + ")");
      expect_same_batch(ahead.next(), plain.next());
      EXPECT_EQ(ahead.epoch(), plain.epoch());
      EXPECT_EQ(ahead.position(), plain.position());
    }
  }
}

}  // namespace
}  // namespace vmrn

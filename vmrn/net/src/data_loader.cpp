#include "vmrn/net/data_loader.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <torch/torch.h>
#include <opencv2/imgproc.hpp>

namespace vmrn {

namespace {

// The objects of a sample with a known class, and their boxes.
std::vector<std::size_t> known_objects(const vmrd::TensorSample& s) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < s.objects(); ++i)
    if (s.classes[i] >= 0) keep.push_back(i);
  return keep;
}

}  // namespace

Batch make_batch(const std::vector<vmrd::TensorSample>& samples) {
  Batch batch;
  std::vector<at::Tensor> images;
  const at::Tensor mean =
      at::tensor(std::vector<float>(kImageMean, kImageMean + 3)).view({3, 1, 1});
  const at::Tensor std = at::tensor(std::vector<float>(kImageStd, kImageStd + 3)).view({3, 1, 1});
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const vmrd::TensorSample& s = samples[k];
    if (s.image.type() != CV_8UC3 || !s.image.isContinuous())
      throw std::invalid_argument("make_batch: images must be continuous 8-bit RGB");
    const at::Tensor hwc = at::from_blob(s.image.data, {s.image.rows, s.image.cols, 3}, at::kByte);
    images.push_back((hwc.permute({2, 0, 1}).to(at::kFloat) / 255 - mean) / std);

    const std::vector<std::size_t> keep = known_objects(s);
    const auto n = static_cast<std::int64_t>(keep.size());
    std::vector<float> b;
    std::vector<std::int64_t> c, r;
    for (std::size_t i : keep) {
      const auto& box = s.boxes[i];
      b.insert(b.end(), box.begin(), box.end());
      c.push_back(s.classes[i]);
      for (std::size_t j : keep) r.push_back(s.relation(i, j));
    }
    batch.boxes.push_back(at::tensor(b, at::kFloat).view({n, 4}));
    batch.classes.push_back(at::tensor(c, at::kLong));
    batch.relations.push_back(at::tensor(r, at::kLong).view({n, n}));
    batch.ids.push_back(s.id);
  }
  batch.images = at::stack(images);
  return batch;
}

DataLoader::DataLoader(const std::filesystem::path& file, DataLoaderOptions options)
    : file_(file), options_(std::move(options)) {
  if (options_.batch_size == 0) throw std::invalid_argument("DataLoader: batch size 0");
  order_ = epoch_order(0);
}

std::size_t DataLoader::batches_per_epoch() const {
  return (size() + options_.batch_size - 1) / options_.batch_size;
}

std::vector<std::size_t> DataLoader::epoch_order(std::size_t epoch) const {
  std::vector<std::size_t> order(size());
  std::iota(order.begin(), order.end(), 0);
  if (options_.shuffle) {
    std::mt19937_64 rng(options_.seed * 1000003 + epoch);
    std::shuffle(order.begin(), order.end(), rng);
  }
  return order;
}

DataLoader::~DataLoader() {
  wait_pending();
}

void DataLoader::wait_pending() {
  if (!pending_.valid()) return;
  pending_.wait();
  pending_ = {};  // its batch, or its exception, is dropped
}

void DataLoader::seek(std::size_t epoch, std::size_t position) {
  wait_pending();
  epoch_ = cursor_epoch_ = epoch;
  position_ = cursor_position_ = position;
  order_ = epoch_order(epoch);
}

Batch DataLoader::next() {
  if (size() == 0) throw std::runtime_error("DataLoader: the tensor file has no images");
  Batch batch;
  if (pending_.valid()) {
    std::future<Batch> ready = std::move(pending_);
    batch = ready.get();  // rethrows what the thread threw
  } else {
    batch = load();
  }
  epoch_ = cursor_epoch_;
  position_ = cursor_position_;
  if (options_.prefetch) pending_ = std::async(std::launch::async, [this] { return load(); });
  return batch;
}

Batch DataLoader::load() {
  if (cursor_position_ >= batches_per_epoch()) {
    ++cursor_epoch_;
    cursor_position_ = 0;
    order_ = epoch_order(cursor_epoch_);
  }
  const std::size_t first = cursor_position_ * options_.batch_size;
  const std::size_t last = std::min(first + options_.batch_size, size());
  std::vector<vmrd::TensorSample> samples;
  std::vector<std::size_t> indices;
  for (std::size_t k = first; k < last; ++k) {
    const std::size_t index = order_[k];
    vmrd::TensorSample s = file_.sample(index);
    if (options_.augment) {
      std::mt19937_64 rng((options_.seed * 1000003 + cursor_epoch_) * 1000033 + index);
      NormalisedBoxes b = s.boxes;
      cv::Mat image = s.image.clone();
      augment(image, b, options_.augmentation, rng);
      cv::resize(image, s.image, s.image.size(), 0, 0, cv::INTER_LINEAR);
      s.boxes = b;
    }
    indices.push_back(index);
    samples.push_back(std::move(s));
  }
  ++cursor_position_;
  Batch batch = make_batch(samples);
  batch.indices = indices;
  return batch;
}

}  // namespace vmrn

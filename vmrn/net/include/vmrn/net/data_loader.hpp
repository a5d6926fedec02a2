// Batches of training tensors (docs/tensors.md) as libtorch tensors, with optional augmentation.
//
// Objects whose class is not in the file's class list (class -1) are left out, with their rows
// and columns of the relation matrix. With augmentation each image goes through vmrn::augment
// and is resized back to the file's image size (cv::INTER_LINEAR); boxes follow exactly, the
// relation matrix is unchanged. Everything random comes from the seed, the epoch and the image's
// position in the file, so a loader moved to (epoch, position) with seek() gives the batches it
// gave the first time.
//
// With `prefetch`, next() hands over the batch a thread has loaded meanwhile and starts loading
// the one after, so that reading and augmenting overlap the caller's work. The batches, epoch()
// and position() are the same as without it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <future>
#include <random>
#include <vector>

#include "vmrd/tensors/tensors.hpp"
#include "vmrn/net/augment.hpp"
#include "vmrn/net/batch.hpp"

namespace vmrn {

struct DataLoaderOptions {
  std::size_t batch_size = 8;
  bool shuffle = true;   // a new order each epoch
  bool augment = false;  // apply `augmentation` to each image
  AugmentOptions augmentation;
  std::uint64_t seed = 0;
  bool prefetch = false;  // load the next batch in a thread while the caller uses this one
};

// Tensors of samples (their images all of one size, continuous 8-bit RGB): what the loader does
// after reading and augmenting. Throws std::invalid_argument for another image type.
Batch make_batch(const std::vector<vmrd::TensorSample>& samples);

class DataLoader {
 public:
  // Opens the tensor file (throws as vmrd::TensorFile::open does). Throws
  // std::invalid_argument for a batch size of 0.
  DataLoader(const std::filesystem::path& file, DataLoaderOptions options);
  // The loading thread holds `this`: a loader is neither copied nor moved. The destructor waits
  // for a batch still loading.
  DataLoader(const DataLoader&) = delete;
  DataLoader& operator=(const DataLoader&) = delete;
  ~DataLoader();

  const vmrd::TensorFile& file() const { return file_; }
  std::size_t size() const { return file_.size(); }  // images
  std::size_t batches_per_epoch() const;             // the last batch may be smaller
  std::size_t epoch() const { return epoch_; }
  std::size_t position() const { return position_; }  // batches of this epoch given so far

  // The next batch; after the last batch of an epoch the next epoch starts.
  Batch next();
  // Continue from batch `position` of epoch `epoch` (as after a checkpoint). A batch being
  // prefetched is waited for and dropped.
  void seek(std::size_t epoch, std::size_t position);

  // The images of `epoch` in the order the loader reads them.
  std::vector<std::size_t> epoch_order(std::size_t epoch) const;

 private:
  vmrd::TensorFile file_;
  DataLoaderOptions options_;
  // Reads the batch at the cursor and moves the cursor on.
  Batch load();
  void wait_pending();

  // What the caller has been given: the batches of epoch_ up to position_.
  std::size_t epoch_ = 0, position_ = 0;
  // The cursor of load(): ahead of (epoch_, position_) by one batch while one is prefetched.
  std::size_t cursor_epoch_ = 0, cursor_position_ = 0;
  std::vector<std::size_t> order_;  // of cursor_epoch_
  std::future<Batch> pending_;
};

}  // namespace vmrn

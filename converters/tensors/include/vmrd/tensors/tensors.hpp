// Training tensors: a VMRD split as one HDF5 file (format "vmrd-tensors", version 1) that the
// network trainer reads, and that Python frameworks can read with h5py. docs/tensors.md gives
// the schema.
//
// Conventions:
// - Images are RGB (OpenCV decodes BGR; the channels are swapped), uint8, resized to
//   size x size x 3 with cv::INTER_AREA (cv::INTER_LINEAR when enlarging), stored one image a
//   chunk.
// - Boxes are normalised by the decoded image's width and height, from VMRD's 1-based inclusive
//   pixels to [0, 1] edges: x0 = (xmin - 1) / width, y0 = (ymin - 1) / height,
//   x1 = xmax / width, y1 = ymax / height. A box touching the borders gives exactly 0 and 1.
//   Values are not clamped.
// - Grasp corners (plain pixel coordinates) are divided by width and height.
// - The relation matrix of an image with n objects is n x n, row-major, int8:
//   0 on the diagonal, else vmrd::Relation (1 parent, 2 child, 3 none), from
//   vmrd::build_relation_graph.
// - Per-object, per-relation and per-grasp data are flat arrays; image i owns the entries
//   [offsets[i], offsets[i + 1]) of the matching offsets array (int64, images + 1 entries).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace vmrd {

inline constexpr const char* kTensorFormat = "vmrd-tensors";
inline constexpr int kTensorFormatVersion = 1;

struct TensorExportOptions {
  std::string split;      // ImageSets/Main/<split>.txt, in its order; empty: every annotation
  int size = 300;         // images are resized to size x size
  bool compress = false;  // deflate level 4 with shuffle on every chunk
  bool force = false;     // replace an existing output file
  // Images gathered before their per-object data is written (their pixels are written one image
  // at a time); bounds the memory besides HDF5's chunk caches.
  std::size_t batch = 64;
  // Called now and then with (images written, images to write), and once at the end.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct TensorExportSummary {
  std::size_t images = 0, objects = 0, relations = 0, grasps = 0;
};

// Writes the tensors of ROOT (one split, or all) to `output`, streaming: annotations, grasps and
// images are read one image at a time, so memory does not grow with the number of images. The
// file is written to a temporary file in the same folder and renamed over `output` at the end.
// Throws std::runtime_error when `output` exists and `force` is off, vmrd::ParseError for an
// annotation, grasp file or image that cannot be read (naming it), std::runtime_error naming
// `output` when it cannot be written, std::invalid_argument for a size outside 1..4096.
TensorExportSummary export_tensors(const std::filesystem::path& root,
                                   const std::filesystem::path& output,
                                   const TensorExportOptions& options = {});

// A decoded picture (8-bit BGR, as cv::imread gives it) as the tensor file stores images: resized
// to size x size (cv::INTER_AREA when both sides shrink, else cv::INTER_LINEAR), RGB, continuous.
// The one home of that conversion: export_tensors uses it, and so do the predictions on plain
// pictures (vmrn predict --images). Throws std::invalid_argument for another picture type or a
// size below 1.
cv::Mat tensor_image(const cv::Mat& bgr, int size);

// One image of a tensor file.
struct TensorSample {
  std::string id;
  int width = 0, height = 0;                 // of the original image, in pixels
  cv::Mat image;                             // size x size, CV_8UC3, RGB
  std::vector<std::array<float, 4>> boxes;   // x0, y0, x1, y1 normalised (see above)
  std::vector<std::int32_t> classes;         // position in the class list, -1 when not in it
  std::vector<std::int32_t> indices;         // node index (<index>) of each object
  std::vector<std::uint8_t> difficult;       // 0 or 1
  std::vector<std::int8_t> relations;        // n x n, row-major
  std::vector<std::array<float, 8>> grasps;  // x1 y1 ... x4 y4, normalised
  std::vector<std::int32_t> grasp_objects;   // position of the grasp's object, -1 when none
  std::vector<std::int32_t> grasp_indices;   // the grasp's <index> as written

  std::size_t objects() const { return indices.size(); }
  // The relation of objects i and j (positions), as in the matrix.
  std::int8_t relation(std::size_t i, std::size_t j) const { return relations[i * objects() + j]; }
};

// Consecutive images, read together.
struct TensorBatch {
  std::size_t first = 0;
  std::vector<TensorSample> samples;
};

// Reads a tensor file without loading it: each call reads only the parts of the datasets it needs
// (hyperslabs). Not thread-safe; open one TensorFile per thread.
class TensorFile {
 public:
  TensorFile();
  explicit TensorFile(const std::filesystem::path& path);
  ~TensorFile();
  TensorFile(TensorFile&&) noexcept;
  TensorFile& operator=(TensorFile&&) noexcept;

  // Opens a file for reading. Throws std::runtime_error naming the file when it cannot be opened,
  // is not a vmrd-tensors file (no or other `format` attribute) or has another format version.
  void open(const std::filesystem::path& path);
  bool is_open() const { return impl_ != nullptr; }

  std::size_t size() const;                         // number of images
  int image_size() const;                           // images are image_size() x image_size()
  const std::vector<std::string>& classes() const;  // the class list
  const std::string& split() const;                 // the split exported ("" for all)

  // Throws std::out_of_range when the images asked for are not all in the file.
  TensorSample sample(std::size_t i) const;
  TensorBatch batch(std::size_t first, std::size_t count) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmrd

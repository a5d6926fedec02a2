#include "vmrn/net/predictor.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include <torch/torch.h>

#include "vmrd/utf8.hpp"
#include "vmrn/net/data_loader.hpp"

namespace vmrn {

vmrd::Box to_pixel_box(const std::array<float, 4>& b, int width, int height) {
  vmrd::Box box;
  box.xmin = double{b[0]} * width + 1;
  box.ymin = double{b[1]} * height + 1;
  box.xmax = std::max(double{b[2]} * width, box.xmin);
  box.ymax = std::max(double{b[3]} * height, box.ymin);
  return box;
}

namespace {

// Unordered-pair scores of `boxes` [n, 4] on image `b` of `shared` as PairPredictions, subject and
// object named by `names` (positions or <index> values). With `flipped` (the shared map of the
// images flipped left to right) defined, the scores are the mean of both passes', the boxes
// mirrored for the second.
std::vector<PairPrediction> pairs_of(VmrnImpl& net, const at::Tensor& shared,
                                     const at::Tensor& flipped, std::int64_t b,
                                     const at::Tensor& boxes, const std::vector<int>& names) {
  std::vector<PairPrediction> out;
  const auto n = static_cast<std::int64_t>(names.size());
  if (n < 2) return out;
  const at::Tensor scores =
      (flipped.defined()
           ? net.relation_scores(shared.narrow(0, b, 1), flipped.narrow(0, b, 1), {boxes})
           : net.relation_scores(shared.narrow(0, b, 1), {boxes}))[0]
          .to(at::kCPU, at::kDouble)
          .contiguous();
  const double* s = scores.data_ptr<double>();
  std::int64_t row = 0;
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = i + 1; j < n; ++j, ++row)
      out.push_back({names[static_cast<std::size_t>(i)], names[static_cast<std::size_t>(j)],
                     RelationScores{s[3 * row], s[3 * row + 1], s[3 * row + 2]}});
  return out;
}

}  // namespace

std::vector<ImagePredictions> predict_samples(VmrnImpl& net,
                                              const std::vector<vmrd::TensorSample>& samples,
                                              const std::vector<std::string>& classes,
                                              const PredictOptions& options, bool ground_truth) {
  if (static_cast<int>(classes.size()) != net.config().num_classes)
    throw std::invalid_argument("predict: " + std::to_string(classes.size()) +
                                " class names, the network has " +
                                std::to_string(net.config().num_classes) + " classes");
  std::vector<ImagePredictions> predictions;
  if (samples.empty()) return predictions;
  const bool was_training = net.is_training();
  net.eval();
  torch::NoGradGuard no_grad;
  const auto device = net.priors().device();
  const at::Tensor images = make_batch(samples).images.to(device);
  const VmrnOutput out = net.forward(images);
  const VmrnOutput flipped = options.flip ? net.forward(images.flip({3})) : VmrnOutput{};
  const at::Tensor flipped_shared = options.flip ? flipped.shared() : at::Tensor();
  const std::vector<Detections> detections = net.rescore(
      out.maps, flipped.maps, options.flip ? net.detect(out, flipped) : net.detect(out));
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const vmrd::TensorSample& s = samples[k];
    const auto b = static_cast<std::int64_t>(k);
    ImagePredictions image;
    image.id = s.id;
    const Detections& d = detections[k];
    const at::Tensor boxes = d.boxes.to(at::kCPU, at::kFloat).contiguous();
    const float* bp = boxes.data_ptr<float>();
    std::vector<int> kept;
    for (std::int64_t i = 0; i < d.scores.size(0); ++i) {
      Detection det;
      det.label = classes[static_cast<std::size_t>(d.labels[i].item<std::int64_t>())];
      det.score = d.scores[i].item<double>();
      det.box =
          to_pixel_box({bp[4 * i], bp[4 * i + 1], bp[4 * i + 2], bp[4 * i + 3]}, s.width, s.height);
      if (det.score >= options.relation_threshold) kept.push_back(static_cast<int>(i));
      image.detections.push_back(std::move(det));
    }
    const at::Tensor kept_boxes =
        d.boxes
            .index_select(
                0, at::tensor(std::vector<std::int64_t>(kept.begin(), kept.end()), at::kLong))
            .to(device);
    image.relations = pairs_of(net, out.shared(), flipped_shared, b, kept_boxes, kept);
    if (ground_truth) {
      std::vector<float> gt;
      for (const auto& box : s.boxes) gt.insert(gt.end(), box.begin(), box.end());
      const at::Tensor gt_boxes =
          at::tensor(gt, at::kFloat).view({static_cast<std::int64_t>(s.objects()), 4}).to(device);
      image.gt_relations = pairs_of(net, out.shared(), flipped_shared, b, gt_boxes, s.indices);
    }
    predictions.push_back(std::move(image));
  }
  if (was_training) net.train();
  return predictions;
}

Predictions predict(VmrnImpl& net, const vmrd::TensorFile& file, const PredictOptions& options) {
  if (static_cast<int>(file.classes().size()) != net.config().num_classes)
    throw std::invalid_argument("predict: the tensor file has " +
                                std::to_string(file.classes().size()) + " classes, the network " +
                                std::to_string(net.config().num_classes));
  if (options.batch_size == 0) throw std::invalid_argument("predict: batch size 0");
  Predictions predictions;
  predictions.relation_score_threshold = options.relation_threshold;
  for (std::size_t first = 0; first < file.size(); first += options.batch_size) {
    const vmrd::TensorBatch batch =
        file.batch(first, std::min(options.batch_size, file.size() - first));
    for (ImagePredictions& image :
         predict_samples(net, batch.samples, file.classes(), options, /*ground_truth=*/true))
      predictions.images.push_back(std::move(image));
    if (options.progress) options.progress(first + batch.samples.size(), file.size());
  }
  return predictions;
}

std::vector<std::filesystem::path> picture_files(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw std::runtime_error(folder.string() + ": not a folder");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file(ec)) continue;
    std::string ext = entry.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".jpg" || ext == ".jpeg" || ext == ".png") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

// The picture at `path` decoded (8-bit BGR), or empty with `why` set.
cv::Mat read_picture(const std::filesystem::path& path, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::string("cannot open it: ") + std::strerror(errno);
    return {};
  }
  in.seekg(0, std::ios::end);
  if (in.tellg() == 0) {
    why = "an empty file";
    return {};
  }
  cv::Mat bgr;
  try {
    bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    why = "cannot decode it: " + e.msg;
    return {};
  }
  if (bgr.empty()) why = "cannot decode it as a JPEG or PNG picture";
  return bgr;
}

}  // namespace

PicturePredictions predict_pictures(VmrnImpl& net, const std::vector<std::string>& classes,
                                    const std::vector<std::filesystem::path>& pictures,
                                    const PredictOptions& options) {
  if (options.batch_size == 0) throw std::invalid_argument("predict: batch size 0");
  if (static_cast<int>(classes.size()) != net.config().num_classes)
    throw std::invalid_argument("predict: " + std::to_string(classes.size()) +
                                " class names, the network has " +
                                std::to_string(net.config().num_classes) + " classes");
  PicturePredictions result;
  result.predictions.relation_score_threshold = options.relation_threshold;
  std::map<std::string, std::filesystem::path> ids;
  const int size = net.config().image_size;
  std::size_t done = 0;
  std::vector<vmrd::TensorSample> batch;
  std::vector<std::filesystem::path> batch_paths;
  const auto flush = [&] {
    for (ImagePredictions& image : predict_samples(net, batch, classes, options, false))
      result.predictions.images.push_back(std::move(image));
    result.paths.insert(result.paths.end(), batch_paths.begin(), batch_paths.end());
    batch.clear();
    batch_paths.clear();
  };
  for (const std::filesystem::path& path : pictures) {
    const std::string id = path.stem().string();
    std::string why;
    cv::Mat bgr;
    if (!vmrd::is_valid_utf8(id)) {
      why = "its name is not valid UTF-8, and a predictions file (JSON) cannot hold its id";
    } else if (const auto it = ids.find(id); it != ids.end()) {
      why = "its id '" + id + "' is that of " + it->second.filename().string();
    } else {
      bgr = read_picture(path, why);
    }
    if (bgr.empty()) {
      result.failures.push_back({path, why});
    } else {
      ids.emplace(id, path);
      vmrd::TensorSample s;
      s.id = id;
      s.width = bgr.cols;
      s.height = bgr.rows;
      s.image = vmrd::tensor_image(bgr, size);
      batch.push_back(std::move(s));
      batch_paths.push_back(path);
      if (batch.size() == options.batch_size) flush();
    }
    ++done;
    if (options.progress) options.progress(done, pictures.size());
  }
  flush();
  return result;
}

vmrd::Dataset ground_truth_of(const vmrd::TensorFile& file) {
  vmrd::Dataset ds;
  ds.classes = file.classes();
  ds.has_class_file = true;
  for (std::size_t first = 0; first < file.size(); first += 64) {
    const vmrd::TensorBatch batch =
        file.batch(first, std::min<std::size_t>(64, file.size() - first));
    for (const vmrd::TensorSample& s : batch.samples) {
      vmrd::Annotation a;
      a.filename = s.id + ".jpg";
      a.size = {s.width, s.height, 3};
      const std::size_t n = s.objects();
      for (std::size_t i = 0; i < n; ++i) {
        if (s.classes[i] < 0) continue;
        vmrd::Object o;
        o.name = ds.classes[static_cast<std::size_t>(s.classes[i])];
        o.index = s.indices[i];
        o.difficult = s.difficult[i] != 0;
        o.box = to_pixel_box(s.boxes[i], s.width, s.height);
        for (std::size_t j = 0; j < n; ++j) {
          if (j == i || s.classes[j] < 0) continue;
          // Entry (i, j): 1 when i is j's parent (j in i's <children>), 2 when i rests on j.
          if (s.relation(i, j) == 1) o.children.push_back(s.indices[j]);
          if (s.relation(i, j) == 2) o.parents.push_back(s.indices[j]);
        }
        a.objects.push_back(std::move(o));
      }
      ds.ids.push_back(s.id);
      ds.annotations.push_back(std::move(a));
    }
  }
  return ds;
}

Metrics evaluate_on(VmrnImpl& net, const vmrd::TensorFile& file, const PredictOptions& options) {
  const vmrd::Dataset truth = ground_truth_of(file);
  Predictions predictions = predict(net, file, options);
  for (std::size_t k = 0; k < predictions.images.size(); ++k) {
    const vmrd::Annotation& a = truth.annotations[k];
    if (!predictions.images[k].gt_relations) continue;
    auto& pairs = *predictions.images[k].gt_relations;
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                               [&](const PairPrediction& p) {
                                 return a.find(p.subject) == nullptr || a.find(p.object) == nullptr;
                               }),
                pairs.end());
  }
  EvalOptions eval;
  eval.source = "validation predictions";
  return evaluate(truth, predictions, eval);
}

}  // namespace vmrn

#include "vmrn/net/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <torch/torch.h>
#include <nlohmann/json.hpp>

#include "vmrd/file_io.hpp"
#include "vmrn/net/checkpoint.hpp"
#include "vmrn/net/data_loader.hpp"
#include "vmrn/net/device.hpp"
#include "vmrn/net/predictor.hpp"
#include "vmrn/net/vmrn_model.hpp"
#include "vmrn/net/weight_average.hpp"
#include "vmrn/report/curves.hpp"

namespace vmrn {

namespace {

using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// The options that define the run (not the stopping criteria, threads or callback).
json options_json(const TrainOptions& o) {
  const NetConfig c;  // for the class head's detections, where unset
  return {{"data", o.data.string()},
          {"val", o.val.string()},
          {"config", o.config},
          {"seed", o.seed},
          {"batch_size", o.batch_size},
          {"augment", o.augment},
          {"rotate", o.rotate},
          {"max_expand", o.max_expand},
          {"optimizer", o.optimizer},
          {"lr", o.lr},
          {"momentum", o.momentum},
          {"weight_decay", o.weight_decay},
          {"lr_steps", o.lr_steps},
          {"lr_decay_at", o.lr_decay_at},
          {"gamma", o.gamma},
          {"relation_lr_scale", o.relation_lr_scale},
          {"warmup", o.warmup},
          {"relation_grad", o.relation_grad},
          {"masks", o.masks},
          {"geometry", o.geometry},
          {"top_down", o.top_down},
          {"class_head", o.class_head},
          {"class_score", o.class_score.value_or(c.class_score)},
          {"class_max_detections", o.class_max_detections.value_or(c.class_max_detections)},
          {"stride4_convs", o.stride4_convs.value_or(0)},
          {"stride8_convs", o.stride8_convs.value_or(0)},
          {"stride16_convs", o.stride16_convs.value_or(0)},
          {"patch_stem", o.patch_stem.value_or(false)},
          {"stride8_channels", o.stride8_channels.value_or(0)},
          {"match_iou", o.match_iou.value_or(0.5)},
          {"negative_iou", o.negative_iou.value_or(0.5)},
          {"negatives_per_positive", o.negatives_per_positive.value_or(3)},
          {"rel_data", o.rel_data},
          {"lambda", o.lambda},
          {"lambda_by_pairs", o.lambda_by_pairs},
          {"mu", o.mu},
          {"ema", o.ema},
          {"checkpoint_every", o.checkpoint_every}};
}

TrainOptions options_from_json(const json& j, const TrainOptions& resume) {
  TrainOptions o = resume;  // stopping criteria, threads, callback, out
  o.data = j.at("data").get<std::string>();
  // Runs from before --val have no "val"; a resume may add a validation file.
  if (resume.val.empty() && j.contains("val")) o.val = j.at("val").get<std::string>();
  o.config = j.at("config").get<std::string>();
  o.seed = j.at("seed").get<std::uint64_t>();
  o.batch_size = j.at("batch_size").get<std::size_t>();
  o.augment = j.at("augment").get<bool>();
  // Runs from before --no-rotate turned their images.
  o.rotate = !j.contains("rotate") || j.at("rotate").get<bool>();
  // ... and zoomed out up to twice each side.
  o.max_expand = j.contains("max_expand") ? j.at("max_expand").get<double>() : 2.0;
  // Runs from before --optimizer used SGD.
  o.optimizer = j.contains("optimizer") ? j.at("optimizer").get<std::string>() : "sgd";
  o.lr = j.at("lr").get<double>();
  o.momentum = j.at("momentum").get<double>();
  o.weight_decay = j.at("weight_decay").get<double>();
  o.lr_steps = j.at("lr_steps").get<std::vector<std::int64_t>>();
  // Runs from before these options had none: no fractions, a head without masks or geometry,
  // no top-down path.
  o.lr_decay_at = j.contains("lr_decay_at") ? j.at("lr_decay_at").get<std::vector<double>>()
                                            : std::vector<double>{};
  o.masks = j.contains("masks") && j.at("masks").get<bool>();
  o.geometry = j.contains("geometry") && j.at("geometry").get<bool>();
  o.top_down = j.contains("top_down") && j.at("top_down").get<bool>();
  o.class_head = j.contains("class_head") && j.at("class_head").get<bool>();
  // Runs from before the class head's own detections trained it on the online data's (whose
  // thresholds no option changes).
  const NetConfig online;
  o.class_score =
      j.contains("class_score") ? j.at("class_score").get<double>() : online.online_score;
  o.class_max_detections = j.contains("class_max_detections")
                               ? j.at("class_max_detections").get<int>()
                               : online.online_max_detections;
  // Runs from before the matching options matched as SSD does.
  o.match_iou = j.contains("match_iou") ? j.at("match_iou").get<double>() : 0.5;
  o.negative_iou = j.contains("negative_iou") ? j.at("negative_iou").get<double>() : 0.5;
  // ... and mined 3 negatives per positive.
  o.negatives_per_positive =
      j.contains("negatives_per_positive") ? j.at("negatives_per_positive").get<int>() : 3;
  // Runs from before the backbone options: compact had one convolution after each downsampling
  // one, vgg16 its own layers.
  const int legacy_convs = o.config == "compact" ? 1 : 0;
  o.stride4_convs = j.contains("stride4_convs") ? j.at("stride4_convs").get<int>() : legacy_convs;
  o.stride8_convs = j.contains("stride8_convs") ? j.at("stride8_convs").get<int>() : legacy_convs;
  // ... and none after the stride-16 one, as vgg16.
  o.stride16_convs = j.contains("stride16_convs") ? j.at("stride16_convs").get<int>() : 0;
  // ... and a stem of 3x3 convolutions, 64 channels at stride 8 (vgg16: neither).
  o.patch_stem = j.contains("patch_stem") && j.at("patch_stem").get<bool>();
  o.stride8_channels = j.contains("stride8_channels") ? j.at("stride8_channels").get<int>()
                                                      : (o.config == "compact" ? 64 : 0);
  o.gamma = j.at("gamma").get<double>();
  o.relation_lr_scale =
      j.contains("relation_lr_scale") ? j.at("relation_lr_scale").get<double>() : 1.0;
  o.warmup = j.at("warmup").get<std::int64_t>();
  o.relation_grad = j.at("relation_grad").get<bool>();
  o.rel_data = j.at("rel_data").get<std::string>();
  // Runs from before --lambda weighed the two relation data by halves.
  o.lambda = j.contains("lambda") ? j.at("lambda").get<double>() : 0.5;
  o.lambda_by_pairs = j.contains("lambda_by_pairs") && j.at("lambda_by_pairs").get<bool>();
  // Runs from before --mu weighed the detection and relation losses by halves.
  o.mu = j.contains("mu") ? j.at("mu").get<double>() : 0.5;
  // Runs from before --ema kept no average.
  o.ema = j.contains("ema") ? j.at("ema").get<double>() : 0.0;
  o.checkpoint_every = j.at("checkpoint_every").get<std::int64_t>();
  return o;
}

// The rate at `iteration`, with `fraction` of the run done (lr_decay_at).
double learning_rate(const TrainOptions& o, std::int64_t iteration, double fraction) {
  double lr = o.lr;
  for (std::int64_t step : o.lr_steps)
    if (iteration >= step) lr *= o.gamma;
  for (double at : o.lr_decay_at)
    if (fraction >= at) lr *= o.gamma;
  return lr;
}

// Keeps the lines of metrics.jsonl up to `iteration` (a resumed run redoes the rest), rewriting
// the file atomically.
void truncate_log(const std::filesystem::path& path, std::int64_t iteration) {
  std::ifstream in(path);
  std::string kept, line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    // A run killed while appending leaves a torn last line: it is dropped with the lines after
    // the checkpoint.
    const json entry = json::parse(line, nullptr, false);
    if (entry.is_discarded() || !entry.contains("iteration")) continue;
    if (entry.at("iteration").get<std::int64_t>() <= iteration) kept += line + "\n";
  }
  in.close();
  vmrd::write_file_atomic(path, kept);  // a crash here keeps the whole old log
}

// A fraction as written on the command line (0.7, not 0.69999999999999996).
std::string fraction_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Finite and above 0 (a learning rate).
bool is_positive(double v) {
  return v > 0 && std::isfinite(v);
}

// The JSON line of val.jsonl.
json validation_json(const ValidationResult& v) {
  const auto optional = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  return {{"iteration", v.iteration},   {"epoch", v.epoch},
          {"seconds", v.seconds},       {"images", v.images},
          {"mAP", optional(v.map)},     {"rel_accuracy", optional(v.rel)},
          {"obj_recall", v.obj_recall}, {"obj_precision", v.obj_precision},
          {"img_accuracy", v.img},      {"weights", v.averaged ? "averaged" : "trained"}};
}

}  // namespace

TrainSummary train(const TrainOptions& given) {
  if (!(given.minutes >= 0 && std::isfinite(given.minutes)))  // nan would never stop the run
    throw std::invalid_argument("train: --minutes is a positive number (or 0: no bound), not " +
                                fraction_text(given.minutes));
  if (given.iterations <= 0 && given.minutes <= 0)
    throw std::invalid_argument("train: give a number of iterations or of minutes");
  const auto start = Clock::now();
  const std::filesystem::path out = given.out;
  const std::filesystem::path options_path = out / "train.json",
                              checkpoint_path = out / "checkpoint.pt",
                              log_path = out / "metrics.jsonl", val_path = out / "val.jsonl";
  TrainOptions o = given;
  if (given.resume) {
    if (!std::filesystem::exists(checkpoint_path) || !std::filesystem::exists(options_path))
      throw std::runtime_error(out.string() +
                               ": no run to resume (no checkpoint.pt or train.json)");
    std::ifstream in(options_path);
    try {
      o = options_from_json(json::parse(in), given);
    } catch (const json::exception& e) {  // a torn or hand-edited file: say which
      throw std::runtime_error(options_path.string() + ": " + e.what());
    }
    if (!(o.max_expand >= 1 && o.max_expand <= 4))  // hand-edited: the augmentation needs [1, 4]
      throw std::runtime_error(options_path.string() + ": max_expand is in [1, 4], not " +
                               fraction_text(o.max_expand));
    if (!(o.ema >= 0 && o.ema < 1))
      throw std::runtime_error(options_path.string() + ": ema is in [0, 1), not " +
                               fraction_text(o.ema));
    if (!(o.lambda >= 0 && o.lambda <= 1))
      throw std::runtime_error(options_path.string() + ": lambda is in [0, 1], not " +
                               fraction_text(o.lambda));
    if (!(o.mu >= 0 && o.mu <= 1))
      throw std::runtime_error(options_path.string() + ": mu is in [0, 1], not " +
                               fraction_text(o.mu));
    if (*o.negatives_per_positive < 1)
      throw std::runtime_error(options_path.string() + ": negatives_per_positive is at least 1, " +
                               "not " + std::to_string(*o.negatives_per_positive));
    if (!is_positive(o.lr))
      throw std::runtime_error(options_path.string() + ": lr is a positive number, not " +
                               fraction_text(o.lr));
    if (!is_positive(o.relation_lr_scale))
      throw std::runtime_error(options_path.string() +
                               ": relation_lr_scale is a positive number, not " +
                               fraction_text(o.relation_lr_scale));
  } else {
    if (std::filesystem::exists(options_path) || std::filesystem::exists(checkpoint_path))
      throw std::runtime_error(out.string() +
                               ": holds a run already (use --resume, or another folder)");
    if (o.batch_size == 0) throw std::invalid_argument("train: batch size 0");
    for (double at : o.lr_decay_at)
      if (!(at > 0 && at < 1))
        throw std::invalid_argument("train: --lr-decay-at fractions are in (0, 1), not " +
                                    fraction_text(at));
    if (o.optimizer != "sgd" && o.optimizer != "adam")
      throw std::invalid_argument("train: the optimiser is sgd or adam, not '" + o.optimizer + "'");
    if (!(o.max_expand >= 1 && o.max_expand <= 4))
      throw std::invalid_argument("train: --max-expand is in [1, 4], not " +
                                  fraction_text(o.max_expand));
    if (!(o.ema >= 0 && o.ema < 1))
      throw std::invalid_argument("train: --ema is in [0, 1), not " + fraction_text(o.ema));
    if (!(o.lambda >= 0 && o.lambda <= 1))
      throw std::invalid_argument("train: --lambda is in [0, 1] (or pairs), not " +
                                  fraction_text(o.lambda));
    if (!(o.mu >= 0 && o.mu <= 1))
      throw std::invalid_argument("train: --mu is in [0, 1], not " + fraction_text(o.mu));
    if (!is_positive(o.lr))
      throw std::invalid_argument("train: --lr is a positive number, not " + fraction_text(o.lr));
    if (!is_positive(o.relation_lr_scale))
      throw std::invalid_argument("train: --relation-lr is a positive number, not " +
                                  fraction_text(o.relation_lr_scale));
    if (!o.lr_decay_at.empty() && !o.lr_steps.empty())
      throw std::invalid_argument("train: --lr-steps and --lr-decay-at do not go together");
    if (o.rel_data != "online" && o.rel_data != "offline" && o.rel_data != "both")
      throw std::invalid_argument("train: rel_data is online, offline or both, not '" + o.rel_data +
                                  "'");
    // Resolved here, so that train.json holds the values and a resume keeps them.
    const NetConfig defaults = make_config(o.config, 1);
    if (!o.match_iou) o.match_iou = defaults.match_iou;
    if (!o.negative_iou) o.negative_iou = o.match_iou;
    if (!o.negatives_per_positive) o.negatives_per_positive = defaults.negatives_per_positive;
    if (*o.negatives_per_positive < 1)
      throw std::invalid_argument("train: --negatives-per-positive is at least 1, not " +
                                  std::to_string(*o.negatives_per_positive));
    if (!o.class_score) o.class_score = defaults.class_score;
    if (!o.class_max_detections) o.class_max_detections = defaults.class_max_detections;
    if (!(*o.class_score >= 0 && *o.class_score <= 1))
      throw std::invalid_argument("train: class_score is in [0, 1], not " +
                                  fraction_text(*o.class_score));
    if (*o.class_max_detections < 1)
      throw std::invalid_argument("train: class_max_detections is at least 1, not " +
                                  std::to_string(*o.class_max_detections));
    if (!(*o.match_iou > 0 && *o.match_iou <= 1))
      throw std::invalid_argument("train: --match-iou is in (0, 1], not " +
                                  fraction_text(*o.match_iou));
    if (!(*o.negative_iou >= 0 && *o.negative_iou <= *o.match_iou))
      throw std::invalid_argument("train: --negative-iou is in [0, " + fraction_text(*o.match_iou) +
                                  "] (--match-iou), not " + fraction_text(*o.negative_iou));
    const auto compact_only = [&](bool set, const char* flag) {
      if (set && o.config != "compact")
        throw std::invalid_argument(std::string("train: ") + flag + " is for compact (" + o.config +
                                    " has its own layers)");
    };
    for (auto [flag, value, fallback] :
         {std::tuple{"--stride4-convs", &o.stride4_convs, defaults.stride4_convs},
          {"--stride8-convs", &o.stride8_convs, defaults.stride8_convs},
          {"--stride16-convs", &o.stride16_convs, defaults.stride16_convs}}) {
      compact_only(value->has_value(), flag);
      if (!*value) *value = fallback;
      if (**value < 0 || **value > 16)
        throw std::invalid_argument(std::string("train: ") + flag + " is in [0, 16], not " +
                                    std::to_string(**value));
    }
    compact_only(o.patch_stem.has_value(), "--stem");
    if (!o.patch_stem) o.patch_stem = defaults.patch_stem;
    compact_only(o.stride8_channels.has_value(), "--stride8-channels");
    if (!o.stride8_channels) {
      o.stride8_channels = defaults.stride8_channels;
    } else if (*o.stride8_channels < 1 || *o.stride8_channels > 512) {
      throw std::invalid_argument("train: --stride8-channels is in [1, 512], not " +
                                  std::to_string(*o.stride8_channels));
    }
    // Absolute, so that --resume works from any working directory.
    o.data = std::filesystem::absolute(o.data);
    if (!o.val.empty()) o.val = std::filesystem::absolute(o.val);
    std::filesystem::create_directories(out);
    vmrd::write_file_atomic(options_path, options_json(o).dump(2) + "\n");
  }
  set_threads(o.threads);
  const c10::Device device = resolve_device(o.device);

  DataLoaderOptions data;
  data.batch_size = o.batch_size;
  data.augment = o.augment;
  data.augmentation.rotate = o.rotate;
  data.augmentation.max_expand = o.max_expand;
  data.seed = o.seed;
  // On a GPU the CPU waits while the step runs, and reading and augmenting the next batch in a
  // thread overlaps it. On the CPU the thread takes the cores from the step: 5-10% slower on 2
  // cores (docs/results.md).
  data.prefetch = device.is_cuda();
  DataLoader loader(o.data, data);
  NetConfig config = make_config(o.config, static_cast<int>(loader.file().classes().size()),
                                 loader.file().image_size());
  config.relation_grad = o.relation_grad;
  config.relation_masks = o.masks;
  config.relation_geometry = o.geometry;
  config.top_down = config.top_down && o.top_down;
  config.class_head = o.class_head;
  config.class_score = o.class_score.value_or(config.class_score);
  config.class_max_detections = o.class_max_detections.value_or(config.class_max_detections);
  config.stride4_convs = o.stride4_convs.value_or(config.stride4_convs);
  config.stride8_convs = o.stride8_convs.value_or(config.stride8_convs);
  config.stride16_convs = o.stride16_convs.value_or(config.stride16_convs);
  config.patch_stem = o.patch_stem.value_or(config.patch_stem);
  config.stride8_channels = o.stride8_channels.value_or(config.stride8_channels);
  config.match_iou = o.match_iou.value_or(config.match_iou);
  config.negative_iou = o.negative_iou.value_or(config.match_iou);
  config.negatives_per_positive = o.negatives_per_positive.value_or(config.negatives_per_positive);
  config.mu = o.mu;
  config.lambda = o.lambda;
  config.lambda_by_pairs = o.lambda_by_pairs;
  config.online = o.rel_data != "offline";
  config.offline = o.rel_data != "online";

  std::optional<vmrd::TensorFile> val;
  if (!o.val.empty()) {
    val.emplace(o.val);
    if (val->classes() != loader.file().classes())
      throw std::invalid_argument("train: " + o.val.string() +
                                  " has another class list than the training tensors");
  }

  // The average of the weights (--ema), made before the seed is set, so that the trained network
  // starts from the same weights with and without it; it starts as a copy of them.
  std::optional<Vmrn> averaged;
  if (o.ema > 0) {
    averaged.emplace(config);
    (*averaged)->to(device);
    (*averaged)->eval();
  }
  torch::manual_seed(o.seed);
  Vmrn net(config);
  // Moved before the optimiser is made and the checkpoint loaded, so that both are on the device.
  net->to(device);
  if (averaged) copy_weights(**averaged, *net);
  VmrnImpl* const averaged_net = averaged ? averaged->get() : nullptr;
  // The options of every parameter group: SGD with Nesterov momentum, or AdamW (decoupled
  // weight decay; momentum is its beta1).
  const auto sgd = torch::optim::SGDOptions(o.lr)
                       .momentum(o.momentum)
                       .nesterov(true)
                       .weight_decay(o.weight_decay);
  const auto adamw = torch::optim::AdamWOptions(o.lr)
                         .betas(std::make_tuple(o.momentum, 0.999))
                         .weight_decay(o.weight_decay);
  const bool adam = o.optimizer == "adam";
  const torch::optim::OptimizerOptions& chosen =
      adam ? static_cast<const torch::optim::OptimizerOptions&>(adamw) : sgd;
  const auto group_options = [&] { return chosen.clone(); };
  // One parameter group, or two when the relation head has its own rate (the rest first); the
  // rate of group k is the schedule's times scales[k].
  std::vector<torch::optim::OptimizerParamGroup> groups;
  std::vector<double> scales;
  if (o.relation_lr_scale == 1) {
    groups.emplace_back(net->parameters(), group_options());
    scales = {1.0};
  } else {
    std::set<const void*> head;
    for (const at::Tensor& p : net->relation_head()->parameters())
      head.insert(p.unsafeGetTensorImpl());
    std::vector<at::Tensor> rest, relation;
    for (const at::Tensor& p : net->parameters())
      (head.count(p.unsafeGetTensorImpl()) ? relation : rest).push_back(p);
    groups.emplace_back(rest, group_options());
    groups.emplace_back(relation, group_options());
    scales = {1.0, o.relation_lr_scale};
  }
  std::unique_ptr<torch::optim::Optimizer> optimiser_owner;
  if (adam)
    optimiser_owner = std::make_unique<torch::optim::AdamW>(std::move(groups), adamw);
  else
    optimiser_owner = std::make_unique<torch::optim::SGD>(std::move(groups), sgd);
  torch::optim::Optimizer& optimiser = *optimiser_owner;
  TrainState state;
  state.seed = o.seed;
  if (given.resume) {
    state = load_checkpoint(checkpoint_path, *net, optimiser, averaged_net);
    loader.seek(state.epoch, state.position);
    truncate_log(log_path, state.iteration);
    if (std::filesystem::exists(val_path)) truncate_log(val_path, state.iteration);
  }
  double seconds_before = 0;  // of earlier calls, from the log
  if (given.resume) {
    std::ifstream in(log_path);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    if (!last.empty()) seconds_before = json::parse(last).at("seconds").get<double>();
  }
  std::ofstream log(log_path, std::ios::app);
  std::int64_t validated_at = -1;  // the iteration of the latest validation of this call
  const auto validate = [&] {
    const auto t = Clock::now();
    // The weights that predict uses: the average when the run keeps one.
    const Metrics m = evaluate_on(averaged_net != nullptr ? *averaged_net : *net, *val);
    net->train();
    ValidationResult v;
    v.iteration = state.iteration;
    v.epoch = loader.position() == loader.batches_per_epoch() ? loader.epoch() + 1 : loader.epoch();
    v.seconds = std::chrono::duration<double>(Clock::now() - t).count();
    v.images = m.images;
    v.map = m.map;
    v.rel = m.rel_accuracy;
    v.obj_recall = m.obj_recall;
    v.obj_precision = m.obj_precision;
    v.img = m.img_accuracy;
    v.averaged = averaged_net != nullptr;
    std::ofstream(val_path, std::ios::app) << validation_json(v).dump() << "\n" << std::flush;
    validated_at = state.iteration;
    write_training_curves(out);
    if (o.validated) o.validated(v);
  };

  const auto save = [&] {
    state.epoch = loader.epoch();
    state.position = loader.position();
    save_checkpoint(checkpoint_path, *net, optimiser, state, averaged_net);
  };
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  net->train();
  while ((o.iterations <= 0 || state.iteration < o.iterations) &&
         (o.minutes <= 0 || elapsed() < o.minutes * 60)) {
    const auto t0 = Clock::now();
    const double done =
        o.iterations > 0 ? static_cast<double>(state.iteration) / static_cast<double>(o.iterations)
                         : (seconds_before + elapsed()) / (seconds_before + o.minutes * 60);
    const double lr = learning_rate(o, state.iteration, done);
    for (std::size_t k = 0; k < scales.size(); ++k)
      optimiser.param_groups()[k].options().set_lr(lr * scales[k]);
    const Batch batch = to_device(loader.next(), device);
    optimiser.zero_grad();
    const VmrnLoss loss = net->loss(batch, state.iteration >= o.warmup);
    loss.total.backward();
    optimiser.step();
    if (averaged_net != nullptr)  // one update a step, so a resume's count is the iteration
      update_average(*averaged_net, *net, average_decay(o.ema, state.iteration));
    ++state.iteration;
    const double step_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

    TrainProgress p;
    p.iteration = state.iteration;
    p.iterations = o.iterations;
    p.loss = loss.total.item<double>();
    p.detection = loss.detection.item<double>();
    p.online = loss.online.item<double>();
    p.offline = loss.offline.item<double>();
    p.lr = lr;
    p.images_per_second = static_cast<double>(batch.size()) / std::max(step_seconds, 1e-9);
    p.seconds = elapsed();
    if (o.iterations > 0)
      p.seconds_left = step_seconds * static_cast<double>(o.iterations - state.iteration);
    if (o.minutes > 0)
      p.seconds_left = p.seconds_left < 0 ? o.minutes * 60 - p.seconds
                                          : std::min(p.seconds_left, o.minutes * 60 - p.seconds);
    json line{{"iteration", p.iteration},
              {"lr", lr},
              {"loss", p.loss},
              {"detection", p.detection},
              {"loc", loss.loc.item<double>()},
              {"conf", loss.conf.item<double>()},
              {"online", p.online},
              {"offline", p.offline},
              {"online_pairs", loss.online_pairs},
              {"offline_pairs", loss.offline_pairs},
              {"seconds", seconds_before + p.seconds},
              {"images_per_second", p.images_per_second}};
    if (o.class_head) {
      line["class"] = loss.cls.item<double>();
      line["class_boxes"] = loss.class_boxes;
    }
    log << line.dump() << "\n" << std::flush;
    if (o.progress) o.progress(p);
    if (o.checkpoint_every > 0 && state.iteration % o.checkpoint_every == 0) {
      save();
      if (!val) write_training_curves(out);
    }
    if (val && loader.position() == loader.batches_per_epoch()) validate();
  }
  if (val && validated_at != state.iteration) validate();
  save();
  write_training_curves(out);
  TrainSummary summary;
  summary.iterations = state.iteration;
  summary.seconds = elapsed();
  summary.checkpoint = checkpoint_path;
  return summary;
}

}  // namespace vmrn

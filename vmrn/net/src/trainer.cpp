#include "vmrn/net/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <torch/torch.h>
#include <nlohmann/json.hpp>

#include "train_options.hpp"
#include "vmrd/classes.hpp"
#include "vmrd/file_io.hpp"
#include "vmrd/tensors/tensors.hpp"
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

// Where options come from, for their refusals: as given (the command line's flags, "train: --ema
// ...", std::invalid_argument) or as read back from a run's train.json (its keys, "<path>: ema
// ...", std::runtime_error).
struct Source {
  std::string prefix;
  bool stored = false;
  // The option's name: the flag, or train.json's key.
  std::string name(const char* flag, const char* key) const { return stored ? key : flag; }
  [[noreturn]] void refuse(const std::string& what) const {
    if (stored) throw std::runtime_error(prefix + what);
    throw std::invalid_argument(prefix + what);
  }
};

// The stopping criteria: the options that a resume takes from the call, not from train.json.
void check_bounds(const TrainOptions& o) {
  if (!(o.minutes >= 0 && std::isfinite(o.minutes)))  // nan would never stop the run
    throw std::invalid_argument("train: --minutes is a positive number (or 0: no bound), not " +
                                fraction_text(o.minutes));
  if (o.iterations <= 0 && o.minutes <= 0)
    throw std::invalid_argument("train: give a number of iterations or of minutes");
}

// The optimiser, its rates and schedule, the augmentation's zoom-out, the average of the weights
// and the losses' weights.
void check_training(const TrainOptions& o, const Source& s) {
  for (double at : o.lr_decay_at)
    if (!(at > 0 && at < 1))
      s.refuse(s.name("--lr-decay-at", "lr_decay_at") + " fractions are in (0, 1), not " +
               fraction_text(at));
  if (o.optimizer != "sgd" && o.optimizer != "adam")
    s.refuse("the optimiser is sgd or adam, not '" + o.optimizer + "'");
  if (!(o.max_expand >= 1 && o.max_expand <= 4))
    s.refuse(s.name("--max-expand", "max_expand") + " is in [1, 4], not " +
             fraction_text(o.max_expand));
  if (!(o.ema >= 0 && o.ema < 1))
    s.refuse(s.name("--ema", "ema") + " is in [0, 1), not " + fraction_text(o.ema));
  if (!(o.lambda >= 0 && o.lambda <= 1))
    s.refuse(s.name("--lambda", "lambda") + " is in [0, 1]" + (s.stored ? "" : " (or pairs)") +
             ", not " + fraction_text(o.lambda));
  if (!(o.mu >= 0 && o.mu <= 1))
    s.refuse(s.name("--mu", "mu") + " is in [0, 1], not " + fraction_text(o.mu));
  if (!is_positive(o.lr))
    s.refuse(s.name("--lr", "lr") + " is a positive number, not " + fraction_text(o.lr));
  if (!is_positive(o.relation_lr_scale))
    s.refuse(s.name("--relation-lr", "relation_lr_scale") + " is a positive number, not " +
             fraction_text(o.relation_lr_scale));
  if (!o.lr_decay_at.empty() && !o.lr_steps.empty())
    s.refuse(s.name("--lr-steps and --lr-decay-at", "lr_steps and lr_decay_at") +
             " do not go together");
}

// The matching, the hard negatives and the class head's detections (those given: the rest are
// the config's `defaults`).
void check_losses(const TrainOptions& o, const NetConfig& defaults, const Source& s) {
  if (o.negatives_per_positive && *o.negatives_per_positive < 1)
    s.refuse(s.name("--negatives-per-positive", "negatives_per_positive") + " is at least 1, not " +
             std::to_string(*o.negatives_per_positive));
  if (o.class_score && !(*o.class_score >= 0 && *o.class_score <= 1))
    s.refuse("class_score is in [0, 1], not " + fraction_text(*o.class_score));
  if (o.class_max_detections && *o.class_max_detections < 1)
    s.refuse("class_max_detections is at least 1, not " + std::to_string(*o.class_max_detections));
  if (o.assignment && *o.assignment != "iou" && *o.assignment != "atss")
    s.refuse(s.name("--assign", "assignment") + " is iou or atss, not '" + *o.assignment + "'");
  for (auto [flag, key, value, low, high] :
       {std::tuple{"--class-head-maps", "class_head_maps", o.class_head_maps, 1, 2},
        {"--class-head-convs", "class_head_convs", o.class_head_convs, 0, 4},
        {"--relation-context", "relation_context", o.relation_context, 0, 4}})
    if (value < low || value > high)
      s.refuse(s.name(flag, key) + " is in [" + std::to_string(low) + ", " + std::to_string(high) +
               "], not " + std::to_string(value));
  if (o.atss_top_k && (*o.atss_top_k < 1 || *o.atss_top_k > 64))
    s.refuse(s.name("--atss-top-k", "atss_top_k") + " is in [1, 64], not " +
             std::to_string(*o.atss_top_k));
  const double match_iou = o.match_iou.value_or(defaults.match_iou);
  if (!(match_iou > 0 && match_iou <= 1))
    s.refuse(s.name("--match-iou", "match_iou") + " is in (0, 1], not " + fraction_text(match_iou));
  if (o.negative_iou && !(*o.negative_iou >= 0 && *o.negative_iou <= match_iou))
    s.refuse(s.name("--negative-iou", "negative_iou") + " is in [0, " + fraction_text(match_iou) +
             "] (" + s.name("--match-iou", "match_iou") + "), not " +
             fraction_text(*o.negative_iou));
}

// compact's backbone: each option in its range, and none given to vgg16 (whose run folders hold
// the values resolved for it, which are its own layers').
void check_backbone(const TrainOptions& o, const Source& s) {
  const bool compact = o.config == "compact";
  const auto compact_only = [&](bool set, const char* flag) {
    if (set && !compact && !s.stored)
      s.refuse(std::string(flag) + " is for compact (" + o.config + " has its own layers)");
  };
  for (auto [flag, key, value] : {std::tuple{"--stride4-convs", "stride4_convs", &o.stride4_convs},
                                  {"--stride8-convs", "stride8_convs", &o.stride8_convs},
                                  {"--stride16-convs", "stride16_convs", &o.stride16_convs}}) {
    compact_only(value->has_value(), flag);
    if (compact && *value && (**value < 0 || **value > 16))
      s.refuse(s.name(flag, key) + " is in [0, 16], not " + std::to_string(**value));
  }
  compact_only(o.patch_stem.has_value(), "--stem");
  compact_only(o.stride8_channels.has_value(), "--stride8-channels");
  if (compact && o.stride8_channels && (*o.stride8_channels < 1 || *o.stride8_channels > 512))
    s.refuse(s.name("--stride8-channels", "stride8_channels") + " is in [1, 512], not " +
             std::to_string(*o.stride8_channels));
}

// Every option of a run but the stopping criteria (check_bounds), in one place.
void check_run(const TrainOptions& o, const Source& s) {
  if (o.batch_size == 0) s.refuse("batch size 0");
  check_training(o, s);
  if (o.rel_data != "online" && o.rel_data != "offline" && o.rel_data != "both")
    s.refuse("rel_data is online, offline or both, not '" + o.rel_data + "'");
  const NetConfig defaults = make_config(o.config, 1);  // throws for an unknown config
  check_losses(o, defaults, s);
  check_backbone(o, s);
}

// The files of a run folder.
struct RunPaths {
  std::filesystem::path out, options, checkpoint, log, val;
  explicit RunPaths(const std::filesystem::path& folder)
      : out(folder),
        options(folder / "train.json"),
        checkpoint(folder / "checkpoint.pt"),
        log(folder / "metrics.jsonl"),
        val(folder / "val.jsonl") {}
};

// A resumed run's options: train.json's, checked, with the call's stopping criteria.
TrainOptions resumed_options(const TrainOptions& given, const RunPaths& paths) {
  if (!std::filesystem::exists(paths.checkpoint) || !std::filesystem::exists(paths.options))
    throw std::runtime_error(paths.out.string() +
                             ": no run to resume (no checkpoint.pt or train.json)");
  std::ifstream in(paths.options);
  TrainOptions o;
  try {
    o = options_from_json(json::parse(in), given);
  } catch (const json::exception& e) {  // a torn or hand-edited file: say which
    throw std::runtime_error(paths.options.string() + ": " + e.what());
  }
  check_run(o, Source{paths.options.string() + ": ", true});  // hand-edited: say which file
  return o;
}

// A new run's options: checked, the config's defaults resolved (so that train.json holds the
// values and a resume keeps them), written to train.json in a new run folder.
TrainOptions fresh_options(const TrainOptions& given, const RunPaths& paths) {
  if (std::filesystem::exists(paths.options) || std::filesystem::exists(paths.checkpoint))
    throw std::runtime_error(paths.out.string() +
                             ": holds a run already (use --resume, or another folder)");
  check(given);
  TrainOptions o = given;
  const NetConfig defaults = make_config(o.config, 1);
  if (!o.match_iou) o.match_iou = defaults.match_iou;
  if (!o.negative_iou) o.negative_iou = o.match_iou;
  if (!o.negatives_per_positive) o.negatives_per_positive = defaults.negatives_per_positive;
  if (!o.assignment) o.assignment = defaults.assignment;
  if (!o.atss_top_k) o.atss_top_k = defaults.atss_top_k;
  if (!o.class_score) o.class_score = defaults.class_score;
  if (!o.class_max_detections) o.class_max_detections = defaults.class_max_detections;
  if (!o.stride4_convs) o.stride4_convs = defaults.stride4_convs;
  if (!o.stride8_convs) o.stride8_convs = defaults.stride8_convs;
  if (!o.stride16_convs) o.stride16_convs = defaults.stride16_convs;
  if (!o.patch_stem) o.patch_stem = defaults.patch_stem;
  if (!o.stride8_channels) o.stride8_channels = defaults.stride8_channels;
  // Absolute, so that --resume works from any working directory.
  o.data = std::filesystem::absolute(o.data);
  if (!o.val.empty()) o.val = std::filesystem::absolute(o.val);
  std::filesystem::create_directories(paths.out);
  vmrd::write_file_atomic(paths.options, options_json(o).dump(2) + "\n");
  return o;
}

// The data loader's options: batches, augmentation, seed and prefetching.
DataLoaderOptions loader_options(const TrainOptions& o, const c10::Device& device) {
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
  return data;
}

// The network's config: the named one for the training file's classes and image size, with the
// run's options.
NetConfig net_config(const TrainOptions& o, const vmrd::TensorFile& file) {
  NetConfig config =
      make_config(o.config, static_cast<int>(file.classes().size()), file.image_size());
  config.relation_grad = o.relation_grad;
  config.relation_masks = o.masks;
  config.relation_geometry = o.geometry;
  config.top_down = config.top_down && o.top_down;
  config.class_head = o.class_head;
  config.class_score = o.class_score.value_or(config.class_score);
  config.class_max_detections = o.class_max_detections.value_or(config.class_max_detections);
  config.class_head_maps = o.class_head_maps;
  config.class_head_convs = o.class_head_convs;
  config.relation_context = o.relation_context;
  if (o.thin_boxes)
    for (std::vector<int>& ratios : config.aspect_ratios)
      for (const int r : {3, 4})
        if (std::find(ratios.begin(), ratios.end(), r) == ratios.end()) ratios.push_back(r);
  config.stride4_convs = o.stride4_convs.value_or(config.stride4_convs);
  config.stride8_convs = o.stride8_convs.value_or(config.stride8_convs);
  config.stride16_convs = o.stride16_convs.value_or(config.stride16_convs);
  config.patch_stem = o.patch_stem.value_or(config.patch_stem);
  config.stride8_channels = o.stride8_channels.value_or(config.stride8_channels);
  config.match_iou = o.match_iou.value_or(config.match_iou);
  config.negative_iou = o.negative_iou.value_or(config.match_iou);
  config.negatives_per_positive = o.negatives_per_positive.value_or(config.negatives_per_positive);
  config.assignment = o.assignment.value_or(config.assignment);
  config.atss_top_k = o.atss_top_k.value_or(config.atss_top_k);
  config.mu = o.mu;
  config.lambda = o.lambda;
  config.lambda_by_pairs = o.lambda_by_pairs;
  config.online = o.rel_data != "offline";
  config.offline = o.rel_data != "online";
  return config;
}

// The validation tensors (none without a validation file), of the training file's classes.
std::optional<vmrd::TensorFile> open_validation(const TrainOptions& o,
                                                const vmrd::TensorFile& training) {
  std::optional<vmrd::TensorFile> val;
  if (!o.val.empty()) {
    val.emplace(o.val);
    if (val->classes() != training.classes())
      throw std::invalid_argument("train: " + o.val.string() +
                                  " has another class list than the training tensors");
  }
  return val;
}

// The trained network and, with --ema, the average of its weights.
struct Networks {
  std::optional<Vmrn> averaged;
  Vmrn net;
};

// The networks on the device. The average (--ema) is made before the seed is set, so that the
// trained network starts from the same weights with and without it; it starts as a copy of them.
Networks make_networks(const NetConfig& config, const TrainOptions& o, const c10::Device& device) {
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
  return Networks{std::move(averaged), std::move(net)};
}

// The optimiser and the rate of each of its parameter groups as a multiple of the schedule's.
struct Optimiser {
  std::unique_ptr<torch::optim::Optimizer> owner;
  std::vector<double> scales;
};

// SGD with Nesterov momentum, or AdamW (decoupled weight decay; momentum is its beta1), over one
// parameter group, or two when the relation head has its own rate (the rest first).
Optimiser make_optimiser(const TrainOptions& o, Vmrn& net) {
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
  std::vector<torch::optim::OptimizerParamGroup> groups;
  Optimiser result;
  if (o.relation_lr_scale == 1) {
    groups.emplace_back(net->parameters(), group_options());
    result.scales = {1.0};
  } else {
    std::set<const void*> head;
    for (const at::Tensor& p : net->relation_head()->parameters())
      head.insert(p.unsafeGetTensorImpl());
    std::vector<at::Tensor> rest, relation;
    for (const at::Tensor& p : net->parameters())
      (head.count(p.unsafeGetTensorImpl()) ? relation : rest).push_back(p);
    groups.emplace_back(rest, group_options());
    groups.emplace_back(relation, group_options());
    result.scales = {1.0, o.relation_lr_scale};
  }
  if (adam)
    result.owner = std::make_unique<torch::optim::AdamW>(std::move(groups), adamw);
  else
    result.owner = std::make_unique<torch::optim::SGD>(std::move(groups), sgd);
  return result;
}

// The training seconds of earlier calls, from the last line of the log (0 when empty).
double seconds_before(const std::filesystem::path& log_path) {
  std::ifstream in(log_path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? 0 : json::parse(last).at("seconds").get<double>();
}

// The JSON line of metrics.jsonl.
json metrics_json(const TrainProgress& p, const VmrnLoss& loss, double seconds_before,
                  bool class_head) {
  json line{{"iteration", p.iteration},
            {"lr", p.lr},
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
  if (class_head) {
    line["class"] = loss.cls.item<double>();
    line["class_boxes"] = loss.class_boxes;
  }
  return line;
}

// One call of train(): the run's parts and the loop over its steps.
class Run {
 public:
  Run(const TrainOptions& o, const RunPaths& paths, bool resume, Clock::time_point start)
      : o_(o),
        paths_(paths),
        start_(start),
        device_((set_threads(o.threads), resolve_device(o.device))),
        loader_(o.data, loader_options(o, device_)),
        config_(net_config(o, loader_.file())),
        val_(open_validation(o, loader_.file())),
        networks_(make_networks(config_, o, device_)),
        averaged_(networks_.averaged ? networks_.averaged->get() : nullptr),
        optimiser_(make_optimiser(o, networks_.net)) {
    state_.seed = o.seed;
    if (resume) {
      state_ = load_checkpoint(paths.checkpoint, *networks_.net, *optimiser_.owner, averaged_);
      loader_.seek(state_.epoch, state_.position);
      truncate_log(paths.log, state_.iteration);
      if (std::filesystem::exists(paths.val)) truncate_log(paths.val, state_.iteration);
      seconds_before_ = seconds_before(paths.log);
    }
  }

  // Steps until a bound is reached, validating every epoch and at the end, checkpointing every
  // checkpoint_every iterations and at the end.
  TrainSummary run() {
    const std::filesystem::path classes = paths_.out / "classes.txt";
    if (!std::filesystem::exists(classes)) {
      std::string text;
      for (const std::string& name : loader_.file().classes()) text += name + "\n";
      vmrd::write_file_atomic(classes, text);
    }
    log_.open(paths_.log, std::ios::app);
    networks_.net->train();
    while ((o_.iterations <= 0 || state_.iteration < o_.iterations) &&
           (o_.minutes <= 0 || elapsed() < o_.minutes * 60)) {
      step();
      if (o_.checkpoint_every > 0 && state_.iteration % o_.checkpoint_every == 0) {
        save();
        if (!val_) write_training_curves(paths_.out);
      }
      if (val_ && loader_.position() == loader_.batches_per_epoch()) validate();
    }
    if (val_ && validated_at_ != state_.iteration) validate();
    save();
    write_training_curves(paths_.out);
    TrainSummary summary;
    summary.iterations = state_.iteration;
    summary.seconds = elapsed();
    summary.checkpoint = paths_.checkpoint;
    return summary;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // The fraction of the run done (lr_decay_at): of the iterations, or of the training seconds.
  double fraction_done() const {
    return o_.iterations > 0
               ? static_cast<double>(state_.iteration) / static_cast<double>(o_.iterations)
               : (seconds_before_ + elapsed()) / (seconds_before_ + o_.minutes * 60);
  }

  // One step on the next batch, its line in metrics.jsonl and the progress callback.
  void step() {
    const auto t0 = Clock::now();
    const double lr = learning_rate(o_, state_.iteration, fraction_done());
    torch::optim::Optimizer& optimiser = *optimiser_.owner;
    for (std::size_t k = 0; k < optimiser_.scales.size(); ++k)
      optimiser.param_groups()[k].options().set_lr(lr * optimiser_.scales[k]);
    const Batch batch = to_device(loader_.next(), device_);
    optimiser.zero_grad();
    const VmrnLoss loss = networks_.net->loss(batch, state_.iteration >= o_.warmup);
    loss.total.backward();
    optimiser.step();
    if (averaged_ != nullptr)  // one update a step, so a resume's count is the iteration
      update_average(*averaged_, *networks_.net, average_decay(o_.ema, state_.iteration));
    ++state_.iteration;
    const double step_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const TrainProgress p = progress(loss, lr, batch.size(), step_seconds);
    log_ << metrics_json(p, loss, seconds_before_, o_.class_head).dump() << "\n" << std::flush;
    if (o_.progress) o_.progress(p);
  }

  // The progress after a step of `step_seconds` on `images` images.
  TrainProgress progress(const VmrnLoss& loss, double lr, std::size_t images,
                         double step_seconds) const {
    TrainProgress p;
    p.iteration = state_.iteration;
    p.iterations = o_.iterations;
    p.loss = loss.total.item<double>();
    p.detection = loss.detection.item<double>();
    p.online = loss.online.item<double>();
    p.offline = loss.offline.item<double>();
    p.lr = lr;
    p.images_per_second = static_cast<double>(images) / std::max(step_seconds, 1e-9);
    p.seconds = elapsed();
    if (o_.iterations > 0)
      p.seconds_left = step_seconds * static_cast<double>(o_.iterations - state_.iteration);
    if (o_.minutes > 0)
      p.seconds_left = p.seconds_left < 0 ? o_.minutes * 60 - p.seconds
                                          : std::min(p.seconds_left, o_.minutes * 60 - p.seconds);
    return p;
  }

  // Evaluates the weights that predict uses (the average when the run keeps one) on the
  // validation tensors: a line in val.jsonl, the curves redrawn, the callback.
  void validate() {
    const auto t = Clock::now();
    const Metrics m = evaluate_on(averaged_ != nullptr ? *averaged_ : *networks_.net, *val_);
    networks_.net->train();
    ValidationResult v;
    v.iteration = state_.iteration;
    v.epoch =
        loader_.position() == loader_.batches_per_epoch() ? loader_.epoch() + 1 : loader_.epoch();
    v.seconds = std::chrono::duration<double>(Clock::now() - t).count();
    v.images = m.images;
    v.map = m.map;
    v.rel = m.rel_accuracy;
    v.obj_recall = m.obj_recall;
    v.obj_precision = m.obj_precision;
    v.img = m.img_accuracy;
    v.averaged = averaged_ != nullptr;
    std::ofstream(paths_.val, std::ios::app) << validation_json(v).dump() << "\n" << std::flush;
    validated_at_ = state_.iteration;
    write_training_curves(paths_.out);
    if (o_.validated) o_.validated(v);
  }

  // The checkpoint: the weights, the optimiser, the position in the data.
  void save() {
    state_.epoch = loader_.epoch();
    state_.position = loader_.position();
    save_checkpoint(paths_.checkpoint, *networks_.net, *optimiser_.owner, state_, averaged_);
  }

  const TrainOptions& o_;
  const RunPaths& paths_;
  const Clock::time_point start_;
  const c10::Device device_;
  DataLoader loader_;
  const NetConfig config_;
  const std::optional<vmrd::TensorFile> val_;
  Networks networks_;
  VmrnImpl* const averaged_;
  Optimiser optimiser_;
  TrainState state_;
  double seconds_before_ = 0;  // of earlier calls, from the log
  std::ofstream log_;
  std::int64_t validated_at_ = -1;  // the iteration of the latest validation of this call
};

}  // namespace

void check(const TrainOptions& o) {
  check_bounds(o);
  check_run(o, Source{"train: ", false});
}

std::vector<std::string> run_classes(const std::filesystem::path& run) {
  const std::filesystem::path classes = run / "classes.txt";
  if (std::filesystem::exists(classes)) return vmrd::read_class_file(classes);
  std::string data;
  try {
    std::ifstream in(run / "train.json");
    data = json::parse(in).at("data").get<std::string>();
    return vmrd::TensorFile(data).classes();
  } catch (const std::exception& e) {
    throw std::runtime_error(
        run.string() + ": no classes.txt, and the class list of its training " +
        "tensors cannot be read" + (data.empty() ? "" : " (" + data + ")") + ": " + e.what());
  }
}

TrainOptions recipe_options() {
  TrainOptions o;
  o.optimizer = "adam";
  o.lr = 0.001;
  o.weight_decay = 0.01;
  o.lr_decay_at = {0.7, 0.9};
  o.rotate = false;
  o.class_head = true;
  o.lambda_by_pairs = true;
  o.ema = 0.999;
  o.assignment = "atss";
  return o;
}

TrainSummary train(const TrainOptions& given) {
  check_bounds(given);  // first: the only options a resume takes from the call
  const auto start = Clock::now();
  const RunPaths paths(given.out);
  const TrainOptions o = given.resume ? resumed_options(given, paths) : fresh_options(given, paths);
  return Run(o, paths, given.resume, start).run();
}

}  // namespace vmrn

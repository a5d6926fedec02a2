// The training loop behind `vmrn train`: SGD with Nesterov momentum and weight decay (or AdamW), a
// step learning-rate schedule, a detector-only warm-up, checkpoints and exact resumption.
//
// The run folder holds:
// - train.json: the training options of the run (written when the run starts; a resumed run
//   reads them back, so only the stopping criteria, the thread count and the progress callback
//   of a resume's options count);
// - checkpoint.pt: the latest checkpoint (checkpoint.hpp), written every checkpoint_every
//   iterations and at the end; with ema, the averaged weights beside the trained ones;
// - metrics.jsonl: one JSON object a line per iteration: iteration, lr, loss, detection, loc,
//   conf, online, offline, online_pairs, offline_pairs, seconds (since the run began, resumed
//   runs included) and images_per_second (over the iteration). A resumed run first drops the lines
//   after the checkpoint's iteration;
// - val.jsonl (with a validation file): one JSON object a line per validation, at the end of every
//   epoch and at the end of each call: iteration, epoch (epochs completed), seconds, images, mAP,
//   rel_accuracy (null when absent), obj_recall, obj_precision, img_accuracy (fractions, as
//   vmrd eval --json), and weights: "averaged" (the moving average, with ema) or "trained". A
//   resumed run drops the lines after the checkpoint's iteration;
// - curves.png: the training curves (curves.hpp), redrawn at every checkpoint and validation;
// - classes.txt: the training tensors' class list, the names of the network's classes (written
//   when the run starts, or when a resumed run has none).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vmrn {

struct TrainProgress {
  std::int64_t iteration = 0;   // iterations done
  std::int64_t iterations = 0;  // to do in all (0 when the run is bounded by time only)
  double loss = 0, detection = 0, online = 0, offline = 0, lr = 0;
  double images_per_second = 0;  // over the latest iteration
  double seconds = 0;            // since this call began
  double seconds_left = -1;      // estimated, -1 when unknown
};

struct ValidationResult {
  std::int64_t iteration = 0;
  std::size_t epoch = 0;  // epochs completed
  double seconds = 0;     // the validation's own time
  std::size_t images = 0;
  std::optional<double> map, rel;
  double obj_recall = 0, obj_precision = 0, img = 0;
  bool averaged = false;  // of the moving average of the weights (ema), not the trained ones
};

struct TrainOptions {
  std::filesystem::path data;   // training tensors (docs/tensors.md)
  std::filesystem::path out;    // the run folder, created when missing
  std::filesystem::path val;    // validation tensors (empty: none); a resume keeps the run's
  std::string device = "auto";  // resolve_device (device.hpp); not part of the run's options
  std::string config = "compact";
  std::int64_t iterations = 0;  // stop after this many iterations in all (0: no bound)
  double minutes = 0;           // stop after this many minutes of this call (0: no bound)
  std::uint64_t seed = 0;
  int threads = 0;      // libtorch intra-op threads; 0: all cores
  bool resume = false;  // continue the run in `out` from its checkpoint
  std::size_t batch_size = 8;
  bool augment = true;
  // Quarter turns in the augmentation (false: --no-rotate). Images of one camera have an up:
  // faces, shading and what rests on what look different turned.
  bool rotate = true;
  // The augmentation's zoom-out: half of the images are placed on a canvas up to max_expand
  // times each side (1: never; --max-expand). In [1, 4].
  double max_expand = 2.0;
  // "sgd" (Nesterov momentum, L2 weight decay) or "adam" (AdamW: momentum is beta1, beta2 is
  // 0.999, the weight decay is decoupled; rates near 0.001 and a decay near 0.01 suit it).
  std::string optimizer = "sgd";
  double lr = 0.01, momentum = 0.9, weight_decay = 5e-4;
  std::vector<std::int64_t>
      lr_steps;  // at each of these iterations the rate is multiplied by gamma
  // At each of these fractions of the run the rate is multiplied by gamma: a schedule that fits
  // any bound. The fraction done is iteration / iterations under an iteration bound, and under a
  // time bound the training seconds so far (earlier calls included) over those of earlier calls
  // plus this call's minutes. Each in (0, 1); not with lr_steps.
  std::vector<double> lr_decay_at;
  double gamma = 0.1;
  // The relation head's learning rate is lr times this (the schedule applies to both): the head
  // starts from random weights under a loss weighted (1 - mu), a quarter of the detector's.
  double relation_lr_scale = 1;
  std::int64_t warmup = 0;    // detector-only iterations at the start
  bool relation_grad = true;  // false: --no-rel-grad
  bool masks = true;          // the relation head's spatial masks (false: --no-masks)
  bool geometry = true;       // the relation head's pair geometry (false: --no-geometry)
  bool top_down = true;       // the config's top-down path, where it has one (false: --no-top-down)
  bool class_head = false;    // a second look at the detections' classes (NetConfig::class_head)
  // compact's backbone (NetConfig::stride4_convs, stride8_convs, stride16_convs), each in
  // [0, 16]; vgg16 takes none. Unset: the config's. train.json holds the values used; compact
  // runs from before these options had 1, 1 and 0 (and runs from before stride16_convs, 0).
  std::optional<int> stride4_convs, stride8_convs, stride16_convs;
  // compact's stem (NetConfig::patch_stem; --stem patch or convs) and its channels at stride 8
  // (NetConfig::stride8_channels, in [1, 512]); vgg16 takes neither. Unset: the config's.
  // train.json holds the values used; compact runs from before these options had the stem of
  // 3x3 convolutions (false) and 64 channels.
  std::optional<bool> patch_stem;
  std::optional<int> stride8_channels;
  // Default boxes are positive from match_iou and mined as negatives below negative_iou
  // (NetConfig). Unset: the config's match_iou, and negative_iou = match_iou (no neutral zone).
  // train.json holds the values used; runs from before these options used 0.5 and 0.5.
  std::optional<double> match_iou, negative_iou;
  // The hard negative mining's background boxes per positive one (NetConfig::
  // negatives_per_positive; SSD's 3). Unset: the config's. train.json holds the value used; runs
  // from before this option mined 3. At least 1.
  std::optional<int> negatives_per_positive;
  // How default boxes become positive (NetConfig::assignment: "iou" or "atss") and ATSS's cells a
  // source map (NetConfig::atss_top_k, in [1, 64]). Unset: the config's. train.json holds the
  // values used; runs from before these options matched by IoU.
  std::optional<std::string> assignment;
  std::optional<int> atss_top_k;
  // The class head's detections in training (NetConfig::class_score, class_max_detections).
  // Unset: the config's. train.json holds the values used; class-head runs from before these
  // options trained on the online data's detections (0.5 and 10).
  std::optional<double> class_score;
  std::optional<int> class_max_detections;
  // The class head as a second stage (NetConfig::class_head_maps in [1, 2], class_head_convs in
  // [0, 4]) and relations judged per image (NetConfig::relation_context, self-attention layers
  // in [0, 4]). Runs from before these options had 1, 0 and 0.
  int class_head_maps = 1, class_head_convs = 0, relation_context = 0;
  // Default boxes for thin objects (--thin-boxes): every source map's aspect ratios get 3 and 4
  // where they lack them (boxes of 1:3, 3:1, 1:4 and 4:1; NetConfig::aspect_ratios), eight boxes
  // a cell. Runs from before this option had none.
  bool thin_boxes = false;
  std::string rel_data = "both";  // online, offline or both
  // The relation loss's weights (NetConfig::lambda, lambda_by_pairs): online data lambda,
  // offline data 1 - lambda, where both are used; lambda in [0, 1] (--lambda X), or each batch's
  // share of online pairs (--lambda pairs). Runs from before these options had 0.5.
  double lambda = 0.5;
  bool lambda_by_pairs = false;
  // The detection loss's weight (NetConfig::mu): mu * L_det + (1 - mu) * L_rel, in [0, 1]
  // (--mu). Runs from before this option had the paper's 0.5.
  double mu = 0.5;
  // The decay of an exponential moving average of the weights, updated after every step
  // (weight_average.hpp: the ramp average_decay(ema, iteration)), kept in checkpoint.pt beside
  // the trained weights; validation and `vmrn predict` use it. In [0, 1); 0: none (--ema 0).
  // Runs from before this option kept none.
  double ema = 0;
  std::int64_t checkpoint_every = 500;
  std::function<void(const TrainProgress&)> progress;      // after every iteration
  std::function<void(const ValidationResult&)> validated;  // after every validation
};

struct TrainSummary {
  std::int64_t iterations = 0;  // in all, resumed runs included
  double seconds = 0;           // of this call
  std::filesystem::path checkpoint;
};

// The best recipe the project has measured (docs/results.md), what `vmrn train` starts from:
// TrainOptions' own defaults (the paper's: SGD, quarter turns, no class head, lambda 0.5, no
// weight average) changed to AdamW at rate 1e-3 with weight decay 0.01, the rate multiplied by 0.1
// at 70% and 90% of the run, no quarter turns, the class head, the relation loss weighted by its
// pairs, a moving average of the weights (decay 0.999) and ATSS's positives (assignment "atss").
TrainOptions recipe_options();

// The names of a run's classes: RUN/classes.txt, else (runs from before it) the class list of
// the training tensors its train.json names. Throws std::runtime_error naming the folder when
// neither can be read.
std::vector<std::string> run_classes(const std::filesystem::path& run);

// Checks a run's options, the one list of the checks of train() and `vmrn train`: throws
// std::invalid_argument naming the option's flag ("train: --ema is in [0, 1), not 1") for no bound
// at all, a negative or nan minutes, a batch size of 0, an unknown config, optimiser or rel_data,
// lr_decay_at fractions outside (0, 1) or given with lr_steps, a max_expand outside [1, 4], an
// ema outside [0, 1), a lambda or mu outside [0, 1], an lr or relation_lr_scale not positive, a
// match_iou outside (0, 1] or a negative_iou outside [0, match_iou] (the config's when unset),
// negatives_per_positive or class_max_detections below 1, an assignment other than iou or atss,
// an atss_top_k outside [1, 64], a class_score outside [0, 1], a class_head_maps outside [1, 2],
// class_head_convs or relation_context outside [0, 4],
// stride4_convs, stride8_convs or stride16_convs outside [0, 16] or given to vgg16, patch_stem
// given to vgg16, stride8_channels outside [1, 512] or given to vgg16. The options as train.json
// holds them (trainer.cpp's reader and writer) are checked by the same list on resume.
void check(const TrainOptions& options);

// Trains (or resumes) a run. Throws std::invalid_argument for options that check() refuses, an
// unknown device or a validation file with another class list than the training file's,
// std::runtime_error when `out` holds a run and `resume` is off, or `resume` is on and `out` has
// no checkpoint, when a resumed run's train.json does not parse or holds a value that check()
// would refuse (naming the file and the key: "<path>: ema is in [0, 1), not 1"; the backbone
// options are not refused for vgg16 there, as train.json holds the values used), and what the
// tensor file reader and the checkpoint throw.
TrainSummary train(const TrainOptions& options);

}  // namespace vmrn

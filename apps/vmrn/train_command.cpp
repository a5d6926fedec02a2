// vmrn train: trains or resumes a run (vmrn/net/trainer.hpp) with progress on a terminal.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "vmrn/net/device.hpp"
#include "vmrn/net/net_config.hpp"
#include "vmrn/net/trainer.hpp"

namespace vmrn::app {

namespace cli = vmrd::cli;

namespace {

std::string clock_time(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buffer;
}

// %g: 0.05 as 0.05.
std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

int run_train(TrainOptions options, std::ostream& out, std::ostream& err) {
  // Progress on stderr only when both streams are terminals (as vmrd's progress lines).
  const bool terminal = isatty(fileno(stdout)) && isatty(fileno(stderr));
  if (terminal)
    options.progress = [](const TrainProgress& p) {
      std::fprintf(stderr,
                   "\riteration %lld%s  loss %.4f (det %.4f, online %.4f, offline %.4f)  %.1f "
                   "images/s  %s left ",
                   static_cast<long long>(p.iteration),
                   p.iterations > 0 ? ("/" + std::to_string(p.iterations)).c_str() : "", p.loss,
                   p.detection, p.online, p.offline, p.images_per_second,
                   p.seconds_left < 0 ? "?" : clock_time(p.seconds_left).c_str());
      std::fflush(stderr);
    };
  options.validated = [terminal, &out](const ValidationResult& v) {
    const auto percent = [](const std::optional<double>& x) {
      char b[16];
      if (!x) return std::string("n/a");
      std::snprintf(b, sizeof b, "%.1f", 100 * *x);
      return std::string(b);
    };
    if (terminal) std::fputc('\n', stderr);
    out << "validation at iteration " << v.iteration << " (epoch " << v.epoch << ", " << v.images
        << " images" << (v.averaged ? ", averaged weights" : "") << "): mAP " << percent(v.map)
        << "  Rel. " << percent(v.rel) << "  Obj. Rec. " << percent(v.obj_recall) << "  Obj. Prec. "
        << percent(v.obj_precision) << "  Img. " << percent(v.img) << "\n"
        << std::flush;
  };
  try {
    const TrainSummary s = train(options);
    if (terminal) std::fputc('\n', stderr);
    out << "trained to iteration " << s.iterations << " in " << clock_time(s.seconds)
        << "; checkpoint " << s.checkpoint.string() << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    if (terminal) std::fputc('\n', stderr);
    err << e.what() << "\n";
    return kExitUsage;
  }
}

// What `vmrn train` parses: the options, and the flags and texts that become options.
// The options start as the recipe (vmrn::recipe_options); the flags change them.
struct TrainFlags {
  TrainOptions options = recipe_options();
  bool no_augment = false, rotate = false, no_rotate = false, no_rel_grad = false, no_masks = false,
       no_geometry = false, no_top_down = false, class_head = false, no_class_head = false;
  std::string stem, lambda;
};

// The run: its data, folder, device, config, bounds, seed, threads, resumption and batch size.
void add_run_options(CLI::App& sub, TrainFlags& f) {
  sub.add_option("--data", f.options.data, "Training tensors (vmrd export-tensors)")
      ->required()
      ->check(CLI::ExistingFile);
  sub.add_option("--val", f.options.val,
                 "Validation tensors: the metrics after every epoch, in val.jsonl and curves.png")
      ->check(CLI::ExistingFile);
  sub.add_option("--device", f.options.device, device_help());
  sub.add_option("--out", f.options.out, "Run folder: train.json, checkpoint.pt, metrics.jsonl")
      ->required();
  sub.add_option("--config", f.options.config, "Network: compact or vgg16 (default compact)")
      ->check(CLI::IsMember(config_names()));
  auto* iters = sub.add_option("--iters", f.options.iterations, "Stop at this iteration")
                    ->check(cli::whole_number_at_least(1));
  auto* minutes = sub.add_option("--minutes", f.options.minutes, "Stop after this many minutes")
                      ->check(cli::positive_number());
  iters->excludes(minutes);
  sub.add_option("--seed", f.options.seed,
                 "Seed of the initial weights, the order and augmentation")
      ->check(cli::seed_number());
  sub.add_option("--threads", f.options.threads, "libtorch threads (default: all cores)")
      ->check(cli::whole_number_at_least(1));
  sub.add_flag("--resume", f.options.resume, "Continue the run in --out from its checkpoint");
  sub.add_option("--batch", f.options.batch_size, "Images per batch (default 8)")
      ->check(cli::whole_number_at_least(1));
}

// The optimiser, its rate and schedule, the warm-up and the checkpoints.
void add_schedule_options(CLI::App& sub, TrainFlags& f) {
  sub.add_option("--optimizer", f.options.optimizer,
                 "adam (AdamW, weight decay 0.01; trains compact faster, docs/results.md; the "
                 "default) or sgd (Nesterov momentum 0.9, weight decay 5e-4; the paper's)")
      ->check(CLI::IsMember({"sgd", "adam"}));
  sub.add_option("--lr", f.options.lr, "Learning rate (default 0.01 with sgd, 0.001 with adam)")
      ->check(cli::positive_number());
  auto* steps = sub.add_option("--lr-steps", f.options.lr_steps,
                               "Iterations at which the rate is multiplied by 0.1")
                    ->delimiter(',');
  auto* decay = sub.add_option("--lr-decay-at", f.options.lr_decay_at,
                               "Fractions of the run (of --iters or of --minutes) at which the "
                               "rate is multiplied by 0.1 (default 0.7,0.9; none with --lr-steps)")
                    ->delimiter(',');
  steps->excludes(decay);
  sub.add_option("--relation-lr", f.options.relation_lr_scale,
                 "The relation head's rate as a multiple of --lr (default 1)")
      ->check(cli::positive_number());
  sub.add_option("--warmup", f.options.warmup, "Detector-only iterations at the start (default 0)")
      ->check(cli::whole_number_at_least(0));
  sub.add_option("--checkpoint-every", f.options.checkpoint_every,
                 "Iterations between checkpoints (default 500)")
      ->check(cli::whole_number_at_least(1));
}

// The augmentation.
void add_augmentation_options(CLI::App& sub, TrainFlags& f) {
  CLI::Option* augment_off =
      sub.add_flag("--no-augment", f.no_augment, "Train on the images as they are");
  CLI::Option* rotate =
      sub.add_flag("--rotate", f.rotate,
                   "Augment with quarter turns too (the paper's; off by default, as the images of "
                   "one camera have an up)")
          ->excludes(augment_off);
  sub.add_flag("--no-rotate", f.no_rotate, "Augment without quarter turns (the default)")
      ->excludes(augment_off)
      ->excludes(rotate);
  sub.add_option("--max-expand", f.options.max_expand,
                 "Zoom-out: half of the images go on a canvas up to this many times each side "
                 "(1: none; default 2)")
      ->check(cli::number_in(1, 4))
      ->excludes(augment_off);
}

// The network: the relation head, the class head and compact's backbone.
void add_network_options(CLI::App& sub, TrainFlags& f) {
  sub.add_flag("--no-rel-grad", f.no_rel_grad,
               "The relation loss does not reach the shared features");
  sub.add_flag("--no-masks", f.no_masks,
               "The paper's relation head: no spatial masks of the pair in the union branch");
  sub.add_flag("--no-geometry", f.no_geometry,
               "No pair geometry (the two boxes as numbers) in the relation head");
  sub.add_flag("--no-top-down", f.no_top_down,
               "compact without the top-down path into the shared map (vgg16 has none)");
  CLI::Option* no_class_head =
      sub.add_flag("--no-class-head", f.no_class_head,
                   "No second look at the detections' classes (the paper's detector)");
  sub.add_flag("--class-head", f.class_head,
               "A second look at each detection's class from its ROI-aligned features, its "
               "score the geometric mean of the two classifiers' (the default)")
      ->excludes(no_class_head);
  // compact's backbone depth and the class head's boxes; the help gives the config's defaults.
  const NetConfig compact = make_config("compact", 1);
  sub.add_option("--class-score", f.options.class_score,
                 "The class head trains on the detections of at least this score (default " +
                     short_number(compact.class_score) + ")")
      ->check(cli::number_in(0, 1))
      ->excludes(no_class_head);
  sub.add_option("--class-max-detections", f.options.class_max_detections,
                 "The class head trains on at most this many detections an image, best first "
                 "(default " +
                     std::to_string(compact.class_max_detections) + ")")
      ->check(cli::whole_number_at_least(1))
      ->excludes(no_class_head);
  sub.add_option("--class-head-maps", f.options.class_head_maps,
                 "The class head pools each box from the first N source maps: 1 the shared "
                 "stride-8 map, 2 also the stride-16 map (default " +
                     std::to_string(compact.class_head_maps) + ")")
      ->check(cli::whole_number_in(1, 2))
      ->excludes(no_class_head);
  sub.add_option("--class-head-convs", f.options.class_head_convs,
                 "3x3 convolutions on the class head's pooled box features before its fully "
                 "connected layers (default " +
                     std::to_string(compact.class_head_convs) + ")")
      ->check(cli::whole_number_in(0, 4))
      ->excludes(no_class_head);
  sub.add_flag("--thin-boxes", f.options.thin_boxes,
               "Default boxes for thin objects: aspect ratios 3 and 4 (1:3, 3:1, 1:4, 4:1) on "
               "every source map, eight boxes a cell");
  sub.add_option("--relation-context", f.options.relation_context,
                 "Self-attention layers over each image's objects before the relation head's "
                 "pair classifier: relations judged per image (default " +
                     std::to_string(compact.relation_context) + ", each pair alone)")
      ->check(cli::whole_number_in(0, 4));
  for (const auto& [flag, value, fallback, what] :
       {std::tuple{"--stride4-convs", &f.options.stride4_convs, compact.stride4_convs,
                   "32 channels at stride 4 after the downsampling one"},
        {"--stride8-convs", &f.options.stride8_convs, compact.stride8_convs,
         "--stride8-channels channels at stride 8 after the downsampling one, the last giving "
         "the shared map"},
        {"--stride16-convs", &f.options.stride16_convs, compact.stride16_convs,
         "128 channels at stride 16 after the downsampling one, the last giving the second "
         "source map and the top-down path's input"}})
    sub.add_option(flag, *value,
                   std::string("compact: 3x3 convolutions of ") + what + " (default " +
                       std::to_string(fallback) + ")")
        ->check(cli::whole_number_in(0, 16));
  sub.add_option(
         "--stem", f.stem,
         std::string("compact: patch (one 4x4 convolution of stride 4 to 32 channels) or "
                     "convs (3x3 convolutions of stride 2 to 16, then 32 channels) (default ") +
             (compact.patch_stem ? "patch" : "convs") + ")")
      ->check(CLI::IsMember({"patch", "convs"}));
  sub.add_option("--stride8-channels", f.options.stride8_channels,
                 "compact: channels at stride 8, and so of the shared map (default " +
                     std::to_string(compact.stride8_channels) + ")")
      ->check(cli::whole_number_in(1, 512));
}

// The losses: matching, hard negatives, the relation data and weights, and the average of the
// weights.
void add_loss_options(CLI::App& sub, TrainFlags& f) {
  const NetConfig compact = make_config("compact", 1);  // the help gives its defaults
  sub.add_option("--match-iou", f.options.match_iou,
                 "IoU with a ground truth from which a default box is positive (default 0.5, as "
                 "in SSD)")
      ->check(cli::number_above_at_most(0, 1));
  sub.add_option("--negative-iou", f.options.negative_iou,
                 "Default boxes whose IoU is in [this, --match-iou) are not mined as negatives "
                 "(default: --match-iou, none)")
      ->check(cli::number_in(0, 1));
  sub.add_option("--negatives-per-positive", f.options.negatives_per_positive,
                 "The hard negative mining's background boxes per positive one (default " +
                     std::to_string(compact.negatives_per_positive) + ", as in SSD)")
      ->check(cli::whole_number_at_least(1));
  sub.add_option("--assign", f.options.assignment,
                 "How default boxes become positive: atss (per object, from the mean plus the "
                 "standard deviation of the IoUs of its nearest default boxes; the default) or "
                 "iou (from --match-iou, as in SSD)")
      ->check(CLI::IsMember({"iou", "atss"}));
  sub.add_option("--atss-top-k", f.options.atss_top_k,
                 "atss: the cells of each source map nearest an object's centre whose default "
                 "boxes are its candidates (default " +
                     std::to_string(compact.atss_top_k) + ")")
      ->check(cli::whole_number_in(1, 64));
  sub.add_option("--rel-data", f.options.rel_data,
                 "Relation data: online, offline or both (default)")
      ->check(CLI::IsMember({"online", "offline", "both"}));
  sub.add_option("--lambda", f.lambda,
                 "The online relation data's weight in the relation loss, the offline data's "
                 "being 1 - this: pairs (each batch's share of online pairs: the mean over all "
                 "its pairs; the default) or a number in [0, 1] (the paper's 0.5)")
      ->check(
          [](const std::string& v) -> std::string {
            const std::optional<double> x = cli::parse_number(v);
            if (v == "pairs" || (x && *x >= 0 && *x <= 1)) return "";
            return "a number in [0, 1] or pairs, not '" + v + "'";
          },
          "NUMBER in [0, 1] or pairs");
  sub.add_option("--mu", f.options.mu,
                 "The detection loss's weight, the relation loss's being 1 - this (default 0.5, "
                 "the paper's)")
      ->check(cli::number_in(0, 1));
  sub.add_option("--ema", f.options.ema,
                 "Keep a moving average of the weights with this decay (0.999: about the last "
                 "1,000 steps), which validation and predict use (0: none; default 0.999)")
      ->check(cli::number_at_least_below(0, 1));
}

// The options that the parsed flags give, with the defaults that depend on other flags.
TrainOptions options_of(const TrainFlags& f, const CLI::App& sub) {
  TrainOptions options = f.options;
  if (sub.count("--stem") > 0) options.patch_stem = f.stem == "patch";
  if (f.lambda == "pairs") {
    options.lambda_by_pairs = true;
  } else if (!f.lambda.empty()) {
    options.lambda_by_pairs = false;
    options.lambda = std::stod(f.lambda);
  }
  options.augment = !f.no_augment;
  options.rotate = f.rotate;
  options.class_head = !f.no_class_head;
  options.relation_grad = !f.no_rel_grad;
  options.masks = !f.no_masks;
  options.geometry = !f.no_geometry;
  options.top_down = !f.no_top_down;
  if (sub.count("--lr-steps") > 0) options.lr_decay_at.clear();
  if (options.optimizer == "sgd") {  // the recipe's rate and decay are AdamW's
    if (sub.count("--lr") == 0) options.lr = 0.01;
    options.weight_decay = 5e-4;
  }
  return options;
}

}  // namespace

CLI::App* add_train_command(CLI::App& app, Runner& run) {
  auto flags = std::make_shared<TrainFlags>();
  CLI::App* sub = app.add_subcommand("train", "Train (or resume) VMRN on training tensors");
  add_run_options(*sub, *flags);
  add_schedule_options(*sub, *flags);
  add_augmentation_options(*sub, *flags);
  add_network_options(*sub, *flags);
  add_loss_options(*sub, *flags);
  sub->callback([sub] {
    if (sub->count("--iters") == 0 && sub->count("--minutes") == 0)
      throw CLI::ValidationError("--iters or --minutes is required");
  });
  run = [flags, sub] { return run_train(options_of(*flags, *sub), std::cout, std::cerr); };
  return sub;
}

}  // namespace vmrn::app

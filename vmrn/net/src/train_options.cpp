#include "train_options.hpp"

#include <string>
#include <vector>

#include "vmrn/net/net_config.hpp"

namespace vmrn {

nlohmann::ordered_json options_json(const TrainOptions& o) {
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
          {"class_head_maps", o.class_head_maps},
          {"class_head_convs", o.class_head_convs},
          {"relation_context", o.relation_context},
          {"thin_boxes", o.thin_boxes},
          {"stride4_convs", o.stride4_convs.value_or(0)},
          {"stride8_convs", o.stride8_convs.value_or(0)},
          {"stride16_convs", o.stride16_convs.value_or(0)},
          {"patch_stem", o.patch_stem.value_or(false)},
          {"stride8_channels", o.stride8_channels.value_or(0)},
          {"match_iou", o.match_iou.value_or(0.5)},
          {"negative_iou", o.negative_iou.value_or(0.5)},
          {"negatives_per_positive", o.negatives_per_positive.value_or(3)},
          {"assignment", o.assignment.value_or("iou")},
          {"atss_top_k", o.atss_top_k.value_or(9)},
          {"rel_data", o.rel_data},
          {"lambda", o.lambda},
          {"lambda_by_pairs", o.lambda_by_pairs},
          {"mu", o.mu},
          {"ema", o.ema},
          {"checkpoint_every", o.checkpoint_every}};
}

TrainOptions options_from_json(const nlohmann::ordered_json& j, const TrainOptions& resume) {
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
  // ... and pooled from the shared map alone into fully connected layers; runs from before
  // relation_context judged each pair alone.
  const auto integer = [&](const char* key, int missing) {
    return j.contains(key) ? j.at(key).get<int>() : missing;
  };
  o.class_head_maps = integer("class_head_maps", 1);
  o.class_head_convs = integer("class_head_convs", 0);
  o.relation_context = integer("relation_context", 0);
  o.thin_boxes = j.contains("thin_boxes") && j.at("thin_boxes").get<bool>();
  // Runs from before the matching options matched as SSD does.
  o.match_iou = j.contains("match_iou") ? j.at("match_iou").get<double>() : 0.5;
  o.negative_iou = j.contains("negative_iou") ? j.at("negative_iou").get<double>() : 0.5;
  // ... and mined 3 negatives per positive.
  o.negatives_per_positive =
      j.contains("negatives_per_positive") ? j.at("negatives_per_positive").get<int>() : 3;
  // ... and matched by IoU.
  o.assignment = j.contains("assignment") ? j.at("assignment").get<std::string>() : "iou";
  o.atss_top_k = j.contains("atss_top_k") ? j.at("atss_top_k").get<int>() : 9;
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

}  // namespace vmrn

// The full VMRN: shared features -> SSD head (detections) and OP2L + relation head (manipulation
// relations), trained end to end with
//   L = mu * L_det + (1 - mu) * (lambda * L_online + (1 - lambda) * L_offline),
// L_det the multibox loss (loc + conf), L_online and L_offline the mean cross entropy over the
// pairs of the online and offline relation data (relation_data.hpp). With only one kind of
// relation data enabled (config.online / config.offline) it takes the whole (1 - mu). A kind of
// data with no pair in the batch adds 0. With config.lambda_by_pairs, lambda is the batch's
// share of online pairs (relation_lambda): the relation term is the mean over all its pairs. With
// config.relation_grad off (--no-rel-grad) OP2L pools from a detached copy of the shared map, so
// the relation loss trains only the relation head. With config.class_head, the detector's term also
// holds the class head's loss:
//   L = mu * (L_det + L_class) + ...,
// L_class the mean cross entropy of the class head (class_head.hpp) over the batch's
// ground-truth boxes (their classes) and the detector's detections of score >= class_score, at
// most class_max_detections an image (the class of the ground truth each overlaps most by at least
// online_min_iou, else the background), from the shared map (not detached: it is the detector's).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>

#include "vmrn/net/backbone.hpp"
#include "vmrn/net/batch.hpp"
#include "vmrn/net/class_head.hpp"
#include "vmrn/net/detection_output.hpp"
#include "vmrn/net/net_config.hpp"
#include "vmrn/net/relation_head.hpp"

namespace vmrn {

struct VmrnOutput {
  std::vector<at::Tensor> maps;  // the backbone's source maps; maps[0] is the shared map
  at::Tensor loc;                // [B, P, 4] offsets to the default boxes
  at::Tensor conf;               // [B, P, C + 1] class logits, 0 background
  const at::Tensor& shared() const { return maps.front(); }
};

struct VmrnLoss {
  at::Tensor total, detection, loc, conf, online, offline;  // scalars; detection = loc + conf
  at::Tensor cls;  // scalar, the class head's loss (0 without the head)
  std::int64_t positives = 0, online_pairs = 0, offline_pairs = 0, class_boxes = 0;
};

// The lambda of a batch with these pair counts: 0 without online data, 1 without offline data;
// with both, config.lambda, or with config.lambda_by_pairs online / (online + offline), 0 where
// the batch has no pair at all.
double relation_lambda(const NetConfig& config, std::int64_t online_pairs,
                       std::int64_t offline_pairs);

class VmrnImpl : public torch::nn::Module {
 public:
  explicit VmrnImpl(NetConfig config);

  const NetConfig& config() const { return config_; }
  // [P, 4] default boxes (centre form), a buffer (moves with the module).
  const at::Tensor& priors() const { return priors_; }
  Backbone backbone() const { return backbone_; }
  RelationHead relation_head() const { return relation_; }
  // The second look at the detections' classes; null without config.class_head.
  ClassHead class_head() const { return class_head_; }

  // forward(images) = heads(features(images)): the two halves, timed apart by `vmrn bench`.
  VmrnOutput forward(const at::Tensor& images);
  // The backbone's source maps of [B, 3, S, S] images; maps[0] is the shared map.
  std::vector<at::Tensor> features(const at::Tensor& images);
  // The SSD head's loc and conf on the source maps (moved into the output).
  VmrnOutput heads(std::vector<at::Tensor> maps);

  // OP2L and the relation head on `shared` [B, C, H, W] for boxes[b] and pairs[b] of each
  // image: [sum p_b, 3] logits, images in order.
  at::Tensor relation_logits(const at::Tensor& shared, const std::vector<at::Tensor>& boxes,
                             const std::vector<at::Tensor>& pairs);
  // Per image, relation probabilities of every unordered pair of boxes[b]
  // (unordered_pair_scores: both directions averaged), [n_b (n_b - 1) / 2, 3].
  std::vector<at::Tensor> relation_scores(const at::Tensor& shared,
                                          const std::vector<at::Tensor>& boxes);

  // config.detection_scores "class": vmrn::detect; "objectness": select_objects (class-agnostic;
  // rescore then scores the classes).
  std::vector<Detections> detect(const VmrnOutput& out) const;
  // Changes config.detection_scores of a trained network ("class" or "objectness"; `vmrn predict
  // --scores`): how it scores, not what it learned. Throws std::invalid_argument for another.
  void set_detection_scores(const std::string& mode);

  // The class head's logits [sum n_b, C + 1] (background first) for boxes[b] [n_b, 4] of each
  // image of the source maps `maps` (VmrnOutput::maps; the first config.class_head_maps of them
  // are pooled). Throws std::logic_error without config.class_head, std::invalid_argument for
  // fewer maps.
  at::Tensor class_logits(const std::vector<at::Tensor>& maps,
                          const std::vector<at::Tensor>& boxes);
  // With config.class_head, each detection's score becomes sqrt(score * q), q the class head's
  // probability of the detection's class at its box (with `flipped_maps` not empty, the source
  // maps of the images flipped left to right: the mean of q there, the box mirrored, and q here),
  // and each image's detections are sorted again, best first (equal scores keep their order).
  // Without the head, `detections` unchanged. With config.detection_scores "objectness" the
  // detections are select_objects' and become score_objects' detections: P(class | object) the
  // class head's class probabilities over their sum, or without the head the SSD head's
  // (Detections::class_probs).
  std::vector<Detections> rescore(const std::vector<at::Tensor>& maps,
                                  const std::vector<at::Tensor>& flipped_maps,
                                  std::vector<Detections> detections);

  // Horizontal-flip test-time augmentation (vmrn predict --flip). `flipped` is forward() of the
  // same images flipped left to right, `flipped_shared` its shared map. Detections: the mean of
  // the two passes per default box (average_mirrored, before NMS); relation scores: the mean of
  // relation_scores on `shared` and on `flipped_shared` with the boxes mirrored (mirror_boxes).
  std::vector<Detections> detect(const VmrnOutput& out, const VmrnOutput& flipped) const;
  std::vector<at::Tensor> relation_scores(const at::Tensor& shared,
                                          const at::Tensor& flipped_shared,
                                          const std::vector<at::Tensor>& boxes);

  // The training loss of a batch. `relations` off: the detector-only warm-up (total = L_det, the
  // relation terms 0 and not computed).
  VmrnLoss loss(const Batch& batch, bool relations = true);

 private:
  NetConfig config_;
  Backbone backbone_{nullptr};
  torch::nn::ModuleList loc_heads_{nullptr}, conf_heads_{nullptr};
  RelationHead relation_{nullptr};
  ClassHead class_head_{nullptr};
  at::Tensor priors_;
  at::Tensor mirror_;  // mirror_permutation(priors_), on the CPU (not a buffer: no state)
};
TORCH_MODULE(Vmrn);

}  // namespace vmrn
